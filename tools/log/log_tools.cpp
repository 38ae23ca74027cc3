#include "tools/log/log_tools.hpp"

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <regex>
#include <set>
#include <stdexcept>

#include "log/log_reader.hpp"
#include "tools/log/lcm_schema.hpp"

namespace forehand::logtools {

namespace fs = std::filesystem;

namespace {


// Walks a log event by event with each event's type, decoded fields (when decodable) and time.
class Walker {
 public:
  explicit Walker(const fs::path& path) : reader_(path) {
    if (!reader_.readable()) throw std::runtime_error(reader_.unreadable_reason());
  }
  struct Item {
    const lcm::LogEvent* ev = nullptr;
    const LcmStruct* type = nullptr;
    std::optional<nlohmann::ordered_json> fields;
    double t = 0;
  };
  bool next(Item& item) {
    const lcm::LogEvent* ev = reader_.next();
    if (!ev) return false;
    item.ev = ev;
    const auto* data = static_cast<const uint8_t*>(ev->data);
    const LcmSchema& schema = LcmSchema::project();
    item.type = schema.type_of(data, ev->datalen);
    std::string error;
    item.fields = item.type ? schema.decode(data, ev->datalen, error) : std::nullopt;
    if (item.fields && item.fields->contains("utime") && (*item.fields)["utime"].is_number_integer()) {
      last_t_ = static_cast<double>((*item.fields)["utime"].get<int64_t>()) * 1e-6;
    }
    item.t = last_t_;
    return true;
  }
  /// The damage warning; throws when the file held no LCM log at all (known only once read).
  std::string warning() const {
    if (!reader_.readable()) throw std::runtime_error(reader_.unreadable_reason());
    return reader_.damage_warning();
  }

 private:
  logs::LogReader reader_;
  double last_t_ = 0;
};

std::string csv_cell(const nlohmann::ordered_json& v) {
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  }
  return v.dump();  // numbers: the shortest text that reads back as the same double
}

void flatten_into(const nlohmann::ordered_json& v, const std::string& prefix, nlohmann::ordered_json& out) {
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) flatten_into(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else if (v.is_array()) {
    out[prefix] = v.dump();
  } else {
    out[prefix] = v;
  }
}

}  // namespace

std::string for_each_message(const fs::path& log, const std::function<void(const LoggedMessage&)>& visit) {
  Walker w(log);
  Walker::Item it;
  while (w.next(it)) visit(LoggedMessage{it.ev->channel, it.type, it.fields ? &*it.fields : nullptr, it.t});
  return w.warning();
}

nlohmann::ordered_json flatten(const nlohmann::ordered_json& message) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  flatten_into(message, "", out);
  return out;
}

LogScan scan_log(const fs::path& log) {
  Walker w(log);
  LogScan s;
  s.path = log;
  Walker::Item it;
  while (w.next(it)) {
    ChannelScan& c = s.channels[it.ev->channel];
    if (c.count == 0) c.first_t = it.t;
    c.last_t = it.t;
    ++c.count;
    c.bytes += it.ev->datalen;
    if (it.type && c.type.empty()) c.type = it.type->name;
    if (!it.fields) ++c.undecodable;
    if (s.events == 0) s.first_t = it.t;
    s.last_t = it.t;
    ++s.events;
  }
  s.warning = w.warning();
  return s;
}

void print_scan(const LogScan& s, std::ostream& out) {
  out << "Scanning log : " << s.path.string() << "\n";
  out << std::left << std::setw(22) << "Channel" << std::setw(26) << "Type" << std::right << std::setw(9) << "Count"
      << std::setw(9) << "Rate/s" << std::setw(11) << "First(s)" << std::setw(11) << "Last(s)" << std::setw(11) << "Bytes"
      << "\n";
  char line[256];
  for (const auto& [name, c] : s.channels) {
    const double span = c.last_t - c.first_t;
    std::string type = c.type.empty() ? "(unknown type)" : c.type;
    if (c.undecodable) type += " !" + std::to_string(c.undecodable);
    std::snprintf(line, sizeof line, "%-22s%-26s%9lld%9.2f%11.2f%11.2f%11lld\n", name.c_str(), type.c_str(),
                  static_cast<long long>(c.count), span > 0 ? static_cast<double>(c.count - 1) / span : 0.0, c.first_t, c.last_t,
                  static_cast<long long>(c.bytes));
    out << line;
  }
  std::snprintf(line, sizeof line, "%lld events on %zu channels, mission time %.2f - %.2f s\n", static_cast<long long>(s.events),
                s.channels.size(), s.first_t, s.last_t);
  out << line;
  for (const auto& [name, c] : s.channels)
    if (c.undecodable) out << "  " << name << ": " << c.undecodable << " message(s) not decodable as any project type (marked !N)\n";
}

nlohmann::ordered_json scan_json(const LogScan& s) {
  nlohmann::ordered_json j = {{"log", s.path.string()}, {"events", s.events}, {"first_t", s.first_t}, {"last_t", s.last_t},
                              {"channels", nlohmann::ordered_json::object()}};
  for (const auto& [name, c] : s.channels) {
    j["channels"][name] = {{"type", c.type}, {"count", c.count}, {"undecodable", c.undecodable}, {"bytes", c.bytes},
                           {"first_t", c.first_t}, {"last_t", c.last_t}};
  }
  if (!s.warning.empty()) j["warning"] = s.warning;
  return j;
}

int64_t write_channel(const fs::path& log, const std::string& channel, const std::vector<std::string>& fields, bool json,
                      std::ostream& out, std::string& warning) {
  Walker w(log);
  Walker::Item it;
  int64_t rows = 0;
  std::vector<std::string> columns;
  std::set<std::string> channels_seen;
  while (w.next(it)) {
    channels_seen.insert(it.ev->channel);
    if (it.ev->channel != channel || !it.fields) continue;
    if (json) {
      nlohmann::ordered_json row = {{"t", it.t}};
      for (auto f = it.fields->begin(); f != it.fields->end(); ++f)
        if (fields.empty() || std::find(fields.begin(), fields.end(), f.key()) != fields.end()) row[f.key()] = f.value();
      out << row.dump() << "\n";
      ++rows;
      continue;
    }
    const nlohmann::ordered_json flat = flatten(*it.fields);
    if (rows == 0) {
      if (fields.empty()) {
        for (auto f = flat.begin(); f != flat.end(); ++f) columns.push_back(f.key());
      } else {
        for (const auto& f : fields) {
          if (!flat.contains(f)) {
            std::string allowed;
            for (auto g = flat.begin(); g != flat.end(); ++g) allowed += (allowed.empty() ? "" : " ") + g.key();
            throw std::runtime_error("--fields " + f + ": " + channel + " (" + it.type->name + ") has no such field; allowed: " + allowed);
          }
          columns.push_back(f);
        }
      }
      out << "t";
      for (const auto& c : columns) out << "," << c;
      out << "\n";
    }
    char t[32];
    std::snprintf(t, sizeof t, "%.6f", it.t);
    out << t;
    for (const auto& c : columns) out << "," << (flat.contains(c) ? csv_cell(flat[c]) : "");
    out << "\n";
    ++rows;
  }
  warning = w.warning();
  if (rows == 0 && !channels_seen.count(channel)) {
    std::string allowed;
    for (const auto& c : channels_seen) allowed += (allowed.empty() ? "" : " ") + c;
    throw std::runtime_error(log.string() + ": no channel " + channel + "; channels in it: " + allowed);
  }
  return rows;
}

int64_t clip_log(const fs::path& log, double from, double to, const fs::path& out_path, std::string& warning) {
  Walker w(log);
  lcm::LogFile out(out_path.string(), "w");
  if (!out.good()) throw std::runtime_error("cannot write " + out_path.string());
  Walker::Item it;
  int64_t n = 0;
  while (w.next(it)) {
    if (it.t < from || it.t > to) continue;
    lcm::LogEvent copy = *it.ev;
    copy.eventnum = n++;
    if (out.writeEvent(&copy) != 0) throw std::runtime_error("cannot write " + out_path.string());
  }
  warning = w.warning();
  return n;
}

int64_t grep_log(const fs::path& log, const std::string& pattern, std::ostream& out, std::string& warning) {
  std::regex re;
  try {
    re = std::regex(pattern, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    throw std::runtime_error("bad pattern '" + pattern + "': " + e.what());
  }
  Walker w(log);
  Walker::Item it;
  int64_t n = 0;
  char t[32];
  while (w.next(it)) {
    const std::string text = it.fields ? it.fields->dump() : "(" + std::to_string(it.ev->datalen) + " bytes, no known type)";
    if (!std::regex_search(it.ev->channel, re) && !std::regex_search(text, re)) continue;
    std::snprintf(t, sizeof t, "%.3f", it.t);
    out << t << " " << it.ev->channel << " " << text << "\n";
    ++n;
  }
  warning = w.warning();
  return n;
}

}  // namespace forehand::logtools
