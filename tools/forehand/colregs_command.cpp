// forehand colregs RUN_DIR...: how well each vessel of a run followed the COLREGS in every
// encounter (lib/colregs/evaluation.hpp): situation, first manoeuvre, CPA and scores.
#include <iostream>
#include <sstream>

#include "colregs/evaluation.hpp"
#include "host/cli_checks.hpp"

#include "tools/colregs/colregs_analysis.hpp"
#include "tools/colregs/colregs_report.hpp"
#include "tools/forehand/commands.hpp"
#include "tools/forehand/report_output.hpp"

namespace forehand::cli {

namespace {

struct ColregsArgs {
  std::vector<std::string> inputs;
  std::string ownship;
  tools::colregs::Thresholds set;
  bool json = false, csv = false;
};

int colregs(const ColregsArgs& a) {
  // Each option is checked on its own by its validator; together they must still make valid
  // parameters (e.g. a collision range below the safe CPA).
  if (a.set.collision_range && a.set.safe_cpa && !(*a.set.collision_range < *a.set.safe_cpa)) {
    std::cerr << "forehand colregs: --collision-range " << *a.set.collision_range << " must be below --safe-cpa "
              << *a.set.safe_cpa << "\n";
    return kEncountersUnreadable;
  }
  const auto analysis = tools::colregs::analyse(a.inputs, {a.ownship, a.set});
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
  using mission::Limits;
  const colregs::EvalParams def;
  const auto num = [](double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  };
  auto& t = a->set;
  sub->add_option("--alert-range", t.alert_range,
                  "an encounter starts within this range, m (default: the ownship's avd_colregs alert_range or "
                  "pwt_outer_dist in the run's mission.yaml, else " + num(def.alert_range) + ")")
      ->check(host::number_in(Limits::above(0)));
  sub->add_option("--safe-cpa", t.safe_cpa,
                  "a situation is safe when the straight-line CPA is above this, and the safety score is 1 from "
                  "it, m (default: the avd_colregs max_util_cpa_dist, else " + num(def.safe_cpa) + ")")
      ->check(host::number_in(Limits::above(0)));
  sub->add_option("--collision-range", t.collision_range,
                  "a CPA at or inside this is a collision (safety score 0), m; below --safe-cpa (default: the "
                  "shoreside collisions block's collision_range, else " + num(def.collision_range) + ")")
      ->check(host::number_in(Limits::at_least(0)));
  sub->add_option("--in-extremis-range", t.in_extremis_range,
                  "the stand-on vessel keeps course and speed until this range (a manoeuvre before it breaks "
                  "stand-on), and a give-way manoeuvre starting inside it is late, m (default: the avd_colregs "
                  "template's inextremis_range resolved, else " + num(def.in_extremis_range) + ")")
      ->check(host::number_in(Limits::at_least(0)));
  sub->add_option("--headon-bearing", t.headon_bearing,
                  "head-on when both relative bearings are within this of dead ahead, deg (default " +
                      num(def.headon_bearing) + ")")
      ->check(host::number_in(Limits::between(0, 90)));
  sub->add_option("--course-change", t.course_change,
                  "a manoeuvre starts when the heading departs by more than this, deg (default " +
                      num(def.course_change) + ")")
      ->check(host::number_in(Limits::between(0.1, 180)));
  sub->add_option("--speed-change", t.speed_change_frac,
                  "... or the speed by more than this fraction of it (and at least 0.2 m/s) (default " +
                      num(def.speed_change_frac) + ")")
      ->check(host::number_in(Limits::between(0, 10)));
  sub->add_option("--apparent-course", t.apparent_course,
                  "a manoeuvre is readily apparent (Rule 8(b)) from this course change, deg (default " +
                      num(def.apparent_course) + ")")
      ->check(host::number_in(Limits::between(0.1, 360)));
  sub->add_option("--apparent-speed", t.apparent_speed_frac,
                  "... or from this speed change, a fraction of the speed (default " + num(def.apparent_speed_frac) + ")")
      ->check(host::number_in(Limits::between(0, 10)));
  sub->add_option("--round-turn", t.round_turn,
                  "a round turn: the heading spans at least this within the encounter, deg (default " +
                      num(def.round_turn) + ")")
      ->check(host::number_in(Limits::between(1, 3600)));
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
      "  forehand colregs runs/b6c --safe-cpa 20 --apparent-course 45   # stricter or looser thresholds\n"
      "Thresholds given here override the mission's and the defaults for every ownship; the report's\n"
      "header names them (\"..., --safe-cpa\").\n"
      "Exit codes (alogcd's): 0 ok, 1 an input cannot be read or bad arguments, 2 collisions, 3 no encounters.");
  sub->callback([a, &exit_code] { exit_code = colregs(*a); });
}

}  // namespace forehand::cli
