#include "tools/colregs/colregs_analysis.hpp"

#include <algorithm>
#include <tuple>

#include "encounter/encounter_detector.hpp"
#include "mission/config_error.hpp"
#include "shoreside/collisions/collisions_app.hpp"
#include "tools/colregs/colregs_tracks.hpp"
#include "vehicles/helm/behaviors/factory.hpp"

namespace forehand::tools::colregs {

namespace {

// The vessel's avd_colregs templates, parsed by the helm's own factory so that a key means here
// exactly what it meant to the helm of the run.
std::vector<vehicles::AvdColregsConfig> templates_of(const mission::Mission& m, const mission::VesselSpec& v) {
  const YAML::Node behaviors = v.helm && v.helm.IsMap() ? v.helm["behaviors"] : YAML::Node(YAML::NodeType::Undefined);
  if (!behaviors.IsDefined() || behaviors.IsNull()) return {};
  return vehicles::make_behaviors(behaviors, m, v, v.path + ".helm.behaviors").templates;
}

}  // namespace

void Thresholds::apply(eval::EvalParams& p, std::string& from) const {
  const std::tuple<const std::optional<double>&, double&, const char*> all[] = {
      {alert_range, p.alert_range, "--alert-range"},
      {safe_cpa, p.safe_cpa, "--safe-cpa"},
      {collision_range, p.collision_range, "--collision-range"},
      {in_extremis_range, p.in_extremis_range, "--in-extremis-range"},
      {headon_bearing, p.headon_bearing, "--headon-bearing"},
      {course_change, p.course_change, "--course-change"},
      {speed_change_frac, p.speed_change_frac, "--speed-change"},
      {apparent_course, p.apparent_course, "--apparent-course"},
      {apparent_speed_frac, p.apparent_speed_frac, "--apparent-speed"},
      {round_turn, p.round_turn, "--round-turn"}};
  for (const auto& [given, field, option] : all) {
    if (!given) continue;
    field = *given;
    from += std::string(", ") + option;
  }
}

OwnshipParams ownship_params(const mission::Mission* m, const std::string& vessel, const Thresholds& set,
                             std::vector<std::string>& warnings) {
  OwnshipParams out{vessel, {}, "defaults"};
  if (m) {
    eval::EvalParams p = out.params;
    std::string from;
    try {
      p.collision_range = shoreside::collisions_config(*m).params.collision_range;
      from = "shoreside collisions";
      const mission::VesselSpec* v = m->find(vessel);
      const auto templates = v ? templates_of(*m, *v) : std::vector<vehicles::AvdColregsConfig>{};
      if (!templates.empty()) {
        const auto& c = templates.front();
        p.alert_range = c.alert_range >= 0 ? c.alert_range : c.params.pwt_outer_dist;
        p.safe_cpa = c.params.max_util_cpa_dist;
        p.in_extremis_range = c.params.standon_act_range();  // where the stand-on vessel may act
        from += ", avd_colregs template " + c.common.name;
      }
      p.validate();
      out.params = p;
      out.from = from;
    } catch (const mission::ConfigError& e) {  // names the file, line and key itself
      warnings.push_back(std::string(e.what()) + "; ownship " + vessel + " is evaluated with the defaults");
    } catch (const std::invalid_argument& e) {
      warnings.push_back(m->file + ": ownship " + vessel + ": " + e.what() + "; it is evaluated with the defaults");
    }
  }
  set.apply(out.params, out.from);
  return out;
}

std::vector<std::pair<std::string, std::string>> ignored_pairs(const mission::Mission& m) {
  const auto params = shoreside::collisions_config(m).params;
  std::vector<std::pair<std::string, std::string>> out;
  for (size_t i = 0; i < m.vessels.size(); ++i)
    for (size_t j = i + 1; j < m.vessels.size(); ++j)
      if (encounter::ignored_pair(params, m.vessels[i].group, m.vessels[j].group)) out.emplace_back(m.vessels[i].name, m.vessels[j].name);
  return out;
}

namespace {

// One run's tracks evaluated into `a` (its run, warnings or error); true when `o.ownship` is one of its vessels.
bool add_run(Analysis& a, const std::string& input, RunTracks tracks, const Options& o) {
  a.warnings.insert(a.warnings.end(), tracks.warnings.begin(), tracks.warnings.end());
  if (!tracks.error.empty()) {
    a.errors.push_back(tracks.error);
    return false;
  }
  bool ownship_seen = false;
  RunResult r;
  r.run = input;
  r.source = tracks.source;
  const mission::Mission* m = tracks.mission ? &*tracks.mission : nullptr;
  try {
    if (m) r.ignored_pairs = ignored_pairs(*m);
  } catch (const std::exception& e) {  // a bad shoreside block: every pair is evaluated
    a.warnings.push_back(std::string(e.what()) + "; no pair is ignored");
  }
  // One evaluation per ownship: each may have its own alert range and CPA thresholds.
  for (const auto& [name, track] : tracks.tracks) {
    if (!o.ownship.empty() && name != o.ownship) continue;
    ownship_seen = true;
    OwnshipParams op = ownship_params(m, name, o.set, a.warnings);
    op.params.encounter_ownships = {name};
    op.params.ignored_pairs = r.ignored_pairs;
    try {
      const auto report = eval::evaluate(tracks.tracks, op.params);
      r.encounters.insert(r.encounters.end(), report.encounters.begin(), report.encounters.end());
    } catch (const std::invalid_argument& e) {  // thresholds that do not fit together; tracks are clean
      a.errors.push_back(input + ": " + name + ": " + e.what());
    }
    r.ownships.push_back(std::move(op));
  }
  std::stable_sort(r.encounters.begin(), r.encounters.end(), [](const eval::Encounter& x, const eval::Encounter& y) {
    return x.t_alert < y.t_alert;
  });
  a.runs.push_back(std::move(r));
  return ownship_seen;
}

Analysis finish(Analysis a, bool ownship_seen, const Options& o) {
  if (!ownship_seen) a.warnings.push_back("--ownship " + o.ownship + ": no such vessel in any run");
  std::vector<eval::Encounter> all;
  for (const auto& r : a.runs) all.insert(all.end(), r.encounters.begin(), r.encounters.end());
  a.totals = eval::tally(all);
  return a;
}

}  // namespace

Analysis analyse(const std::vector<std::string>& inputs, const Options& o) {
  Analysis a;
  bool ownship_seen = o.ownship.empty();
  for (const auto& input : inputs) ownship_seen = add_run(a, input, read_run_tracks(input), o) || ownship_seen;
  return finish(std::move(a), ownship_seen, o);
}

Analysis analyse_tracks(const std::string& run, RunTracks tracks, const Options& o) {
  Analysis a;
  const bool ownship_seen = add_run(a, run, std::move(tracks), o) || o.ownship.empty();
  return finish(std::move(a), ownship_seen, o);
}

int exit_code(const Analysis& a) {
  if (!a.errors.empty()) return 1;
  if (a.totals.collisions > 0) return 2;
  if (a.totals.encounters == 0) return 3;
  return 0;
}

}  // namespace forehand::tools::colregs
