#include "tools/encounters/encounter_analysis.hpp"

#include <memory>
#include <sstream>
#include <stdexcept>

#include "mission/config_error.hpp"
#include "mission/mission.hpp"
#include "shoreside/collisions/collisions_app.hpp"
#include "log/log_reader.hpp"

namespace forehand::tools::encounters {

namespace {

std::string describe(const encounter::EncounterParams& p) {
  std::ostringstream os;
  os << "encounter_range " << p.encounter_range << " m, near_miss_range " << p.near_miss_range
     << " m, collision_range " << p.collision_range << " m, swing_range " << p.swing_range << " m, max_gap "
     << p.max_gap << " s, ignore_groups ";
  if (p.ignore_groups.empty()) os << "(none)";
  for (size_t i = 0; i < p.ignore_groups.size(); ++i) os << (i ? "," : "") << p.ignore_groups[i];
  return os.str();
}

std::string names(const std::set<std::string>& s) {
  std::string out;
  for (const auto& n : s) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

// The mission a recomputation takes its groups and hysteresis from: a run directory's own
// mission.yaml (the mission as run), else --mission.
std::optional<std::filesystem::path> mission_of(const std::filesystem::path& input, const Options& o) {
  if (std::filesystem::is_directory(input)) {
    const auto m = input / "mission.yaml";
    if (std::filesystem::exists(m)) return m;
    return std::nullopt;
  }
  return o.mission;
}

void analyse_one(const std::string& input, const Options& o, Analysis& out) {
  const std::filesystem::path in(input);
  const std::filesystem::path log_path = shoreside_log_of(in);
  if (std::filesystem::is_directory(in) && !std::filesystem::exists(log_path)) {
    out.errors.push_back(input + ": not a run directory (no logs/shoreside.lcmlog)");
    return;
  }
  std::unique_ptr<EventCollector> collector;
  bool recomputed = false;
  std::string recomputed_note;
  if (o.ranges || o.semantics == Semantics::moos) {
    const auto mission = mission_of(in, o);
    try {
      if (o.semantics == Semantics::moos) {
        const auto [params, period] = moos_params(mission, o.ranges);
        collector = std::make_unique<MoosRecomputedEvents>(params, period);
        std::ostringstream os;
        os << " with uFldCollisionDetect's sampled ranges (rounds every " << period << " s): " << describe(params);
        recomputed_note = os.str();
      } else {
        auto r = std::make_unique<RecomputedEvents>(recompute_params(mission, *o.ranges));
        recomputed_note = ": " + describe(r->params());
        collector = std::move(r);
      }
    } catch (const std::exception& e) {  // mission::ConfigError or std::invalid_argument
      out.errors.push_back(input + ": " + e.what());
      return;
    }
    recomputed = true;
    if (!mission) {
      out.warnings.push_back(input + ": no mission file (" +
                             (std::filesystem::is_directory(in) ? std::string("no mission.yaml in the run directory")
                                                                : std::string("give --mission")) +
                             "), so no ignore groups and the default " +
                             (o.ranges ? std::string("swing_range and max_gap") : std::string("ranges, swing_range and rate")));
    }
  } else {
    collector = std::make_unique<LoggedEvents>();
  }

  logs::LogReader log(log_path);
  while (const lcm::LogEvent* ev = log.next()) collector->add(*ev);
  collector->finish();
  if (!log.readable()) {  // missing, or not an LCM log from its first byte
    out.errors.push_back(log.unreadable_reason());
    return;
  }
  if (log.damage()) out.warnings.push_back(log.damage_warning());
  if (collector->bad_messages()) {
    out.warnings.push_back(log_path.string() + ": " + std::to_string(collector->bad_messages()) + " garbled " +
                           (recomputed ? "NODE_REPORT" : "ENCOUNTER") + " message(s) skipped");
  }
  if (!o.ownship.empty() && !collector->vessels().count(o.ownship)) {
    out.warnings.push_back("--ownship " + o.ownship + ": no such vessel in " + log_path.string() + " (vessels: " +
                           names(collector->vessels()) + ")");
  }
  if (recomputed) {
    out.notes.push_back("Recomputed from " + std::to_string(collector->reports()) + " node reports" + recomputed_note);
  }
  collector->set_ownship(o.ownship);
  for (auto& e : collector->events()) {
    out.events.push_back(std::move(e));
    out.event_logs.push_back(log_path.string());
  }
  out.logs.push_back(log_path.string());
  out.log_events += log.events();
}

}  // namespace

std::filesystem::path shoreside_log_of(const std::filesystem::path& input) {
  return std::filesystem::is_directory(input) ? input / "logs" / "shoreside.lcmlog" : input;
}

encounter::EncounterParams recompute_params(const std::optional<std::filesystem::path>& mission, const Ranges& r) {
  return moos_params(mission, r).first;  // the same block and ranges; only the detector differs
}

std::pair<encounter::EncounterParams, double> moos_params(const std::optional<std::filesystem::path>& mission,
                                                          const std::optional<Ranges>& r) {
  shoreside::CollisionsConfig c;
  if (mission) c = shoreside::collisions_config(mission::load_mission(mission->string()));
  if (r) {
    c.params.encounter_range = r->encounter;
    c.params.near_miss_range = r->near_miss;
    c.params.collision_range = r->collision;
  }
  encounter::validate(c.params);
  return {c.params, 1.0 / c.rate};
}

Analysis analyse(const std::vector<std::string>& inputs, const Options& o) {
  Analysis a;
  for (const auto& in : inputs) {
    try {
      analyse_one(in, o, a);
    } catch (const std::exception& e) {  // e.g. a filesystem error on a path we may not read
      a.errors.push_back(in + ": " + e.what());
    }
  }
  return a;
}

int exit_code(const Analysis& a) {
  if (!a.errors.empty()) return 1;
  const Figures f = tally(a.events);
  if (f.collisions > 0) return 2;
  if (f.encounters == 0) return 3;
  return 0;
}

}  // namespace forehand::tools::encounters
