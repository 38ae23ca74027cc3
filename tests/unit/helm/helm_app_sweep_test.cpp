// The helm takes DENSITY_SWEEP for its own vessel only and hands it to density_count (use_sweep)
// through HelmContext, with its age.
#include <fhmsg/density_sweep_t.hpp>
#include <fhmsg/density_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <string>
#include <vector>

#include "clock/clock.hpp"
#include "density/sweep.hpp"
#include "host/inprocess_host.hpp"
#include "mission/mission.hpp"
#include "vehicles/density/density_app.hpp"
#include "vehicles/helm/helm_app.hpp"
#include "unit/support/bus_watch.hpp"

namespace forehand::vehicles {
namespace {

const char* const kMission = R"(name: lane
vessels:
  - name: nelson
    port: 7601
    start: {x: -100, y: -75, heading: 90}
    helm:
      start_deployed: true
      behaviors:
        - {type: waypoint, name: transit, mode: SURVEYING, points: [[420, -75]], speed: 2}
        - {type: density_count, name: density_count, pwt: 200, polygon: "60,90:110,90:110,-270:60,-270",
           transition_distance: 20, transition_period: 120, transit_speed: 2, use_sweep: true, max_sweep_age: 3}
)";

class HelmSweep : public ::testing::Test {
 protected:
  void SetUp() override {
    mission_ = mission::parse_mission(kMission, "lane.yaml");
    host_.add_community("nelson");
    auto helm = HelmApp::info().make(mission_, mission_.vessels[0]);
    helm_ = helm.get();
    host_.add_app("nelson", std::move(helm));
  }
  template <class T>
  void publish(const std::string& channel, T msg) {
    host_.bus("nelson").publish(channel, msg);
    host_.drain();
  }
  // NAV, a DENSITY for the leg (slow speeds crowded) and a sweep for `vessel`, all stamped now.
  void feed(const std::string& sweep_vessel) {
    const double now = host_.now();
    fhmsg::nav_t n{};
    n.utime = clock::to_utime(now);
    n.name = "nelson";
    n.x = -100;
    n.y = -75;
    n.heading = 90;
    n.speed = 2;
    publish("NAV", n);
    fhmsg::density_t d{};
    d.utime = clock::to_utime(now);
    d.vessel = "nelson";
    d.goal_x = 420;
    d.goal_y = -75;
    d.speeds = {1, 2, 3};
    d.peak = {2, 2, 0};
    d.utility = {60, 60, 100};
    d.peak_time = {0, 0, 0};
    d.min_range = {50, 50, -1};
    d.closest = {"abe", "abe", ""};
    d.num_speeds = 3;
    publish("DENSITY", d);
    const ivp::Domain dom;
    density::SweepParams p;
    p.range_limit = 70;
    const std::vector<density::ContactState> group{{{85, 60}, 180, 1.5}};
    publish("DENSITY_SWEEP",
            DensityApp::sweep_message(sweep_vessel, now, {-100, -75}, dom, p, density::sweep(dom, {-100, -75}, group, p), 1));
  }
  std::string status() const {
    app::Report r;
    helm_->report(r);
    for (const auto& l : r.lines)
      if (l.rfind("density_count:", 0) == 0) return l;
    return "";
  }

  mission::Mission mission_;
  host::InProcessHost host_;
  app::App* helm_ = nullptr;
};

TEST_F(HelmSweep, AnotherVesselsSweepIsIgnoredAndItsOwnIsUsedWhileFresh) {
  host_.run(0.5);
  feed("other");
  host_.run(1.0);
  EXPECT_NE(status().find("planned phase"), std::string::npos) << status();
  EXPECT_NE(status().find("speed only: no DENSITY_SWEEP received"), std::string::npos) << status();
  feed("nelson");
  host_.run(1.5);
  EXPECT_NE(status().find("from DENSITY_SWEEP: best course"), std::string::npos) << status();
  host_.run(5.0);  // the sweep from t = 1 is ~4 s old, max_sweep_age 3 (DENSITY, max 5, is still fresh)
  EXPECT_NE(status().find("speed only: DENSITY_SWEEP stale ("), std::string::npos) << status();
}

}  // namespace
}  // namespace forehand::vehicles
