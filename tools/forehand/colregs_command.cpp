// forehand colregs RUN_DIR...: how well each vessel of a run followed the COLREGS in every
// encounter (lib/colregs/evaluation.hpp): situation, first manoeuvre, CPA and scores.
#include <cmath>
#include <iostream>

#include "tools/colregs/colregs_analysis.hpp"
#include "tools/colregs/colregs_report.hpp"
#include "tools/forehand/commands.hpp"
#include "tools/forehand/report_output.hpp"

namespace forehand::cli {

namespace {

struct ColregsArgs {
  std::vector<std::string> inputs;
  std::string ownship;
  std::optional<double> alert_range;
  bool json = false, csv = false;
};

int colregs(const ColregsArgs& a) {
  if (a.alert_range && !(std::isfinite(*a.alert_range) && *a.alert_range > 0)) {
    std::cerr << "forehand colregs: --alert-range " << *a.alert_range << ": must be a number > 0 (metres)\n";
    return kEncountersUnreadable;
  }
  const auto analysis = tools::colregs::analyse(a.inputs, {a.ownship, a.alert_range});
  print_problems("colregs", analysis.errors, analysis.warnings);
  if (a.json) {
    print_json(tools::colregs::to_json(analysis));
  } else if (a.csv) {
    std::cout << tools::colregs::format_csv(analysis);
  } else {
    std::cout << tools::colregs::format_report(analysis);
  }
  return tools::colregs::exit_code(analysis);
}

}  // namespace

void add_colregs(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<ColregsArgs>();
  CLI::App* sub = app.add_subcommand("colregs", "COLREGS evaluation of runs: situation, manoeuvre, CPA, scores per encounter");
  sub->add_option("inputs", a->inputs, "run directories written by forehand run / launch / batch")->required();
  sub->add_option("--ownship", a->ownship, "evaluate only this vessel as ownship (default: every vessel)");
  sub->add_option("--alert-range", a->alert_range,
                  "an encounter starts within this range, m (default: the ownship's avd_colregs alert_range or "
                  "pwt_outer_dist in the run's mission.yaml, else 60)");
  auto* json = sub->add_flag("--json", a->json, "JSON: every encounter, the totals, warnings (fields in README)");
  auto* csv = sub->add_flag("--csv", a->csv, "CSV: one row per encounter");
  json->excludes(csv);
  sub->footer(
      "For every ordered pair (ownship, contact) that comes within the alert range: the situation at the\n"
      "alert (headon, overtaking, overtaken, crossing_giveway, crossing_standon, or safe when the\n"
      "straight-line CPA is above safe_cpa), ownship's role, its first manoeuvre (time, range, side, size,\n"
      "readily apparent or not), the CPA, whether it passed ahead of or astern of the contact, flags\n"
      "(starboard first, port turn for a starboard contact, stand-on kept, round turn, thrashing) and\n"
      "scores in [0, 1] after Woerner et al. 2019. Thresholds and sources: README, \"COLREGS evaluation\".\n"
      "Tracks are each vessel's NAV (logs/<vessel>.lcmlog), else the shoreside's NODE_REPORTs. A truncated\n"
      "or corrupt log gives a warning naming where the damage starts, and the samples before it are used.\n"
      "Example:\n"
      "  forehand run missions/colregs_crossing.yaml --out runs/crossing\n"
      "  forehand colregs runs/crossing\n"
      "Output (abridged):\n"
      "  Evaluating COLREGS encounters in run : runs/crossing\n"
      "    ownship alder: alert_range 60.0 m, safe_cpa 30.0 m, collision_range 5.0 m, in_extremis_range 30.0 m (...)\n"
      "    t_alert  ownship    contact    situation        role      man_t  man_rng side       course  speed appr   cpa_m ...\n"
      "       55.0  alder      birch      crossing_giveway giveway      56.4    56.0 starboard   +82.4   -15% yes    28.10 ...\n"
      "       55.0  birch      alder      crossing_standon standon         -       - none            -      - -      28.10 ...\n"
      "  =========================================\n"
      "  COLREGS Report:\n"
      "  =========================================\n"
      "  Encounters:      6  (safe 0, headon 0, overtaking 0, overtaken 0, crossing_giveway 3, crossing_standon 3)\n"
      "  Starboard first: 3/3  (100%)\n"
      "  ...\n"
      "  Mean scores:     safety 0.90  protocol 0.88  score 0.78\n"
      "Other uses:\n"
      "  forehand colregs runs/crossing --ownship alder --csv   # one row per encounter of alder\n"
      "  forehand colregs runs/*/ --alert-range 80 --json      # every run, one alert range\n"
      "Exit codes (alogcd's): 0 ok, 1 an input cannot be read or bad arguments, 2 collisions, 3 no encounters.");
  sub->callback([a, &exit_code] { exit_code = colregs(*a); });
}

}  // namespace forehand::cli
