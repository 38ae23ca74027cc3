#include "shoreside/viewer/fleet_picture.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "shoreside/viewer/page/page_colours.hpp"

namespace forehand::shoreside {

namespace {

using nlohmann::json;

// Centimetres, hundredths of a second and tenths of a degree, as the replay writes them: a long
// trail stays small on the wire.
double round_to(double v, double unit) { return std::round(v / unit) * unit; }
double secs(int64_t utime) { return static_cast<double>(utime) * 1e-6; }

constexpr size_t kMaxEncounters = 5000;  // newest kept; the running totals count all
constexpr size_t kMaxAcks = 50;
constexpr size_t kMaxNotes = 50;

template <class T>
void push_bounded(std::deque<T>& d, T v, size_t cap) {
  d.push_back(std::move(v));
  while (d.size() > cap) d.pop_front();
}

}  // namespace

FleetPicture::FleetPicture(ViewerConfig config, PictureMission mission) : config_(std::move(config)), mission_(std::move(mission)) {
  for (const auto& v : mission_.vessels) {
    Vessel& s = vessel(v.name);
    s.type = v.type;
    s.group = v.group;
  }
}

FleetPicture::Vessel& FleetPicture::vessel(const std::string& name) {
  auto it = index_.find(name);
  if (it != index_.end()) return vessels_[it->second];
  index_[name] = vessels_.size();
  Vessel v;
  v.name = name;
  v.colour = track_colour(vessels_.size());
  vessels_.push_back(std::move(v));
  return vessels_.back();
}

std::vector<std::string> FleetPicture::vessel_names() const {
  std::vector<std::string> out;
  for (const auto& v : vessels_) out.push_back(v.name);
  return out;
}

std::vector<std::string> FleetPicture::commandable_names() const {
  std::vector<std::string> out;
  for (const auto& v : mission_.vessels) out.push_back(v.name);
  return out;
}

bool FleetPicture::in_mission(const std::string& name) const {
  for (const auto& v : mission_.vessels)
    if (v.name == name) return true;
  return false;
}

std::string FleetPicture::ais_mmsi(const std::string& name) const {
  const std::string& p = mission_.ais_prefix;
  if (p.empty() || name.size() <= p.size() || name.compare(0, p.size(), p) != 0) return "";
  const std::string rest = name.substr(p.size());
  return std::all_of(rest.begin(), rest.end(), [](unsigned char c) { return std::isdigit(c) != 0; }) ? rest : "";
}

std::string FleetPicture::why_not_commandable(const std::string& name) const {
  if (in_mission(name) || !knows_vessel(name)) return "";
  const std::string mmsi = ais_mmsi(name);
  if (mmsi.empty()) return "is not a vessel of the mission (no helm of it would answer): it takes no commands";
  const auto it = mission_.ais_names.find(mmsi);
  return "is a recorded AIS contact (MMSI " + mmsi + (it != mission_.ais_names.end() ? ", " + it->second : "") +
         ", replayed by forehand-ais): it takes no commands";
}

void FleetPicture::add_report(const fhmsg::node_report_t& r) {
  const double t = secs(r.utime);
  if (r.name.empty() || !std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.heading) || !std::isfinite(r.speed) ||
      !std::isfinite(t)) {
    ++rejected_;
    return;
  }
  ++reports_;
  Vessel& v = vessel(r.name);
  if (v.heard && t < v.latest.t) return;  // an older report arriving late changes nothing shown
  v.heard = true;
  v.type = r.type;
  v.group = r.group;
  v.length = r.length;
  v.mode = r.mode;
  v.allstop = r.allstop;
  v.latest = {t, r.x, r.y, r.heading, r.speed};
  if (v.trail.empty() || t - v.trail.back().t >= config_.trail_spacing) v.trail.push_back(v.latest);
  trim_trail(v);
  if (t_first_ < 0 || t < t_first_) t_first_ = t;
  moved_.insert(index_[r.name]);
}

void FleetPicture::trim_trail(Vessel& v) {
  while (v.trail.size() > static_cast<size_t>(config_.trail_points)) v.trail.pop_front();
  while (!v.trail.empty() && v.trail.front().t < v.latest.t - config_.trail) v.trail.pop_front();
}

void FleetPicture::add_visual(const fhmsg::visual_t& m) {
  const VisualKey key{m.vessel, m.source, m.label};
  if (m.active) {
    visuals_[key] = m;
  } else if (!visuals_.erase(key)) {
    return;  // erasing a shape never shown
  }
  reshaped_.insert(key);
}

void FleetPicture::add_encounter(const fhmsg::encounter_t& e) {
  push_bounded(encounters_, e, kMaxEncounters);
  new_encounters_.push_back(e);
  totals_ = e;
}

void FleetPicture::add_appcast(const fhmsg::appcast_t& a) {
  const auto key = std::make_pair(a.node, a.app);
  appcasts_[key] = a;
  recast_.insert(key);
}

void FleetPicture::add_ack(const fhmsg::command_ack_t& a) {
  json j = ack_json(a);
  push_bounded(acks_, j, kMaxAcks);
  new_acks_.push_back(std::move(j));
}

void FleetPicture::add_note(double t, const std::string& text, bool warning) {
  json j = {{"t", round_to(t, 0.01)}, {"text", text}, {"warning", warning}};
  push_bounded(notes_, j, kMaxNotes);
  new_notes_.push_back(std::move(j));
}

json FleetPicture::report_json(const Vessel& v) const {
  json j = {{"name", v.name},        {"t", round_to(v.latest.t, 0.01)}, {"x", round_to(v.latest.x, 0.01)},
            {"y", round_to(v.latest.y, 0.01)}, {"h", round_to(v.latest.h, 0.1)},  {"v", round_to(v.latest.v, 0.01)},
            {"mode", v.mode},        {"allstop", v.allstop},             {"type", v.type},
            {"group", v.group},      {"length", v.length},               {"colour", v.colour}};
  if (!in_mission(v.name)) {
    // No command buttons on the page for it; a recorded ship says what it is.
    j["commandable"] = false;
    const std::string mmsi = ais_mmsi(v.name);
    if (!mmsi.empty()) {
      const auto it = mission_.ais_names.find(mmsi);
      j["contact"] = {{"kind", "AIS"}, {"mmsi", mmsi}, {"ship", it != mission_.ais_names.end() ? it->second : ""}};
    }
  }
  return j;
}

json FleetPicture::vessel_json(const Vessel& v, bool with_trail) const {
  json j = report_json(v);
  j["heard"] = v.heard;
  j["source"] = "NODE_REPORT";
  json t = json::array(), x = json::array(), y = json::array(), h = json::array(), s = json::array();
  if (with_trail && v.heard) {
    auto add = [&](const Pose& p) {
      t.push_back(round_to(p.t, 0.01));
      x.push_back(round_to(p.x, 0.01));
      y.push_back(round_to(p.y, 0.01));
      h.push_back(round_to(p.h, 0.1));
      s.push_back(round_to(p.v, 0.01));
    };
    for (const Pose& p : v.trail) add(p);
    if (v.trail.empty() || v.trail.back().t < v.latest.t) add(v.latest);
  }
  j["t"] = t;  // the trail's times; the latest report is its last point
  j["x"] = x;
  j["y"] = y;
  j["h"] = h;
  j["v"] = s;
  j["last_t"] = v.heard ? json(round_to(v.latest.t, 0.01)) : json(nullptr);
  return j;
}

json FleetPicture::visual_json(const fhmsg::visual_t& v) {
  json x = json::array(), y = json::array();
  for (int i = 0; i < v.n; ++i) {
    x.push_back(round_to(v.xs[static_cast<size_t>(i)], 0.01));
    y.push_back(round_to(v.ys[static_cast<size_t>(i)], 0.01));
  }
  return {{"vessel", v.vessel}, {"source", v.source}, {"label", v.label}, {"kind", v.kind},
          {"active", v.active}, {"t", round_to(secs(v.utime), 0.01)}, {"x", x}, {"y", y}};
}

json FleetPicture::encounter_json(const fhmsg::encounter_t& e) {
  return {{"t", round_to(secs(e.utime), 0.01)}, {"a", e.a}, {"b", e.b}, {"cpa", round_to(e.cpa, 0.01)},
          {"class", e.event_class}, {"x", round_to(e.x, 0.01)}, {"y", round_to(e.y, 0.01)}};
}

json FleetPicture::appcast_json(const fhmsg::appcast_t& a) {
  return {{"node", a.node},     {"app", a.app},           {"t", round_to(secs(a.utime), 0.01)},
          {"rate_hz", a.rate_hz}, {"measured_hz", round_to(a.measured_hz, 0.01)}, {"iterations", a.iterations},
          {"garbled", a.garbled}, {"source", a.source},    {"lines", a.lines},
          {"warnings", a.warnings}};
}

json FleetPicture::ack_json(const fhmsg::command_ack_t& a) {
  return {{"t", round_to(secs(a.utime), 0.01)}, {"vessel", a.vessel}, {"verb", a.verb}, {"sequence", a.sequence},
          {"sender", a.sender}, {"accepted", a.accepted}, {"mode", a.mode}};
}

json FleetPicture::snapshot(double now) const {
  json j;
  j["type"] = "snapshot";
  j["mission"] = mission_.name;
  j["mission_id"] = mission_.id;
  j["host"] = "process";
  j["now"] = round_to(now, 0.01);
  j["t_begin"] = round_to(t_first_ < 0 ? now : t_first_, 0.01);
  j["t_end"] = round_to(now, 0.01);
  j["comms_range"] = mission_.comms_range;
  j["settings"] = {{"trail", config_.trail}, {"trail_points", config_.trail_points}, {"trail_spacing", config_.trail_spacing},
                   {"stale", config_.stale}, {"pulses", config_.pulses}};
  json vessels = json::array();
  for (const auto& v : vessels_) vessels.push_back(vessel_json(v, true));
  j["vessels"] = vessels;
  json encounters = json::array();
  for (const auto& e : encounters_) encounters.push_back(encounter_json(e));
  j["encounters"] = encounters;
  j["totals"] = {{"encounters", totals_.encounters}, {"near_misses", totals_.near_misses}, {"collisions", totals_.collisions}};
  json visuals = json::array();
  for (const auto& [key, v] : visuals_) visuals.push_back(visual_json(v));
  j["visuals"] = visuals;
  j["polygons"] = json::array();  // the replay's mission lanes; live, the helm's VISUAL shapes carry them
  json appcasts = json::array();
  for (const auto& [key, a] : appcasts_) appcasts.push_back(appcast_json(a));
  j["appcasts"] = appcasts;
  j["acks"] = json(acks_);
  j["notes"] = json(notes_);
  json classes = json::object();
  for (const char* c : {"encounter", "near_miss", "collision"}) classes[c] = encounter_colour(c);
  j["class_colours"] = classes;
  j["warnings"] = json::array();
  return j;
}

json FleetPicture::take_delta(double now, bool with_appcasts) {
  const bool casts = with_appcasts && !recast_.empty();
  if (moved_.empty() && reshaped_.empty() && new_encounters_.empty() && !casts && new_acks_.empty() && new_notes_.empty()) {
    return nullptr;
  }
  json j;
  j["type"] = "delta";
  j["now"] = round_to(now, 0.01);
  json reports = json::array();
  for (size_t i : moved_) reports.push_back(report_json(vessels_[i]));
  j["reports"] = reports;
  json visuals = json::array();
  for (const auto& key : reshaped_) {
    auto it = visuals_.find(key);
    if (it != visuals_.end()) {
      visuals.push_back(visual_json(it->second));
    } else {
      visuals.push_back({{"vessel", std::get<0>(key)}, {"source", std::get<1>(key)}, {"label", std::get<2>(key)}, {"active", false}});
    }
  }
  j["visuals"] = visuals;
  json encounters = json::array();
  for (const auto& e : new_encounters_) encounters.push_back(encounter_json(e));
  j["encounters"] = encounters;
  j["totals"] = {{"encounters", totals_.encounters}, {"near_misses", totals_.near_misses}, {"collisions", totals_.collisions}};
  json appcasts = json::array();
  if (casts) {
    for (const auto& key : recast_) appcasts.push_back(appcast_json(appcasts_.at(key)));
    recast_.clear();
  }
  j["appcasts"] = appcasts;
  j["acks"] = new_acks_;
  j["notes"] = new_notes_;
  moved_.clear();
  reshaped_.clear();
  new_encounters_.clear();
  new_acks_.clear();
  new_notes_.clear();
  return j;
}

}  // namespace forehand::shoreside
