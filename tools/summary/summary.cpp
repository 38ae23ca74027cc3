#include "tools/summary/summary.hpp"

#include <fhmsg/appcast_t.hpp>
#include <fhmsg/helm_state_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <sstream>
#include <vector>

#include "density/lane_exposure.hpp"
#include "tools/encounters/encounter_events.hpp"
#include "tools/encounters/encounter_report.hpp"
#include "log/log_reader.hpp"
#include "shoreside/collisions/collisions_app.hpp"
#include "vehicles/helm/shown_mode.hpp"

namespace forehand::tools {

namespace {

struct VesselTally {
  bool have_nav = false;
  double last_x = 0, last_y = 0;
  double distance = 0;
  double speed_sum = 0;
  int64_t nav_count = 0;
  fhmsg::nav_t final;
  fhmsg::helm_state_t helm;
  bool have_helm = false;
  std::string last_mode;
  int32_t captured = 0;               // waypoints_captured seen so far
  std::vector<double> capture_times;  // mission seconds of each capture
  nlohmann::json modes = nlohmann::json::array();
  int64_t events = 0;
  // Other vessels' reports that reached this vessel (through shoreside comms): how many, and the
  // largest range between this vessel and the reported position when one arrived.
  std::map<std::string, int64_t> heard;
  double max_heard_range = -1;
  std::optional<density::LaneExposure> lane;  // when the run tracks this vessel's lane exposure
  bool keep_track = false;                    // RunTally::keep_nav_tracks
  std::vector<geom::TrackPoint> track;
};

// How well each app kept its configured rate, from its APPCASTs (the first 5 s are start-up).
struct RateTally {
  double rate = 0, min_ratio = 1e9, sum_ratio = 0;
  int64_t n = 0;
};

void tally_rate(const lcm::LogEvent& ev, std::map<std::string, RateTally>& rates) {
  if (ev.channel != "APPCAST") return;
  fhmsg::appcast_t a;
  if (!logs::decode_event(ev, a) || a.utime < 5'000'000 || !(a.rate_hz > 0)) return;
  RateTally& r = rates[a.node + "/" + a.app];
  r.rate = a.rate_hz;
  const double ratio = a.measured_hz / a.rate_hz;
  r.min_ratio = std::min(r.min_ratio, ratio);
  r.sum_ratio += ratio;
  ++r.n;
}

void tally_vessel(const lcm::LogEvent& ev, const std::string& vessel, VesselTally& t) {
  if (ev.channel == "NAV") {
    fhmsg::nav_t n;
    if (!logs::decode_event(ev, n) || n.name != vessel) return;
    if (t.have_nav) t.distance += std::hypot(n.x - t.last_x, n.y - t.last_y);
    t.last_x = n.x;
    t.last_y = n.y;
    t.have_nav = true;
    t.speed_sum += n.speed;
    ++t.nav_count;
    t.final = n;
    // As read_run_tracks keeps a logged NAV: its own, every value finite.
    if (t.keep_track && std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.heading) && std::isfinite(n.speed)) {
      t.track.push_back({static_cast<double>(n.utime) * 1e-6, n.x, n.y, n.heading, n.speed});
    }
    if (t.lane) t.lane->add(static_cast<double>(n.utime) * 1e-6, geom::Vec2(n.x, n.y));
  } else if (ev.channel == "NODE_REPORT") {
    fhmsg::node_report_t r;
    if (!logs::decode_event(ev, r) || r.name == vessel) return;
    ++t.heard[r.name];
    if (t.have_nav) t.max_heard_range = std::max(t.max_heard_range, std::hypot(r.x - t.last_x, r.y - t.last_y));
  } else if (ev.channel == "HELM_STATE") {
    fhmsg::helm_state_t h;
    if (!logs::decode_event(ev, h)) return;
    t.helm = h;
    t.have_helm = true;
    for (; t.captured < h.waypoints_captured; ++t.captured) t.capture_times.push_back(static_cast<double>(h.utime) * 1e-6);
    const std::string mode = vehicles::shown_mode(h.state, h.mode);
    if (mode != t.last_mode) {
      t.modes.push_back({std::round(static_cast<double>(h.utime) / 1e4) / 100.0, mode});
      t.last_mode = mode;
    }
  }
}

// Reads one log once, handing every intact event to `each`. A missing log is reported only when
// `missing_is_warning`; a damaged one always, with where the damage starts.
template <class F>
void read_log(const std::filesystem::path& path, bool missing_is_warning, nlohmann::json& warnings, F&& each) {
  logs::LogReader log(path);
  if (!log.is_open()) {
    if (missing_is_warning || std::filesystem::exists(path)) warnings.push_back(path.string() + ": " + log.open_error());
    return;
  }
  while (const lcm::LogEvent* ev = log.next()) each(*ev);
  if (log.damage()) warnings.push_back(log.damage_warning());
}

}  // namespace

struct RunTally::Shore {
  std::map<std::string, RateTally> rates;
  encounters::LoggedEvents logged;
  // The same passes counted as MOOS's uFldCollisionDetect would (sampled ranges), from the
  // shoreside's NODE_REPORTs with the run's own ranges and rate: "encounters_moos" in summary.json.
  encounters::MoosRecomputedEvents moos;
  std::string semantics;  // what the live detector counted with: "cpa" | "moos"
  explicit Shore(const shoreside::CollisionsConfig& c) : moos(c.params, 1.0 / c.rate), semantics(c.semantics) {}
};

struct RunTally::Vessel {
  VesselTally t;
  std::map<std::string, RateTally> rates;
};

RunTally::RunTally(const mission::Mission& m) : m_(m), shore_(std::make_unique<Shore>(shoreside::collisions_config(m))) {
  for (const auto& v : m.vessels) vessels_[v.name] = std::make_unique<Vessel>();
}

RunTally::~RunTally() = default;

void RunTally::track_lane(const std::string& vessel, density::ConvexPolygon lane) {
  const auto it = vessels_.find(vessel);
  if (it == vessels_.end()) throw std::invalid_argument("track_lane: no vessel named '" + vessel + "' in the mission");
  it->second->t.lane.emplace(std::move(lane));
}

void RunTally::keep_nav_tracks() {
  for (auto& [name, v] : vessels_) v->t.keep_track = true;
}

std::map<std::string, std::vector<geom::TrackPoint>> RunTally::take_nav_tracks() {
  std::map<std::string, std::vector<geom::TrackPoint>> out;
  for (auto& [name, v] : vessels_) out[name] = std::move(v->t.track);
  return out;
}

void RunTally::add(const std::string& community, const lcm::LogEvent& ev) {
  if (community == "shoreside") {
    tally_rate(ev, shore_->rates);
    shore_->logged.add(ev);
    shore_->moos.add(ev);
    return;
  }
  if (!last_ || community != last_name_) {
    const auto it = vessels_.find(community);
    if (it == vessels_.end()) return;  // not a vessel of the mission
    last_ = it->second.get();
    last_name_ = community;
  }
  ++last_->t.events;
  tally_vessel(ev, community, last_->t);
  tally_rate(ev, last_->rates);
}

nlohmann::json RunTally::summary(const std::string& host, nlohmann::json warnings) const {
  const mission::Mission& m = m_;
  nlohmann::json s;
  s["mission"] = m.name;
  s["mission_id"] = m.id;
  s["host"] = host;
  s["seed"] = m.seed;
  s["duration_s"] = m.duration;
  s["warp"] = host == "process" ? m.warp : 0.0;
  nlohmann::json vessels = nlohmann::json::object();
  // A vessel's apps' APPCASTs are in its own log (and, bridged, in the shoreside's): each app is
  // counted from its own community's log.
  std::map<std::string, RateTally> rates = shore_->rates;
  for (const auto& v : m.vessels) {
    const Vessel& vt = *vessels_.at(v.name);
    const VesselTally& t = vt.t;
    for (const auto& [k, r] : vt.rates) rates[k] = r;
    nlohmann::json j;
    j["distance_m"] = t.distance;
    j["waypoints_captured"] = t.have_helm ? t.helm.waypoints_captured : 0;
    j["laps"] = t.have_helm ? t.helm.laps : 0;
    j["mean_speed_mps"] = t.nav_count ? t.speed_sum / static_cast<double>(t.nav_count) : 0.0;
    j["final"] = {{"x", t.final.x}, {"y", t.final.y}, {"heading", t.final.heading}, {"speed", t.final.speed}};
    j["final_mode"] = t.last_mode;
    // Each capture ends a leg; the first leg starts at mission start (vessels start at a leg end),
    // so the mean leg time is the time of the last capture over the number of captures.
    j["capture_times_s"] = t.capture_times;
    j["mean_leg_time_s"] = t.capture_times.empty() ? nlohmann::json(nullptr)
                                                   : nlohmann::json(t.capture_times.back() / static_cast<double>(t.capture_times.size()));
    j["modes"] = t.modes;
    j["nav_samples"] = t.nav_count;
    j["log_events"] = t.events;
    j["reports_heard"] = t.heard;
    j["max_heard_range_m"] = t.max_heard_range;
    if (t.lane) {
      j["lane"] = {{"transits", t.lane->transits()}, {"visits", t.lane->visits()}, {"time_s", t.lane->time_inside_s()},
                   {"distance_m", t.lane->distance_inside_m()}};
    }
    if (!t.have_nav) warnings.push_back(v.name + ": no NAV in the log");
    vessels[v.name] = j;
  }
  s["vessels"] = vessels;
  s["apps"] = nlohmann::json::object();
  s["encounters"] = encounters::figures_json(shore_->logged.events());
  s["encounters_semantics"] = shore_->semantics;  // shoreside.collisions.semantics: how "encounters" was counted
  encounters::MoosRecomputedEvents moos = shore_->moos;  // a copy: summary() may be asked again
  moos.finish();
  s["encounters_moos"] = encounters::figures_json(moos.events());
  nlohmann::json app_rates = nlohmann::json::object();
  double worst = 1e9;
  for (const auto& [k, r] : rates) {
    if (!r.n) continue;
    app_rates[k] = {{"rate_hz", r.rate}, {"min_ratio", r.min_ratio}, {"mean_ratio", r.sum_ratio / static_cast<double>(r.n)}};
    // Judge an app by its mean rate over the run: a single 1 s window is a handful of ticks,
    // so one late tick there says little (min_ratio keeps that detail).
    worst = std::min(worst, r.sum_ratio / static_cast<double>(r.n));
  }
  s["app_rates"] = app_rates;
  s["worst_rate_ratio"] = app_rates.empty() ? 0.0 : worst;
  s["warnings"] = warnings;
  return s;
}

nlohmann::json summarize_run(const RunDir& dir, const mission::Mission& m, const std::string& host) {
  RunTally tally(m);
  nlohmann::json warnings = nlohmann::json::array();
  read_log(dir.log_of("shoreside"), false, warnings, [&](const lcm::LogEvent& ev) { tally.add("shoreside", ev); });
  for (const auto& v : m.vessels)
    read_log(dir.log_of(v.name), true, warnings, [&](const lcm::LogEvent& ev) { tally.add(v.name, ev); });
  return tally.summary(host, std::move(warnings));
}

std::string format_report(const nlohmann::json& s) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << "Mission " << s["mission"].get<std::string>() << " on the " << s["host"].get<std::string>() << " host, "
     << s["duration_s"].get<double>() << " s, seed " << s["seed"].get<int>() << "\n";
  for (const auto& [name, v] : s["vessels"].items()) {
    os << "  " << name << ": " << v["distance_m"].get<double>() << " m travelled, "
       << v["waypoints_captured"].get<int>() << " waypoints, " << v["laps"].get<int>() << " laps, mean speed "
       << v["mean_speed_mps"].get<double>() << " m/s, final (" << v["final"]["x"].get<double>() << ", "
       << v["final"]["y"].get<double>() << ") hdg " << v["final"]["heading"].get<double>() << ", mode "
       << v["final_mode"].get<std::string>() << "\n";
    os << "    modes:";
    for (const auto& m : v["modes"]) os << "  " << m[0].get<double>() << "s " << m[1].get<std::string>();
    os << "\n";
  }
  if (s.contains("encounters") && s["encounters"].contains("encounter_avg_m")) {
    const auto& e = s["encounters"];
    os << "  Encounters: " << e["encounters"].get<int>() << " (avg " << e["encounter_avg_m"].get<double>() << " m)"
       << "  Near Misses: " << e["near_misses"].get<int>() << "  Collisions: " << e["collisions"].get<int>() << "\n";
  }
  for (const auto& w : s["warnings"]) os << "  warning: " << w.get<std::string>() << "\n";
  return os.str();
}

}  // namespace forehand::tools
