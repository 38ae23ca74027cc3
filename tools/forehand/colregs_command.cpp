// forehand colregs RUN_DIR...: how well each vessel of a run followed the COLREGS in every
// encounter (lib/colregs/evaluation.hpp): situation, first manoeuvre, CPA and scores.
#include <cmath>
#include <iostream>

#include "tools/colregs/colregs_analysis.hpp"
#include "tools/colregs/colregs_report.hpp"
#include "tools/forehand/commands.hpp"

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
  for (const auto& e : analysis.errors) std::cerr << "forehand colregs: " << e << "\n";
  for (const auto& w : analysis.warnings) std::cerr << "forehand colregs: warning: " << w << "\n";
  if (a.json) {
    // A garbled name in a log must not stop the report: invalid UTF-8 is replaced, not thrown.
    std::cout << tools::colregs::to_json(analysis).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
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
      "  forehand run missions/fleet/two.yaml --duration 300 --out runs/two\n"
      "  forehand colregs runs/two --ownship alder\n"
      "Output:\n"
      "  Evaluating COLREGS encounters in run : runs/two\n"
      "    ownship alder: alert_range 60.0 m, safe_cpa 30.0 m, collision_range 5.0 m, ... (defaults)\n"
      "    t_alert  ownship    contact    situation        role      man_t  man_rng side   ...  score  flags\n"
      "       61.0  alder      birch      crossing_giveway giveway    63.5    57.1 starboard ...  0.92  -\n"
      "  =========================================\n"
      "  COLREGS Report:\n"
      "  ...\n"
      "Exit codes (alogcd's): 0 ok, 1 an input cannot be read or bad arguments, 2 collisions, 3 no encounters.");
  sub->callback([a, &exit_code] { exit_code = colregs(*a); });
}

}  // namespace forehand::cli
