#include "waypoint/waypoint_objective.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace forehand::waypoint {
namespace {

using geom::Vec2;

const ivp::Domain kDomain;  // course 0..359 (1 degree), speed 0..5 (0.2 m/s)

ivp::Decision best(const ivp::Grid& g) { return ivp::solve(kDomain, {{"waypoint", 100, g}}); }

// Ownship at the origin heading north, track point due east, 2 m/s.
//   course: A(c) = 100 - (100/180) d(c, 90), B(c) = heading term around 0; A + B runs from 110 at
//           c = 90 (A 100, B 15 - 60/12 = 10) down to 10 at c = 270 (A 0, B 10); scaled to 0..50.
//   speed:  peak 2, width 1, base 1.6: 100 at 2, 92 at 1.6, 0 at 5; scaled to 0..50.
// The sum already spans 0 (270, 5) .. 100 (90, 2), so the final normalisation leaves it alone.
TEST(WaypointObjective, ArgmaxTowardTrackPointAtCruiseSpeed) {
  const ivp::Grid g = waypoint_objective(kDomain, Vec2(0, 0), 0, Vec2(100, 0), 2);
  const ivp::Decision r = best(g);
  ASSERT_TRUE(r.ok);
  // The heading term's slope (at most 5/30 per degree) never beats the track term's (100/180),
  // so the pull toward heading 0 cannot move the argmax off 90.
  EXPECT_EQ(r.course_index, 90);
  EXPECT_EQ(r.speed_index, 10);
  EXPECT_NEAR(r.course, 90, 1e-9);
  EXPECT_NEAR(r.speed, 2, 1e-9);
  EXPECT_NEAR(r.utility, 100 * 100, 1e-6);
}

struct GridCase {
  const char* name;
  int course_index, speed_index;
  double expected;
};

class WaypointObjectiveValues : public ::testing::TestWithParam<GridCase> {};

TEST_P(WaypointObjectiveValues, MatchHandComputedGrid) {
  const auto& c = GetParam();
  const ivp::Grid g = waypoint_objective(kDomain, Vec2(0, 0), 0, Vec2(100, 0), 2);
  EXPECT_NEAR(g(c.course_index, c.speed_index), c.expected, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    Golden, WaypointObjectiveValues,
    ::testing::Values(GridCase{"Best", 90, 10, 100},
                      GridCase{"Worst", 270, 25, 0},
                      // A + B at 180 = 50 + 2.5 = 52.5 -> 50 (52.5 - 10)/100 = 21.25; speed 50.
                      GridCase{"Astern", 180, 10, 71.25},
                      // speed 1.6: 92 -> 46; course 50.
                      GridCase{"Slower", 90, 8, 96},
                      // A + B at 0 = 50 + 20 = 70 -> 30; speed 0: 80 - 50 (2 - 1) = 30 -> 15.
                      GridCase{"NorthStopped", 0, 0, 45}),
    [](const auto& tp) { return std::string(tp.param.name); });

struct PullCase {
  const char* name;
  double heading;
  int course_index;
};

class WaypointObjectiveHeadingPull : public ::testing::TestWithParam<PullCase> {};

TEST_P(WaypointObjectiveHeadingPull, BreaksTheTieBetweenTwoCourses) {
  // The track bearing is 90.5: courses 90 and 91 score the same on the track term, so the heading
  // term decides. Heading 0: B(90) = 10 > B(91) = 15 - 61/12. Heading 180: B(91) = 15 - 59/12 > 10.
  const double h = geom::deg_to_rad(90.5);
  const Vec2 track(100 * std::sin(h), 100 * std::cos(h));
  const ivp::Decision r = best(waypoint_objective(kDomain, Vec2(0, 0), GetParam().heading, track, 2));
  EXPECT_EQ(r.course_index, GetParam().course_index);
}

INSTANTIATE_TEST_SUITE_P(Golden, WaypointObjectiveHeadingPull,
                         ::testing::Values(PullCase{"HeadingNorth", 0, 90}, PullCase{"HeadingSouth", 180, 91}),
                         [](const auto& tp) { return std::string(tp.param.name); });

TEST(WaypointObjective, SpeedAboveDomainMaxIsClipped) {
  // 7 m/s becomes 5 (the domain max) with peakwidth 2.5: speed 4 scores 100 - 20/2.5 = 92 -> 46
  // (unclipped peakwidth 3.5 would give 94.29); course 90 adds 50.
  const ivp::Grid g = waypoint_objective(kDomain, Vec2(0, 0), 0, Vec2(100, 0), 7);
  const ivp::Decision r = best(g);
  EXPECT_EQ(r.course_index, 90);
  EXPECT_EQ(r.speed_index, 25);
  EXPECT_NEAR(r.speed, 5, 1e-9);
  EXPECT_NEAR(g(90, 20), 96, 1e-9);
}

TEST(WaypointObjective, ZeroSpeedPeaksAtStop) {
  // peakwidth 0: 100 - (100/1.6) v, so the stop wins.
  const ivp::Decision r = best(waypoint_objective(kDomain, Vec2(0, 0), 0, Vec2(0, 100), 0));
  EXPECT_EQ(r.course_index, 0);
  EXPECT_EQ(r.speed_index, 0);
}

TEST(WaypointObjective, RejectsBadInputs) {
  EXPECT_THROW(waypoint_objective(kDomain, Vec2(0, 0), 0, Vec2(1, 0), -1), std::invalid_argument);
  EXPECT_THROW(waypoint_objective(kDomain, Vec2(0, 0), std::nan(""), Vec2(1, 0), 1), std::invalid_argument);
}

TEST(WaypointParts, SeparableFormPicksTheGridsPoint) {
  // The behavior hands the helm the separable form; solved line by line it must pick what the
  // grid gives (a different cell only on an exact tie, at the same utility).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-300, 300), hdg(0, 360), spd(0, 6);
  int same = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Vec2 own(pos(rng), pos(rng)), track(pos(rng), pos(rng));
    const double h = hdg(rng), v = spd(rng);
    const ivp::Decision grid = best(waypoint_objective(kDomain, own, h, track, v));
    const ivp::Decision parts = ivp::solve(kDomain, {{"waypoint", 100, waypoint_parts(kDomain, own, h, track, v)}});
    ASSERT_NEAR(parts.utility, grid.utility, 1e-9) << "trial " << trial;
    same += parts.course_index == grid.course_index && parts.speed_index == grid.speed_index;
  }
  EXPECT_GE(same, 495);
}

}  // namespace
}  // namespace forehand::waypoint
