// The helm's contact tracking and AvdColregs spawning (spec 3.7, 5.8, 7.3), through HelmApp on a
// memq bus: spawn on the alert transition, one instance per contact, group filters, retirement on
// completion and on a dropped contact, and "no safe option" stopping the vessel.
#include <fhmsg/desired_t.hpp>
#include <fhmsg/helm_state_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <memory>
#include <string>

#include "app/lcm_bus.hpp"
#include "app/bus.hpp"
#include "clock/clock.hpp"
#include "colregs/contact_state.hpp"
#include "cpa/cpa.hpp"
#include "geom/angles.hpp"
#include "mission/config_error.hpp"
#include "mission/mission.hpp"
#include "vehicles/helm/helm_app.hpp"

namespace forehand::vehicles {
namespace {

const char* kMission = R"(name: avd
vessels:
  - name: nelson
    port: 7601
    start: {x: 0, y: 0, heading: 0}
    helm:
      start_deployed: true
      startup_delay: 0
      contacts: {contact_max_age: 10}
      behaviors:
        - {type: waypoint, name: transit, mode: SURVEYING, points: [[0, 1000]], speed: 2}
        - {type: avd_colregs, name: avdcol_, mode: SURVEYING, pwt: 300, completed_dist: 70, max_util_cpa_dist: 30,
           min_util_cpa_dist: 10, pwt_inner_dist: 20, pwt_outer_dist: 60, ignore_group: friends}
)";

struct Harness {
  lcm::LCM lcm{"memq://"};
  app::LcmBus bus{lcm, "nelson"};
  mission::Mission m;
  std::unique_ptr<app::App> app;
  HelmApp* helm = nullptr;
  double now = 0;
  fhmsg::helm_state_t state;
  fhmsg::desired_t desired;

  explicit Harness(const std::string& text = kMission) : m(mission::parse_mission(text, "avd.yaml")) {
    app = HelmApp::info().make(m, m.vessels[0]);
    helm = dynamic_cast<HelmApp*>(app.get());
    app->attach(bus);
    bus.set_clock([this] { return now; });
    bus.subscribe<fhmsg::helm_state_t>("HELM_STATE", [this](const fhmsg::helm_state_t& s) { state = s; });
    bus.subscribe<fhmsg::desired_t>("DESIRED", [this](const fhmsg::desired_t& d) { desired = d; });
  }
  void nav(double x, double y, double heading, double speed) {
    fhmsg::nav_t n;
    n.utime = clock::to_utime(now);
    n.name = "nelson";
    n.x = x;
    n.y = y;
    n.heading = heading;
    n.speed = speed;
    bus.publish("NAV", n);
  }
  void contact(const std::string& name, const std::string& group, double x, double y, double heading, double speed) {
    fhmsg::node_report_t r;
    r.utime = clock::to_utime(now);
    r.name = name;
    r.group = group;
    r.x = x;
    r.y = y;
    r.heading = heading;
    r.speed = speed;
    bus.publish("NODE_REPORT", r);
  }
  void step(double dt = 0.25) {
    drain();
    app->iterate(now);
    drain();
    now += dt;
  }
  void drain() {
    while (lcm.handleTimeout(0) > 0) {
    }
  }
  bool has(const std::string& name) const {
    const auto names = helm->behavior_names();
    return std::find(names.begin(), names.end(), name) != names.end();
  }
};

TEST(HelmAvdColregs, SpawnsOneInstancePerAlertedContact) {
  Harness h;
  h.nav(0, 0, 0, 2);
  h.contact("abe", "contacts", 0, 200, 180, 2);  // head-on, far
  h.step();
  EXPECT_FALSE(h.has("avdcol_abe")) << "spawned outside the alert ranges";
  h.contact("abe", "contacts", 0, 65, 180, 2);  // inside cpa_range 70 on a collision course
  h.step();
  EXPECT_TRUE(h.has("avdcol_abe"));
  h.contact("abe", "contacts", 0, 50, 180, 2);
  h.contact("ben", "contacts", 40, 20, 270, 1);
  h.step();
  const auto names = h.helm->behavior_names();
  EXPECT_EQ(std::count(names.begin(), names.end(), "avdcol_abe"), 1) << "a second instance for the same contact";
  EXPECT_TRUE(h.has("avdcol_ben"));
  EXPECT_NE(std::find(h.state.active.begin(), h.state.active.end(), "avdcol_abe"), h.state.active.end());
}

TEST(HelmAvdColregs, IgnoredGroupsAndOwnReportsNeverSpawn) {
  Harness h;
  h.nav(0, 0, 0, 2);
  h.contact("pal", "friends", 0, 30, 180, 2);
  h.contact("nelson", "own", 0, 5, 0, 2);  // our own report looped back
  h.step();
  EXPECT_EQ(h.helm->behavior_names().size(), 1u);
  EXPECT_EQ(h.helm->contacts().reports().count("nelson"), 0u);
}

TEST(HelmAvdColregs, RetiresOnCompletionAndOnADroppedContact) {
  Harness h;
  h.nav(0, 0, 0, 2);
  h.contact("abe", "contacts", 0, 50, 180, 2);
  h.contact("ben", "contacts", 30, 30, 270, 1);
  h.step();
  ASSERT_TRUE(h.has("avdcol_abe"));
  ASSERT_TRUE(h.has("avdcol_ben"));
  // abe opens past 1.1 x completed_dist (77 m): its instance completes and is removed.
  h.contact("abe", "contacts", 0, -80, 180, 2);
  h.step();
  EXPECT_FALSE(h.has("avdcol_abe"));
  EXPECT_TRUE(h.has("avdcol_ben"));
  // ben falls silent: dropped after contact_max_age (10 s), and its instance with it.
  for (int i = 0; i < 50; ++i) {
    h.nav(0, 0, 0, 2);
    h.contact("abe", "contacts", 0, -80, 180, 2);
    h.step();
  }
  EXPECT_FALSE(h.has("avdcol_ben"));
  EXPECT_EQ(h.helm->contacts().reports().count("ben"), 0u);
  // abe comes back into range: spawned again.
  h.contact("abe", "contacts", 0, 40, 180, 2);
  h.step();
  EXPECT_TRUE(h.has("avdcol_abe"));
}

TEST(HelmAvdColregs, NoSafeOptionStopsTheVessel) {
  Harness h;
  h.nav(0, 0, 0, 2);
  h.contact("abe", "contacts", 0, 12, 180, 20);  // on us within a second, whatever we do
  h.step();
  EXPECT_TRUE(h.desired.allstop);
  EXPECT_EQ(h.state.allstop.rfind("BehaviorError: avdcol_abe: no safe option", 0), 0u) << h.state.allstop;
}

TEST(HelmAvdColregs, TwoObligationsGiveOneStarboardManoeuvreThatKeepsClearOfBoth) {
  // abe head-on and ben crossing from starboard: each instance's constraints (no port alteration,
  // CPA >= min_util) hold together in the solver, so the decision is one alteration to starboard
  // that is safe from both, not a weighted compromise between two pulls.
  Harness h;
  for (int i = 0; i < 8; ++i) {
    h.nav(0, 0, 0, 2);
    h.contact("abe", "contacts", 0, 55, 180, 2);
    h.contact("ben", "contacts", 45, 35, 270, 2);
    h.step();
  }
  ASSERT_TRUE(h.has("avdcol_abe"));
  ASSERT_TRUE(h.has("avdcol_ben"));
  ASSERT_FALSE(h.desired.allstop) << h.state.allstop;
  const double turn = geom::angle180(h.desired.heading);
  EXPECT_GT(turn, 5) << "desired heading " << h.desired.heading;
  for (const cpa::Track& cn : {cpa::Track{{0, 55}, 180, 2}, cpa::Track{{45, 35}, 270, 2}}) {
    const cpa::CpaEngine e({0, 0}, cn);
    EXPECT_GE(e.cpa_distance(h.desired.heading, h.desired.speed, colregs::kCpaHorizon), 10)
        << "desired " << h.desired.heading << " at " << h.desired.speed;
  }
}

TEST(HelmAvdColregs, AppcastListsTheConstraintsADecisionHadToDrop) {
  // A head-on contact 25 m ahead: no option passes it at max_util_cpa_dist (30 m, the ample
  // margin) any more, but turning away keeps min_util (10 m). The solver drops the ample margin
  // only, and the appcast says so.
  Harness h;
  for (int i = 0; i < 2; ++i) {
    h.nav(0, 0, 0, 2);
    h.contact("abe", "contacts", 0, 25, 180, 2);
    h.step();
  }
  ASSERT_TRUE(h.has("avdcol_abe"));
  ASSERT_FALSE(h.desired.allstop) << h.state.allstop;
  app::Report r;
  h.helm->report(r);
  std::vector<std::string> relaxed;
  for (const auto& line : r.lines) {
    if (line.rfind("relaxed: ", 0) == 0) relaxed.push_back(line);
  }
  ASSERT_EQ(relaxed.size(), 1u);
  EXPECT_EQ(relaxed[0], "relaxed: avdcol_abe: CPA >= 30.0 m");
  EXPECT_GE(cpa::CpaEngine({0, 0}, cpa::Track{{0, 25}, 180, 2}).cpa_distance(h.desired.heading, h.desired.speed, 120), 10);
}

TEST(HelmAvdColregs, TemplateParametersAreValidated) {
  const std::string bad = std::string(kMission).replace(std::string(kMission).find("pwt_inner_dist: 20"), 18,
                                                        "pwt_inner_dist: 90");
  try {
    Harness h(bad);
    FAIL() << "pwt_inner_dist > pwt_outer_dist was accepted";
  } catch (const mission::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("pwt_inner_dist"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("vessels[0].helm.behaviors[1]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace forehand::vehicles
