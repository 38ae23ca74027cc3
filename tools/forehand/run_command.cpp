#include <algorithm>
#include <iostream>

#include "host/cli_checks.hpp"
#include "host/process_host.hpp"
#include "tools/forehand/commands.hpp"
#include "tools/forehand/launch_check.hpp"
#include "tools/forehand/mission_args.hpp"
#include "tools/launcher/launch.hpp"
#include "tools/launcher/run_inprocess.hpp"
#include "tools/summary/summary.hpp"

namespace forehand::cli {

namespace {
struct RunArgs {
  std::string mission;
  std::optional<double> duration;
  std::optional<int> seed;
  std::optional<double> warp;
  std::string out;
  bool quiet = false;
  std::vector<std::string> only;
  double listen = 1.5;  // launch: wall seconds of the isolation check (0: none)
  double wall0 = 0;     // launch: the shared epoch of mission time 0 (0: 1 s from now)
  std::string bus = "local";  // run: the in-process bus
};

void add_common(CLI::App* sub, RunArgs& a) {
  sub->add_option("mission", a.mission, "mission file (YAML)")->required();
  sub->add_option("--duration", a.duration, "mission seconds to run (default: the mission's duration)")->check(host::number_in(mission::Limits::above(0)));
  sub->add_option("--out", a.out, "run directory (default: runs/<mission>-<host>-<time>)");
  sub->add_flag("-q,--quiet", a.quiet, "no progress output");
}

std::optional<tools::RunDir> make_dir(const RunArgs& a, const mission::Mission& m, const std::string& host) {
  try {
    return tools::create_run_dir(a.out, m, host);
  } catch (const std::exception& e) {
    std::cerr << "forehand: " << e.what() << "\n";
    return std::nullopt;
  }
}
}  // namespace

void add_run(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run", "run a mission on the in-process host (deterministic, as fast as the CPU allows)");
  add_common(sub, *a);
  sub->add_option("--seed", a->seed, "seed of every random draw (default: the mission's seed)")->check(host::whole_number_in(mission::Limits::between(0, 2147483647)));
  sub->add_option("--bus", a->bus, "the in-process bus: local (default) or memq (LCM's, slower; the logs are the same)")
      ->check(CLI::IsMember({"local", "memq"}))
      ->capture_default_str();
  sub->footer(
      "Writes a run directory: logs/<community>.lcmlog (LCM log format), mission.yaml, summary.json.\n"
      "Example:\n  forehand run missions/alpha.yaml --duration 1200 --out runs/alpha1\n"
      "Exit codes: 0 ok, 1 the run failed, 2 bad mission or arguments.");
  sub->callback([a, &exit_code] {
    auto m = load_checked(a->mission, a->duration, a->seed, std::nullopt);
    if (!m) {
      exit_code = kUsage;
      return;
    }
    auto dir = make_dir(*a, *m, "inprocess");
    if (!dir) {
      exit_code = kFailed;
      return;
    }
    try {
      tools::InProcessOptions opt;
      host::parse_bus_kind(a->bus, opt.bus);
      opt.progress = !a->quiet;
      const auto s = tools::run_inprocess(*m, *dir, opt);
      std::cout << tools::format_report(s) << "Run directory: " << dir->root.string() << "\n";
      exit_code = kOk;
    } catch (const std::exception& e) {
      std::cerr << "forehand run: " << e.what() << "\n";
      exit_code = kFailed;
    }
  });
}

void add_launch(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("launch", "launch a mission as real processes over LCM udpm (the live system)");
  add_common(sub, *a);
  sub->add_option("--warp", a->warp, "time warp (default: the mission's warp)")->check(host::number_in(mission::Limits::between(0.01, 1000)));
  sub->add_option("--only", a->only, "start only these groups (shoreside and/or vessel names), e.g. to spread a mission over machines");
  sub->add_option("--wall0", a->wall0,
                  "wall-clock epoch seconds (UTC, as date +%s.%N) of mission time 0, the same on every machine of a mission "
                  "spread with --only (clocks kept in sync, e.g. by NTP; default: 1 s from now)")
      ->check(host::number_in(mission::Limits::above(0)));
  sub->add_option("--listen", a->listen,
                  "wall seconds to listen on each bus and on the DDS partition for another mission before starting (0: no check)")
      ->capture_default_str()
      ->check(host::number_in(mission::Limits::between(0, 60)));
  sub->footer(
      "Starts lcm-logger per community, the shoreside group (forehand-shore-bridge, comms, collisions) and\n"
      "per vessel forehand-sim, -pid, -helm, -bridge, each group in its own process group; groups meet\n"
      "over Cyclone DDS. Stops everything on Ctrl-C, SIGTERM or the end of --duration.\n"
      "First it listens (--listen) on the LCM bus of every group it starts and on the mission's DDS partition,\n"
      "and refuses to start when another mission, another file with this id, or a running copy of one of its\n"
      "groups is there: two missions on one bus or in one partition mix their vessels.\n"
      "Example:\n  forehand launch missions/alpha.yaml --warp 10 --duration 600\n"
      "  forehand launch missions/fleet/hosts.yaml --only alder --wall0 1797580800   # one group of a fleet across\n"
      "                                                    # machines (missions/fleet/README.md, \"one vessel per computer\")\n"
      "Exit codes: 0 ok, 1 an app died, 2 bad mission or arguments, or another mission is on its buses or\n"
      "partition, 3 LCM multicast unavailable.");
  sub->callback([a, &exit_code] {
    auto m = load_checked(a->mission, a->duration, std::nullopt, a->warp);
    if (!m) {
      exit_code = kUsage;
      return;
    }
    // No run directory for a launch that cannot start: check the bus first.
    std::string bus_error;
    if (!host::preflight_udpm(mission::udpm_url(*m, m->shoreside_port), bus_error)) {
      std::cerr << "forehand launch: " << bus_error << "\n";
      exit_code = 3;
      return;
    }
    for (const auto& g : a->only) {
      if (g != "shoreside" && !m->find(g)) {
        std::cerr << "forehand launch: --only " << g << ": no such group; allowed: shoreside or a vessel name\n";
        exit_code = kUsage;
        return;
      }
    }
    if (a->listen > 0) {
      std::vector<std::string> starts, groups{"shoreside"};
      for (const auto& v : m->vessels) groups.push_back(v.name);
      for (const auto& g : groups)
        if (a->only.empty() || std::find(a->only.begin(), a->only.end(), g) != a->only.end()) starts.push_back(g);
      if (!a->quiet) std::cerr << "forehand launch: checking that no other mission is on its buses or DDS partition (" << a->listen << " s)\n";
      std::vector<std::string> problems;
      try {
        problems = check_isolation(*m, starts, a->listen);
      } catch (const std::exception& e) {
        std::cerr << "forehand launch: " << e.what() << "\n";
        exit_code = 3;
        return;
      }
      for (const auto& p : problems) std::cerr << "forehand launch: refusing to start: " << p << "\n";
      if (!problems.empty()) {
        exit_code = kUsage;
        return;
      }
    }
    auto dir = make_dir(*a, *m, "process");
    if (!dir) {
      exit_code = kFailed;
      return;
    }
    tools::LaunchOptions opt;
    opt.bin_dir = tools::executable_dir();
    opt.quiet = a->quiet;
    opt.only = a->only;
    opt.wall0 = a->wall0;
    nlohmann::json s;
    exit_code = tools::launch(*m, a->mission, *dir, opt, &s);
    if (!s.is_null()) std::cout << tools::format_report(s) << "Run directory: " << dir->root.string() << "\n";
  });
}

}  // namespace forehand::cli
