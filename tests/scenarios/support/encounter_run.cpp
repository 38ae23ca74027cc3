#include "scenarios/support/encounter_run.hpp"

#include <fhmsg/helm_state_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "host/inprocess_host.hpp"
#include "mission/mission.hpp"
#include "tools/launcher/run_inprocess.hpp"
#include "unit/support/bus_watch.hpp"

namespace forehand::scenario {

namespace {

struct Watch {
  std::map<std::string, fhmsg::nav_t> nav;
  std::map<std::string, double> desired;
  std::vector<std::string> spawned;
  std::vector<std::string> allstops;
  void on_nav(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::nav_t* n) { nav[n->name] = *n; }
  void on_state(const std::string& vessel, const fhmsg::helm_state_t* s) {
    desired[vessel] = s->desired_heading;
    for (const auto& a : s->active)
      if (a.rfind("avdcol_", 0) == 0 && std::find(spawned.begin(), spawned.end(), a) == spawned.end())
        spawned.push_back(a);
    const bool starting = s->allstop == "Starting" || s->allstop == "NoNav";
    if (s->allstop != "clear" && !starting && std::find(allstops.begin(), allstops.end(), s->allstop) == allstops.end())
      allstops.push_back(s->allstop);
  }
};

// HELM_STATE names no vessel: one small handler per vessel's bus says whose it is.
struct StateHandler {
  Watch* watch;
  std::string vessel;
  void on(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::helm_state_t* s) { watch->on_state(vessel, s); }
};

}  // namespace

std::string encounter_mission(const std::vector<EncounterVessel>& vessels, const AvoidParams& p,
                              const std::string& name, double duration) {
  std::ostringstream s;
  s << "name: " << name << "\n";
  if (duration > 0) s << "duration: " << duration << "\n";
  s << "shoreside:\n  comms: {comms_range: 1000, critical_range: 30, stale_time: 5}\n"
    << "  collisions: {encounter_range: 70, near_miss_range: 15, collision_range: 5}\nvessels:\n";
  int port = 7801;
  for (const auto& v : vessels) {
    s << "  - name: " << v.name << "\n    port: " << port++ << "\n    group: " << v.name << "\n"
      << "    start: {x: " << v.start.x() << ", y: " << v.start.y() << ", heading: " << v.heading;
    if (v.start_speed > 0) s << ", speed: " << v.start_speed;
    s << "}\n"
      << "    helm:\n      start_deployed: true\n      startup_delay: 0\n      behaviors:\n"
      << "        - {type: waypoint, name: transit, mode: SURVEYING, points: [[" << v.goal.x() << ", " << v.goal.y()
      << "]], speed: " << v.speed << ", capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true}\n";
    if (v.avoids) {
      s << "        - {type: avd_colregs, name: avdcol_, mode: SURVEYING, pwt: " << p.pwt
        << ", completed_dist: " << p.completed_dist << ", max_util_cpa_dist: " << p.max_util_cpa_dist
        << ", min_util_cpa_dist: " << p.min_util_cpa_dist << ", pwt_inner_dist: " << p.pwt_inner_dist
        << ", pwt_outer_dist: " << p.pwt_outer_dist;
      if (p.max_alteration >= 0) s << ", max_alteration: " << p.max_alteration;
      s << "}\n";
    }
  }
  return s.str();
}

EncounterResult run_encounter(const std::vector<EncounterVessel>& vessels, double duration, const AvoidParams& p,
                              bool stop_when_clear) {
  std::vector<std::string> names;
  for (const auto& v : vessels) names.push_back(v.name);
  return run_mission_text(encounter_mission(vessels, p), names, duration, stop_when_clear ? p.completed_dist : -1);
}

EncounterResult run_mission_text(const std::string& yaml, const std::vector<std::string>& vessels, double duration,
                                 double stop_when_clear_beyond) {
  const mission::Mission m = mission::parse_mission(yaml, "encounter.yaml");
  host::InProcessHost h;
  tools::add_mission_apps(h, m);
  Watch w;
  std::vector<StateHandler> states;
  states.reserve(m.vessels.size());
  for (const auto& v : m.vessels) {
    test_support::watch(h.bus(v.name), "NAV", &Watch::on_nav, &w);
    states.push_back({&w, v.name});
    test_support::watch(h.bus(v.name), "HELM_STATE", &StateHandler::on, &states.back());
  }
  EncounterResult out;
  out.tracks.resize(vessels.size());
  out.cpa = std::numeric_limits<double>::infinity();
  for (int step = 1; step <= static_cast<int>(duration * 4); ++step) {
    const double t = step * 0.25;
    h.run(t);
    bool all = true;
    for (size_t i = 0; i < vessels.size(); ++i) {
      auto it = w.nav.find(vessels[i]);
      if (it == w.nav.end()) {
        all = false;
        continue;
      }
      out.tracks[i].push_back({t, {it->second.x, it->second.y}, it->second.heading, it->second.speed,
                               w.desired[vessels[i]]});
    }
    if (all && vessels.size() >= 2) {
      const double r = (out.tracks[0].back().pos - out.tracks[1].back().pos).norm();
      if (r < out.cpa) {
        out.cpa = r;
        out.cpa_time = t;
      }
      if (stop_when_clear_beyond >= 0 && t > out.cpa_time + 5 && r > 1.1 * stop_when_clear_beyond + 10) break;
    }
  }
  h.finish();
  out.spawned = w.spawned;
  out.allstops = w.allstops;
  return out;
}

}  // namespace forehand::scenario
