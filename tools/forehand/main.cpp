// forehand: the user's command line. Subcommands: run, launch, deploy, return, station, allstop,
// status, stop, encounters, colregs, replay, batch, log, plot, mission, ais.
#include <algorithm>
#include <iostream>

#include "host/allocator.hpp"
#include "tools/forehand/commands.hpp"

int main(int argc, char** argv) {
  forehand::host::tune_allocator();
  CLI::App app("forehand - multi-vessel marine autonomy simulation over LCM", "forehand");
  app.require_subcommand(1);
  app.footer(
      "Examples:\n"
      "  forehand run missions/alpha.yaml --duration 1200      # in-process host, as fast as the CPU allows\n"
      "  forehand launch missions/alpha.yaml --warp 10          # real processes over LCM udpm\n"
      "  forehand deploy --vessel all missions/alpha.yaml       # command a launched mission\n"
      "  forehand status missions/fleet/five.yaml --watch       # every vessel and app of a launched mission\n"
      "  forehand stop missions/fleet/five.yaml                 # end a launch (or: forehand stop RUN_DIR)\n"
      "  forehand encounters runs/alpha1                        # encounter report of a run (like alogcd)\n"
      "  forehand colregs runs/alpha1                           # COLREGS evaluation of every encounter\n"
      "  forehand replay runs/alpha1 -o alpha1.html             # self-contained HTML replay of a run\n"
      "  forehand batch missions/experiments/batch6.yaml -j 2   # an experiment's runs, with statistics\n"
      "  forehand log info runs/alpha1                          # channels of every log (like alogscan); csv, clip, grep\n"
      "  forehand plot runs/alpha1 henry:NAV.heading -o h.svg   # any fields over time, the helm mode shaded (like alogview)\n"
      "  forehand mission traffic --vessels 100 -o t100.yaml    # generate a mission: N vessels on crossing routes\n"
      "  forehand ais density feed.nmea --cell 50 -o map.svg    # recorded AIS: info, import to a traffic file, density maps\n"
      "Run 'forehand <subcommand> --help' for each one's options.");
  int exit_code = forehand::cli::kOk;
  forehand::cli::add_run(app, exit_code);
  forehand::cli::add_launch(app, exit_code);
  forehand::cli::add_vessel_commands(app, exit_code);
  forehand::cli::add_status(app, exit_code);
  forehand::cli::add_encounters(app, exit_code);
  forehand::cli::add_colregs(app, exit_code);
  forehand::cli::add_replay(app, exit_code);
  forehand::cli::add_view(app, exit_code);
  forehand::cli::add_batch(app, exit_code);
  forehand::cli::add_stop(app, exit_code);
  forehand::cli::add_log(app, exit_code);
  forehand::cli::add_plot(app, exit_code);
  forehand::cli::add_mission(app, exit_code);
  forehand::cli::add_ais(app, exit_code);
  // CLI11 would say only that an argument was not expected; name the subcommand and the choices.
  const auto subcommands = app.get_subcommands({});
  if (argc > 1 && argv[1][0] != '-' &&
      std::none_of(subcommands.begin(), subcommands.end(), [&](const CLI::App* sub) { return sub->check_name(argv[1]); })) {
    std::cerr << "forehand: '" << argv[1] << "' is not a forehand subcommand; allowed:";
    for (const auto* sub : subcommands) std::cerr << " " << sub->get_name();
    std::cerr << " (see forehand --help)\n";
    return forehand::cli::kUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    if (rc == 0) return 0;
    // encounters' and colregs' exit 2 means collisions (alogcd), so their usage errors must not look like that.
    const bool alogcd_codes = app.get_subcommand("encounters")->parsed() || app.get_subcommand("colregs")->parsed();
    return alogcd_codes ? forehand::cli::kEncountersUnreadable : forehand::cli::kUsage;
  }
  return exit_code;
}
