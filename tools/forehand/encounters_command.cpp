// forehand encounters RUN_DIR|LOG...: alogcd for Forehand runs. Tallies the logged ENCOUNTER
// events, or recomputes them from the logged node reports with new ranges.
#include <cmath>
#include <iostream>
#include <sstream>

#include "host/cli_checks.hpp"
#include "tools/encounters/encounter_analysis.hpp"
#include "tools/encounters/encounter_report.hpp"
#include "tools/forehand/commands.hpp"
#include "tools/forehand/report_output.hpp"

namespace forehand::cli {

namespace {

struct EncountersArgs {
  std::vector<std::string> inputs;
  std::string ownship;
  std::optional<double> encounter_range, near_miss_range, collision_range;
  std::string mission;
  std::string semantics = "cpa";
  bool terse = false, json = false, csv = false;
};

// The three ranges come together or not at all; a partial set is a usage error naming the
// missing options, and the order is checked here so the message names the options, not fields.
std::optional<tools::encounters::Ranges> ranges_of(const EncountersArgs& a, std::string& error) {
  const std::pair<const char*, const std::optional<double>*> opts[] = {
      {"--encounter-range", &a.encounter_range}, {"--near-miss-range", &a.near_miss_range}, {"--collision-range", &a.collision_range}};
  std::string given, missing;
  const auto append = [](std::string& list, const char* name) { list += (list.empty() ? "" : ", ") + std::string(name); };
  for (const auto& [name, v] : opts) append(v->has_value() ? given : missing, name);
  if (given.empty()) return std::nullopt;
  if (!missing.empty()) {
    error = "recomputing needs all three ranges: missing " + missing;
    return std::nullopt;
  }
  const tools::encounters::Ranges r{*a.encounter_range, *a.near_miss_range, *a.collision_range};
  if (!(r.collision <= r.near_miss && r.near_miss <= r.encounter)) {
    std::ostringstream os;
    os << "ranges out of order: need --collision-range (" << r.collision << ") <= --near-miss-range (" << r.near_miss
       << ") <= --encounter-range (" << r.encounter << ")";
    error = os.str();
  }
  return r;
}

int encounters(const EncountersArgs& a) {
  std::string error;
  tools::encounters::Options o;
  o.ownship = a.ownship;
  o.ranges = ranges_of(a, error);
  if (!error.empty()) {
    std::cerr << "forehand encounters: " << error << "\n";
    return kEncountersUnreadable;
  }
  o.semantics = a.semantics == "moos" ? tools::encounters::Semantics::moos : tools::encounters::Semantics::cpa;
  if (!a.mission.empty() && !o.ranges && o.semantics == tools::encounters::Semantics::cpa) {
    std::cerr << "forehand encounters: --mission is used only by a recomputation: give the three ranges or --semantics moos\n";
    return kEncountersUnreadable;
  }
  if (!a.mission.empty()) o.mission = a.mission;
  const auto analysis = tools::encounters::analyse(a.inputs, o);
  print_problems("encounters", analysis.errors, analysis.warnings);
  if (a.json) {
    print_json(tools::encounters::to_json(analysis));
  } else if (a.csv) {
    std::cout << tools::encounters::format_csv(analysis);
  } else if (a.terse) {
    std::cout << tools::encounters::format_terse(analysis);
  } else {
    std::cout << tools::encounters::format_report(analysis);
  }
  return tools::encounters::exit_code(analysis);
}

}  // namespace

void add_encounters(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<EncountersArgs>();
  CLI::App* sub = app.add_subcommand("encounters", "encounter / near-miss / collision report of runs (like alogcd)");
  sub->add_option("inputs", a->inputs, "run directories (their logs/shoreside.lcmlog) or shoreside LCM log files")->required();
  sub->add_option("--ownship", a->ownship, "count only the pairs with this vessel");
  sub->add_option("--semantics", a->semantics,
                  "how passes are counted: cpa (Forehand: the true CPA between reports; without ranges the logged "
                  "events) or moos (uFldCollisionDetect: the smallest sampled range at report times, recomputed from "
                  "the logged node reports with the mission's ranges, or the ones given)")
      ->check(CLI::IsMember({"cpa", "moos"}))
      ->default_str("cpa");
  sub->add_option("--encounter-range", a->encounter_range,
                              "recompute from the logged node reports: a pass within this is an encounter, m")
                  ->check(host::number_in(mission::Limits::at_least(0)));
  sub->add_option("--near-miss-range", a->near_miss_range, "... a near miss, m (with --encounter-range)")->check(host::number_in(mission::Limits::at_least(0)));
  sub->add_option("--collision-range", a->collision_range, "... a collision, m (with --encounter-range)")->check(host::number_in(mission::Limits::at_least(0)));
  sub->add_option("--mission", a->mission,
                  "for LOG inputs: the mission whose shoreside.collisions ignore_groups, swing_range and max_gap a "
                  "recomputation uses (a RUN_DIR uses its own mission.yaml)")
      ->check(CLI::ExistingFile);
  auto* terse = sub->add_flag("-t,--terse", a->terse, "one line: encounters/near misses/collisions");
  auto* json = sub->add_flag("--json", a->json, "JSON: figures, every event, warnings");
  auto* csv = sub->add_flag("--csv", a->csv, "CSV: one row per event (t,a,b,cpa_m,class,x,y,log)");
  json->excludes(csv)->excludes(terse);
  csv->excludes(terse);
  sub->footer(
      "Without ranges it tallies the ENCOUNTER events the shoreside logged. With all three ranges it\n"
      "recomputes the events from the logged NODE_REPORTs with the shoreside's own detector, pairing and\n"
      "ignore groups (from the run's mission.yaml), so the run's own ranges reproduce the logged tally.\n"
      "--semantics moos counts as MOOS's uFldCollisionDetect does (sampled ranges once per round, its\n"
      "ignore range, its running minimum and maximum), so figures compare with results from MOOS runs.\n"
      "Encounters counts every event; Near Misses counts near misses and collisions (as alogcd). A\n"
      "truncated or corrupt log gives a warning naming where the damage starts, and the result of\n"
      "everything before it.\n"
      "Examples:\n"
      "  forehand encounters runs/b6                         # the logged tally of a run\n"
      "  forehand encounters runs/b6 --ownship nelson --encounter-range 50 --near-miss-range 10 --collision-range 3\n"
      "  forehand encounters runs/*/logs/shoreside.lcmlog --terse\n"
      "  forehand encounters runs/b6 --semantics moos --ownship nelson   # as uFldCollisionDetect would count\n"
      "Output (non-terse):\n"
      "  Encounters:  12  (avg 41.27 m)\n"
      "  Near Misses: 3  (avg 9.80 m)\n"
      "  Collisions:  0  (avg 0.00 m)\n"
      "Exit codes (alogcd's): 0 ok, 1 an input cannot be read or bad arguments, 2 collisions, 3 no encounters.");
  sub->callback([a, &exit_code] { exit_code = encounters(*a); });
}

}  // namespace forehand::cli
