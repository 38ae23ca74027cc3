#include "tools/replay/replay_data.hpp"

#include <fhmsg/nav_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <fhmsg/visual_t.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include "mission/mission.hpp"
#include "log/log_reader.hpp"
#include "shoreside/ais/ais_app.hpp"
#include "tools/ais/traffic_input.hpp"

namespace forehand::replay {

namespace fs = std::filesystem;

namespace {

// A run could log a shape that changes every step; beyond this many distinct polygons the
// page would only get heavy, so the rest are dropped with a warning.
constexpr size_t kMaxPolygons = 64;

struct Window {
  double from = -INFINITY, to = INFINITY;
  bool contains(double t) const { return t >= from && t <= to; }
};

double seconds(int64_t utime) { return static_cast<double>(utime) * 1e-6; }

struct VesselInfo {
  std::string name;
  std::string group;
};

// Collects polygons, keeping each distinct shape once (the first source that named it).
class PolygonSet {
 public:
  explicit PolygonSet(ReplayData& d) : d_(d) {}
  void add(Polygon p) {
    if (p.points.size() < 3) return;
    for (const auto& q : d_.polygons)
      if (same(q.points, p.points)) return;
    if (d_.polygons.size() >= kMaxPolygons) {
      if (!warned_) d_.warnings.push_back("more than " + std::to_string(kMaxPolygons) + " distinct polygons; the rest are not drawn");
      warned_ = true;
      return;
    }
    d_.polygons.push_back(std::move(p));
  }

 private:
  static bool same(const std::vector<std::pair<double, double>>& a, const std::vector<std::pair<double, double>>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
      if (std::fabs(a[i].first - b[i].first) > 1e-6 || std::fabs(a[i].second - b[i].second) > 1e-6) return false;
    return true;
  }
  ReplayData& d_;
  bool warned_ = false;
};

// The vessels and density_count lanes of the run's mission.yaml; false when there is none usable.
bool read_mission(const fs::path& file, ReplayData& d, std::vector<VesselInfo>& vessels, PolygonSet& polygons,
                  std::optional<mission::GeoOrigin>& origin, std::string& recorded_prefix) {
  if (!fs::exists(file)) {
    d.warnings.push_back(file.string() + ": missing; vessels taken from the log file names");
    return false;
  }
  mission::Mission m;
  try {
    m = mission::load_mission(file.string());
  } catch (const std::exception& e) {
    d.warnings.push_back(std::string(e.what()) + "; vessels taken from the log file names");
    return false;
  }
  d.mission = m.name;
  origin = m.origin;
  // Recorded AIS ships (forehand-ais) are tracks too: their NODE_REPORTs on the shoreside log.
  try {
    recorded_prefix = shoreside::recorded_prefix(m);
  } catch (const std::exception& e) {
    d.warnings.push_back(std::string(e.what()) + " (recorded ships not drawn)");
  }
  for (const auto& v : m.vessels) {
    vessels.push_back({v.name, v.group});
    const YAML::Node behaviors = v.helm && v.helm.IsMap() ? v.helm["behaviors"] : YAML::Node();
    if (!behaviors || !behaviors.IsSequence()) continue;
    for (size_t i = 0; i < behaviors.size(); ++i) {
      const YAML::Node b = behaviors[i];
      if (!b.IsMap() || !b["type"] || !b["type"].IsScalar() || b["type"].as<std::string>() != "density_count" || !b["polygon"]) continue;
      const std::string path = v.path + ".helm.behaviors[" + std::to_string(i) + "]";
      std::vector<geom::Vec2> pts;
      try {
        mission::YamlReader(b, file.string(), path)("polygon", pts, "the lane");
      } catch (const std::exception& e) {
        d.warnings.push_back(std::string(e.what()) + " (lane not drawn)");
        continue;
      }
      Polygon p{"lane", "mission.yaml " + v.name + "/" + (b["name"] && b["name"].IsScalar() ? b["name"].as<std::string>() : "density_count"), {}};
      for (const auto& q : pts) p.points.emplace_back(q.x(), q.y());
      polygons.add(std::move(p));
    }
  }
  return true;
}

// Without a mission: every logs/<name>.lcmlog except the shoreside's is a vessel.
void vessels_from_logs(const fs::path& logs, std::vector<VesselInfo>& vessels) {
  std::error_code ec;
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(logs, ec))
    if (e.path().extension() == ".lcmlog" && e.path().stem() != "shoreside") names.insert(e.path().stem().string());
  for (const auto& n : names) vessels.push_back({n, ""});
}

std::string read_host(const fs::path& summary, ReplayData& d) {
  std::ifstream in(summary);
  if (!in) {
    d.warnings.push_back(summary.string() + ": missing; the run may not have finished");
    return "";
  }
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    d.warnings.push_back(summary.string() + ": not valid JSON");
    return "";
  }
  return j.contains("host") && j["host"].is_string() ? j["host"].get<std::string>() : "";
}

// Streams every event of a log to `on_event`, going on past damage (the replay draws all it can),
// and adds one warning for what was wrong (naming the file).
template <class OnEvent>
void read_whole_log(const fs::path& path, ReplayData& d, const std::string& if_unopened, OnEvent on_event) {
  logs::LogReader log(path);
  if (!log.is_open()) {
    d.warnings.push_back(log.unreadable_reason() + if_unopened);
    return;
  }
  do {
    while (const lcm::LogEvent* ev = log.next()) on_event(*ev);
  } while (log.resync());
  if (!log.readable()) {
    d.warnings.push_back(log.unreadable_reason());
  } else if (log.damage()) {
    d.warnings.push_back(log.damage_warning());
  }
}

// NAV of one vessel, and any polygon it drew, from its own log. Returns how many NAV messages
// of the vessel the log holds, inside the window or not.
int64_t read_vessel_log(const fs::path& path, const Window& w, Track& track, PolygonSet& polygons, ReplayData& d) {
  int64_t garbled = 0, seen = 0;
  read_whole_log(path, d, "", [&](const lcm::LogEvent& ev) {
    if (ev.channel == "NAV") {
      fhmsg::nav_t n;
      if (!logs::decode_event(ev, n)) {
        ++garbled;
        return;
      }
      const double t = seconds(n.utime);
      if (n.name != track.name) return;
      ++seen;
      if (!w.contains(t)) return;
      track.poses.push_back({t, n.x, n.y, n.heading, n.speed});
    } else if (ev.channel == "VISUAL") {
      fhmsg::visual_t v;
      if (!logs::decode_event(ev, v) || v.kind != "polygon" || !v.active) return;
      Polygon p{v.label, "VISUAL " + v.vessel + "/" + v.source, {}};
      const size_t n = std::min({static_cast<size_t>(std::max(0, v.n)), v.xs.size(), v.ys.size()});
      for (size_t i = 0; i < n; ++i) p.points.emplace_back(v.xs[i], v.ys[i]);
      polygons.add(std::move(p));
    }
  });
  if (garbled) d.warnings.push_back(path.string() + ": " + std::to_string(garbled) + " NAV message(s) could not be decoded (skipped)");
  if (seen) track.source = "NAV";
  return seen;
}

// ENCOUNTER events and, for the vessels in `need_reports`, their NODE_REPORTs from the shoreside log.
void read_shoreside_log(const fs::path& path, const Window& w, std::map<std::string, std::vector<Pose>>& need_reports,
                        bool add_unknown, const std::string& recorded_prefix, ReplayData& d) {
  int64_t garbled = 0;
  tools::encounters::LoggedEvents logged;  // the same reading of ENCOUNTER as forehand encounters
  read_whole_log(path, d, "; no encounters shown", [&](const lcm::LogEvent& ev) {
    if (ev.channel == "ENCOUNTER") {
      logged.add(ev);
    } else if (ev.channel == "NODE_REPORT") {
      fhmsg::node_report_t n;
      if (!logs::decode_event(ev, n)) {
        ++garbled;
        return;
      }
      auto it = need_reports.find(n.name);
      if (it == need_reports.end()) {
        const bool recorded = !recorded_prefix.empty() && n.name.size() > recorded_prefix.size() &&
                              n.name.compare(0, recorded_prefix.size(), recorded_prefix) == 0;
        if (!(add_unknown || recorded) || n.name.empty() || std::any_of(d.tracks.begin(), d.tracks.end(), [&](const Track& t) {
              return t.name == n.name;
            })) {
          return;
        }
        it = need_reports.emplace(n.name, std::vector<Pose>{}).first;
      }
      const double t = seconds(n.utime);
      if (w.contains(t)) it->second.push_back({t, n.x, n.y, n.heading, n.speed});
    }
  });
  for (auto& e : logged.events())
    if (w.contains(e.t)) d.encounters.push_back(std::move(e));
  garbled += logged.bad_messages();
  if (garbled) d.warnings.push_back(path.string() + ": " + std::to_string(garbled) + " message(s) could not be decoded (skipped)");
}

// The layer from the traffic file, or from the run's own node reports; one grid code for both
// and for `forehand ais density` (tools/ais/traffic_input, ais::density_grid).
DensityLayer density_layer(const fs::path& run_dir, const DensityOptions& o, const std::optional<mission::GeoOrigin>& origin,
                           ReplayData& d) {
  // A page draws every cell; beyond this many a larger cell is the fix.
  constexpr size_t kMaxPageCells = 1'000'000;
  aistools::TrafficQuery q;
  q.input = o.traffic.empty() ? run_dir.string() : o.traffic;
  if (!o.traffic.empty() && origin) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9f,%.9f", origin->lat, origin->lon);
    q.origin = buf;  // the traffic in the mission's frame, where the tracks are
  }
  try {
    const aistools::TrafficInput in = aistools::read_traffic_input(q);
    for (const auto& w : in.warnings) d.warnings.push_back("--density: " + w);
    if (in.stats.bad) d.warnings.push_back("--density: " + std::to_string(in.stats.bad) + " bad line(s) in " + o.traffic + " skipped");
    DensityLayer layer;
    layer.source = o.traffic.empty() ? "NODE_REPORT of logs/shoreside.lcmlog" : o.traffic;
    layer.tracks = in.traffic.tracks.size();
    layer.grid = ais::density_grid(in.traffic, o.cell, aistools::density_params(in, ais::ReplayParams{}.max_interpolation_gap, std::nullopt), 1,
                                   kMaxPageCells);
    return layer;
  } catch (const std::exception& e) {
    throw DensityError("--density: " + std::string(e.what()));
  }
}

}  // namespace

ReplayData extract_replay(const fs::path& run_dir, const ReplayOptions& options) {
  if (options.max_points < 2) throw std::invalid_argument("--max-points must be at least 2");
  if (options.density && !(options.density->cell > 0)) throw std::invalid_argument("--cell must be above 0 m");
  if (options.from && options.to && !(*options.from < *options.to)) throw std::invalid_argument("--from must be before --to");
  if (!fs::is_directory(run_dir)) {
    throw NotARunDir(run_dir.string() + (fs::exists(run_dir) ? ": not a directory" : ": no such directory") +
                     "; give a run directory written by forehand run or forehand launch");
  }
  const fs::path logs = run_dir / "logs";
  if (!fs::exists(run_dir / "mission.yaml") && !fs::is_directory(logs)) {
    throw NotARunDir(run_dir.string() + ": not a run directory (no mission.yaml and no logs/); "
                     "give a directory written by forehand run or forehand launch");
  }
  Window w;
  if (options.from) w.from = *options.from;
  if (options.to) w.to = *options.to;

  ReplayData d;
  d.run_dir = run_dir.string();
  PolygonSet polygons(d);
  std::vector<VesselInfo> vessels;
  std::optional<mission::GeoOrigin> origin;
  std::string recorded_prefix;
  const bool have_mission = read_mission(run_dir / "mission.yaml", d, vessels, polygons, origin, recorded_prefix);
  if (!have_mission) vessels_from_logs(logs, vessels);
  d.host = read_host(run_dir / "summary.json", d);

  std::map<std::string, std::vector<Pose>> need_reports;
  for (const auto& v : vessels) {
    Track t{v.name, v.group, "", 0, {}};
    const fs::path log = logs / (v.name + ".lcmlog");
    if (read_vessel_log(log, w, t, polygons, d) == 0) need_reports[v.name];
    d.tracks.push_back(std::move(t));
  }
  read_shoreside_log(logs / "shoreside.lcmlog", w, need_reports, !have_mission, recorded_prefix, d);
  for (auto& [name, poses] : need_reports) {
    auto it = std::find_if(d.tracks.begin(), d.tracks.end(), [&](const Track& t) { return t.name == name; });
    if (it == d.tracks.end()) it = d.tracks.insert(d.tracks.end(), Track{name, "", "", 0, {}});
    if (poses.empty()) {
      d.warnings.push_back(name + ": no NAV in logs/" + name + ".lcmlog and no NODE_REPORT on the shoreside log; no track");
      continue;
    }
    // A recorded ship has no log of its own: its reports are its track, nothing is missing.
    const bool recorded = !recorded_prefix.empty() && name.compare(0, recorded_prefix.size(), recorded_prefix) == 0 &&
                          std::none_of(vessels.begin(), vessels.end(), [&](const VesselInfo& v) { return v.name == name; });
    if (!recorded) d.warnings.push_back(name + ": no NAV in logs/" + name + ".lcmlog; track from the shoreside's NODE_REPORTs");
    it->poses = std::move(poses);
    it->source = "NODE_REPORT";
  }

  bool any = false;
  double lo = INFINITY, hi = -INFINITY;
  for (auto& t : d.tracks) {
    geom::sort_unique_by_time(t.poses);
    t.samples_read = t.poses.size();
    t.poses = decimate(t.poses, options.max_points, options.tolerance_m);
    if (t.poses.empty()) continue;
    any = true;
    lo = std::min(lo, t.poses.front().t);
    hi = std::max(hi, t.poses.back().t);
  }
  for (const auto& e : d.encounters) {
    lo = std::min(lo, e.t);
    hi = std::max(hi, e.t);
  }
  if (any || !d.encounters.empty()) {
    d.t_begin = lo;
    d.t_end = hi;
  }
  if (options.density) d.density = density_layer(run_dir, *options.density, origin, d);
  return d;
}

}  // namespace forehand::replay
