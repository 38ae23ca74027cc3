#include "tools/ais/traffic_input.hpp"

#include <fhmsg/node_report_t.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "log/log_reader.hpp"
#include "mission/mission.hpp"

namespace forehand::aistools {

namespace fs = std::filesystem;

namespace {

double utc_arg(const std::string& opt, const std::string& v) {
  const auto t = ais::parse_iso_utc(v);
  if (!t) throw std::invalid_argument(opt + " '" + v + "' is not a UTC time (YYYY-MM-DDTHH:MM:SSZ)");
  return *t;
}

// "LATMIN,LONMIN,LATMAX,LONMAX"
void box_arg(const std::string& v, ais::ImportFilter& f) {
  std::istringstream is(v);
  double a[4];
  char c[3];
  if (!(is >> a[0] >> c[0] >> a[1] >> c[1] >> a[2] >> c[2] >> a[3]) || c[0] != ',' || c[1] != ',' || c[2] != ',' || !(is >> std::ws).eof() ||
      a[0] > a[2] || a[1] > a[3]) {
    throw std::invalid_argument("--box '" + v + "' is not LATMIN,LONMIN,LATMAX,LONMAX in degrees (e.g. 51.8,4.0,52.0,4.5)");
  }
  f.lat_min = a[0], f.lon_min = a[1], f.lat_max = a[2], f.lon_max = a[3];
}

ais::ImportFilter filter_of(const TrafficQuery& q) {
  ais::ImportFilter f;
  if (!q.from.empty()) f.from = utc_arg("--from", q.from);
  if (!q.to.empty()) f.to = utc_arg("--to", q.to);
  if (!q.box.empty()) box_arg(q.box, f);
  return f;
}

// A recording or a traffic file, filtered, about --origin or else its own or the centre of its positions.
ais::Traffic recorded_traffic(const TrafficQuery& q, ais::DecodeStats& stats) {
  std::ifstream probe(q.input);
  if (!probe) throw std::runtime_error(q.input + ": cannot open");
  std::string first;
  std::getline(probe, first);
  const ais::ImportFilter f = filter_of(q);
  std::optional<ais::LatLon> origin;
  if (!q.origin.empty()) origin = ais::parse_lat_lon(q.origin);
  std::vector<ais::Record> records;
  if (ais::detect_kind(first) == ais::FileKind::kTraffic) {
    // A traffic file: back to records so the same filter and origin rules apply.
    const ais::Traffic t = ais::load_traffic(q.input, std::nullopt, stats);
    for (const auto& tr : t.tracks) {
      for (const auto& fx : tr.fixes) {
        ais::Record r;
        r.time_s = fx.t;
        r.msg.mmsi = tr.mmsi;
        r.msg.lat_deg = fx.lat, r.msg.lon_deg = fx.lon;
        if (fx.sog_mps) r.msg.sog_knots = *fx.sog_mps / ais::kKnot;
        r.msg.cog_deg = fx.cog_deg, r.msg.heading_deg = fx.heading_deg;
        if (!tr.name.empty()) r.msg.name = tr.name;
        r.msg.length_m = tr.length_m;
        records.push_back(r);
      }
    }
    if (!origin) origin = t.origin;
  } else {
    ais::read_recording_file(q.input, [&](const ais::Record& r) { records.push_back(r); }, stats);
  }
  if (!origin) {
    // The centre of the positions inside the filter.
    ais::Traffic all = ais::build_traffic(records, ais::LatLon{}, f);
    double lat0 = 1e9, lat1 = -1e9, lon0 = 1e9, lon1 = -1e9;
    for (const auto& tr : all.tracks) {
      for (const auto& fx : tr.fixes) lat0 = std::min(lat0, fx.lat), lat1 = std::max(lat1, fx.lat), lon0 = std::min(lon0, fx.lon), lon1 = std::max(lon1, fx.lon);
    }
    if (lat0 > lat1) throw std::runtime_error(q.input + ": no position reports" + (q.box.empty() && q.from.empty() && q.to.empty() ? "" : " inside --from/--to/--box"));
    origin = ais::LatLon{(lat0 + lat1) / 2, (lon0 + lon1) / 2};
  }
  return ais::build_traffic(records, *origin, f);
}

// Every vessel's NODE_REPORTs on the run's shoreside log, as tracks in the run's frame.
ais::Traffic run_traffic(const TrafficQuery& q, std::vector<std::string>& warnings) {
  if (!q.from.empty() || !q.to.empty() || !q.box.empty()) {
    throw std::invalid_argument(q.input + ": a run directory is read whole; --from, --to and --box apply to AIS recordings");
  }
  const fs::path run(q.input), log_path = run / "logs" / "shoreside.lcmlog";
  ais::Traffic t;
  if (!q.origin.empty()) {
    t.origin = ais::parse_lat_lon(q.origin);
  } else if (fs::exists(run / "mission.yaml")) {
    try {
      const mission::Mission m = mission::load_mission((run / "mission.yaml").string());
      if (m.origin) t.origin = ais::LatLon{m.origin->lat, m.origin->lon};
    } catch (const std::exception& e) {
      warnings.push_back(std::string(e.what()) + "; origin taken as 0, 0");
    }
  }
  logs::LogReader log(log_path);
  if (!log.is_open()) throw std::runtime_error(log.unreadable_reason() + "; the density map of a run reads its node reports there");
  std::map<std::string, std::vector<geom::TrackPoint>> poses;
  int64_t garbled = 0;
  do {
    while (const lcm::LogEvent* ev = log.next()) {
      if (ev->channel != "NODE_REPORT") continue;
      fhmsg::node_report_t r;
      if (!logs::decode_event(*ev, r)) {
        ++garbled;
        continue;
      }
      if (r.name.empty() || !std::isfinite(r.x) || !std::isfinite(r.y)) continue;
      poses[r.name].push_back({static_cast<double>(r.utime) * 1e-6, r.x, r.y, r.heading, r.speed});
    }
  } while (log.resync());
  if (!log.readable()) throw std::runtime_error(log.unreadable_reason());
  if (log.damage()) warnings.push_back(log.damage_warning());
  if (garbled) warnings.push_back(log_path.string() + ": " + std::to_string(garbled) + " NODE_REPORT(s) could not be decoded (skipped)");
  if (poses.empty()) throw std::runtime_error(log_path.string() + ": no NODE_REPORT; nothing to map");
  const ais::LocalFrame frame(t.origin);
  bool first = true;
  for (auto& [name, p] : poses) {
    t.tracks.push_back(ais::track_of_poses(name, std::move(p), frame));
    const auto& fx = t.tracks.back().fixes;
    t.t0 = first ? fx.front().t : std::min(t.t0, fx.front().t);
    t.t1 = first ? fx.back().t : std::max(t.t1, fx.back().t);
    first = false;
  }
  return t;
}

}  // namespace

TrafficInput read_traffic_input(const TrafficQuery& q) {
  TrafficInput in;
  std::error_code ec;
  if (fs::is_directory(q.input, ec)) {
    in.run = true;
    in.traffic = run_traffic(q, in.warnings);
  } else {
    in.traffic = recorded_traffic(q, in.stats);
  }
  return in;
}

ais::ReplayParams density_params(const TrafficInput& in, double max_gap, std::optional<double> dead_reckon) {
  ais::ReplayParams p;
  p.max_interpolation_gap = max_gap;
  p.dead_reckon_limit = dead_reckon ? *dead_reckon : in.run ? 0.0 : ais::ReplayParams{}.dead_reckon_limit;
  return p;
}

nlohmann::json grid_json(const ais::DensityGrid& g) {
  size_t occupied = 0;
  for (const double v : g.seconds) occupied += v > 0 ? 1 : 0;
  return {{"cell_m", g.cell}, {"x0", g.x0}, {"y0", g.y0}, {"nx", g.nx}, {"ny", g.ny}, {"vessel_seconds", g.total()},
          {"peak_cell_s", g.peak()}, {"occupied_cells", occupied}, {"seconds", g.seconds}};
}

}  // namespace forehand::aistools
