// forehand view MISSION|RUN_DIR: the fleet page in a browser.
//   MISSION: a viewer against the running launch of that mission (its clock, run directory and
//            token from launch.json), as if the launch had started one.
//   RUN_DIR: the same page over a finished run's logs, with the replay's time slider, served
//            until Ctrl-C (the file `forehand replay` writes, without writing it).
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "host/cli_checks.hpp"
#include "host/process_host.hpp"
#include "shoreside/viewer/viewer_app.hpp"
#include "shoreside/viewer/web_server.hpp"
#include "tools/forehand/commands.hpp"
#include "tools/forehand/density_args.hpp"
#include "tools/forehand/mission_args.hpp"
#include "tools/launcher/launch.hpp"
#include "tools/launcher/stop.hpp"
#include "tools/replay/replay_data.hpp"
#include "tools/replay/replay_html.hpp"

namespace forehand::cli {

namespace fs = std::filesystem;

namespace {

struct ViewArgs {
  std::string target;
  std::string bind = "127.0.0.1";
  int port = 8480;
  DensityArgs density;
};

int view_run_dir(const ViewArgs& a) {
  replay::ReplayData data;
  replay::ReplayOptions opt;
  opt.density = a.density.options();
  try {
    data = replay::extract_replay(a.target, opt);
  } catch (const replay::DensityError& e) {
    std::cerr << "forehand view: " << e.what() << "\n";
    return kFailed;
  } catch (const std::exception& e) {
    std::cerr << "forehand view: " << e.what() << "\n";
    return kUsage;
  }
  for (const auto& w : data.warnings) std::cerr << "forehand view: warning: " << w << "\n";
  shoreside::WebServerOptions w;
  w.bind = a.bind;
  w.port = a.port;
  w.page = replay::render_html(data);
  try {
    host::install_stop_handlers();
    shoreside::WebServer server(w);
    std::cout << "forehand view: " << a.target << " at " << server.url() << "  (Ctrl-C to stop)" << std::endl;
    while (!host::stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  } catch (const std::runtime_error& e) {
    std::cerr << "forehand view: " << e.what() << "\n";
    return kFailed;
  }
  return kOk;
}

std::string text_of(const nlohmann::json& j, const char* key) { return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : ""; }

int view_mission(const ViewArgs& a) {
  auto m = load_checked(a.target, std::nullopt, std::nullopt, std::nullopt);
  if (!m) return kUsage;
  const auto runs = tools::running_launches(m->id, m->shoreside_port);
  if (runs.empty()) {
    std::cerr << "forehand view: no running launch of mission '" << m->id << "' on this host; start it with 'forehand launch "
              << a.target << "', or give a run directory to view a finished run\n";
    return kFailed;
  }
  const fs::path run = runs.front();
  std::ifstream in(run / "launch.json");
  const nlohmann::json launch = nlohmann::json::parse(in, nullptr, false);
  if (launch.is_discarded() || !launch.contains("wall0") || !launch.contains("warp")) {
    std::cerr << "forehand view: " << (run / "launch.json").string() << ": unreadable (no wall0/warp)\n";
    return kFailed;
  }
  // The launch's own viewer, when it has one, already serves this mission.
  if (launch.contains("viewer")) {
    std::ifstream vf(text_of(launch["viewer"], "url_file"));
    const nlohmann::json v = nlohmann::json::parse(vf, nullptr, false);
    if (!v.is_discarded() && v.contains("address")) {
      std::cout << "forehand view: the launch in " << run.string() << " has its viewer at " << text_of(v, "address") << "\n";
      return kOk;
    }
  }
  std::string token = launch.contains("viewer") ? text_of(launch["viewer"], "token") : "";
  if (token.empty()) token = shoreside::new_page_token();
  char wall0[64], warp[32];
  std::snprintf(wall0, sizeof wall0, "%.6f", launch["wall0"].get<double>());
  std::snprintf(warp, sizeof warp, "%g", launch["warp"].get<double>());
  const std::string exe = (tools::executable_dir() / "forehand-viewer").string();
  std::vector<std::string> argv{exe, fs::absolute(a.target).string(), "--warp", warp, "--wall0", wall0, "--run-dir", run.string(),
                                "--bind", a.bind, "--port", std::to_string(a.port), "--token", token};
  std::vector<char*> cargv;
  for (auto& s : argv) cargv.push_back(s.data());
  cargv.push_back(nullptr);
  std::cout << "forehand view: a viewer for the launch in " << run.string() << std::endl;
  execv(exe.c_str(), cargv.data());  // Ctrl-C then stops the viewer itself
  std::cerr << "forehand view: cannot start " << exe << ": " << std::strerror(errno) << "\n";
  return kFailed;
}

}  // namespace

void add_view(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<ViewArgs>();
  CLI::App* sub = app.add_subcommand("view", "the fleet in a browser: live against a launched mission, or a finished run with a time slider");
  sub->add_option("target", a->target, "mission file of a running launch, or a run directory")->required();
  sub->add_option("--bind", a->bind, "address to serve on (127.0.0.1: this machine only)")->capture_default_str();
  sub->add_option("--port", a->port, "first TCP port to try; the next free one up to +19 is taken; 0 = any")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  add_density_options(sub, a->density);
  sub->footer(
      "Live (pMarineViewer): against the running launch of the mission on this host, with its clock, run\n"
      "directory and token (launch.json). A launch whose mission has a shoreside.viewer block already runs a\n"
      "viewer; this prints its address. Open the printed address, ?token= included, to command the fleet.\n"
      "A finished run (alogview): the page forehand replay writes, served with play, pause, speed and a slider\n"
      "(--density and --cell as for forehand replay; only for a run directory).\n"
      "Examples:\n"
      "  forehand launch missions/fleet/five.yaml --warp 10 &\n"
      "  forehand view missions/fleet/five.yaml\n"
      "  forehand view runs/b6 --port 8500\n"
      "Exit codes: 0 ok (served until Ctrl-C), 1 nothing running or the port could not be opened, 2 bad arguments.");
  sub->callback([a, &exit_code] {
    std::error_code ec;
    if (!fs::is_directory(a->target, ec) && a->density.options()) {
      std::cerr << "forehand view: --density draws on the page of a finished run; give a run directory\n";
      exit_code = kUsage;
      return;
    }
    exit_code = fs::is_directory(a->target, ec) ? view_run_dir(*a) : view_mission(*a);
  });
}

}  // namespace forehand::cli
