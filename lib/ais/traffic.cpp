#include "ais/traffic.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>

namespace forehand::ais {

namespace {

double wrap360(double a) {
  a = std::fmod(a, 360.0);
  return a < 0 ? a + 360.0 : a;
}

// A fix's direction: heading, else course over ground.
std::optional<double> direction(const Fix& f) { return f.heading_deg ? f.heading_deg : f.cog_deg; }

std::optional<double> opt_number(std::string_view f, bool& ok) {
  if (f.empty()) return std::nullopt;
  double v = 0;
  const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
  if (r.ec != std::errc() || r.ptr != f.data() + f.size() || !std::isfinite(v)) ok = false;
  return v;
}

void put(std::ostream& out, const std::optional<double>& v, const char* fmt) {
  if (!v) return;
  char buf[32];
  std::snprintf(buf, sizeof buf, fmt, *v);
  out << buf;
}

void finish(Traffic& t) {
  bool any = false;
  for (auto& tr : t.tracks) {
    std::stable_sort(tr.fixes.begin(), tr.fixes.end(), [](const Fix& a, const Fix& b) { return a.t < b.t; });
    // One fix a time (the later report wins: class A ships repeat a position between updates).
    std::vector<Fix> kept;
    for (const auto& f : tr.fixes) {
      if (!kept.empty() && kept.back().t == f.t) kept.back() = f;
      else kept.push_back(f);
    }
    tr.fixes = std::move(kept);
    if (tr.fixes.empty()) continue;
    t.t0 = any ? std::min(t.t0, tr.fixes.front().t) : tr.fixes.front().t;
    t.t1 = any ? std::max(t.t1, tr.fixes.back().t) : tr.fixes.back().t;
    any = true;
  }
  t.tracks.erase(std::remove_if(t.tracks.begin(), t.tracks.end(), [](const Track& tr) { return tr.fixes.empty(); }), t.tracks.end());
}

}  // namespace

size_t Traffic::fixes() const {
  size_t n = 0;
  for (const auto& t : tracks) n += t.fixes.size();
  return n;
}

Traffic build_traffic(const std::vector<Record>& records, LatLon origin, const ImportFilter& filter) {
  const LocalFrame frame(origin);
  std::map<uint32_t, Track> by_mmsi;
  double last_time = 0;
  for (const auto& r : records) {
    if (r.time_s) last_time = *r.time_s;
    const double t = r.time_s.value_or(last_time);
    const Message& m = r.msg;
    Track& tr = by_mmsi[m.mmsi];
    tr.mmsi = m.mmsi;
    if (m.name) tr.name = *m.name;
    if (m.length_m) tr.length_m = m.length_m;
    if (!m.has_position()) continue;
    if ((filter.from && t < *filter.from) || (filter.to && t > *filter.to)) continue;
    const double lat = *m.lat_deg, lon = *m.lon_deg;
    if ((filter.lat_min && lat < *filter.lat_min) || (filter.lat_max && lat > *filter.lat_max) ||
        (filter.lon_min && lon < *filter.lon_min) || (filter.lon_max && lon > *filter.lon_max)) {
      continue;
    }
    Fix f;
    f.t = t;
    f.lat = lat;
    f.lon = lon;
    frame.forward({lat, lon}, f.x, f.y);
    if (m.sog_knots) f.sog_mps = *m.sog_knots * kKnot;
    f.cog_deg = m.cog_deg;
    f.heading_deg = m.heading_deg;
    tr.fixes.push_back(f);
  }
  Traffic out;
  out.origin = origin;
  for (auto& [mmsi, tr] : by_mmsi) out.tracks.push_back(std::move(tr));
  finish(out);
  return out;
}

void write_traffic(std::ostream& out, const Traffic& t) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "# origin: %.7f,%.7f\n", t.origin.lat, t.origin.lon);
  out << "# forehand-traffic 1\n" << buf << "t,mmsi,lat,lon,x,y,sog,cog,heading,name,length\n";
  for (const auto& tr : t.tracks) {
    std::string name = tr.name;
    std::replace(name.begin(), name.end(), ',', ' ');
    for (const auto& f : tr.fixes) {
      std::snprintf(buf, sizeof buf, "%.3f,%u,%.7f,%.7f,%.2f,%.2f,", f.t, tr.mmsi, f.lat, f.lon, f.x, f.y);
      out << buf;
      put(out, f.sog_mps, "%.3f");
      out << ',';
      put(out, f.cog_deg, "%.1f");
      out << ',';
      put(out, f.heading_deg, "%.0f");
      out << ',' << name << ',';
      put(out, tr.length_m, "%.0f");
      out << '\n';
    }
  }
}

Traffic read_traffic(std::istream& in, const std::string& name) {
  std::string line;
  size_t line_no = 0;
  auto fail = [&](const std::string& why) { throw std::runtime_error(name + ":" + std::to_string(line_no) + ": " + why); };
  if (!std::getline(in, line) || (++line_no, line.rfind("# forehand-traffic 1", 0) != 0)) fail("not a forehand traffic file (no '# forehand-traffic 1' line)");
  Traffic t;
  if (!std::getline(in, line) || (++line_no, line.rfind("# origin: ", 0) != 0)) fail("no '# origin: LAT,LON' line");
  try {
    t.origin = parse_lat_lon(line.substr(10));
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  if (!std::getline(in, line) || (++line_no, line.rfind("t,mmsi,", 0) != 0)) fail("no column header (t,mmsi,lat,lon,...)");
  std::map<uint32_t, Track> by_mmsi;
  std::vector<std::string> storage;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const auto f = split_csv(line, storage);
    if (f.size() != 11) fail("expected 11 columns (t,mmsi,lat,lon,x,y,sog,cog,heading,name,length), found " + std::to_string(f.size()));
    bool ok = true;
    Fix fx;
    const auto tt = opt_number(f[0], ok), mmsi = opt_number(f[1], ok), lat = opt_number(f[2], ok), lon = opt_number(f[3], ok),
               x = opt_number(f[4], ok), y = opt_number(f[5], ok);
    fx.sog_mps = opt_number(f[6], ok);
    fx.cog_deg = opt_number(f[7], ok);
    fx.heading_deg = opt_number(f[8], ok);
    const auto len = opt_number(f[10], ok);
    if (!ok || !tt || !mmsi || !lat || !lon || !x || !y) fail("a missing or malformed number among t, mmsi, lat, lon, x, y, sog, cog, heading, length");
    fx.t = *tt, fx.lat = *lat, fx.lon = *lon, fx.x = *x, fx.y = *y;
    Track& tr = by_mmsi[static_cast<uint32_t>(*mmsi)];
    tr.mmsi = static_cast<uint32_t>(*mmsi);
    if (!f[9].empty()) tr.name = std::string(f[9]);
    if (len) tr.length_m = len;
    tr.fixes.push_back(fx);
  }
  for (auto& [mmsi, tr] : by_mmsi) t.tracks.push_back(std::move(tr));
  finish(t);
  return t;
}

void reproject(Traffic& t, LatLon origin) {
  const LocalFrame frame(origin);
  t.origin = origin;
  for (auto& tr : t.tracks)
    for (auto& f : tr.fixes) frame.forward({f.lat, f.lon}, f.x, f.y);
}

Track track_of_poses(std::string name, std::vector<geom::TrackPoint> poses, const LocalFrame& frame) {
  geom::sort_unique_by_time(poses);
  Track tr;
  tr.name = std::move(name);
  tr.fixes.reserve(poses.size());
  for (const auto& p : poses) {
    Fix f;
    f.t = p.t;
    f.x = p.x;
    f.y = p.y;
    const LatLon ll = frame.reverse(p.x, p.y);
    f.lat = ll.lat;
    f.lon = ll.lon;
    f.sog_mps = p.speed;
    f.cog_deg = p.heading;
    f.heading_deg = p.heading;
    tr.fixes.push_back(f);
  }
  return tr;
}

Traffic load_traffic(const std::string& path, std::optional<LatLon> origin, DecodeStats& stats) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string first;
  std::getline(in, first);
  in.clear();
  in.seekg(0);
  if (detect_kind(first) == FileKind::kTraffic) {
    Traffic t = read_traffic(in, path);
    if (origin && (origin->lat != t.origin.lat || origin->lon != t.origin.lon)) reproject(t, *origin);
    return t;
  }
  std::vector<Record> records;
  read_recording(in, path, [&](const Record& r) { records.push_back(r); }, stats);
  if (!origin) {
    for (const auto& r : records) {
      if (r.msg.has_position()) {
        origin = LatLon{*r.msg.lat_deg, *r.msg.lon_deg};
        break;
      }
    }
  }
  return build_traffic(records, origin.value_or(LatLon{}));
}

std::optional<ShipState> state_at(const Track& track, double t, const ReplayParams& p, size_t* cursor) {
  const auto& f = track.fixes;
  if (f.empty() || t < f.front().t) return std::nullopt;
  // i: the last fix at or before t.
  size_t i = 0;
  if (cursor && *cursor < f.size() && f[*cursor].t <= t) {
    i = *cursor;
    while (i + 1 < f.size() && f[i + 1].t <= t) ++i;
  } else {
    i = static_cast<size_t>(std::upper_bound(f.begin(), f.end(), t, [](double v, const Fix& x) { return v < x.t; }) - f.begin()) - 1;
  }
  if (cursor) *cursor = i;
  const Fix& a = f[i];
  ShipState s;
  if (i + 1 < f.size() && f[i + 1].t - a.t <= p.max_interpolation_gap) {
    const Fix& b = f[i + 1];
    const double dt = b.t - a.t, u = (t - a.t) / dt;
    s.x = a.x + u * (b.x - a.x);
    s.y = a.y + u * (b.y - a.y);
    const double moved = std::hypot(b.x - a.x, b.y - a.y);
    s.speed = a.sog_mps && b.sog_mps ? *a.sog_mps + u * (*b.sog_mps - *a.sog_mps) : moved / dt;
    const auto da = direction(a), db = direction(b);
    if (da && db) {
      const double turn = std::remainder(*db - *da, 360.0);  // the short way round
      s.heading = wrap360(*da + u * turn);
    } else if (moved > 0) {
      s.heading = wrap360(std::atan2(b.x - a.x, b.y - a.y) * 180.0 / M_PI);
    } else {
      s.heading = da.value_or(db.value_or(0));
    }
    return s;
  }
  const double since = t - a.t;
  if (since > p.dead_reckon_limit) return std::nullopt;
  s.dead_reckoned = since > 0;
  s.speed = a.sog_mps.value_or(0);
  s.heading = direction(a).value_or(0);
  // Dead reckoning follows the course over ground (the heading may differ by drift).
  const double course = a.cog_deg.value_or(s.heading) * M_PI / 180.0;
  const double run = a.cog_deg || a.heading_deg ? s.speed * since : 0;
  s.x = a.x + run * std::sin(course);
  s.y = a.y + run * std::cos(course);
  return s;
}

}  // namespace forehand::ais
