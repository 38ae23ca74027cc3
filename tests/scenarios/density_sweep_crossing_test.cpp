// The course x speed sweep on the in-process host: the crossing group of density_crossing_test,
// with nelson's density app sweeping its helm's domain every 2 s and DensityCount's planned phase
// using DENSITY_SWEEP (use_sweep). In the planned phase the helm's decision lies in a cell the
// sweep predicts less crowded than straight on at the transit speed, nelson's minimum range to
// the group is larger than the control's, and it still reaches its goal. With use_sweep false
// the sweep changes nothing: nelson's track is the same as without it, sample for sample.

#include <fhmsg/density_sweep_t.hpp>
#include <fhmsg/helm_state_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "geom/angles.hpp"
#include "host/inprocess_host.hpp"
#include "mission/mission.hpp"
#include "tools/launcher/run_inprocess.hpp"
#include "unit/support/bus_watch.hpp"

namespace forehand {
namespace {

const geom::Vec2 kGoal{420, -75};

struct Setup {
  bool density_count = true;
  bool sweep = true;      // density app publishes DENSITY_SWEEP
  bool use_sweep = true;  // density_count uses it
};

std::string mission_text(const Setup& setup) {
  std::string s = std::string(R"(name: density_sweep_crossing
shoreside:
  comms: {comms_range: 1000, critical_range: 30, stale_time: 5}
vessels:
  - name: nelson
    port: 7601
    start: {x: -200, y: -75, heading: 90}
    density: {range_limit: 70, contact_max_age: 10)") +
                  (setup.sweep ? ", sweep_period: 2" : "") + R"(}
    helm:
      start_deployed: true
      behaviors:
        - {type: waypoint, name: transit, mode: SURVEYING, points: [[420, -75]], speed: 2,
           capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true}
)";
  if (setup.density_count) {
    s += R"(        - {type: density_count, name: density_count, pwt: 200, polygon: "60,90:110,90:110,-270:60,-270",
           transition_distance: 20, transition_period: 120, transit_speed: 2, max_sweep_age: 5, use_sweep: )" +
         std::string(setup.use_sweep ? "true" : "false") + "}\n";
  }
  // Three contacts heading south at 1.5 m/s, at y = -75 when nelson would be mid-lane at 2 m/s.
  const char* names[] = {"abe", "ben", "cal"};
  const int xs[] = {70, 85, 100};
  for (int i = 0; i < 3; ++i) {
    s += std::string("  - name: ") + names[i] + "\n    port: " + std::to_string(7602 + i) + "\n    start: {x: " +
         std::to_string(xs[i]) + ", y: 140, heading: 180}\n    helm:\n      start_deployed: true\n      behaviors:\n" +
         "        - {type: waypoint, name: transit, mode: SURVEYING, points: [[" + std::to_string(xs[i]) +
         ", -400]], speed: 1.5}\n";
  }
  return s;
}

struct Watch {
  std::map<std::string, geom::Vec2> pos;
  std::vector<geom::Vec2> track;  // nelson's NAV positions
  std::optional<fhmsg::density_sweep_t> sweep;
  int sweeps = 0;
  fhmsg::helm_state_t state{};
  void on_nav(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::nav_t* n) {
    pos[n->name] = {n->x, n->y};
    if (n->name == "nelson") track.push_back(pos[n->name]);
  }
  void on_sweep(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::density_sweep_t* m) {
    sweep = *m;
    ++sweeps;
  }
  void on_state(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::helm_state_t* s) { state = *s; }
};

int peak_at(const fhmsg::density_sweep_t& m, double course, double speed) {
  const int i = static_cast<int>(std::lround((course - m.course_min) / m.course_step)) % m.n_course;
  const int j = std::min(m.n_speed - 1, std::max(0, static_cast<int>(std::lround((speed - m.speed_min) / m.speed_step))));
  return m.peak[static_cast<size_t>(i * m.n_speed + j)];
}

struct Outcome {
  double min_range = std::numeric_limits<double>::infinity();
  double closest_to_goal = std::numeric_limits<double>::infinity();
  int sweeps = 0;
  int planned_samples = 0;       // helm states with density_count active
  int chosen_less_crowded = 0;   // ... whose decision the sweep rates below straight on at 2 m/s
  double max_turn = 0;           // largest |desired heading - 90| while density_count was active
  std::vector<geom::Vec2> track;
};

Outcome run(const Setup& setup, double duration = 600) {
  const mission::Mission m = mission::parse_mission(mission_text(setup), "density_sweep_crossing.yaml");
  host::InProcessHost h;
  tools::add_mission_apps(h, m);
  Watch w;
  for (const auto& v : m.vessels) test_support::watch(h.bus(v.name), "NAV", &Watch::on_nav, &w);
  test_support::watch(h.bus("nelson"), "DENSITY_SWEEP", &Watch::on_sweep, &w);
  test_support::watch(h.bus("nelson"), "HELM_STATE", &Watch::on_state, &w);
  Outcome out;
  for (double t = 0.25; t <= duration; t += 0.25) {
    h.run(t);
    const auto own = w.pos.find("nelson");
    if (own == w.pos.end()) continue;
    for (const auto& [name, p] : w.pos)
      if (name != "nelson") out.min_range = std::min(out.min_range, (p - own->second).norm());
    out.closest_to_goal = std::min(out.closest_to_goal, (own->second - kGoal).norm());
    bool planned = false;
    for (const auto& a : w.state.active) planned = planned || a == "density_count";
    if (planned && w.sweep) {
      ++out.planned_samples;
      out.chosen_less_crowded += peak_at(*w.sweep, w.state.desired_heading, w.state.desired_speed) <
                                 peak_at(*w.sweep, 90, 2.0);
      out.max_turn = std::max(out.max_turn, std::fabs(geom::angle180(w.state.desired_heading - 90)));
    }
  }
  h.finish();
  out.sweeps = w.sweeps;
  out.track = w.track;
  return out;
}

TEST(DensitySweepScenario, HelmUsesTheSweepAndOpensTheRange) {
  const Outcome off = run({false, false, false});
  const Outcome on = run({true, true, true});
  EXPECT_EQ(off.sweeps, 0);
  EXPECT_GE(on.sweeps, 250);  // every 2 s for 600 s
  ASSERT_GT(on.planned_samples, 0);
  EXPECT_GT(on.chosen_less_crowded, 0);
  EXPECT_GT(on.min_range, off.min_range) << "control " << off.min_range << " m, sweep " << on.min_range << " m";
  EXPECT_LT(on.closest_to_goal, 20) << "nelson did not reach its goal";
  std::printf("min range to the group: control %.1f m, sweep %.1f m; planned samples %d, %d less crowded than "
              "straight on at 2 m/s; largest turn %.0f deg\n",
              off.min_range, on.min_range, on.planned_samples, on.chosen_less_crowded, on.max_turn);
}

TEST(DensitySweepScenario, WithoutUseSweepTheSweepChangesNothing) {
  const Outcome plain = run({true, false, false}, 300);
  const Outcome swept = run({true, true, false}, 300);
  EXPECT_EQ(plain.sweeps, 0);
  EXPECT_GT(swept.sweeps, 100);
  ASSERT_GT(plain.track.size(), 1000u);
  ASSERT_EQ(plain.track.size(), swept.track.size());
  size_t differing = 0;
  for (size_t i = 0; i < plain.track.size(); ++i) differing += plain.track[i] != swept.track[i];
  EXPECT_EQ(differing, 0u);
  EXPECT_EQ(plain.min_range, swept.min_range);
}

}  // namespace
}  // namespace forehand
