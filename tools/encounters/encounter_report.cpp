#include "tools/encounters/encounter_report.hpp"

#include <sstream>

#include "tools/text/format.hpp"

namespace forehand::tools::encounters {

namespace {

using text::csv_field;
using text::fixed;

// 1234567 -> "1,234,567", as alogcd prints its line count.
std::string grouped(int64_t n) {
  std::string s = std::to_string(n);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<size_t>(i), ",");
  return s;
}

nlohmann::json event_json(const EventRow& e) {
  return {{"t", e.t}, {"a", e.a}, {"b", e.b}, {"cpa_m", e.cpa_m}, {"class", e.event_class}, {"x", e.x}, {"y", e.y}};
}

}  // namespace

nlohmann::json figures_json(const std::vector<EventRow>& events) {
  const Figures f = tally(events);
  nlohmann::json j;
  j["encounters"] = f.encounters;
  j["encounter_avg_m"] = f.encounter_avg_m;
  j["near_misses"] = f.near_misses;
  j["near_miss_avg_m"] = f.near_miss_avg_m;
  j["collisions"] = f.collisions;
  j["collision_avg_m"] = f.collision_avg_m;
  j["collision_worst_m"] = f.collision_worst_m.value_or(-1.0);
  j["events"] = nlohmann::json::array();
  for (const auto& e : events) j["events"].push_back(event_json(e));
  return j;
}

nlohmann::json to_json(const Analysis& a) {
  nlohmann::json j = figures_json(a.events);
  for (size_t i = 0; i < a.events.size(); ++i) j["events"][i]["log"] = a.event_logs[i];
  j["logs"] = a.logs;
  j["log_events"] = a.log_events;
  j["notes"] = a.notes;
  j["warnings"] = a.warnings;
  j["errors"] = a.errors;
  return j;
}

std::string format_report(const Analysis& a) {
  const Figures f = tally(a.events);
  std::ostringstream os;
  for (const auto& log : a.logs) os << "Analyzing collision encounters in file : " << log << "\n";
  os << grouped(a.log_events) << " total log events.\n";
  for (const auto& n : a.notes) os << n << "\n";
  os << "\n=========================================\n"
     << "Collision Report:\n"
     << "=========================================\n"
     << "Encounters:  " << f.encounters << "  (avg " << fixed(f.encounter_avg_m, 2) << " m)\n"
     << "Near Misses: " << f.near_misses << "  (avg " << fixed(f.near_miss_avg_m, 2) << " m)\n"
     << "Collisions:  " << f.collisions << "  (avg " << fixed(f.collision_avg_m, 2) << " m)\n";
  if (f.collision_worst_m) os << "Collision Worst: " << fixed(*f.collision_worst_m, 2) << "\n";
  return os.str();
}

std::string format_terse(const Analysis& a) {
  const Figures f = tally(a.events);
  return std::to_string(f.encounters) + "/" + std::to_string(f.near_misses) + "/" + std::to_string(f.collisions) + "\n";
}

std::string format_csv(const Analysis& a) {
  std::string out = "t,a,b,cpa_m,class,x,y,log\n";
  for (size_t i = 0; i < a.events.size(); ++i) {
    const EventRow& e = a.events[i];
    out += fixed(e.t, 6) + "," + csv_field(e.a) + "," + csv_field(e.b) + "," + fixed(e.cpa_m, 4) + "," +
           csv_field(e.event_class) + "," + fixed(e.x, 3) + "," + fixed(e.y, 3) + "," + csv_field(a.event_logs[i]) + "\n";
  }
  return out;
}

}  // namespace forehand::tools::encounters
