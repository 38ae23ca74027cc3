#include "tools/ais/ais_info.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

namespace forehand::aistools {

namespace {
void widen(std::optional<double>& lo, std::optional<double>& hi, double v) {
  lo = lo ? std::min(*lo, v) : v;
  hi = hi ? std::max(*hi, v) : v;
}
}  // namespace

AisInfo scan_ais(const std::string& path) {
  AisInfo i;
  i.file = path;
  std::set<uint32_t> ships, positioned;
  i.kind = ais::read_recording_file(path, [&](const ais::Record& r) {
    ships.insert(r.msg.mmsi);
    if (r.time_s) {
      ++i.timed;
      widen(i.t_first, i.t_last, *r.time_s);
    }
    if (r.msg.has_position()) {
      ++i.positions;
      positioned.insert(r.msg.mmsi);
      widen(i.lat_min, i.lat_max, *r.msg.lat_deg);
      widen(i.lon_min, i.lon_max, *r.msg.lon_deg);
    }
  }, i.stats);
  i.ships = ships.size();
  i.ships_with_position = positioned.size();
  return i;
}

void print_info(std::ostream& os, const AisInfo& i, size_t max_bad) {
  const auto& s = i.stats;
  char buf[256];
  os << i.file << ": " << ais::to_string(i.kind) << "\n";
  std::snprintf(buf, sizeof buf, "  lines %llu, messages %llu, bad lines %llu, incomplete multi-fragment messages %llu\n",
                static_cast<unsigned long long>(s.lines), static_cast<unsigned long long>(s.messages), static_cast<unsigned long long>(s.bad),
                static_cast<unsigned long long>(s.incomplete));
  os << buf;
  std::snprintf(buf, sizeof buf, "  ships %zu (%zu with positions), position reports %zu\n", i.ships, i.ships_with_position, i.positions);
  os << buf;
  if (i.t_first) {
    std::snprintf(buf, sizeof buf, "  time %s .. %s (%.0f s), %zu of %llu messages timed\n", ais::format_iso_utc(*i.t_first).c_str(),
                  ais::format_iso_utc(*i.t_last).c_str(), *i.t_last - *i.t_first, i.timed, static_cast<unsigned long long>(s.messages));
    os << buf;
  } else {
    os << "  time: none (no tag blocks with c:); a replay or density map puts every report at one time\n";
  }
  if (i.lat_min) {
    std::snprintf(buf, sizeof buf, "  box lat %.5f .. %.5f, lon %.5f .. %.5f\n", *i.lat_min, *i.lat_max, *i.lon_min, *i.lon_max);
    os << buf;
  }
  os << "  messages by type:";
  for (size_t t = 0; t < s.by_type.size(); ++t) {
    if (s.by_type[t]) os << " " << (t == 0 ? std::string("csv-row") : std::to_string(t)) << ": " << s.by_type[t];
  }
  os << "\n";
  for (size_t k = 0; k < std::min(max_bad, s.bad_lines.size()); ++k) os << "  bad line " << s.bad_lines[k].line << ": " << s.bad_lines[k].reason << "\n";
  if (s.bad > max_bad) os << "  ... " << s.bad - max_bad << " more bad lines (--json lists the first " << ais::DecodeStats::kKeptBad << ")\n";
}

nlohmann::json info_json(const AisInfo& i) {
  const auto& s = i.stats;
  nlohmann::json by_type = nlohmann::json::object();
  for (size_t t = 0; t < s.by_type.size(); ++t)
    if (s.by_type[t]) by_type[t == 0 ? "csv" : std::to_string(t)] = s.by_type[t];
  nlohmann::json bad = nlohmann::json::array();
  for (const auto& b : s.bad_lines) bad.push_back({{"line", b.line}, {"reason", b.reason}});
  nlohmann::json j{{"file", i.file}, {"kind", ais::to_string(i.kind)}, {"lines", s.lines}, {"messages", s.messages}, {"bad", s.bad},
                   {"incomplete", s.incomplete}, {"ships", i.ships}, {"ships_with_position", i.ships_with_position},
                   {"positions", i.positions}, {"by_type", by_type}, {"bad_lines", bad}};
  j["time"] = i.t_first ? nlohmann::json{{"first", ais::format_iso_utc(*i.t_first)}, {"last", ais::format_iso_utc(*i.t_last)},
                                         {"span_s", *i.t_last - *i.t_first}}
                        : nlohmann::json(nullptr);
  j["box"] = i.lat_min ? nlohmann::json{{"lat_min", *i.lat_min}, {"lat_max", *i.lat_max}, {"lon_min", *i.lon_min}, {"lon_max", *i.lon_max}}
                       : nlohmann::json(nullptr);
  return j;
}

}  // namespace forehand::aistools
