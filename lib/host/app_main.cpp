#include "host/app_main.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

#include "clock/clock.hpp"
#include "host/allocator.hpp"
#include "host/cli_checks.hpp"
#include "host/process_host.hpp"
#include "mission/mission.hpp"
#include "mission/mission_digest.hpp"

namespace forehand::host {

void print_interface(const app::AppInfo& info, std::ostream& os) {
  os << "forehand-" << info.kind << " (mirrors " << info.moos_name << "): " << info.synopsis << "\n\n";
  auto section = [&](const char* title, const std::vector<app::ChannelUse>& uses) {
    os << title << "\n";
    for (const auto& u : uses) {
      os << "  " << u.channel << "  [" << u.type << "]\n      " << u.meaning << "\n";
      if (!u.sample.empty()) os << "      sample: " << u.sample << "\n";
    }
    os << "\n";
  };
  section("SUBSCRIBES", info.subscribes);
  section("PUBLISHES", info.publishes);
}

int app_main(const app::AppInfo& info, int argc, char** argv, const LinkFactory& make_link) {
  AppHooks hooks;
  hooks.make_link = make_link;
  return app_main(info, argc, argv, hooks);
}

int app_main(const app::AppInfo& info, int argc, char** argv, const AppHooks& hooks) {
  const LinkFactory& make_link = hooks.make_link;
  tune_allocator();
  const std::string exe = "forehand-" + info.kind;
  CLI::App cli(exe + " - " + info.synopsis + " (mirrors " + info.moos_name + ")", exe);
  cli.footer(
      "Normally started by 'forehand launch'. By hand:\n"
      "  " + exe + " missions/alpha.yaml --vessel henry --warp 10\n"
      "Every process of a run must get the same --wall0 and --warp to share mission time.\n"
      "Exit codes: 0 ok, 2 bad mission or arguments, 3 LCM bus could not be opened.");
  std::string mission_file, vessel, run_dir;
  double warp = 0, wall0 = 0, duration = std::numeric_limits<double>::infinity();
  bool example = false, interface = false;
  cli.add_option("mission", mission_file, "mission file (YAML)");
  cli.add_option("--vessel", vessel, "the vessel (community) this app serves");
  cli.add_option("--warp", warp, "time warp (default: the mission's warp)")->check(number_in(mission::Limits{0, 1000, true, false}));
  cli.add_option("--wall0", wall0, "wall-clock epoch seconds of mission time 0 (default: now)")->check(number_in(mission::Limits::above(0)));
  cli.add_option("--duration", duration, "stop at this mission time, seconds")->check(number_in(mission::Limits::above(0)));
  cli.add_option("--run-dir", run_dir, "the launch's run directory: an app restarted by hand picks up its state from the run's logs there (the collision detector its totals)");
  cli.add_flag("--example", example, "print a valid configuration block and exit");
  cli.add_flag("--interface", interface, "print the channels in and out with sample values and exit");
  if (hooks.add_options) hooks.add_options(cli);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = cli.exit(e);
    return rc == 0 ? 0 : kExitConfig;
  }
  if (example) {
    info.example(std::cout);
    return 0;
  }
  if (interface) {
    print_interface(info, std::cout);
    return 0;
  }
  if (info.shoreside) vessel = "shoreside";
  if (mission_file.empty() || vessel.empty()) {
    std::cerr << exe << ": a mission file and --vessel are required (see --help)\n";
    return kExitConfig;
  }
  try {
    const mission::Mission m = mission::load_mission(mission_file);
    const mission::VesselSpec shore = mission::shoreside_spec(m);
    const mission::VesselSpec* spec = info.shoreside ? &shore : m.find(vessel);
    if (!spec) {
      std::cerr << exe << ": " << mission_file << ": no vessel named '" << vessel << "'\n";
      return kExitConfig;
    }
    auto a = info.make(m, *spec);
    std::unique_ptr<app::FleetLink> link;
    if (a->needs_fleet_link()) {
      if (!make_link) {
        std::cerr << exe << ": this app needs a fleet link and none is available\n";
        return kExitConfig;
      }
      try {
        link = make_link(m, spec->name);
      } catch (const std::exception& e) {
        std::cerr << exe << ": " << e.what() << "\n";
        return kExitBus;
      }
      a->set_fleet_link(link.get());
    }
    ProcessOptions opt;
    opt.url = mission::udpm_url(m, spec->port);
    opt.community = spec->name;
    opt.clock.warp = warp > 0 ? warp : m.warp;
    opt.clock.wall0 = wall0 > 0 ? wall0 : clock::WarpClock::wall_now();
    opt.duration = duration;
    opt.sender.mission_id = m.id;
    opt.sender.mission_digest = mission::mission_digest(m);
    opt.run_dir = run_dir;
    std::shared_ptr<void> provided;
    if (hooks.prepare) {
      try {
        provided = hooks.prepare(*a, m, opt);
      } catch (const mission::ConfigError&) {
        throw;
      } catch (const std::runtime_error& e) {
        std::cerr << exe << ": " << e.what() << "\n";
        return kExitBus;
      }
    }
    return run_process(*a, opt);
  } catch (const mission::ConfigError& e) {
    std::cerr << exe << ": " << e.what() << "\n";
    return kExitConfig;
  }
}

}  // namespace forehand::host
