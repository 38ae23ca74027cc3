// The planned phase on the in-process host: a group of three contacts crosses nelson's track
// in the lane ahead of it, timed to meet nelson at its transit speed. With DensityCount on,
// nelson's chosen speed in the planned phase avoids the predicted peak and its minimum range to
// the group is larger than with DensityCount off (the control).
//
// The whole fleet path runs: vessel bridges, the in-memory fleet link, the shoreside bridge and
// shoreside comms (range 1000 m, so every contact is known as in the thesis's 500 m set-up).

#include <fhmsg/density_t.hpp>
#include <fhmsg/helm_state_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "host/inprocess_host.hpp"
#include "mission/mission.hpp"
#include "tools/launcher/run_inprocess.hpp"
#include "unit/support/bus_watch.hpp"

namespace forehand {
namespace {

std::string mission_text(bool density_on) {
  std::string s = R"(name: density_crossing
shoreside:
  comms: {comms_range: 1000, critical_range: 30, stale_time: 5}
vessels:
  - name: nelson
    port: 7601
    start: {x: -200, y: -75, heading: 90}
    density: {range_limit: 70, method: exact, contact_max_age: 10}
    helm:
      start_deployed: true
      behaviors:
        - {type: waypoint, name: transit, mode: SURVEYING, points: [[420, -75]], speed: 2,
           capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true}
)";
  if (density_on) {
    s += R"(        - {type: density_count, name: density_count, pwt: 200, polygon: "60,90:110,90:110,-270:60,-270",
           transition_distance: 20, transition_period: 120, transit_speed: 2}
)";
  }
  // The group: heading south at 1.5 m/s, at y = -75 when nelson would be mid-lane at 2 m/s.
  const char* names[] = {"abe", "ben", "cal"};
  const double xs[] = {70, 85, 100};
  for (int i = 0; i < 3; ++i) {
    s += std::string("  - name: ") + names[i] + "\n    port: " + std::to_string(7602 + i) +
         "\n    start: {x: " + std::to_string(xs[i]) + ", y: 140, heading: 180}\n" +
         "    helm:\n      start_deployed: true\n      behaviors:\n" +
         "        - {type: waypoint, name: transit, mode: SURVEYING, points: [[" + std::to_string(xs[i]) +
         ", -400]], speed: 1.5}\n";
  }
  return s;
}

struct Watch {
  std::map<std::string, geom::Vec2> pos;
  std::vector<fhmsg::density_t> density;
  double desired_speed = 0;
  void on_nav(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::nav_t* n) { pos[n->name] = {n->x, n->y}; }
  void on_density(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::density_t* d) { density.push_back(*d); }
  void on_state(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::helm_state_t* s) {
    desired_speed = s->desired_speed;
  }
};

struct Outcome {
  double min_range = std::numeric_limits<double>::infinity();
  int peak_at_chosen = -1;     // predicted peak at the speed the helm chose, mid planned phase
  int peak_at_transit = -1;    // predicted peak at the transit speed 2 m/s, same table
  double chosen_speed = 0;
};

int peak_at(const fhmsg::density_t& d, double speed) {
  int best = -1;
  double gap = std::numeric_limits<double>::infinity();
  for (int i = 0; i < d.num_speeds; ++i) {
    if (std::fabs(d.speeds[i] - speed) < gap) {
      gap = std::fabs(d.speeds[i] - speed);
      best = d.peak[i];
    }
  }
  return best;
}

Outcome run(bool density_on) {
  const mission::Mission m = mission::parse_mission(mission_text(density_on), "density_crossing.yaml");
  host::InProcessHost h;
  tools::add_mission_apps(h, m);
  Watch w;
  for (const auto& v : m.vessels) test_support::watch(h.bus(v.name), "NAV", &Watch::on_nav, &w);
  test_support::watch(h.bus("nelson"), "DENSITY", &Watch::on_density, &w);
  test_support::watch(h.bus("nelson"), "HELM_STATE", &Watch::on_state, &w);

  Outcome out;
  for (double t = 0.1; t <= 400; t += 0.1) {
    h.run(t);
    const auto own = w.pos.find("nelson");
    if (own == w.pos.end()) continue;
    for (const auto& [name, p] : w.pos)
      if (name != "nelson") out.min_range = std::min(out.min_range, (p - own->second).norm());
    // Mid planned phase (activation 240 m, transition 20 m before x = 60): read the table.
    if (out.peak_at_chosen < 0 && own->second.x() > -100 && !w.density.empty()) {
      out.chosen_speed = w.desired_speed;
      out.peak_at_chosen = peak_at(w.density.back(), w.desired_speed);
      out.peak_at_transit = peak_at(w.density.back(), 2.0);
    }
  }
  h.finish();
  return out;
}

TEST(DensityCrossingScenario, DensityCountAvoidsThePeakAndOpensTheRange) {
  const Outcome off = run(false);
  const Outcome on = run(true);
  // The control meets the group: the table predicts it at the transit speed.
  EXPECT_GE(off.peak_at_transit, 2);
  EXPECT_NEAR(off.chosen_speed, 2.0, 1e-9);
  EXPECT_EQ(off.peak_at_chosen, off.peak_at_transit);
  // With DensityCount the helm picks a speed whose predicted peak is lower.
  EXPECT_LT(on.peak_at_chosen, on.peak_at_transit) << "chosen speed " << on.chosen_speed;
  EXPECT_GT(on.min_range, off.min_range) << "control " << off.min_range << " m, density " << on.min_range << " m";
  RecordProperty("min_range_off", std::to_string(off.min_range));
  RecordProperty("min_range_on", std::to_string(on.min_range));
  std::printf("min range to the group: control %.1f m, DensityCount %.1f m (chosen speed %.1f m/s)\n", off.min_range,
              on.min_range, on.chosen_speed);
}

}  // namespace
}  // namespace forehand
