#include "tools/launcher/launch.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>
#include <vector>

#include "clock/clock.hpp"
#include "host/process_host.hpp"
#include "tools/launcher/proc.hpp"
#include "tools/launcher/stop.hpp"
#include "tools/summary/summary.hpp"
#include "shoreside/shoreside_apps.hpp"
#include "shoreside/viewer/viewer_app.hpp"
#include "vehicles/vessel_apps.hpp"

namespace forehand::tools {

namespace fs = std::filesystem;

namespace {

// Wall seconds after the mission's end at which an app ends by itself (see the --duration it gets).
constexpr double kAppDeadlineWallS = 5.0;

struct Child {
  std::string group;  // vessel name, or "loggers"
  std::string app;    // sim, pid, helm, logger
  pid_t pid = -1;
  bool running = true;
  int status = 0;
  fs::path output;
  long peak_rss_kb = -1;  // VmHWM just before shutdown
  std::vector<std::string> argv;
};

// Starts argv with stdout and stderr to `output`, in process group `pgid` (0 = a new group).
// The child gets SIGTERM when the launcher dies, however it dies (kill -9 included), so no app
// or logger outlives its launch.
pid_t spawn(const std::vector<std::string>& argv, const fs::path& output, pid_t pgid) {
  const pid_t launcher = getpid();
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    // A launcher that died between fork() and prctl() sends no signal: check it is still there.
    if (getppid() != launcher) _exit(1);
    setpgid(0, pgid);
    const int fd = open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, 0);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    std::perror(("exec " + argv[0]).c_str());
    _exit(127);
  }
  setpgid(pid, pgid == 0 ? pid : pgid);  // also here, so the group exists before we signal it
  return pid;
}

std::string describe_exit(int status) {
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + strsignal(WTERMSIG(status));
  return "stopped";
}

void reap(std::vector<Child>& children, bool report, int& died) {
  for (auto& c : children) {
    if (!c.running) continue;
    int status = 0;
    if (waitpid(c.pid, &status, WNOHANG) == c.pid) {
      c.running = false;
      c.status = status;
      if (report) {
        ++died;
        std::cerr << "forehand launch: " << c.group << "/" << c.app << " (pid " << c.pid << ") " << describe_exit(status)
                  << " - see " << c.output.string() << "\n";
      }
    }
  }
}

// SIGTERM to the apps (or the loggers), SIGKILL to whatever is left after 5 s.
void stop_all(std::vector<Child>& children, bool loggers) {
  for (auto& c : children) {
    if (!c.running || ((c.app == "logger") != loggers)) continue;
    c.peak_rss_kb = peak_rss_kb(c.pid);
    kill(c.pid, SIGTERM);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  int ignored = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    reap(children, false, ignored);
    bool any = false;
    for (auto& c : children) any = any || (c.running && ((c.app == "logger") == loggers));
    if (!any) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (auto& c : children) {
    if (c.running && ((c.app == "logger") == loggers)) {
      kill(c.pid, SIGKILL);
      waitpid(c.pid, &c.status, 0);
      c.running = false;
    }
  }
}

// The viewer writes its address once it serves (the port may be the next free one): wait a
// moment for it and print it, the way a user expects to learn where to point the browser.
void announce_viewer(const fs::path& file, bool quiet) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < deadline && !fs::exists(file)) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("address")) {
    std::cerr << "forehand launch: the viewer did not start serving within 5 s (see apps/shoreside_viewer.log)\n";
  } else if (!quiet) {
    std::cerr << "forehand launch: viewer at " << j["address"].get<std::string>() << "\n";
  }
}

}  // namespace

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

int launch(const mission::Mission& m, const std::string& mission_file, const RunDir& dir, const LaunchOptions& opt,
           nlohmann::json* summary_out) {
  host::install_stop_handlers();
  write_mission_as_run(dir, m);
  const fs::path mission_path = fs::absolute(mission_file);

  std::vector<Child> children;
  auto wanted = [&](const std::string& group) {
    return opt.only.empty() || std::find(opt.only.begin(), opt.only.end(), group) != opt.only.end();
  };
  // Loggers first, so the first messages of every app are recorded.
  std::vector<std::pair<std::string, int>> communities;
  if (wanted("shoreside")) communities.emplace_back("shoreside", m.shoreside_port);
  for (const auto& v : m.vessels)
    if (wanted(v.name)) communities.emplace_back(v.name, v.port);
  pid_t logger_group = 0;
  for (const auto& [name, port] : communities) {
    Child c{"loggers", "logger", -1, true, 0, dir.apps() / ("logger_" + name + ".log"), -1, {}};
    const bool liblcm = host::uses_liblcm_receiver();
    const std::string logger = liblcm ? "lcm-logger" : (opt.bin_dir / "forehand-logger").string();
    std::vector<std::string> argv{logger, "--flush-interval=200", "--lcm-url=" + mission::udpm_url(m, port) + "&recv_buf_size=4194304",
                                  dir.log_of(name).string()};
    if (liblcm) argv.insert(argv.begin() + 1, {"-q", "-f"});
    c.pid = spawn(argv,
                  c.output, logger_group);
    if (logger_group == 0) logger_group = c.pid;
    children.push_back(c);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));

  // Mission time 0 a little in the future: every app is up and subscribed when it starts.
  // Launches on other machines share the epoch they are given.
  const double wall0 = opt.wall0 > 0 ? opt.wall0 : clock::WarpClock::wall_now() + 1.0;
  clock::WarpClock clk{0, wall0, m.warp};
  char wall0_text[64];
  std::snprintf(wall0_text, sizeof wall0_text, "%.6f", wall0);
  char warp_text[32];
  std::snprintf(warp_text, sizeof warp_text, "%g", m.warp);
  // Each app also ends by itself a little after the mission's end (5 s of wall time later, after
  // the launcher's own stop), in case the launcher is stopped or hung rather than dead.
  char deadline_text[32];
  std::snprintf(deadline_text, sizeof deadline_text, "%.3f", m.duration + kAppDeadlineWallS * m.warp);
  // The viewer's page commands the fleet only with this launch's token (printed, and kept in
  // launch.json for `forehand view` and for whoever may command this launch).
  const std::string viewer_token = shoreside::new_page_token();
  const fs::path viewer_file = fs::absolute(dir.root) / "viewer.json";
  // One process group per vessel and one for the shoreside, so each can be signalled whole.
  auto start_group = [&](const std::string& group_name, const std::vector<const app::AppInfo*>& apps) {
    pid_t group = 0;
    for (const auto* info : apps) {
      Child c{group_name, info->kind, -1, true, 0, dir.apps() / (group_name + "_" + info->kind + ".log"), -1, {}};
      std::vector<std::string> argv{(opt.bin_dir / ("forehand-" + info->kind)).string(), mission_path.string(),
                                    "--warp", warp_text, "--wall0", wall0_text, "--duration", deadline_text,
                                    // An app restarted by hand with this argv picks its state up from the run's logs.
                                    "--run-dir", fs::absolute(dir.root).string()};
      if (!info->shoreside) argv.insert(argv.end(), {"--vessel", group_name});
      if (info->kind == "viewer") argv.insert(argv.end(), {"--token", viewer_token, "--url-file", viewer_file.string()});
      c.pid = spawn(argv, c.output, group);
      c.argv = argv;
      if (c.pid < 0) std::cerr << "forehand launch: cannot start " << group_name << "/" << info->kind << "\n";
      if (group == 0) group = c.pid;
      children.push_back(c);
    }
  };
  if (wanted("shoreside")) start_group("shoreside", shoreside::launched_shoreside_apps(m));
  for (const auto& v : m.vessels)
    if (wanted(v.name)) start_group(v.name, vehicles::vessel_apps(m, v));
  // launch.json: the shared clock and every process, so a group or an app can be restarted by
  // hand against the running mission (e.g. on another machine, or after a crash).
  // The launcher's and each process's pid with its start time let `forehand stop` end exactly
  // these processes, never a later process that got a reused pid.
  nlohmann::json info = {{"wall0", wall0},
                         {"warp", m.warp},
                         {"mission", mission_path.string()},
                         {"mission_id", m.id},
                         {"shoreside_port", m.shoreside_port},
                         {"launcher", {{"pid", getpid()}, {"start_ticks", process_start_ticks(getpid())}}},
                         {"processes", nlohmann::json::array()}};
  for (const auto& c : children) {
    info["processes"].push_back({{"group", c.group}, {"app", c.app}, {"pid", c.pid},
                                 {"start_ticks", process_start_ticks(c.pid)}, {"argv", c.argv}});
  }
  const bool with_viewer = wanted("shoreside") && shoreside::viewer_settings(m).present;
  if (with_viewer) info["viewer"] = {{"token", viewer_token}, {"url_file", viewer_file.string()}};
  write_file_atomically(dir.root / "launch.json", info.dump(2) + "\n");
  const LaunchRegistration registration(dir.root);  // `forehand stop MISSION` finds the launch by it
  if (!opt.quiet) {
    std::cerr << "forehand launch: " << m.vessels.size() << " vessel group(s), " << children.size()
              << " processes, warp " << m.warp << ", run directory " << dir.root.string() << "\n";
  }
  if (with_viewer) announce_viewer(viewer_file, opt.quiet);

  int died = 0;
  double next_progress = 0;
  const bool tty = isatty(fileno(stderr));
  while (!host::stop_requested()) {
    const double t = clk.now();
    if (t >= m.duration) break;
    reap(children, true, died);
    if (!opt.quiet && t >= next_progress) {
      std::fprintf(stderr, tty ? "\r  mission time %6.0f / %.0f s" : "  mission time %6.0f / %.0f s\n", std::max(0.0, t), m.duration);
      next_progress = t + (tty ? 10 : m.duration / 4);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (!opt.quiet && tty) std::fprintf(stderr, "\n");
  const double end_time = std::min(clk.now(), m.duration);
  stop_all(children, false);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let the loggers flush the tail
  stop_all(children, true);

  mission::Mission as_run = m;
  as_run.duration = end_time;
  nlohmann::json s = summarize_run(dir, as_run, "process");
  nlohmann::json apps = nlohmann::json::object();
  for (const auto& c : children) {
    if (c.app == "logger") continue;
    apps[c.group + "/" + c.app] = {{"pid", c.pid}, {"exit", describe_exit(c.status)}, {"output", c.output.string()},
                                      {"peak_rss_mib", static_cast<double>(c.peak_rss_kb) / 1024.0}};
  }
  s["apps"] = apps;
  s["apps_died"] = died;
  write_file_atomically(dir.summary(), s.dump(2) + "\n");
  if (summary_out) *summary_out = s;
  return died ? 1 : 0;
}

}  // namespace forehand::tools
