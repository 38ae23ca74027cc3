// leg_speeds: the Waypoint behavior's speed per leg (the thesis contacts go out at their drawn
// speed and come back at 1.3 m/s).
#include <gtest/gtest.h>

#include "ivp/objective.hpp"
#include "mission/config_error.hpp"
#include "mission/mission.hpp"
#include "vehicles/helm/behaviors/factory.hpp"
#include "vehicles/helm/behaviors/waypoint.hpp"

namespace forehand::vehicles {
namespace {

HelmBehaviors build(const std::string& behavior) {
  const mission::Mission m = mission::parse_mission(
      "name: x\nvessels:\n  - name: abe\n    port: 7601\n    helm:\n      behaviors:\n        - " + behavior + "\n", "x.yaml");
  return make_behaviors(m.vessels[0].helm["behaviors"], m, m.vessels[0], "vessels[0].helm.behaviors");
}

double chosen_speed(Behavior& b, const HelmContext& ctx) {
  const auto g = b.run(ctx);
  EXPECT_TRUE(g);
  return ivp::solve(*ctx.domain, {{"w", 100, *g}}).speed;
}

TEST(WaypointLegSpeeds, EachLegHasItsOwnSpeed) {
  auto hb = build("{type: waypoint, name: w, points: [[0, -300], [0, 0]], speed: 3, leg_speeds: [3, 1.3], repeat: forever}");
  ASSERT_EQ(hb.fixed.size(), 1u);
  Behavior& b = *hb.fixed[0];
  const ivp::Domain d;
  HelmContext ctx;
  ctx.domain = &d;
  ctx.pos = {0, 0};
  ctx.heading = 180;
  EXPECT_NEAR(chosen_speed(b, ctx), 3, 0.1) << "outbound leg";
  ctx.pos = {0, -299};  // reached the far end: heading home
  EXPECT_NEAR(chosen_speed(b, ctx), 1.3, 0.11) << "return leg";
  EXPECT_NEAR(dynamic_cast<WaypointBehavior&>(b).leg_speed(), 1.3, 1e-12);
}

TEST(WaypointLegSpeeds, OnePerPointOrNone) {
  try {
    build("{type: waypoint, name: w, points: [[0, -300], [0, 0]], speed: 3, leg_speeds: [3]}");
    FAIL() << "one speed for two points was accepted";
  } catch (const mission::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("leg_speeds"), std::string::npos) << e.what();
  }
  EXPECT_THROW(build("{type: waypoint, name: w, points: [[0, 1]], leg_speeds: [-1]}"), mission::ConfigError);
  EXPECT_THROW(build("{type: waypoint, name: w, points: [[0, 1]], leg_speeds: 2}"), mission::ConfigError);
}

}  // namespace
}  // namespace forehand::vehicles
