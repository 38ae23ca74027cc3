#include "tools/launcher/stop.hpp"

#include <nlohmann/json.hpp>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <ostream>
#include <thread>

#include "tools/launcher/proc.hpp"

namespace forehand::tools {

namespace fs = std::filesystem;

namespace {

struct Proc {
  std::string name;  // "launcher" or "group/app"
  pid_t pid = -1;
  long long start_ticks = -1;
  bool alive() const { return process_alive(pid, start_ticks); }
};

bool read_launch_json(const fs::path& run_dir, nlohmann::json& out) {
  std::ifstream f(run_dir / "launch.json");
  if (!f) return false;
  try {
    out = nlohmann::json::parse(f);
  } catch (const nlohmann::json::exception&) {
    return false;
  }
  return out.is_object();
}

Proc launcher_of(const nlohmann::json& j) {
  const auto& l = j.value("launcher", nlohmann::json::object());
  return {"launcher", l.value("pid", -1), l.value("start_ticks", -1LL)};
}

std::vector<Proc> alive_of(const std::vector<Proc>& ps) {
  std::vector<Proc> out;
  for (const auto& p : ps)
    if (p.alive()) out.push_back(p);
  return out;
}

// Waits until none of `ps` runs, polling /proc, for at most `seconds`; true when all are gone.
bool wait_gone(const std::vector<Proc>& ps, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!alive_of(ps).empty()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return true;
}

void signal_all(const std::vector<Proc>& ps, int sig, std::ostream& out) {
  for (const auto& p : ps) {
    if (kill(p.pid, sig) != 0 && errno != ESRCH) {
      out << "forehand stop: cannot signal " << p.name << " (pid " << p.pid << "): " << std::strerror(errno) << "\n";
    }
  }
}

}  // namespace

fs::path launches_dir() {
  if (const char* d = std::getenv("FOREHAND_STATE_DIR"); d && *d) return fs::path(d) / "launches";
  if (const char* d = std::getenv("XDG_RUNTIME_DIR"); d && *d) return fs::path(d) / "forehand" / "launches";
  return fs::path("/tmp") / ("forehand-" + std::to_string(getuid())) / "launches";
}

LaunchRegistration::LaunchRegistration(const fs::path& run_dir) {
  std::error_code ec;
  const fs::path dir = launches_dir();
  fs::create_directories(dir, ec);
  entry_ = dir / std::to_string(getpid());
  fs::remove(entry_, ec);  // a dead launcher's entry with our pid
  fs::create_directory_symlink(fs::absolute(run_dir), entry_, ec);
  if (ec) entry_.clear();
}

LaunchRegistration::~LaunchRegistration() {
  std::error_code ec;
  if (!entry_.empty()) fs::remove(entry_, ec);
}

std::vector<fs::path> running_launches(const std::string& mission_id, int shoreside_port) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(launches_dir(), ec)) {
    std::error_code link_ec;
    const fs::path run_dir = fs::read_symlink(e.path(), link_ec);
    nlohmann::json j;
    // A launch registers after writing launch.json, so an entry without a readable one (its run
    // directory removed) or with a dead launcher (killed before it could unregister) is stale.
    if (link_ec || !read_launch_json(run_dir, j) || !launcher_of(j).alive()) {
      fs::remove(e.path(), link_ec);
      continue;
    }
    if (j.value("mission_id", "") == mission_id && j.value("shoreside_port", 0) == shoreside_port) out.push_back(run_dir);
  }
  return out;
}

int stop_launch(const fs::path& run_dir, double timeout_s, std::ostream& out) {
  nlohmann::json j;
  if (!read_launch_json(run_dir, j)) {
    out << "forehand stop: " << run_dir.string() << ": no readable launch.json; not the run directory of a forehand launch\n";
    return kStopBadArgs;
  }
  const Proc launcher = launcher_of(j);
  if (launcher.pid <= 0) {
    out << "forehand stop: " << run_dir.string()
        << "/launch.json names no launcher (written by an older forehand); end its processes by their pids\n";
    return kStopBadArgs;
  }
  std::vector<Proc> children;
  for (const auto& p : j.value("processes", nlohmann::json::array())) {
    children.push_back({p.value("group", "") + "/" + p.value("app", ""), p.value("pid", -1), p.value("start_ticks", -1LL)});
  }
  const std::string where = "forehand stop: " + run_dir.string() + ": ";
  const bool launcher_up = launcher.alive();
  if (!launcher_up && alive_of(children).empty()) {
    out << where << "not running (launcher pid " << launcher.pid << " has ended and none of its processes is left)\n";
    return kStopNotRunning;
  }
  int rc = kStopOk;
  if (launcher_up) {
    out << where << "SIGTERM to launcher pid " << launcher.pid << ", waiting up to " << timeout_s
        << " s for it to stop its processes and write summary.json\n";
    signal_all({launcher}, SIGTERM, out);
    if (!wait_gone({launcher}, timeout_s)) {
      out << where << "launcher pid " << launcher.pid << " did not end within " << timeout_s << " s; SIGKILL\n";
      signal_all({launcher}, SIGKILL, out);
      wait_gone({launcher}, 5);
      rc = kStopKilled;
    }
  } else {
    out << where << "launcher pid " << launcher.pid << " has already ended; ending the processes it left\n";
    rc = kStopKilled;
  }
  // Children end with their launcher (SIGTERM on its death); whatever is left gets the same
  // treatment the launcher gives: SIGTERM, then SIGKILL after 5 s.
  std::vector<Proc> left = alive_of(children);
  if (!left.empty()) {
    signal_all(left, SIGTERM, out);
    if (!wait_gone(left, 5)) {
      left = alive_of(left);
      out << where << left.size() << " process(es) still running 5 s after SIGTERM; SIGKILL\n";
      signal_all(left, SIGKILL, out);
      wait_gone(left, 2);
      rc = kStopKilled;
    }
  }
  left = alive_of(children);
  if (launcher.alive()) left.push_back(launcher);
  if (!left.empty()) {
    out << where << "could not end:";
    for (const auto& p : left) out << " " << p.name << " (pid " << p.pid << ")";
    out << "\n";
    return kStopKilled;
  }
  const bool summary = fs::exists(run_dir / "summary.json");
  out << where << "stopped: launcher and " << children.size() << " processes ended; summary.json "
      << (summary ? "written" : "missing (the launcher was killed before writing it)") << "\n";
  return summary ? rc : kStopKilled;
}

}  // namespace forehand::tools
