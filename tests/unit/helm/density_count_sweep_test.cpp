// DensityCount with use_sweep: in the planned phase a course x speed objective from
// DENSITY_SWEEP (computed here by the real density::sweep and packed by the density app), a
// fallback to the speed-only function with the reason in the status, and no change at all with
// use_sweep false.
#include <fhmsg/density_sweep_t.hpp>
#include <fhmsg/density_t.hpp>
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "density/sweep.hpp"
#include "geom/angles.hpp"
#include "ivp/objective.hpp"
#include "mission/mission.hpp"
#include "vehicles/density/density_app.hpp"
#include "vehicles/helm/behaviors/density_count.hpp"
#include "vehicles/helm/behaviors/factory.hpp"

namespace forehand::vehicles {
namespace {

// The behavior's function at every grid point, for cell-by-cell checks.
std::optional<ivp::Grid> as_grid(const std::optional<ivp::Function>& f) {
  if (!f) return std::nullopt;
  return f->grid();
}

DensityCountConfig lane_config(bool use_sweep) {
  DensityCountConfig c;
  c.common.type = "density_count";
  c.common.name = "density_count";
  c.common.pwt = 200;
  c.polygon = {{60, 90}, {110, 90}, {110, -270}, {60, -270}};
  c.transition_distance = 20;
  c.transition_period = 120;
  c.transit_speed = 2;
  c.use_sweep = use_sweep;
  return c;
}

// DENSITY for the leg to (420, -75): slow speeds meet the group, fast ones not.
fhmsg::density_t table() {
  fhmsg::density_t d{};
  d.vessel = "nelson";
  d.goal_x = 420;
  d.goal_y = -75;
  for (int j = 1; j <= 50; ++j) {
    d.speeds.push_back(j * 0.1);
    const int peak = j <= 30 ? 3 : 0;
    d.peak.push_back(peak);
    d.utility.push_back(100 - 20 * peak);
  }
  d.num_speeds = 50;
  return d;
}

const geom::Vec2 kOwn{-100, -75};  // 160 m before the lane: planned phase

// Three contacts heading south at 1.5 m/s through the lane, at y = -75 when nelson, going east
// at 2 m/s, is mid-lane (x = 85, 92.5 s from now).
std::vector<density::ContactState> crossing_group() {
  const double y = -75 + 1.5 * (85 - kOwn.x()) / 2;
  return {{{70, y}, 180, 1.5}, {{85, y}, 180, 1.5}, {{100, y}, 180, 1.5}};
}

fhmsg::density_sweep_t sweep_msg(const ivp::Domain& d, double now = 10) {
  density::SweepParams p;
  p.range_limit = 70;
  const auto group = crossing_group();
  return DensityApp::sweep_message("nelson", now, kOwn, d, p, density::sweep(d, kOwn, group, p),
                                   static_cast<int>(group.size()));
}

struct Drive {
  ivp::Domain domain;  // the helm's default, 360 x 26
  fhmsg::density_t density = table();
  fhmsg::density_sweep_t sweep = sweep_msg(domain);
  HelmContext ctx;
  Drive() {
    ctx.pos = kOwn;
    ctx.heading = 90;
    ctx.speed = 2;
    ctx.domain = &domain;
    ctx.density = &density;
    ctx.density_age = 0.2;
    ctx.density_sweep = &sweep;
    ctx.density_sweep_age = 0.5;
  }
};

std::string status_of(const DensityCountBehavior& b) {
  std::vector<std::string> lines;
  b.status(lines);
  return lines.empty() ? "" : lines.back();
}

// What the waypoint behavior asks for: east at 2 m/s (course and speed falling off linearly).
ivp::Grid head_east_at_2(const ivp::Domain& d) {
  ivp::Line course(d.course.n), speed(d.speed.n);
  for (int i = 0; i < d.course.n; ++i) course(i) = 100 - geom::heading_diff(d.course.value(i), 90) / 1.8;
  for (int j = 0; j < d.speed.n; ++j) speed(j) = 100 - 20 * std::abs(d.speed.value(j) - 2);
  return ivp::couple(d, course, speed);
}

TEST(DensityCountSweep, CourseVaryingObjectiveThatAvoidsTheCrossingGroup) {
  Drive drive;
  DensityCountBehavior b(lane_config(true));
  const auto grid = as_grid(b.run(drive.ctx));
  ASSERT_TRUE(grid);
  ASSERT_EQ(b.phase(), DensityCountBehavior::Phase::planned);
  ASSERT_EQ(grid->rows(), 360);
  ASSERT_EQ(grid->cols(), 26);
  const int s2 = drive.domain.speed.nearest(2);
  // Straight east at 2 m/s meets the whole group (100 - 3 x 20); the grid varies along course.
  EXPECT_FLOAT_EQ(static_cast<float>((*grid)(90, s2)), 40.0f);
  EXPECT_GT((grid->col(s2).maxCoeff() - grid->col(s2).minCoeff()), 0);
  // Every cell is the sweep's utility.
  for (int i = 0; i < 360; i += 7)
    for (int j = 0; j < 26; ++j) EXPECT_EQ((*grid)(i, j), drive.sweep.utility[static_cast<size_t>(i * 26 + j)]);
  EXPECT_NE(status_of(b).find("from DENSITY_SWEEP: best course"), std::string::npos) << status_of(b);

  // With the waypoint's wish (east at 2 m/s, pwt 100) the helm turns away from the group at
  // about its speed: the chosen course is not east, and nobody is predicted in range there.
  const ivp::Decision with = ivp::solve(drive.domain, {{"density_count", 200, *grid}, {"transit", 100, head_east_at_2(drive.domain)}});
  ASSERT_TRUE(with.ok);
  EXPECT_EQ(drive.sweep.peak[static_cast<size_t>(with.course_index * 26 + with.speed_index)], 0);
  EXPECT_GT(geom::heading_diff(with.course, 90), 0.5) << with.course << " " << with.speed;
  EXPECT_NEAR(with.speed, 2, 1.0);

  // Speed only (use_sweep false): east, and a speed the table marks as clear (> 3 m/s).
  DensityCountBehavior plain(lane_config(false));
  const auto line = as_grid(plain.run(drive.ctx));
  ASSERT_TRUE(line);
  const ivp::Decision without = ivp::solve(drive.domain, {{"density_count", 200, *line}, {"transit", 100, head_east_at_2(drive.domain)}});
  EXPECT_DOUBLE_EQ(without.course, 90);
  EXPECT_GT(without.speed, 3);
}

TEST(DensityCountSweep, UseSweepFalseIgnoresTheSweep) {
  Drive drive;
  DensityCountBehavior with_sweep_around(lane_config(false));
  const auto a = as_grid(with_sweep_around.run(drive.ctx));
  const std::string status_a = status_of(with_sweep_around);
  drive.ctx.density_sweep = nullptr;
  drive.ctx.density_sweep_age = 1e9;
  DensityCountBehavior without(lane_config(false));
  const auto b = as_grid(without.run(drive.ctx));
  ASSERT_TRUE(a && b);
  EXPECT_EQ((*a - *b).abs().maxCoeff(), 0);
  EXPECT_EQ((a->row(0) - a->row(180)).abs().maxCoeff(), 0);  // speed only
  EXPECT_EQ(status_a, status_of(without));
  EXPECT_EQ(status_a.find("SWEEP"), std::string::npos) << status_a;
}

TEST(DensityCountSweep, FallsBackToSpeedOnlyAndSaysWhy) {
  Drive drive;
  DensityCountBehavior plain(lane_config(false));
  const ivp::Grid speed_only = *as_grid(plain.run(drive.ctx));
  const auto expect_fallback = [&](const HelmContext& ctx, const std::string& why) {
    DensityCountBehavior b(lane_config(true));
    const auto g = as_grid(b.run(ctx));
    ASSERT_TRUE(g) << why;
    EXPECT_EQ((*g - speed_only).abs().maxCoeff(), 0) << why;
    EXPECT_NE(status_of(b).find("speed only: " + why), std::string::npos) << status_of(b);
  };
  HelmContext none = drive.ctx;
  none.density_sweep = nullptr;
  expect_fallback(none, "no DENSITY_SWEEP received");
  HelmContext stale = drive.ctx;
  stale.density_sweep_age = 11;
  expect_fallback(stale, "DENSITY_SWEEP stale (11.0 s old, max 10.0 s)");
  ivp::Domain coarse;
  coarse.course = ivp::Axis::from_step("course", 0, 350, 10);
  const fhmsg::density_sweep_t other = sweep_msg(coarse);
  HelmContext mismatch = drive.ctx;
  mismatch.density_sweep = &other;
  expect_fallback(mismatch, "DENSITY_SWEEP domain 36 courses from 0 step 10 x 26 speeds from 0 step 0.2 is not the helm's");
  fhmsg::density_sweep_t short_msg = drive.sweep;
  short_msg.utility.pop_back();
  HelmContext truncated = drive.ctx;
  truncated.density_sweep = &short_msg;
  expect_fallback(truncated, "DENSITY_SWEEP has the wrong number of cells");
  fhmsg::density_sweep_t corrupt = drive.sweep;
  corrupt.utility[77] = std::numeric_limits<float>::quiet_NaN();
  HelmContext nan = drive.ctx;
  nan.density_sweep = &corrupt;
  expect_fallback(nan, "DENSITY_SWEEP has a non-finite utility");
}

TEST(DensityCountSweep, FactoryReadsUseSweep) {
  const std::string head = "name: x\nvessels:\n  - name: nelson\n    port: 7601\n    helm:\n      behaviors:\n"
                           "        - {type: density_count, name: dc, polygon: \"60,90:110,90:110,-270:60,-270\", ";
  const auto build = [&](const std::string& rest) {
    const mission::Mission m = mission::parse_mission(head + rest + "}\n", "x.yaml");
    return make_behaviors(m.vessels[0].helm["behaviors"], m, m.vessels[0], "vessels[0].helm.behaviors");
  };
  EXPECT_EQ(build("use_sweep: true, max_sweep_age: 4").fixed.size(), 1u);
  for (const char* bad : {"use_sweep: maybe", "max_sweep_age: 0"}) {
    try {
      build(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const mission::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(bad).substr(0, 9)), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace forehand::vehicles
