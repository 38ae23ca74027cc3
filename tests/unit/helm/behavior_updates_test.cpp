// POKE (MOOS updates): a behavior's parameter changed while the helm runs, checked exactly as the
// mission file is, applied all or none, acknowledged with what changed or why not; the behavior
// keeps its state (a waypoint its progress unless its points change). And the sim's RESET.
#include <fhmsg/command_ack_t.hpp>
#include <fhmsg/command_t.hpp>
#include <fhmsg/desired_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <gtest/gtest.h>

#include "clock/clock.hpp"
#include "marine/sim_reset.hpp"
#include "mission/mission.hpp"
#include "unit/support/mock_bus.hpp"
#include "vehicles/helm/helm_app.hpp"
#include "vehicles/sim/sim_app.hpp"

namespace forehand::vehicles {
namespace {

using test_support::MockBus;

const char* const kMission = R"(name: poke
id: poke-1
vessels:
  - name: henry
    port: 7601
    start: {x: 0, y: 0, heading: 90, speed: 0}
    helm:
      start_deployed: true
      startup_delay: 0
      domain: {course_step: 1, speed_max: 4, speed_step: 0.1}
      behaviors:
        - {type: constant_heading, name: const_hdg, mode: SURVEYING, heading: 90}
        - {type: constant_speed, name: const_spd, mode: SURVEYING, speed: 2, peakwidth: 0}
  - name: ida
    port: 7602
    start: {x: 0, y: 0, heading: 0, speed: 0}
    helm:
      start_deployed: true
      startup_delay: 0
      behaviors:
        - {type: waypoint, name: route, mode: SURVEYING, points: [[0, 10], [0, 100]], speed: 2, capture_radius: 3}
)";

struct Vessel {
  explicit Vessel(const std::string& name) : bus(name) {
    app = HelmApp::info().make(m, *m.find(name));
    helm = dynamic_cast<HelmApp*>(app.get());
    app->attach(bus);
  }
  // One helm iteration at t with ownship at (x, y); returns the decision.
  fhmsg::desired_t step(double t, double x = 0, double y = 0) {
    bus.set_time(t);
    fhmsg::nav_t n{};
    n.utime = clock::to_utime(t);
    n.x = x;
    n.y = y;
    EXPECT_TRUE(bus.inject("NAV", n));
    bus.clear_sent();
    helm->iterate(t);
    return bus.sent_on<fhmsg::desired_t>("DESIRED").back();
  }
  fhmsg::command_ack_t command(const std::string& verb, std::vector<std::string> args) {
    fhmsg::command_t c{};
    c.mission_id = "poke-1";
    c.target = bus.community();
    c.verb = verb;
    c.sequence = 7;
    c.args = std::move(args);
    c.num_args = static_cast<int32_t>(c.args.size());
    bus.clear_sent();
    EXPECT_TRUE(bus.inject("COMMAND", c));
    const auto acks = bus.sent_on<fhmsg::command_ack_t>("COMMAND_ACK");
    EXPECT_EQ(acks.size(), 1u);
    return acks.empty() ? fhmsg::command_ack_t{} : acks.back();
  }
  mission::Mission m = mission::parse_mission(kMission, "poke.yaml");
  MockBus bus;
  std::unique_ptr<app::App> app;
  HelmApp* helm = nullptr;
};

TEST(BehaviorUpdates, APokedHeadingSteersTheNewHeadingAndTheAckSaysWhatChanged) {
  Vessel henry("henry");
  EXPECT_NEAR(henry.step(1).heading, 90, 1e-9);
  const auto ack = henry.command("POKE", {"helm.behaviors.const_hdg.heading=180"});
  EXPECT_TRUE(ack.accepted);
  EXPECT_EQ(ack.app, "helm");
  EXPECT_EQ(ack.sequence, 7);
  EXPECT_EQ(ack.detail, "const_hdg.heading: 90 -> 180");
  EXPECT_NEAR(henry.step(2).heading, 180, 1e-9);
  EXPECT_NEAR(henry.step(2).speed, 2, 1e-9);
  // A key the entry did not set: its default was in force.
  const auto pw = henry.command("POKE", {"helm.behaviors.const_hdg.peakwidth=20", "helm.behaviors.const_spd.speed=1.5"});
  EXPECT_TRUE(pw.accepted) << pw.detail;
  EXPECT_EQ(pw.detail, "const_hdg.peakwidth: (default) -> 20; const_spd.speed: 2 -> 1.5");
  EXPECT_NEAR(henry.step(3).speed, 1.5, 1e-9);
}

TEST(BehaviorUpdates, ABadUpdateIsRefusedAsAWholeWithTheMissionFilesReason) {
  Vessel henry("henry");
  const auto refused = [&](std::vector<std::string> args, const std::string& reason) {
    const auto ack = henry.command("POKE", std::move(args));
    EXPECT_FALSE(ack.accepted);
    EXPECT_NE(ack.detail.find(reason), std::string::npos) << ack.detail;
  };
  // One good update and one out of range: neither is applied.
  refused({"helm.behaviors.const_spd.speed=3", "helm.behaviors.const_hdg.heading=400"}, "heading");
  refused({"helm.behaviors.const_hdg.heading=north"}, "heading");
  refused({"helm.behaviors.const_hdg.heading=.nan"}, "heading");
  refused({"helm.behaviors.const_hdg.bogus=1"}, "bogus");
  refused({"helm.behaviors.nope.heading=1"}, "no behavior 'nope' in this helm; allowed: const_hdg, const_spd");
  refused({"helm.behaviors.const_hdg.type=waypoint"}, "cannot change while it runs");
  refused({"helm.behaviors.const_hdg.name=other"}, "cannot change while it runs");
  refused({"sim.speed=3"}, "only the helm's behaviors take live updates");
  refused({"helm.behaviors.const_hdg.heading"}, "expected helm.behaviors.NAME.KEY=VALUE");
  refused({"helm.behaviors.const_hdg.heading=[1, 2"}, "not YAML");
  refused({}, "nothing to update");
  // The error names the key, not a line of a file the poker never saw.
  const auto ack = henry.command("POKE", {"helm.behaviors.const_hdg.heading=400"});
  EXPECT_EQ(ack.detail.rfind("vessels[0].helm.behaviors[0].heading", 0), 0u) << ack.detail;
  EXPECT_NEAR(henry.step(1).heading, 90, 1e-9);
  EXPECT_NEAR(henry.step(1).speed, 2, 1e-9);
  // An unknown verb says which there are.
  const auto unknown = henry.command("JUMP", {});
  EXPECT_FALSE(unknown.accepted);
  EXPECT_NE(unknown.detail.find("allowed: DEPLOY, RETURN, STATION, ALLSTOP, POKE, RESET"), std::string::npos);
}

TEST(BehaviorUpdates, AWaypointKeepsItsProgressUnlessItsPointsChange) {
  Vessel ida("ida");
  ida.step(1, 0, 0);
  ida.step(2, 0, 9);  // inside the capture radius of (0, 10): now heading for (0, 100)
  EXPECT_NEAR(ida.step(3, 0, 20).heading, 0, 1.0);
  ASSERT_TRUE(ida.command("POKE", {"helm.behaviors.route.speed=1"}).accepted);
  auto d = ida.step(4, 5, 20);  // still the second point: north-west-ish from (5, 20) to (0, 100)
  EXPECT_GT(d.heading, 350);
  EXPECT_NEAR(d.speed, 1, 1e-9);
  // New points: the route starts again at its first, (50, 20), due east.
  ASSERT_TRUE(ida.command("POKE", {"helm.behaviors.route.points=[[50, 20], [0, 0]]"}).accepted);
  EXPECT_NEAR(ida.step(5, 5, 20).heading, 90, 1.0);
}

TEST(SimReset, PutsTheVesselAtThePoseAndKeepsWhatIsNotGiven) {
  marine::SimState s{1, 2, 30, 1.5};
  const auto r = marine::reset_state(s, {"x=10", "heading=-90"});
  EXPECT_EQ(r.x, 10);
  EXPECT_EQ(r.y, 2);
  EXPECT_EQ(r.heading, 270);
  EXPECT_EQ(r.speed, 1.5);
  const auto moos = marine::reset_state(s, {"x=0, y=-20,heading=180 ,speed=0"});  // USM_RESET's own form
  EXPECT_EQ(moos.y, -20);
  EXPECT_EQ(moos.speed, 0);
  const auto bad = [&](std::vector<std::string> f, const std::string& reason) {
    try {
      marine::reset_state(s, f);
      ADD_FAILURE() << "accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  };
  bad({"z=1"}, "unknown reset field 'z'; allowed: x, y, heading, speed");
  bad({"x=nan"}, "x='nan' is not a finite number");
  bad({"x=1e999"}, "not a finite number");
  bad({"x=3m"}, "not a finite number");
  bad({"speed=-1"}, "speed must be >= 0");
  bad({"x=1", "x=2"}, "x given twice");
  bad({"x"}, "expected x=VALUE");
  bad({}, "nothing to reset");
}

TEST(SimReset, TheSimAnswersResetAndTheHelmStaysQuiet) {
  mission::Mission m = mission::parse_mission(kMission, "poke.yaml");
  MockBus bus("henry");
  auto sim = SimApp::info().make(m, *m.find("henry"));
  auto helm = HelmApp::info().make(m, *m.find("henry"));
  sim->attach(bus);
  helm->attach(bus);
  bus.set_time(1);
  sim->iterate(1);
  fhmsg::command_t c{};
  c.mission_id = "poke-1";
  c.target = "henry";
  c.verb = "RESET";
  c.args = {"x=40", "y=-20", "heading=180", "speed=0"};
  c.num_args = 4;
  bus.clear_sent();
  ASSERT_TRUE(bus.inject("COMMAND", c));
  const auto acks = bus.sent_on<fhmsg::command_ack_t>("COMMAND_ACK");
  ASSERT_EQ(acks.size(), 1u);  // the sim's; the helm does not answer RESET
  EXPECT_EQ(acks[0].app, "sim");
  EXPECT_TRUE(acks[0].accepted);
  EXPECT_EQ(acks[0].detail, "reset from x=0.00 y=0.00 heading=90.0 speed=0.00 to x=40.00 y=-20.00 heading=180.0 speed=0.00");
  sim->iterate(1.1);
  const auto nav = bus.sent_on<fhmsg::nav_t>("NAV").back();
  EXPECT_NEAR(nav.x, 40, 1e-9);
  EXPECT_NEAR(nav.y, -20, 1e-9);
  EXPECT_NEAR(nav.heading, 180, 1e-9);
  // Another mission's RESET: nobody answers.
  c.mission_id = "other";
  bus.clear_sent();
  ASSERT_TRUE(bus.inject("COMMAND", c));
  EXPECT_TRUE(bus.sent_on<fhmsg::command_ack_t>("COMMAND_ACK").empty());
}

}  // namespace
}  // namespace forehand::vehicles
