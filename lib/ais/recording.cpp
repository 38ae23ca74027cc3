#include "ais/recording.hpp"

#include <charconv>
#include <cstdio>
#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

namespace forehand::ais {

namespace {

int64_t days_from_civil(int64_t y, unsigned m, unsigned d) {  // H. Hinnant's algorithm
  y -= m <= 2;
  const int64_t era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<int64_t>(doe) - 719468;
}

bool digits(std::string_view s, size_t at, size_t n, int& out) {
  if (at + n > s.size()) return false;
  out = 0;
  for (size_t i = at; i < at + n; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
    out = out * 10 + (s[i] - '0');
  }
  return true;
}

std::optional<double> civil(int y, int mo, int d, int h, int mi, double sec) {
  if (mo < 1 || mo > 12 || d < 1 || d > 31 || h > 23 || mi > 59 || sec < 0 || sec >= 61) return std::nullopt;
  return static_cast<double>(days_from_civil(y, static_cast<unsigned>(mo), static_cast<unsigned>(d)) * 86400 + h * 3600 + mi * 60) + sec;
}

std::optional<double> seconds_field(std::string_view s, size_t at) {
  int sec = 0;
  if (!digits(s, at, 2, sec)) return std::nullopt;
  double frac = 0;
  size_t end = at + 2;
  if (end < s.size() && s[end] == '.') {
    double scale = 0.1;
    for (++end; end < s.size() && s[end] >= '0' && s[end] <= '9'; ++end, scale /= 10) frac += (s[end] - '0') * scale;
  }
  if (end < s.size() && s[end] == 'Z') ++end;
  if (end != s.size()) return std::nullopt;
  return sec + frac;
}

std::optional<double> number(std::string_view f) {
  while (!f.empty() && f.front() == ' ') f.remove_prefix(1);
  while (!f.empty() && (f.back() == ' ' || f.back() == '\r')) f.remove_suffix(1);
  if (f.empty()) return std::nullopt;
  double v = 0;
  const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
  if (r.ec != std::errc() || r.ptr != f.data() + f.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::string> text(std::string_view f) {
  while (!f.empty() && (f.back() == ' ' || f.back() == '\r')) f.remove_suffix(1);
  if (f.empty() || f == "Unknown" || f == "Undefined") return std::nullopt;
  return std::string(f);
}

// Column indexes of an archive by header name; -1 when the archive has no such column.
struct Columns {
  std::map<std::string, int> index;
  int of(const std::string& name) const {
    const auto it = index.find(name);
    return it == index.end() ? -1 : it->second;
  }
};

Columns header_columns(std::string_view header) {
  if (!header.empty() && header[0] == '#') header.remove_prefix(1);
  while (!header.empty() && header[0] == ' ') header.remove_prefix(1);
  std::vector<std::string> storage;
  Columns c;
  const auto fields = split_csv(header, storage);
  for (size_t i = 0; i < fields.size(); ++i) {
    std::string_view f = fields[i];
    while (!f.empty() && (f.back() == ' ' || f.back() == '\r')) f.remove_suffix(1);
    c.index[std::string(f)] = static_cast<int>(i);
  }
  return c;
}

// The archives' own not-available values, applied alike to both.
void archive_position(Message& m, std::optional<double> lat, std::optional<double> lon, std::optional<double> sog,
                      std::optional<double> cog, std::optional<double> heading) {
  if (lat && std::fabs(*lat) <= 90 && lon && std::fabs(*lon) <= 180) m.lat_deg = lat, m.lon_deg = lon;
  if (sog && *sog >= 0 && *sog < 102.3) m.sog_knots = sog;
  if (cog && *cog >= 0 && *cog < 360) m.cog_deg = cog;
  if (heading && *heading >= 0 && *heading < 360) m.heading_deg = heading;
}

struct CsvLayout {
  const char* mmsi;
  const char* time;
  const char* lat;
  const char* lon;
  const char* sog;
  const char* cog;
  const char* heading;
  const char* name;
  const char* length;
  const char* width;
  std::optional<double> (*parse_time)(std::string_view);
};

constexpr CsvLayout kMarineCadastre{"MMSI", "BaseDateTime", "LAT", "LON", "SOG", "COG", "Heading", "VesselName", "Length", "Width",
                                    parse_iso_utc};
constexpr CsvLayout kDanish{"MMSI", "Timestamp", "Latitude", "Longitude", "SOG", "COG", "Heading", "Name", "Length", "Width",
                            parse_dmy_utc};

void read_csv(std::istream& in, std::string_view header, const CsvLayout& layout, const std::function<void(const Record&)>& on_record,
              DecodeStats& stats) {
  const Columns cols = header_columns(header);
  const int c_mmsi = cols.of(layout.mmsi), c_time = cols.of(layout.time), c_lat = cols.of(layout.lat), c_lon = cols.of(layout.lon);
  if (c_mmsi < 0 || c_time < 0 || c_lat < 0 || c_lon < 0) {
    throw std::runtime_error(std::string("the header names no ") + layout.mmsi + ", " + layout.time + ", " + layout.lat + " and " +
                             layout.lon + " columns");
  }
  const int c_sog = cols.of(layout.sog), c_cog = cols.of(layout.cog), c_head = cols.of(layout.heading), c_name = cols.of(layout.name),
            c_len = cols.of(layout.length), c_wid = cols.of(layout.width);
  std::string line;
  std::vector<std::string> storage;
  size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    ++stats.lines;
    if (line.find_first_not_of(" \r") == std::string::npos) continue;
    const auto f = split_csv(line, storage);
    auto field = [&](int c) { return c >= 0 && static_cast<size_t>(c) < f.size() ? f[static_cast<size_t>(c)] : std::string_view{}; };
    const auto mmsi = number(field(c_mmsi));
    const auto t = layout.parse_time(field(c_time));
    if (!mmsi || *mmsi < 1 || *mmsi > 999999999 || std::floor(*mmsi) != *mmsi) {
      stats.add_bad(line_no, "no MMSI (column " + std::string(layout.mmsi) + ")");
      continue;
    }
    if (!t) {
      stats.add_bad(line_no, "bad time '" + std::string(field(c_time)) + "' (column " + layout.time + ")");
      continue;
    }
    Record r;
    r.line = line_no;
    r.time_s = t;
    r.msg.mmsi = static_cast<uint32_t>(*mmsi);
    archive_position(r.msg, number(field(c_lat)), number(field(c_lon)), number(field(c_sog)), number(field(c_cog)), number(field(c_head)));
    r.msg.name = text(field(c_name));
    if (const auto len = number(field(c_len)); len && *len > 0) r.msg.length_m = len;
    if (const auto wid = number(field(c_wid)); wid && *wid > 0) r.msg.beam_m = wid;
    ++stats.sentences;
    ++stats.messages;
    ++stats.by_type[0];
    on_record(r);
  }
}

}  // namespace

const char* to_string(FileKind k) {
  switch (k) {
    case FileKind::kNmea: return "NMEA 0183";
    case FileKind::kMarineCadastre: return "MarineCadastre CSV";
    case FileKind::kDanish: return "Danish Maritime Authority CSV";
    case FileKind::kTraffic: return "forehand traffic file";
  }
  return "?";
}

FileKind detect_kind(std::string_view first) {
  if (first.rfind("# forehand-traffic", 0) == 0) return FileKind::kTraffic;
  if (first.rfind("MMSI,BaseDateTime", 0) == 0) return FileKind::kMarineCadastre;
  if (first.rfind("# Timestamp,", 0) == 0 || first.rfind("Timestamp,", 0) == 0) return FileKind::kDanish;
  return FileKind::kNmea;
}

std::optional<double> parse_iso_utc(std::string_view s) {
  int y, mo, d, h, mi;
  if (s.size() < 19 || !digits(s, 0, 4, y) || s[4] != '-' || !digits(s, 5, 2, mo) || s[7] != '-' || !digits(s, 8, 2, d) ||
      (s[10] != 'T' && s[10] != ' ') || !digits(s, 11, 2, h) || s[13] != ':' || !digits(s, 14, 2, mi) || s[16] != ':') {
    return std::nullopt;
  }
  const auto sec = seconds_field(s, 17);
  if (!sec) return std::nullopt;
  return civil(y, mo, d, h, mi, *sec);
}

std::optional<double> parse_dmy_utc(std::string_view s) {
  int y, mo, d, h, mi;
  if (s.size() < 19 || !digits(s, 0, 2, d) || s[2] != '/' || !digits(s, 3, 2, mo) || s[5] != '/' || !digits(s, 6, 4, y) || s[10] != ' ' ||
      !digits(s, 11, 2, h) || s[13] != ':' || !digits(s, 14, 2, mi) || s[16] != ':') {
    return std::nullopt;
  }
  const auto sec = seconds_field(s, 17);
  if (!sec) return std::nullopt;
  return civil(y, mo, d, h, mi, *sec);
}

std::string format_iso_utc(double unix_s) {
  const int64_t t = static_cast<int64_t>(std::floor(unix_s));
  int64_t days = t / 86400, rem = t % 86400;
  if (rem < 0) rem += 86400, --days;
  // civil_from_days (H. Hinnant)
  const int64_t z = days + 719468;
  const int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  const unsigned d = doy - (153 * mp + 2) / 5 + 1;
  const unsigned m = mp < 10 ? mp + 3 : mp - 9;
  const int64_t y = static_cast<int64_t>(yoe) + era * 400 + (m <= 2);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04lld-%02u-%02uT%02d:%02d:%02dZ", static_cast<long long>(y), m, d, static_cast<int>(rem / 3600),
                static_cast<int>(rem / 60 % 60), static_cast<int>(rem % 60));
  return buf;
}

std::vector<std::string_view> split_csv(std::string_view line, std::vector<std::string>& storage) {
  std::vector<std::string_view> out;
  storage.clear();
  if (line.find('"') == std::string_view::npos) {
    size_t start = 0;
    while (true) {
      const size_t comma = line.find(',', start);
      out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
      if (comma == std::string_view::npos) return out;
      start = comma + 1;
    }
  }
  // Quoted fields: unquote into storage (reserved so the views stay valid).
  storage.reserve(line.size() + 1);
  std::string cur;
  bool quoted = false;
  std::vector<std::string> fields;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cur.push_back('"'), ++i;
      else if (c == '"') quoted = false;
      else cur.push_back(c);
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(cur));
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  fields.push_back(std::move(cur));
  storage = std::move(fields);
  for (const auto& f : storage) out.emplace_back(f);
  return out;
}

FileKind read_recording(std::istream& in, const std::string& name, const std::function<void(const Record&)>& on_record,
                        DecodeStats& stats, DecoderOptions options) {
  std::string first;
  size_t skipped = 0;
  while (std::getline(in, first) && first.find_first_not_of(" \r\n") == std::string::npos) ++skipped;
  const FileKind kind = detect_kind(first);
  if (kind == FileKind::kTraffic) throw std::runtime_error(name + ": a forehand traffic file, not an AIS recording");
  if (kind != FileKind::kNmea) {
    ++stats.lines;
    try {
      read_csv(in, first, kind == FileKind::kMarineCadastre ? kMarineCadastre : kDanish, on_record, stats);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(name + ":" + std::to_string(skipped + 1) + ": " + e.what());
    }
    return kind;
  }
  NmeaDecoder dec(options);
  size_t line_no = skipped + 1;
  auto one = [&](const std::string& l) {
    if (auto d = dec.feed(l, line_no)) on_record(Record{std::move(d->msg), d->time_s, d->line});
  };
  if (!first.empty()) one(first);
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    one(line);
  }
  dec.finish();
  const DecodeStats& s = dec.stats();
  stats.lines += s.lines;
  stats.sentences += s.sentences;
  stats.messages += s.messages;
  stats.incomplete += s.incomplete;
  for (size_t i = 0; i < s.by_type.size(); ++i) stats.by_type[i] += s.by_type[i];
  for (const auto& b : s.bad_lines) stats.add_bad(b.line, b.reason);
  stats.bad += s.bad - s.bad_lines.size();
  return kind;
}

FileKind read_recording_file(const std::string& path, const std::function<void(const Record&)>& on_record, DecodeStats& stats,
                             DecoderOptions options) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return read_recording(in, path, on_record, stats, options);
}

}  // namespace forehand::ais
