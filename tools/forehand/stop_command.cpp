// forehand stop MISSION|RUN_DIR: ends a running `forehand launch` from its launch.json.
#include <filesystem>
#include <iostream>

#include "host/cli_checks.hpp"
#include "tools/forehand/commands.hpp"
#include "tools/forehand/mission_args.hpp"
#include "tools/launcher/stop.hpp"

namespace forehand::cli {

namespace {

struct StopArgs {
  std::string target;
  double timeout = 30;
};

int stop(const StopArgs& a) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(a.target, ec)) return tools::stop_launch(a.target, a.timeout, std::cout);
  auto m = load_checked(a.target, std::nullopt, std::nullopt, std::nullopt);
  if (!m) return tools::kStopBadArgs;
  const auto runs = tools::running_launches(m->id, m->shoreside_port);
  if (runs.empty()) {
    std::cout << "forehand stop: " << a.target << ": no running launch of mission '" << m->id << "' (shoreside port "
              << m->shoreside_port << ") on this host\n";
    return tools::kStopNotRunning;
  }
  // Every launch of the mission here: with --only, one mission may run as several launches.
  int rc = tools::kStopOk;
  for (const auto& dir : runs) {
    const int one = tools::stop_launch(dir, a.timeout, std::cout);
    if (one != tools::kStopOk && one != tools::kStopNotRunning) rc = one;
  }
  return rc;
}

}  // namespace

void add_stop(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<StopArgs>();
  CLI::App* sub = app.add_subcommand("stop", "stop a running 'forehand launch' (by its mission file or run directory)");
  sub->add_option("target", a->target, "mission file of the launch (stops every launch of it on this host), or its run directory")
      ->required();
  sub->add_option("--timeout", a->timeout, "seconds the launcher gets to stop its processes before SIGKILL")
      ->capture_default_str()
      ->check(host::number_in(mission::Limits::between(0.1, 3600)));
  sub->footer(
      "SIGTERM to the launcher (it stops every app and logger and writes summary.json); after --timeout,\n"
      "SIGKILL to the launcher and to every process of launch.json still running.\n"
      "Examples:\n  forehand stop missions/fleet/five.yaml\n  forehand stop runs/five-process-20261217-010203\n"
      "Exit codes: 0 stopped, 1 something had to be killed (or survived), 2 not a run directory or bad mission,\n"
      "3 no running launch.");
  sub->callback([a, &exit_code] { exit_code = stop(*a); });
}

}  // namespace forehand::cli
