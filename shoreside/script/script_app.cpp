#include "shoreside/script/script_app.hpp"

#include <cstdio>
#include <ostream>

#include "mission/yaml_fields.hpp"

namespace forehand::shoreside {

namespace {

// One entry's keys, read by the mission reader (unknown keys, types and ranges named).
struct EntryFields {
  double at = -1;
  std::string after;
  double delay = 0;
  std::string vessel = "all";
  std::string command;
  std::vector<std::string> args;
};

template <class V>
void visit(V& v, EntryFields& e) {
  using mission::Limits;
  v("at", e.at, "mission seconds to send the command at (or give after)", Limits::at_least(-1));
  v("after", e.after, "VESSEL=MODE: send once that vessel's helm first reports the mode (plus delay)");
  v("delay", e.delay, "seconds after `after` is seen", Limits::at_least(0));
  v("vessel", e.vessel, "the vessel to command, or all");
  v("command", e.command, "the command", mission::Choices{{"DEPLOY", "RETURN", "STATION", "ALLSTOP", "POKE", "RESET"}});
  v("args", e.args, "POKE's updates [helm.behaviors.NAME.KEY=VALUE, ...] or RESET's fields [x=.., y=.., heading=.., speed=..]");
}

constexpr const char* kSender = "forehand-script";

}  // namespace

std::vector<ScriptEntry> read_script(const mission::Mission& m) {
  std::vector<ScriptEntry> out;
  const YAML::Node list = m.root["script"];
  if (!list || list.IsNull()) return out;
  mission::YamlReader top(m.root, m.file, "");
  if (!list.IsSequence()) top.fail(list, "script", "expected a list of entries", "- {at: 10, vessel: all, command: DEPLOY}");
  auto known = [&](const std::string& v) { return v == "all" || m.find(v) != nullptr; };
  std::string names = "all";
  for (const auto& v : m.vessels) names += ", " + v.name;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = "script[" + std::to_string(i) + "]";
    EntryFields f;
    mission::YamlReader r(list[i], m.file, path);
    if (!list[i].IsMap()) r.fail(list[i], "", "expected an entry mapping", "at or after, vessel, command");
    visit(r, f);
    r.finish();
    ScriptEntry e;
    e.path = path;
    e.at = f.at;
    e.delay = f.delay;
    e.vessel = f.vessel;
    e.command = f.command;
    e.args = f.args;
    const bool has_at = list[i]["at"].IsDefined(), has_after = list[i]["after"].IsDefined();
    if (has_at == has_after) r.fail(list[i], "", "give exactly one of 'at' and 'after'", "at: SECONDS | after: VESSEL=MODE");
    if (has_at && e.at < 0) r.fail(list[i]["at"], "at", "a time before the mission starts", "a number >= 0");
    if (f.command.empty()) r.fail(list[i], "command", "no command", "DEPLOY | RETURN | STATION | ALLSTOP | POKE | RESET");
    const bool takes_args = f.command == "POKE" || f.command == "RESET";
    if (takes_args && f.args.empty()) {
      r.fail(list[i], "args", f.command + " needs args", f.command == "POKE" ? "[helm.behaviors.NAME.KEY=VALUE, ...]" : "[x=.., y=.., heading=.., speed=..]");
    }
    if (!takes_args && !f.args.empty()) r.fail(list[i]["args"], "args", f.command + " takes no args", "args only with POKE or RESET");
    if (!known(e.vessel)) r.fail(list[i]["vessel"], "vessel", "no vessel named '" + e.vessel + "'", names);
    if (has_after) {
      const auto eq = f.after.find('=');
      e.after_vessel = f.after.substr(0, eq == std::string::npos ? 0 : eq);
      e.after_mode = eq == std::string::npos ? "" : f.after.substr(eq + 1);
      if (e.after_vessel.empty() || e.after_mode.empty()) {
        r.fail(list[i]["after"], "after", "'" + f.after + "' is not VESSEL=MODE", "e.g. henry=ACTIVE:RETURNING");
      }
      if (!m.find(e.after_vessel)) r.fail(list[i]["after"], "after", "no vessel named '" + e.after_vessel + "'", names.substr(5));
      e.at = -1;
    }
    out.push_back(e);
  }
  return out;
}

ScriptApp::ScriptApp(const mission::Mission& m, std::vector<ScriptEntry> entries)
    : App("shoreside"), entries_(std::move(entries)), state_(entries_.size()), commands_(m.id, kSender, {4, 40}) {
  // 4 iterations a mission second: resent every second, given up after ten.
  for (const auto& v : m.vessels) vessels_.push_back(v.name);
  for (size_t i = 0; i < entries_.size(); ++i) state_[i].due = entries_[i].at;
}

void ScriptApp::on_attach(app::Bus& bus) {
  bus.subscribe<fhmsg::node_report_t>("NODE_REPORT", [this](const fhmsg::node_report_t& r) {
    for (size_t i = 0; i < entries_.size(); ++i) {
      const auto& e = entries_[i];
      if (state_[i].due < 0 && !e.after_vessel.empty() && r.name == e.after_vessel && r.mode == e.after_mode) {
        state_[i].due = static_cast<double>(r.utime) * 1e-6 + e.delay;
      }
    }
  });
  bus.subscribe<fhmsg::command_ack_t>("COMMAND_ACK", [this](const fhmsg::command_ack_t& a) {
    if (commands_.on_ack(a) && !a.accepted) warnings_.push_back(a.vessel + " refused " + a.verb + ": " + a.detail);
  });
}

void ScriptApp::iterate(double now) {
  for (size_t i = 0; i < entries_.size(); ++i) {
    State& s = state_[i];
    if (s.fired || s.due < 0 || now < s.due) continue;
    const ScriptEntry& e = entries_[i];
    commands_.send(bus(), now, e.command, e.vessel == "all" ? vessels_ : std::vector<std::string>{e.vessel}, i, e.args);
    s.fired = true;
    char buf[160];
    std::snprintf(buf, sizeof buf, "t=%.2f %s: %s to %s", now, e.path.c_str(), e.command.c_str(), e.vessel.c_str());
    log_.push_back(buf);
  }
  for (const auto& u : commands_.tick(bus(), now)) {
    warnings_.push_back(entries_[u.tag].path + ": " + u.verb + " to " + u.target + ": no acknowledgement within 10 s");
  }
}

void ScriptApp::report(app::Report& out) const {
  size_t fired = 0;
  for (const auto& s : state_) fired += s.fired ? 1 : 0;
  out.lines.push_back("script: " + std::to_string(fired) + "/" + std::to_string(entries_.size()) + " entries sent; " +
                      std::to_string(commands_.acknowledged()) + "/" + std::to_string(commands_.sent()) + " commands acknowledged");
  const size_t from = log_.size() > 8 ? log_.size() - 8 : 0;
  for (size_t i = from; i < log_.size(); ++i) out.lines.push_back("  " + log_[i]);
  for (const auto& w : warnings_) out.warnings.push_back(w);
}

const app::AppInfo& ScriptApp::info() {
  static const app::AppInfo i{
      "script",
      "uTimerScript",
      "the mission's script: commands at mission times or after a vessel reports a mode",
      {{"NODE_REPORT", "fhmsg.node_report_t", "every vessel's mode, for `after` entries", "name=henry mode=ACTIVE:RETURNING"},
       {"COMMAND_ACK", "fhmsg.command_ack_t", "acknowledgements of the script's commands", "vessel=henry verb=DEPLOY"}},
      {{"COMMAND", "fhmsg.command_t", "each entry's command, resent until acknowledged", "target=all verb=DEPLOY sender=forehand-script"}},
      [](std::ostream& os) {
        os << "script:   # top level of the mission file\n"
              "  - {at: 5, vessel: all, command: DEPLOY}\n"
              "  - {at: 300, vessel: henry, command: RETURN}\n"
              "  - {after: henry=ACTIVE:RETURNING, delay: 60, vessel: henry, command: STATION}\n"
              "  - {at: 120, vessel: henry, command: POKE, args: [helm.behaviors.survey.speed=1.5]}   # MOOS updates\n"
              "  - {at: 200, vessel: henry, command: RESET, args: [x=0, y=-20, heading=180, speed=0]}  # USM_RESET\n";
      },
      [](const mission::Mission& m, const mission::VesselSpec&) -> std::unique_ptr<app::App> {
        return std::make_unique<ScriptApp>(m, read_script(m));
      },
      true};
  return i;
}

}  // namespace forehand::shoreside
