#include "vehicles/helm/helm_app.hpp"

#include <fhmsg/command_ack_t.hpp>
#include <fhmsg/command_t.hpp>
#include <fhmsg/desired_t.hpp>
#include <fhmsg/helm_goal_t.hpp>
#include <fhmsg/helm_state_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "clock/clock.hpp"
#include "host/inprocess_host.hpp"
#include "mission/mission.hpp"
#include "vehicles/pid/pid_app.hpp"
#include "vehicles/sim/sim_app.hpp"
#include "unit/support/bus_watch.hpp"

namespace forehand::vehicles {
namespace {

// henry runs a short two-point survey (alpha geometry: start (0,-20) heading south), then
// returns home and keeps station. "other" exists so a command can name another vessel.
const char* const kMission = R"(name: harbor
id: harbor-1
vessels:
  - name: henry
    port: 7601
    start: {x: 0, y: -20, heading: 180, speed: 0}
    helm:
      rate: 4
      behaviors:
        - type: waypoint
          name: survey
          mode: SURVEYING
          points: [[0, -50], [30, -50]]
          speed: 2
          capture_radius: 8
          slip_radius: 15
          repeat: 0
          on_complete: RETURN
        - type: return
          name: home
          mode: RETURNING
          speed: 2
          capture_radius: 5
        - type: station_keep
          name: station
          mode: STATION-KEEPING
  - name: other
    port: 7602
)";

// Everything the helm publishes, as seen on henry's bus.
struct Recorder {
  std::vector<fhmsg::command_ack_t> acks;
  std::vector<fhmsg::helm_state_t> states;
  std::vector<fhmsg::desired_t> desired;
  std::vector<fhmsg::nav_t> navs;
  std::vector<fhmsg::helm_goal_t> goals;

  void on_ack(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::command_ack_t* m) { acks.push_back(*m); }
  void on_state(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::helm_state_t* m) { states.push_back(*m); }
  void on_desired(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::desired_t* m) { desired.push_back(*m); }
  void on_nav(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::nav_t* m) { navs.push_back(*m); }
  void on_goal(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::helm_goal_t* m) { goals.push_back(*m); }
};

class HelmAppHost : public ::testing::Test {
 protected:
  // Builds henry's apps from `yaml` on a one-community in-process host.
  void build(const std::string& yaml, bool with_sim, bool with_pid) {
    mission_ = mission::parse_mission(yaml, "harbor.yaml");
    const mission::VesselSpec& v = *mission_.find("henry");
    host_.add_community("henry");
    if (with_sim) host_.add_app("henry", SimApp::info().make(mission_, v));
    if (with_pid) host_.add_app("henry", PidApp::info().make(mission_, v));
    auto helm = HelmApp::info().make(mission_, v);
    helm_ = dynamic_cast<HelmApp*>(helm.get());
    ASSERT_NE(helm_, nullptr);
    host_.add_app("henry", std::move(helm));
    app::Bus& bus = host_.bus("henry");
    test_support::watch(bus, "COMMAND_ACK", &Recorder::on_ack, &rec_);
    test_support::watch(bus, "HELM_STATE", &Recorder::on_state, &rec_);
    test_support::watch(bus, "DESIRED", &Recorder::on_desired, &rec_);
    test_support::watch(bus, "NAV", &Recorder::on_nav, &rec_);
    test_support::watch(bus, "HELM_GOAL", &Recorder::on_goal, &rec_);
  }

  // Publishes a command on henry's bus and delivers it (and any acknowledgement) at once.
  void command(const std::string& verb, const std::string& target = "henry", const std::string& mission_id = "harbor-1") {
    fhmsg::command_t c{};
    c.utime = 0;
    c.mission_id = mission_id;
    c.target = target;
    c.verb = verb;
    c.sequence = ++sequence_;
    c.sender = "helm_app_test";
    host_.bus("henry").publish("COMMAND", c);
    host_.drain();
  }

  // Runs `seconds` more mission time.
  void run_for(double seconds) { host_.run(host_.now() + seconds); }

  const fhmsg::helm_state_t& last_state() const { return rec_.states.back(); }

  mission::Mission mission_;
  host::InProcessHost host_;
  Recorder rec_;
  HelmApp* helm_ = nullptr;
  int64_t sequence_ = 0;
};

TEST_F(HelmAppHost, ParkedAndInactiveBeforeDeploy) {
  build(kMission, true, false);
  host_.run(3.0);
  ASSERT_EQ(rec_.states.size(), 13u);  // 4 Hz over [0, 3]
  ASSERT_EQ(rec_.desired.size(), 13u);
  for (const auto& s : rec_.states) {
    EXPECT_EQ(s.state, "PARK");
    EXPECT_EQ(s.mode, "INACTIVE");
    EXPECT_EQ(s.allstop, "ManualOverride");
    EXPECT_EQ(s.num_active, 0);
  }
  for (const auto& d : rec_.desired) {
    EXPECT_TRUE(d.allstop);
    EXPECT_EQ(d.speed, 0);
  }
  EXPECT_EQ(helm_->mode(), "INACTIVE");
  EXPECT_FALSE(helm_->driving());
}

TEST_F(HelmAppHost, DeployIsAcknowledgedAndStartsTheSurvey) {
  build(kMission, true, false);
  host_.run(2.0);
  command("DEPLOY");
  ASSERT_EQ(rec_.acks.size(), 1u);
  const fhmsg::command_ack_t& ack = rec_.acks[0];
  EXPECT_TRUE(ack.accepted);
  EXPECT_EQ(ack.mode, "ACTIVE:SURVEYING");
  EXPECT_EQ(ack.verb, "DEPLOY");
  EXPECT_EQ(ack.vessel, "henry");
  EXPECT_EQ(ack.mission_id, "harbor-1");
  EXPECT_EQ(ack.sequence, 1);
  EXPECT_EQ(ack.sender, "helm_app_test");
  EXPECT_EQ(ack.utime, clock::to_utime(host_.now()));

  run_for(1.0);
  EXPECT_EQ(last_state().state, "DRIVE");
  EXPECT_EQ(last_state().mode, "ACTIVE:SURVEYING");
  EXPECT_EQ(last_state().allstop, "clear");
  ASSERT_EQ(last_state().num_active, 1);
  EXPECT_EQ(last_state().active[0], "survey");
  EXPECT_FALSE(rec_.desired.back().allstop);
  EXPECT_DOUBLE_EQ(rec_.desired.back().speed, 2.0);
  // The first point (0,-50) is due south of the start (0,-20).
  EXPECT_NEAR(rec_.desired.back().heading, 180.0, 1.0);
}

TEST_F(HelmAppHost, GoalGoesOutOnChangeAndEverySecondForLateSubscribers) {
  // HELM_GOAL is where the helm takes the vessel (the density app's goal): none before any
  // behavior ran, then the survey's next point at once and at least once a mission second, and
  // the same goal repeated while the helm is stopped.
  build(kMission, true, false);
  host_.run(2.0);
  EXPECT_TRUE(rec_.goals.empty());
  command("DEPLOY");
  run_for(5.0);
  ASSERT_FALSE(rec_.goals.empty());
  const auto& first = rec_.goals.front();
  EXPECT_EQ(first.vessel, "henry");
  EXPECT_EQ(first.source, "survey");
  EXPECT_TRUE(first.active);
  EXPECT_DOUBLE_EQ(first.x, 0);
  EXPECT_DOUBLE_EQ(first.y, -50);
  for (size_t i = 1; i < rec_.goals.size(); ++i) {
    const double gap = static_cast<double>(rec_.goals[i].utime - rec_.goals[i - 1].utime) * 1e-6;
    EXPECT_LE(gap, 1.0 + 1e-9) << "goal " << i;
  }
  EXPECT_GE(rec_.goals.size(), 5u);
  EXPECT_LE(rec_.goals.size(), 7u);  // not every iteration (4 Hz): on change and once a second
  command("ALLSTOP");
  const size_t before = rec_.goals.size();
  run_for(3.0);
  EXPECT_GE(rec_.goals.size(), before + 2);
  EXPECT_EQ(rec_.goals.back().source, "survey");  // the last goal, repeated
}

TEST_F(HelmAppHost, CommandOfAnotherMissionIsIgnored) {
  build(kMission, true, false);
  host_.run(1.0);
  command("DEPLOY", "henry", "harbor-2");
  command("DEPLOY", "all", "");
  EXPECT_TRUE(rec_.acks.empty());
  run_for(1.0);
  EXPECT_EQ(last_state().mode, "INACTIVE");
  EXPECT_EQ(last_state().state, "PARK");
}

TEST_F(HelmAppHost, CommandForAnotherVesselIsIgnored) {
  build(kMission, true, false);
  host_.run(1.0);
  command("DEPLOY", "other");
  command("DEPLOY", "henr");
  EXPECT_TRUE(rec_.acks.empty());
  run_for(1.0);
  EXPECT_EQ(last_state().mode, "INACTIVE");

  command("DEPLOY", "all");
  ASSERT_EQ(rec_.acks.size(), 1u);
  EXPECT_TRUE(rec_.acks[0].accepted);
  EXPECT_EQ(rec_.acks[0].mode, "ACTIVE:SURVEYING");
}

TEST_F(HelmAppHost, ReturnStationAllstopSwitchModes) {
  // Without a pid the vessel never leaves home, so return somewhere else: a return leg
  // that is already there completes at once and switches to STATION by itself.
  std::string yaml = kMission;
  yaml.replace(yaml.find("          name: home\n"), 21, "          name: home\n          point: [100, -100]\n");
  build(yaml, true, false);
  host_.run(2.0);
  command("DEPLOY");
  run_for(0.5);
  EXPECT_EQ(last_state().mode, "ACTIVE:SURVEYING");

  command("RETURN");
  ASSERT_EQ(rec_.acks.size(), 2u);
  EXPECT_TRUE(rec_.acks.back().accepted);
  EXPECT_EQ(rec_.acks.back().mode, "ACTIVE:RETURNING");
  run_for(0.5);
  EXPECT_EQ(last_state().mode, "ACTIVE:RETURNING");
  EXPECT_EQ(last_state().state, "DRIVE");

  command("STATION");
  ASSERT_EQ(rec_.acks.size(), 3u);
  EXPECT_TRUE(rec_.acks.back().accepted);
  EXPECT_EQ(rec_.acks.back().mode, "ACTIVE:STATION-KEEPING");
  run_for(0.5);
  EXPECT_EQ(last_state().mode, "ACTIVE:STATION-KEEPING");
  ASSERT_EQ(last_state().num_active, 1);
  EXPECT_EQ(last_state().active[0], "station");

  command("ALLSTOP");
  ASSERT_EQ(rec_.acks.size(), 4u);
  EXPECT_TRUE(rec_.acks.back().accepted);
  EXPECT_EQ(rec_.acks.back().mode, "INACTIVE");
  const size_t desired_before = rec_.desired.size();
  run_for(0.5);
  EXPECT_EQ(last_state().mode, "INACTIVE");
  EXPECT_EQ(last_state().state, "PARK");
  EXPECT_EQ(last_state().allstop, "ManualOverride");
  ASSERT_GT(rec_.desired.size(), desired_before);
  for (size_t i = desired_before; i < rec_.desired.size(); ++i) EXPECT_TRUE(rec_.desired[i].allstop);
  EXPECT_FALSE(helm_->driving());
}

TEST_F(HelmAppHost, UnknownVerbIsRefused) {
  build(kMission, true, false);
  host_.run(1.0);
  command("DEPLOY");
  command("JUMP");
  ASSERT_EQ(rec_.acks.size(), 2u);
  EXPECT_FALSE(rec_.acks[1].accepted);
  EXPECT_EQ(rec_.acks[1].verb, "JUMP");
  EXPECT_EQ(rec_.acks[1].mode, "ACTIVE:SURVEYING");  // unchanged
  run_for(0.5);
  EXPECT_EQ(last_state().mode, "ACTIVE:SURVEYING");
}

TEST_F(HelmAppHost, ApplyReturnsFalseOnlyForUnknownVerbs) {
  build(kMission, false, false);
  EXPECT_TRUE(helm_->apply("STATION"));  // also deploys
  EXPECT_EQ(helm_->mode(), "ACTIVE:STATION-KEEPING");
  EXPECT_TRUE(helm_->apply("RETURN"));
  EXPECT_EQ(helm_->mode(), "ACTIVE:RETURNING");
  EXPECT_TRUE(helm_->apply("DEPLOY"));
  EXPECT_EQ(helm_->mode(), "ACTIVE:SURVEYING");
  EXPECT_FALSE(helm_->apply("deploy"));
  EXPECT_FALSE(helm_->apply(""));
  EXPECT_EQ(helm_->mode(), "ACTIVE:SURVEYING");
  EXPECT_TRUE(helm_->apply("ALLSTOP"));
  EXPECT_EQ(helm_->mode(), "INACTIVE");
}

TEST_F(HelmAppHost, NoDecisionInTheFirstSecond) {
  std::string yaml = kMission;
  yaml.replace(yaml.find("      rate: 4\n"), 14, "      rate: 4\n      start_deployed: true\n");
  build(yaml, true, false);
  host_.run(2.0);
  ASSERT_EQ(rec_.states.size(), 9u);
  EXPECT_EQ(rec_.states[0].mode, "ACTIVE:SURVEYING");
  EXPECT_EQ(rec_.states[0].allstop, "NoNav");  // NAV of t=0 arrives after the helm's t=0 iteration
  for (size_t i = 1; i < 4; ++i) EXPECT_EQ(rec_.states[i].allstop, "Starting") << "t=" << rec_.states[i].utime;
  EXPECT_EQ(rec_.states[4].allstop, "clear");
  for (const auto& d : rec_.desired) {
    if (d.utime < 1'000'000) {
      EXPECT_TRUE(d.allstop) << "t=" << d.utime;
    } else {
      EXPECT_FALSE(d.allstop) << "t=" << d.utime;
    }
  }
  EXPECT_EQ(rec_.desired[4].utime, 1'000'000);
  EXPECT_DOUBLE_EQ(rec_.desired[4].speed, 2.0);
}

TEST_F(HelmAppHost, SurveyCompletionReturnsThenKeepsStation) {
  build(kMission, true, true);
  host_.run(1.0);
  command("DEPLOY");
  // Two 30 m legs and 30 m home at 2 m/s: well inside 300 s.
  size_t first_returning = 0, first_station = 0;
  while (host_.now() < 300 && first_station == 0) {
    run_for(1.0);
    for (size_t i = 1; i < rec_.states.size(); ++i) {
      if (!first_returning && rec_.states[i].mode == "ACTIVE:RETURNING") first_returning = i;
      if (!first_station && rec_.states[i].mode == "ACTIVE:STATION-KEEPING") first_station = i;
    }
  }
  ASSERT_GT(first_returning, 0u) << "the survey never completed";
  ASSERT_GT(first_station, first_returning) << "the return never completed";

  // The iteration that completes the survey applies on_complete before it reports.
  const auto& before = rec_.states[first_returning - 1];
  EXPECT_EQ(before.mode, "ACTIVE:SURVEYING");
  EXPECT_EQ(before.laps, 0);
  EXPECT_EQ(before.waypoints_captured, 1);
  const auto& done = rec_.states[first_returning];
  EXPECT_EQ(done.laps, 1);
  EXPECT_EQ(done.waypoints_captured, 2);
  EXPECT_EQ(done.num_active, 0);  // a completed waypoint behavior contributes nothing
  ASSERT_GT(rec_.states.size(), first_returning + 1);
  const auto& next = rec_.states[first_returning + 1];
  ASSERT_EQ(next.active.size(), 1u);
  EXPECT_EQ(next.active[0], "home");
  EXPECT_EQ(next.allstop, "clear");

  // Home reached: one more waypoint, no more laps (a return leg is not a lap).
  const auto& home = rec_.states[first_station];
  EXPECT_EQ(home.waypoints_captured, 3);
  EXPECT_EQ(home.laps, 1);
  EXPECT_EQ(rec_.states[first_station - 1].mode, "ACTIVE:RETURNING");
  ASSERT_FALSE(rec_.navs.empty());
  const fhmsg::nav_t& at = rec_.navs.back();
  EXPECT_LT(std::hypot(at.x - 0.0, at.y + 20.0), 10.0) << "(" << at.x << ", " << at.y << ")";
  // While surveying the vessel actually went out to the route.
  double deepest = 0;
  for (const auto& n : rec_.navs) deepest = std::min(deepest, n.y);
  EXPECT_LT(deepest, -40.0);
}

}  // namespace
}  // namespace forehand::vehicles
