// The behavior set as one registry, the new MOOS behaviors (constant_heading, constant_speed,
// timer) against hand-computed objectives, and `duration` on every behavior.
#include <fhmsg/command_t.hpp>
#include <fhmsg/desired_t.hpp>
#include <fhmsg/helm_state_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <gtest/gtest.h>

#include <sstream>

#include "host/inprocess_host.hpp"
#include "mission/config_error.hpp"
#include "mission/mission.hpp"
#include "unit/support/bus_watch.hpp"
#include "vehicles/helm/behaviors/constant_heading.hpp"
#include "vehicles/helm/behaviors/loiter.hpp"
#include "vehicles/helm/behaviors/op_region.hpp"
#include "vehicles/helm/behaviors/registry.hpp"
#include "vehicles/helm/behaviors/timer.hpp"
#include "vehicles/helm/helm_app.hpp"
#include "vehicles/pid/pid_app.hpp"
#include "vehicles/sim/sim_app.hpp"

namespace forehand::vehicles {
namespace {

TEST(BehaviorRegistry, EveryKindsExampleIsAValidEntryAndTheTypeListIsTheRegistrys) {
  std::ostringstream os;
  os << "name: ex\nvessels:\n  - name: v\n    port: 9001\n    helm:\n      behaviors:\n";
  print_behavior_examples(os, 8);
  const mission::Mission m = mission::parse_mission(os.str(), "ex.yaml");
  const HelmBehaviors b = make_behaviors(m.vessels[0].helm["behaviors"], m, m.vessels[0], "vessels[0].helm.behaviors");
  EXPECT_EQ(b.fixed.size() + b.templates.size(), behavior_kinds().size()) << os.str();
  std::vector<std::string> types;
  for (const auto* k : behavior_kinds()) types.push_back(k->type);
  EXPECT_EQ(behavior_types(), types);
  EXPECT_NE(std::find(types.begin(), types.end(), "constant_heading"), types.end());
}

TEST(BehaviorRegistry, AnUnknownTypeNamesEveryKindAllowed) {
  const char* yaml = "name: ex\nvessels:\n  - name: v\n    port: 9001\n    helm:\n      behaviors:\n        - {type: loiterz, name: l}\n";
  const mission::Mission m = mission::parse_mission(yaml, "ex.yaml");
  try {
    make_behaviors(m.vessels[0].helm["behaviors"], m, m.vessels[0], "vessels[0].helm.behaviors");
    FAIL() << "an unknown type was accepted";
  } catch (const mission::ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("vessels[0].helm.behaviors[0].type: unknown behavior type 'loiterz'"), std::string::npos) << msg;
    for (const auto* k : behavior_kinds()) EXPECT_NE(msg.find(k->type), std::string::npos) << msg;
  }
}

TEST(BehaviorRegistry, ATimerWithoutADurationIsRefusedAtItsEntry) {
  const char* yaml = "name: ex\nvessels:\n  - name: v\n    port: 9001\n    helm:\n      behaviors:\n        - {type: timer, name: t}\n";
  const mission::Mission m = mission::parse_mission(yaml, "ex.yaml");
  try {
    make_behaviors(m.vessels[0].helm["behaviors"], m, m.vessels[0], "vessels[0].helm.behaviors");
    FAIL() << "a timer without a duration was accepted";
  } catch (const mission::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("a timer needs a duration > 0"), std::string::npos) << e.what();
  }
}

// The ZAIC peak by hand: f = 100 - 25 d / 10 on the peak (d <= 10), then linear from 75 at d = 10
// to 0 at d = 180, and 0 beyond (course distance d wraps at 360).
double heading_utility(double d) {
  if (d <= 10) return 100 - 25 * d / 10;
  if (d <= 180) return 75 * (180 - d) / 170;
  return 0;
}

TEST(ConstantHeading, ObjectiveIsTheHandComputedPeakOverCourseAndFlatOverSpeed) {
  ConstantHeadingConfig c;
  c.common.name = "h";
  c.heading = 350;
  ConstantHeadingBehavior b(c);
  ivp::Domain domain;
  HelmContext ctx;
  ctx.domain = &domain;
  const auto f = b.run(ctx);
  ASSERT_TRUE(f);
  ASSERT_TRUE(f->separable());
  const ivp::Grid g = f->grid();
  for (int ci : {350, 355, 0, 5, 10, 90, 170, 180, 260}) {
    const double course = domain.course.value(ci);
    const double d = std::min(std::abs(course - 350), 360 - std::abs(course - 350));
    EXPECT_NEAR(g(ci, 0), heading_utility(d), 1e-9) << "course " << course;
    EXPECT_NEAR(g(ci, domain.speed.n - 1), g(ci, 0), 1e-12);
  }
}

TEST(ConstantSpeed, ObjectiveIsTheHandComputedPeakOverSpeedAndFlatOverCourse) {
  ConstantSpeedConfig c;
  c.common.name = "s";
  c.speed = 1.0;
  c.shape = {0.2, 0.5, 10};
  ConstantSpeedBehavior b(c);
  ivp::Domain domain;
  HelmContext ctx;
  ctx.domain = &domain;
  const auto f = b.run(ctx);
  ASSERT_TRUE(f);
  const ivp::Grid g = f->grid();
  for (int si = 0; si < domain.speed.n; ++si) {
    const double d = std::abs(domain.speed.value(si) - 1.0);
    const double want = d <= 0.2 ? 100 - 10 * d / 0.2 : d <= 0.7 ? 90 * (0.7 - d) / 0.5 : 0;
    EXPECT_NEAR(g(0, si), want, 1e-9) << "speed " << domain.speed.value(si);
    EXPECT_NEAR(g(200, si), g(0, si), 1e-12);
  }
}

// A heading step the MOOS way without flags: hold 90 for 40 s at priority 200, then the lower
// priority 180 takes over when the first one's duration is over; a timer returns home at 70 s.
const char* const kStep = R"(name: step
id: step
vessels:
  - name: henry
    port: 7601
    start: {x: 0, y: 0, heading: 90, speed: 0}
    helm:
      behaviors:
        - {type: constant_heading, name: east, mode: SURVEYING, heading: 90, pwt: 200, duration: 40}
        - {type: constant_heading, name: south, mode: SURVEYING, heading: 180, pwt: 100}
        - {type: constant_speed, name: cruise, mode: SURVEYING, speed: 2}
        - {type: timer, name: clock, mode: SURVEYING, duration: 70, on_complete: RETURN}
        - {type: return, name: home, mode: RETURNING, speed: 2}
)";

struct Desired {
  std::vector<fhmsg::desired_t> all;
  std::vector<fhmsg::helm_state_t> states;
  void on(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::desired_t* m) { all.push_back(*m); }
  void on_state(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::helm_state_t* m) { states.push_back(*m); }
};

TEST(BehaviorDuration, EndsABehaviorAfterItsSecondsAndATimerFiresItsOnComplete) {
  const mission::Mission m = mission::parse_mission(kStep, "step.yaml");
  const mission::VesselSpec& v = m.vessels[0];
  host::InProcessHost host;
  host.add_community("henry");
  host.add_app("henry", SimApp::info().make(m, v));
  host.add_app("henry", PidApp::info().make(m, v));
  host.add_app("henry", HelmApp::info().make(m, v));
  Desired rec;
  test_support::watch(host.bus("henry"), "DESIRED", &Desired::on, &rec);
  test_support::watch(host.bus("henry"), "HELM_STATE", &Desired::on_state, &rec);
  host.run(1.0);
  fhmsg::command_t c{};
  c.mission_id = "step";
  c.target = "henry";
  c.verb = "DEPLOY";
  c.sender = "test";
  host.bus("henry").publish("COMMAND", c);
  host.drain();
  const double deployed = host.now();
  host.run(deployed + 39);
  EXPECT_NEAR(rec.all.back().heading, 90, 1.0);
  EXPECT_NEAR(rec.all.back().speed, 2, 0.11);
  host.run(deployed + 45);
  EXPECT_NEAR(rec.all.back().heading, 180, 1.0);
  EXPECT_EQ(rec.states.back().mode, "ACTIVE:SURVEYING");
  host.run(deployed + 69);
  EXPECT_EQ(rec.states.back().mode, "ACTIVE:SURVEYING");
  host.run(deployed + 72);
  EXPECT_EQ(rec.states.back().mode, "ACTIVE:RETURNING");
}

}  // namespace
}  // namespace forehand::vehicles

namespace forehand::vehicles {
namespace {

const std::vector<geom::Vec2> kSquare{{0, 0}, {100, 0}, {100, 100}, {0, 100}};  // counter-clockwise

TEST(Loiter, GoesRoundClockwiseOrNotFromTheNearestVertex) {
  LoiterConfig c;
  c.common.name = "l";
  c.polygon = kSquare;
  LoiterBehavior cw(c);
  const std::vector<geom::Vec2> want_cw{{0, 100}, {100, 100}, {100, 0}, {0, 0}};
  EXPECT_EQ(cw.ring(), want_cw);
  c.clockwise = false;
  LoiterBehavior ccw(c);
  EXPECT_EQ(ccw.ring(), kSquare);
  ivp::Domain domain;
  HelmContext ctx;
  ctx.domain = &domain;
  ctx.pos = {130, 110};  // nearest vertex (100, 100); clockwise the next after it is (100, 0)
  ASSERT_TRUE(cw.run(ctx));
  EXPECT_EQ(*cw.goal(), geom::Vec2(100, 100));
  EXPECT_DOUBLE_EQ(cw.distance_outside({130, 100}), 30.0);
  EXPECT_DOUBLE_EQ(cw.distance_outside({50, 50}), 0.0);
}

TEST(Loiter, ANonConvexPolygonIsRefused) {
  LoiterConfig c;
  c.common.name = "l";
  c.polygon = {{0, 0}, {100, 0}, {50, 20}, {100, 100}, {0, 100}};
  EXPECT_THROW(LoiterBehavior{c}, std::invalid_argument);
}

TEST(OpRegion, LeavingTheRegionAfterEnteringItIsAnErrorNamingWhereAndHowFar) {
  OpRegionConfig c;
  c.common.name = "op";
  c.polygon = kSquare;
  c.margin = 5;
  OpRegionBehavior b(c);
  ivp::Domain domain;
  HelmContext ctx;
  ctx.domain = &domain;
  ctx.pos = {-50, 50};  // outside, never entered: not enforced yet
  EXPECT_FALSE(b.run(ctx));
  EXPECT_TRUE(b.error().empty());
  ctx.pos = {50, 50};
  b.run(ctx);
  ctx.pos = {103, 50};  // within the margin
  b.run(ctx);
  EXPECT_TRUE(b.error().empty());
  ctx.pos = {110, 50};
  b.run(ctx);
  EXPECT_EQ(b.error(), "left the operating region at (110.0, 50.0), 10.0 m outside");
  ctx.pos = {50, 50};  // back inside: the all-stop holds
  b.run(ctx);
  EXPECT_FALSE(b.error().empty());
  b.on_idle();  // all-stopped (the helm leaves the mode), then deployed again
  b.run(ctx);
  EXPECT_TRUE(b.error().empty());
}

TEST(OpRegion, MaxTimeIsAnError) {
  OpRegionConfig c;
  c.common.name = "op";
  c.polygon = kSquare;
  c.max_time = 30;
  OpRegionBehavior b(c);
  ivp::Domain domain;
  HelmContext ctx;
  ctx.domain = &domain;
  ctx.pos = {50, 50};
  ctx.now = 10;
  b.run(ctx);
  ctx.now = 40;
  b.run(ctx);
  EXPECT_TRUE(b.error().empty());
  ctx.now = 40.5;
  b.run(ctx);
  EXPECT_EQ(b.error(), "max_time of 30 s exceeded");
}

// A loiter on the in-process host with the sim and PID: it goes round, stays near the polygon,
// and the op_region around it all-stops the vessel once a smaller region is left.
const char* const kLoiter = R"(name: lo
id: lo
vessels:
  - name: henry
    port: 7601
    start: {x: -60, y: 50, heading: 90, speed: 0}
    helm:
      behaviors:
        - {type: loiter, name: box, mode: SURVEYING, polygon: [[0, 0], [100, 0], [100, 100], [0, 100]], speed: 2}
)";

struct Navs {
  std::vector<fhmsg::nav_t> all;
  void on(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::nav_t* m) { all.push_back(*m); }
};

// henry's apps on a one-community host, deployed at t = 1.
struct Loitering {
  mission::Mission m;
  host::InProcessHost host;
  HelmApp* helm = nullptr;
  Desired rec;
  Navs navs;
  explicit Loitering(const std::string& yaml) : m(mission::parse_mission(yaml, "lo.yaml")) {
    const mission::VesselSpec& v = m.vessels[0];
    host.add_community("henry");
    host.add_app("henry", SimApp::info().make(m, v));
    host.add_app("henry", PidApp::info().make(m, v));
    auto h = HelmApp::info().make(m, v);
    helm = static_cast<HelmApp*>(h.get());
    host.add_app("henry", std::move(h));
    test_support::watch(host.bus("henry"), "HELM_STATE", &Desired::on_state, &rec);
    test_support::watch(host.bus("henry"), "NAV", &Navs::on, &navs);
    host.run(1.0);
    fhmsg::command_t c{};
    c.mission_id = "lo";
    c.target = "henry";
    c.verb = "DEPLOY";
    host.bus("henry").publish("COMMAND", c);
    host.drain();
  }
};

TEST(Loiter, OnTheHostItLapsThePolygonAndStaysNearIt) {
  Loitering lo(kLoiter);
  lo.host.run(500);  // 400 m a lap at 2 m/s, plus the approach
  EXPECT_GE(lo.rec.states.back().laps, 1);
  EXPECT_EQ(lo.rec.states.back().allstop, "clear");
  LoiterConfig c;
  c.common.name = "l";
  c.polygon = kSquare;
  const LoiterBehavior shape(c);
  double worst = 0;
  for (const auto& n : lo.navs.all)
    if (n.utime > 100'000'000) worst = std::max(worst, shape.distance_outside({n.x, n.y}));
  EXPECT_LT(worst, 10.0) << worst;  // the turns at the corners overshoot by about 7 m
  app::Report r;
  lo.helm->report(r);
  bool loitering = false;
  for (const auto& l : r.lines) loitering = loitering || l.find("[loiter] loitering, clockwise") != std::string::npos;
  EXPECT_TRUE(loitering);
}

TEST(OpRegion, OnTheHostLeavingItAllStopsTheVesselWithTheReason) {
  const std::string yaml = std::string(kLoiter) +
                           "        - {type: op_region, name: guard, polygon: [[-100, -100], [50, -100], [50, 200], [-100, 200]]}\n";
  Loitering lo(yaml);
  lo.host.run(300);
  const auto& s = lo.rec.states.back();
  EXPECT_EQ(s.allstop.rfind("BehaviorError: guard: left the operating region at (", 0), 0u) << s.allstop;
  EXPECT_EQ(s.desired_speed, 0);
}

}  // namespace
}  // namespace forehand::vehicles
