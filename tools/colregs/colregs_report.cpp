#include "tools/colregs/colregs_report.hpp"

#include <cstdio>
#include <sstream>

#include "tools/text/format.hpp"

namespace forehand::tools::colregs {

namespace {

using eval::Encounter;
using text::csv_field;
using text::fixed;

nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }
nlohmann::json opt(const std::optional<bool>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

std::string str(std::string_view s) { return std::string(s); }

nlohmann::json encounter_json(const std::string& run, const Encounter& e) {
  nlohmann::json j{{"run", run},
                   {"ownship", e.ownship},
                   {"contact", e.contact},
                   {"t_alert", e.t_alert},
                   {"range_alert_m", e.range_alert},
                   {"t_end", e.t_end},
                   {"os_cn_rel_bng_deg", e.os_cn_rel_bng},
                   {"cn_os_rel_bng_deg", e.cn_os_rel_bng},
                   {"predicted_cpa_m", e.predicted_cpa},
                   {"situation", str(to_string(e.situation))},
                   {"role", str(to_string(e.role))},
                   {"manoeuvre", nullptr},
                   {"manoeuvring_at_alert", e.manoeuvring_at_alert},
                   {"cpa_m", e.cpa},
                   {"t_cpa", e.t_cpa},
                   {"pass", str(to_string(e.pass))},
                   {"collision", e.collision},
                   {"starboard_first", opt(e.starboard_first)},
                   {"port_turn_for_starboard_contact", e.port_turn_for_starboard_contact},
                   {"stand_on_kept", opt(e.stand_on_kept)},
                   {"round_turn", e.round_turn},
                   {"thrash", e.thrash}};
  if (e.manoeuvre) {
    const auto& m = *e.manoeuvre;
    j["manoeuvre"] = {{"t", m.t},
                      {"range_m", m.range},
                      {"side", str(to_string(m.side))},
                      {"course_change_deg", m.course_change},
                      {"speed_change", m.speed_change},
                      {"apparent", m.apparent}};
  }
  const auto& s = e.scores;
  j["scores"] = {{"safety", s.safety},     {"delay", opt(s.delay)},       {"starboard", opt(s.starboard)},
                 {"apparent", opt(s.apparent)}, {"stand_on", opt(s.stand_on)}, {"protocol", s.protocol},
                 {"score", s.score}};
  return j;
}

// The flags worth a reader's attention, comma-separated ("-" when none).
std::string flags(const Encounter& e) {
  std::string out;
  const auto add = [&](bool on, const char* name) {
    if (on) out += (out.empty() ? "" : ",") + std::string(name);
  };
  add(e.collision, "collision");
  add(e.starboard_first == false, "not-starboard-first");
  add(e.port_turn_for_starboard_contact, "port-turn");
  add(e.stand_on_kept == false, "stand-on-broken");
  add(e.round_turn, "round-turn");
  add(e.thrash, "thrash");
  add(e.manoeuvring_at_alert, "under-way");
  return out.empty() ? "-" : out;
}

std::string signed_fixed(double v, int decimals) { return (v >= 0 ? "+" : "") + fixed(v, decimals); }

std::string line(const Encounter& e) {
  char buf[512];
  std::string man = "-", man_range = "-", side = "none", course = "-", speed = "-", apparent = "-";
  if (e.manoeuvre) {
    const auto& m = *e.manoeuvre;
    man = fixed(m.t, 1);
    man_range = fixed(m.range, 1);
    side = str(to_string(m.side));
    course = signed_fixed(m.course_change, 1);
    speed = signed_fixed(100 * m.speed_change, 0) + "%";
    apparent = m.apparent ? "yes" : "no";
  }
  std::snprintf(buf, sizeof buf, "%9.1f  %-10s %-10s %-16s %-8s %8s %7s %-9s %7s %6s %-4s %7.2f %8.1f %-6s %5.2f  %s\n",
                e.t_alert, e.ownship.c_str(), e.contact.c_str(), str(to_string(e.situation)).c_str(),
                str(to_string(e.role)).c_str(), man.c_str(), man_range.c_str(), side.c_str(), course.c_str(),
                speed.c_str(), apparent.c_str(), e.cpa, e.t_cpa, str(to_string(e.pass)).c_str(), e.scores.score,
                flags(e).c_str());
  return buf;
}

}  // namespace

nlohmann::json totals_json(const eval::EvalTotals& t) {
  nlohmann::json by = nlohmann::json::object();
  for (const auto& [s, n] : t.by_situation) by[str(to_string(s))] = n;
  return {{"encounters", t.encounters},
          {"by_situation", by},
          {"starboard_required", t.starboard_required},
          {"starboard_first", t.starboard_first},
          {"starboard_first_rate", opt(t.starboard_first_rate)},
          {"stand_on_required", t.stand_on_required},
          {"stand_on_kept", t.stand_on_kept},
          {"collisions", t.collisions},
          {"round_turns", t.round_turns},
          {"thrashes", t.thrashes},
          {"mean_safety", t.mean_safety},
          {"mean_protocol", t.mean_protocol},
          {"mean_score", t.mean_score}};
}

nlohmann::json to_json(const Analysis& a) {
  nlohmann::json j;
  j["runs"] = nlohmann::json::array();
  j["encounters"] = nlohmann::json::array();
  for (const auto& r : a.runs) {
    nlohmann::json run{{"run", r.run}, {"vessels", r.source}, {"ownships", nlohmann::json::array()},
                       {"ignored_pairs", nlohmann::json::array()}};
    for (const auto& [x, y] : r.ignored_pairs) run["ignored_pairs"].push_back({x, y});
    for (const auto& o : r.ownships) {
      run["ownships"].push_back({{"vessel", o.vessel},
                                 {"from", o.from},
                                 {"alert_range_m", o.params.alert_range},
                                 {"safe_cpa_m", o.params.safe_cpa},
                                 {"collision_range_m", o.params.collision_range},
                                 {"in_extremis_range_m", o.params.in_extremis_range}});
    }
    j["runs"].push_back(run);
    for (const auto& e : r.encounters) j["encounters"].push_back(encounter_json(r.run, e));
  }
  j["totals"] = totals_json(a.totals);
  j["warnings"] = a.warnings;
  j["errors"] = a.errors;
  return j;
}

std::string format_report(const Analysis& a) {
  std::ostringstream os;
  for (const auto& r : a.runs) {
    os << "Evaluating COLREGS encounters in run : " << r.run << "\n";
    for (const auto& [name, source] : r.source) os << "  track " << name << " from " << source << "\n";
    for (const auto& o : r.ownships) {
      os << "  ownship " << o.vessel << ": alert_range " << fixed(o.params.alert_range, 1) << " m, safe_cpa "
         << fixed(o.params.safe_cpa, 1) << " m, collision_range " << fixed(o.params.collision_range, 1)
         << " m, in_extremis_range " << fixed(o.params.in_extremis_range, 1) << " m (" << o.from << ")\n";
    }
    if (!r.ignored_pairs.empty()) {
      os << "  pairs not evaluated (shoreside ignore_groups):";
      for (const auto& [x, y] : r.ignored_pairs) os << " " << x << "/" << y;
      os << "\n";
    }
    os << "\n  t_alert  ownship    contact    situation        role      man_t  man_rng side       course  speed appr"
          "   cpa_m    t_cpa pass   score  flags\n";
    for (const auto& e : r.encounters) os << line(e);
    os << "\n";
  }
  const auto& t = a.totals;
  os << "=========================================\n"
     << "COLREGS Report:\n"
     << "=========================================\n"
     << "Encounters:      " << t.encounters << "  (";
  bool first = true;
  for (const auto& [s, n] : t.by_situation) {
    os << (first ? "" : ", ") << to_string(s) << " " << n;
    first = false;
  }
  os << ")\n"
     << "Starboard first: " << t.starboard_first << "/" << t.starboard_required;
  if (t.starboard_first_rate) os << "  (" << fixed(100 * *t.starboard_first_rate, 0) << "%)";
  os << "\n"
     << "Stand-on kept:   " << t.stand_on_kept << "/" << t.stand_on_required << "\n"
     << "Collisions:      " << t.collisions << "\n"
     << "Round turns:     " << t.round_turns << "\n"
     << "Thrashing:       " << t.thrashes << "\n"
     << "Mean scores:     safety " << fixed(t.mean_safety, 2) << "  protocol " << fixed(t.mean_protocol, 2) << "  score "
     << fixed(t.mean_score, 2) << "\n";
  return os.str();
}

std::string format_csv(const Analysis& a) {
  std::string out =
      "run,t_alert,ownship,contact,situation,role,range_alert_m,predicted_cpa_m,manoeuvre_t,manoeuvre_range_m,side,"
      "course_change_deg,speed_change,apparent,cpa_m,t_cpa,pass,collision,starboard_first,"
      "port_turn_for_starboard_contact,stand_on_kept,round_turn,thrash,safety,delay,starboard,apparent_score,"
      "stand_on,protocol,score,manoeuvring_at_alert\n";
  const auto num = [](const std::optional<double>& v, int d) { return v ? fixed(*v, d) : std::string(); };
  const auto flag = [](const std::optional<bool>& v) { return v ? std::string(*v ? "1" : "0") : std::string(); };
  for (const auto& r : a.runs) {
    for (const auto& e : r.encounters) {
      const auto& m = e.manoeuvre;
      const auto& s = e.scores;
      out += csv_field(r.run) + "," + fixed(e.t_alert, 3) + "," + csv_field(e.ownship) + "," + csv_field(e.contact) + "," +
             str(to_string(e.situation)) + "," + str(to_string(e.role)) + "," + fixed(e.range_alert, 3) + "," +
             fixed(e.predicted_cpa, 3) + "," + num(m ? std::optional(m->t) : std::nullopt, 3) + "," +
             num(m ? std::optional(m->range) : std::nullopt, 3) + "," + str(to_string(m ? m->side : eval::Side::none)) + "," +
             num(m ? std::optional(m->course_change) : std::nullopt, 2) + "," +
             num(m ? std::optional(m->speed_change) : std::nullopt, 4) + "," +
             flag(m ? std::optional(m->apparent) : std::nullopt) + "," + fixed(e.cpa, 3) + "," + fixed(e.t_cpa, 3) + "," +
             str(to_string(e.pass)) + "," + flag(e.collision) + "," + flag(e.starboard_first) + "," +
             flag(e.port_turn_for_starboard_contact) + "," + flag(e.stand_on_kept) + "," + flag(e.round_turn) + "," +
             flag(e.thrash) + "," + fixed(s.safety, 4) + "," + num(s.delay, 4) + "," + num(s.starboard, 4) + "," +
             num(s.apparent, 4) + "," + num(s.stand_on, 4) + "," + fixed(s.protocol, 4) + "," + fixed(s.score, 4) + "," +
             flag(e.manoeuvring_at_alert) + "\n";
    }
  }
  return out;
}

}  // namespace forehand::tools::colregs
