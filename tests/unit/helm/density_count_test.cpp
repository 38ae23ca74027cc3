#include "vehicles/helm/behaviors/density_count.hpp"

#include <fhmsg/density_t.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mission/mission.hpp"
#include "vehicles/helm/behaviors/factory.hpp"

namespace forehand::vehicles {
namespace {

const std::vector<geom::Vec2> kLane{{60, 90}, {110, 90}, {110, -270}, {60, -270}};

DensityCountConfig batch6() {
  DensityCountConfig c;
  c.common.type = "density_count";
  c.common.name = "density_count";
  c.common.pwt = 200;
  c.polygon = kLane;
  c.transition_distance = 70;
  c.transition_period = 120;
  c.transit_speed = 2;  // activation 240 m before the lane
  return c;
}

// A DENSITY for nelson heading for `goal`: slow speeds meet two contacts, fast ones none.
fhmsg::density_t table(geom::Vec2 goal) {
  fhmsg::density_t d{};
  d.vessel = "nelson";
  d.goal_x = goal.x();
  d.goal_y = goal.y();
  for (int j = 1; j <= 50; ++j) {
    d.speeds.push_back(j * 0.1);
    const int peak = j <= 25 ? 2 : 0;
    d.peak.push_back(peak);
    d.utility.push_back(100 - 20 * peak);
  }
  d.num_speeds = 50;
  return d;
}

struct Drive {
  ivp::Domain domain;
  HelmContext ctx;
  fhmsg::density_t density;
  explicit Drive(geom::Vec2 goal) : density(table(goal)) {
    ctx.domain = &domain;
    ctx.density = &density;
    ctx.density_age = 0.2;
  }
};

TEST(DensityCountBehavior, ActivatesAndTransitionsAtTheConfiguredDistancesWithinOneHelmStep) {
  // nelson's outbound leg at 2 m/s, helm at 4 Hz: 0.5 m per helm step.
  DensityCountBehavior b(batch6());
  Drive drive({420, -75});
  const double dt = 0.25, v = 2;
  std::optional<double> on_at, off_at;
  for (double x = -250; x < 60; x += v * dt) {
    drive.ctx.pos = {x, -75};
    const bool planned = b.run(drive.ctx).has_value();
    EXPECT_EQ(planned, b.phase() == DensityCountBehavior::Phase::planned);
    const double edge = 60 - x;  // distance to the lane along the goal ray
    if (planned && !on_at) on_at = edge;
    if (!planned && on_at && !off_at) off_at = edge;
  }
  ASSERT_TRUE(on_at && off_at);
  EXPECT_LE(*on_at, 240.0);
  EXPECT_GE(*on_at, 240.0 - v * dt);
  EXPECT_LE(*off_at, 70.0);
  EXPECT_GE(*off_at, 70.0 - v * dt);
  EXPECT_EQ(b.phase(), DensityCountBehavior::Phase::past_transition);
}

TEST(DensityCountBehavior, ReturnLegStartsOverWithItsOwnPoints) {
  DensityCountBehavior b(batch6());
  Drive out({420, -75});
  out.ctx.pos = {0, -75};  // 60 m from the west edge: past the transition point
  EXPECT_FALSE(b.run(out.ctx));
  EXPECT_EQ(b.phase(), DensityCountBehavior::Phase::past_transition);
  Drive back({-250, -75});
  back.ctx.pos = {300, -75};  // 190 m from the east edge: between 240 and 70
  ASSERT_TRUE(b.run(back.ctx));
  EXPECT_EQ(b.phase(), DensityCountBehavior::Phase::planned);
  ASSERT_TRUE(b.distance_to_lane());
  EXPECT_NEAR(*b.distance_to_lane(), 190, 1e-9);
}

TEST(DensityCountBehavior, SpeedOnlyObjectiveFromTheTable) {
  DensityCountBehavior b(batch6());
  Drive drive({420, -75});
  drive.ctx.pos = {-100, -75};  // 160 m before the lane
  const auto of = b.run(drive.ctx);
  ASSERT_TRUE(of);
  EXPECT_TRUE(of->separable());
  const auto grid = std::optional<ivp::Grid>(of->grid());
  ASSERT_EQ(grid->rows(), 360);
  ASSERT_EQ(grid->cols(), 26);
  // Constant along course; speeds up to 2.5 m/s meet two contacts (60), faster ones none (100).
  EXPECT_EQ((grid->row(0) - grid->row(200)).abs().maxCoeff(), 0);
  EXPECT_DOUBLE_EQ((*grid)(0, 0), 60);   // speed 0 padded from 0.1
  EXPECT_DOUBLE_EQ((*grid)(0, 10), 60);  // 2.0 m/s
  EXPECT_DOUBLE_EQ((*grid)(0, 15), 100); // 3.0 m/s
  std::vector<std::string> lines;
  b.status(lines);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("planned phase"), std::string::npos) << lines[0];
  const auto vis = b.visuals();
  ASSERT_EQ(vis.size(), 10u);  // lane, activation and transition points, vector, a marker per phase
  EXPECT_EQ(vis[0].label, "lane");
  EXPECT_EQ(vis[0].points, kLane);
  EXPECT_FALSE(vis[1].active);  // past the activation point
  EXPECT_TRUE(vis[2].active);
  EXPECT_NEAR((vis[2].points[0] - geom::Vec2{-10, -75}).norm(), 0, 1e-9);  // 70 m before x = 60
  EXPECT_EQ(vis[3].kind, "vector");
  // The phase as a marker at the lane's first corner: only the current phase's is shown.
  std::vector<std::string> shown;
  for (size_t i = 4; i < vis.size(); ++i) {
    EXPECT_EQ(vis[i].kind, "marker");
    if (vis[i].active) {
      shown.push_back(vis[i].label);
      EXPECT_EQ(vis[i].points.front(), kLane.front());
    } else {
      EXPECT_TRUE(vis[i].points.empty());
    }
  }
  EXPECT_EQ(shown, std::vector<std::string>{"phase: planned phase"});
}

TEST(DensityCountBehavior, IdleAndSaysSoWithoutFreshDensity) {
  DensityCountBehavior b(batch6());
  Drive drive({420, -75});
  drive.ctx.pos = {-100, -75};
  drive.ctx.density = nullptr;
  EXPECT_FALSE(b.run(drive.ctx));
  std::vector<std::string> lines;
  b.status(lines);
  EXPECT_NE(lines.back().find("idle: no DENSITY received"), std::string::npos) << lines.back();
  drive.ctx.density = &drive.density;
  drive.ctx.density_age = 12;
  EXPECT_FALSE(b.run(drive.ctx));
  b.status(lines);
  EXPECT_NE(lines.back().find("stale"), std::string::npos) << lines.back();
  EXPECT_EQ(b.phase(), DensityCountBehavior::Phase::idle);
  drive.ctx.density_age = 1;
  EXPECT_TRUE(b.run(drive.ctx));
}

TEST(DensityCountBehavior, NoPlannedPhaseWhenTheLaneIsNotOnTheWay) {
  DensityCountBehavior b(batch6());
  Drive drive({-100, 200});  // north-west, away from the lane
  drive.ctx.pos = {-100, -75};
  EXPECT_FALSE(b.run(drive.ctx));
  EXPECT_EQ(b.phase(), DensityCountBehavior::Phase::no_lane_ahead);
  Drive short_leg({0, -75});  // the goal is before the lane
  short_leg.ctx.pos = {-100, -75};
  EXPECT_FALSE(b.run(short_leg.ctx));
  EXPECT_EQ(b.phase(), DensityCountBehavior::Phase::no_lane_ahead);
}

TEST(DensityCountBehavior, FactoryValidatesThePolygon) {
  const std::string head = "name: x\nvessels:\n  - name: nelson\n    port: 7601\n    helm:\n      behaviors:\n"
                           "        - {type: density_count, name: dc, polygon: ";
  const auto build = [&](const std::string& poly) {
    const mission::Mission m = mission::parse_mission(head + poly + "}\n", "x.yaml");
    return make_behaviors(m.vessels[0].helm["behaviors"], m, m.vessels[0], "vessels[0].helm.behaviors");
  };
  EXPECT_EQ(build("\"60,90:110,90:110,-270:60,-270\"").fixed.size(), 1u);
  try {
    build("[[0, 0], [10, 0], [5, 2], [10, 10], [0, 10]]");
    FAIL() << "a reflex polygon was accepted";
  } catch (const mission::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("polygon: polygon is not convex"), std::string::npos) << e.what();
  }
  EXPECT_THROW(build("[[0, 0], [1, 1]]"), mission::ConfigError);
}

}  // namespace
}  // namespace forehand::vehicles
