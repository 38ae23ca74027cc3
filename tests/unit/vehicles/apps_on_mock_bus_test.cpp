// The vessel apps alone on a MockBus, no host: what each publishes for what it is given, at the
// time the test sets. The same code runs on LocalBus and LcmBus; only the carrier differs.
#include <fhmsg/actuation_t.hpp>
#include <fhmsg/command_ack_t.hpp>
#include <fhmsg/command_t.hpp>
#include <fhmsg/desired_t.hpp>
#include <fhmsg/helm_state_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <gtest/gtest.h>

#include <cmath>

#include "clock/clock.hpp"
#include "mission/mission.hpp"
#include "unit/support/mock_bus.hpp"
#include "vehicles/helm/helm_app.hpp"
#include "vehicles/pid/pid_app.hpp"
#include "vehicles/sim/sim_app.hpp"

namespace forehand::vehicles {
namespace {

using test_support::MockBus;

const char* const kMission = R"(name: mock
id: mock-1
vessels:
  - name: henry
    port: 7601
    start: {x: 0, y: 0, heading: 90, speed: 0}
    helm:
      start_deployed: false
      behaviors:
        - {type: waypoint, name: go, mode: SURVEYING, points: [[0, 100]], speed: 2}
)";

struct Henry {
  mission::Mission m = mission::parse_mission(kMission, "mock.yaml");
  const mission::VesselSpec& v = *m.find("henry");
};

TEST(SimOnMockBus, FullThrustAheadSpeedsUpOnItsHeadingAndReportsEveryStep) {
  Henry h;
  MockBus bus("henry");
  auto sim = SimApp::info().make(h.m, h.v);
  sim->attach(bus);
  ASSERT_TRUE(bus.subscribed("ACTUATION"));
  fhmsg::actuation_t a{};
  a.thrust = 100;
  ASSERT_TRUE(bus.inject("ACTUATION", a));
  for (int i = 0; i <= 100; ++i) {
    bus.set_time(i * 0.1);
    sim->iterate(i * 0.1);
  }
  const auto navs = bus.sent_on<fhmsg::nav_t>("NAV");
  ASSERT_EQ(navs.size(), 101u);
  EXPECT_EQ(navs.back().utime, 10'000'000);
  EXPECT_EQ(navs.back().name, "henry");
  EXPECT_GT(navs.back().speed, 1.0);                 // 10 s at full thrust
  EXPECT_NEAR(navs.back().heading, 90.0, 1e-9);      // no rudder: no turn
  EXPECT_NEAR(navs.back().y, 0.0, 1e-9);
  EXPECT_GT(navs.back().x, 5.0);                     // it went east
  for (size_t i = 1; i < navs.size(); ++i) EXPECT_GE(navs[i].speed, navs[i - 1].speed) << i;
  EXPECT_FALSE(bus.sent_on<fhmsg::node_report_t>("NODE_REPORT_LOCAL").empty());

  // A garbled ACTUATION is counted and changes nothing.
  const double speed = navs.back().speed;
  ASSERT_TRUE(bus.inject_raw("ACTUATION", {1, 2, 3}));
  EXPECT_EQ(bus.garbled(), 1);
  bus.clear_sent();
  sim->iterate(10.1);
  EXPECT_GE(bus.sent_on<fhmsg::nav_t>("NAV").back().speed, speed);
}

TEST(PidOnMockBus, TurnsTowardTheDesiredHeadingAndStopsOnAllStop) {
  Henry h;
  MockBus bus("henry");
  auto pid = PidApp::info().make(h.m, h.v);
  pid->attach(bus);
  fhmsg::nav_t n{};
  n.heading = 0;
  n.speed = 1;
  fhmsg::desired_t d{};
  d.heading = 90;  // to starboard
  d.speed = 2;
  bus.set_time(1.0);
  ASSERT_TRUE(bus.inject("NAV", n));
  ASSERT_TRUE(bus.inject("DESIRED", d));
  pid->iterate(1.0);
  auto acts = bus.sent_on<fhmsg::actuation_t>("ACTUATION");
  ASSERT_EQ(acts.size(), 1u);
  EXPECT_EQ(acts[0].utime, 1'000'000);
  EXPECT_GT(acts[0].rudder, 0);  // positive = starboard
  EXPECT_GT(acts[0].thrust, 0);

  d.allstop = true;
  bus.set_time(1.25);
  ASSERT_TRUE(bus.inject("NAV", n));
  ASSERT_TRUE(bus.inject("DESIRED", d));
  pid->iterate(1.25);
  acts = bus.sent_on<fhmsg::actuation_t>("ACTUATION");
  ASSERT_EQ(acts.size(), 2u);
  EXPECT_EQ(acts[1].thrust, 0);
}

TEST(HelmOnMockBus, DeployIsAcknowledgedAndTheDecisionPointsAtTheWaypoint) {
  Henry h;
  MockBus bus("henry");
  auto helm = HelmApp::info().make(h.m, h.v);
  helm->attach(bus);
  fhmsg::nav_t n{};
  n.name = "henry";
  n.heading = 90;
  bus.set_time(0.5);
  ASSERT_TRUE(bus.inject("NAV", n));
  helm->iterate(0.5);
  EXPECT_EQ(bus.sent_on<fhmsg::helm_state_t>("HELM_STATE").back().mode, "INACTIVE");

  fhmsg::command_t c{};
  c.mission_id = "mock-1";
  c.target = "henry";
  c.verb = "DEPLOY";
  c.sequence = 7;
  c.sender = "test";
  ASSERT_TRUE(bus.inject("COMMAND", c));
  const auto acks = bus.sent_on<fhmsg::command_ack_t>("COMMAND_ACK");
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_TRUE(acks[0].accepted);
  EXPECT_EQ(acks[0].sequence, 7);
  bus.set_time(2.0);  // past the helm's startup_delay (1 s after its first iteration)
  n.utime = clock::to_utime(2.0);
  ASSERT_TRUE(bus.inject("NAV", n));
  helm->iterate(2.0);
  const auto desired = bus.sent_on<fhmsg::desired_t>("DESIRED");
  ASSERT_FALSE(desired.empty());
  EXPECT_FALSE(desired.back().allstop);
  EXPECT_NEAR(desired.back().heading, 0.0, 3.0);  // (0, 100) is due north
  EXPECT_NEAR(desired.back().speed, 2.0, 0.1);
  EXPECT_EQ(bus.sent_on<fhmsg::helm_state_t>("HELM_STATE").back().mode, "ACTIVE:SURVEYING");
}

}  // namespace
}  // namespace forehand::vehicles
