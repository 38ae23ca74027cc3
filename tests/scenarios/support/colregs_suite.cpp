#include "scenarios/support/colregs_suite.hpp"

#include <cctype>

namespace forehand::scenario {

namespace {

// Ownship reaches y at this time on its unaltered track.
constexpr double own_time_at(double y) { return (y - kSuiteStartY) / kSuiteSpeed; }

// A target crossing or meeting ownship's track (the evaluator says which situation it is).
SuiteTarget meeting(double course, double speed, double meet_y, double meet_x = 0) {
  return {course, speed, meet_y, meet_x, own_time_at(meet_y), false};
}

// A target on ownship's own track line, northbound, at `speed`, level with ownship at time t.
SuiteTarget same_track(double speed, double level_t) {
  const double y = kSuiteStartY + kSuiteSpeed * level_t;
  return {0, speed, y, 0, level_t, speed < kSuiteSpeed};
}

}  // namespace

const std::vector<SuiteCase>& suite_cases() {
  static const std::vector<SuiteCase> cases = {
      {"headon", "head-on", {meeting(180, 2, 0)}},
      {"headon_port_offset", "head-on, target 6 m to port", {meeting(180, 2, 0, -6)}},
      {"headon_stbd_offset", "head-on, target 6 m to starboard", {meeting(180, 2, 0, 6)}},
      {"cross_stbd_90", "crossing from starboard, 90 deg", {meeting(270, 2, 0)}},
      {"cross_stbd_45", "crossing from starboard bow, 135 deg", {meeting(225, 2, 0)}},
      {"cross_stbd_135", "crossing from starboard quarter-beam, 45 deg", {meeting(315, 2, 0)}},
      {"cross_stbd_fast", "crossing from starboard, faster target", {meeting(250, 3, 0)}},
      {"cross_port_90", "crossing from port, 90 deg", {meeting(90, 2, 0)}},
      {"cross_port_45", "crossing from port bow, 135 deg", {meeting(135, 2, 0)}},
      {"cross_port_slow", "crossing from port, slower target", {meeting(110, 1.2, 0)}},
      {"overtaking", "overtaking a 1 m/s target", {same_track(1.0, 90)}},
      {"overtaken", "being overtaken by a 3.5 m/s target", {same_track(3.5, 100)}},
      {"headon+stbd", "head-on + crossing from starboard", {meeting(180, 2, 0), meeting(270, 2, 20)}},
      {"headon+port", "head-on + crossing from port", {meeting(180, 2, 0), meeting(90, 2, 20)}},
      {"stbd+port", "crossing from starboard + from port", {meeting(270, 2, 0), meeting(90, 2, 10)}},
      {"stbd+stbd", "two crossing from starboard", {meeting(270, 2, 0), meeting(225, 2, 30)}},
      {"overtaking+stbd", "overtaking + crossing from starboard", {same_track(1.0, 90), meeting(270, 2, 20)}},
      {"overtaking+headon", "overtaking + head-on", {same_track(1.0, 90), meeting(180, 2, 10)}},
      {"port+overtaken", "crossing from port + being overtaken", {meeting(90, 2, 0), same_track(3.5, 100)}},
      {"headon+stbd+port", "head-on + from starboard + from port",
       {meeting(180, 2, 0), meeting(270, 2, 20), meeting(90, 2, -20)}},
      {"stbd45+stbd90+port45", "two from starboard + one from port",
       {meeting(225, 2, 0), meeting(270, 2, 25), meeting(135, 2, -15)}},
      {"overtaking+headon+stbd", "overtaking + head-on + from starboard",
       {same_track(1.0, 90), meeting(180, 2, 10), meeting(270, 2, 30)}},
  };
  return cases;
}

std::vector<EncounterVessel> suite_vessels(const SuiteCase& c, bool targets_avoid) {
  std::vector<EncounterVessel> out;
  out.push_back({"own", {0, kSuiteStartY}, 0, {0, kSuiteGoalY}, kSuiteSpeed, true, kSuiteSpeed});
  const char* names[] = {"tgt1", "tgt2", "tgt3"};
  for (size_t i = 0; i < c.targets.size() && i < 3; ++i) {
    const SuiteTarget& t = c.targets[i];
    const geom::Vec2 dir = geom::heading_vector(t.course);
    const geom::Vec2 meet{t.meet_x, t.meet_y};
    EncounterVessel v;
    v.name = names[i];
    v.start = meet - dir * (t.speed * t.meet_t);
    v.heading = t.course;
    v.goal = meet + dir * 600.0;
    v.speed = t.speed;
    v.avoids = targets_avoid;
    v.start_speed = t.speed;
    out.push_back(v);
  }
  return out;
}

std::string suite_file_stem(const SuiteCase& c, bool targets_avoid) {
  std::string n = c.name;
  for (char& ch : n) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return n + (targets_avoid ? "_avoid" : "_hold");
}

std::string suite_mission(const SuiteCase& c, bool targets_avoid) {
  std::string header = "# COLREGS suite: " + c.situation + (targets_avoid ? ", every vessel avoiding" : ", targets hold course and speed") +
                       ".\n# Generated from tests/scenarios/support/colregs_suite.cpp (see missions/colregs/README.md).\n"
                       "#   forehand run missions/colregs/" + suite_file_stem(c, targets_avoid) + ".yaml\n";
  return header + encounter_mission(suite_vessels(c, targets_avoid), AvoidParams{}, "colregs_" + suite_file_stem(c, targets_avoid),
                                    kSuiteDuration);
}

}  // namespace forehand::scenario
