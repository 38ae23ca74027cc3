#include "cpa/cpa.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace forehand::cpa {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct CpaCase {
  const char* name;
  geom::Vec2 own;
  double course, speed;  // ownship candidate
  Track cn;
  double horizon;
  double dist, time;  // expected
};

class CpaGolden : public ::testing::TestWithParam<CpaCase> {};

TEST_P(CpaGolden, DistanceAndTime) {
  const auto& c = GetParam();
  const CpaEngine e(c.own, c.cn);
  const Approach a = e.approach(c.course, c.speed, c.horizon);
  EXPECT_NEAR(a.distance, c.dist, 1e-9);
  EXPECT_NEAR(a.time, c.time, 1e-9);
  EXPECT_NEAR(e.cpa_distance(c.course, c.speed, c.horizon), c.dist, 1e-9);
  EXPECT_NEAR(e.cpa_time(c.course, c.speed, c.horizon), c.time, 1e-9);
  // The CPA is the range at the CPA time, and never more than the current range.
  EXPECT_NEAR(e.range_at(c.course, c.speed, a.time), a.distance, 1e-9);
  EXPECT_LE(a.distance, e.range() + 1e-12);
}

// rel = own - contact, w = own velocity - contact velocity; t* = -rel.w / |w|^2, d = |rel + w t*|.
INSTANTIATE_TEST_SUITE_P(
    Golden, CpaGolden,
    ::testing::Values(
        // Same course and speed, 50 m abeam: w = 0, the range never changes.
        CpaCase{"IdenticalVelocities", {0, 0}, 0, 2, Track{{50, 0}, 0, 2}, 120, 50, 0},
        // Parallel, overtaking a slower contact 20 m to starboard: w = (0, 2), t* = 100/2 = 50.
        CpaCase{"ParallelOvertaking", {0, 0}, 0, 3, Track{{20, 100}, 0, 1}, 120, 20, 50},
        // Parallel reciprocal courses 30 m apart: w = (0, 5), t* = 200/5 = 40, d = 30.
        CpaCase{"ParallelReciprocal", {0, 0}, 0, 2, Track{{30, 200}, 180, 3}, 120, 30, 40},
        // Exactly head-on: closing at 4 m/s from 200 m, collision at t = 50.
        CpaCase{"HeadOn", {0, 0}, 0, 2, Track{{0, 200}, 180, 2}, 120, 0, 50},
        // Crossing, collision course: rel = (-100,-100), w = (2,2), t* = 400/8 = 50, d = 0.
        CpaCase{"CrossingCollision", {0, 0}, 0, 2, Track{{100, 100}, 270, 2}, 120, 0, 50},
        // Crossing, miss: rel = (-120,-100), rel.w = -440, t* = 55, rel + 55 w = (-10, 10).
        CpaCase{"CrossingMiss", {0, 0}, 0, 2, Track{{120, 100}, 270, 2}, 120, std::sqrt(200.0), 55},
        // Stationary contact (heading irrelevant) 30 m off the track: t* = 100/5 = 20, d = 30.
        CpaCase{"StationaryContact", {0, 0}, 90, 5, Track{{100, 30}, 45, 0}, 120, 30, 20},
        // Stationary contact astern while we steam away: opening, so the current range at t = 0.
        CpaCase{"StationaryAstern", {0, 0}, 0, 5, Track{{0, -50}, 0, 0}, 120, 50, 0},
        // Ownship stopped, contact crossing ahead 40 m off: w = (-4, 0), t* = 400/16 = 25.
        CpaCase{"OwnshipStopped", {0, 0}, 0, 0, Track{{-100, 40}, 90, 4}, 120, 40, 25},
        // A negative speed counts as stopped (MOOS clamps it).
        CpaCase{"NegativeSpeedIsStopped", {0, 0}, 0, -3, Track{{-100, 40}, 90, 4}, 120, 40, 25},
        // Opening: reciprocal headings away from each other, range 100 now and growing.
        CpaCase{"Opening", {0, 0}, 180, 2, Track{{0, 100}, 0, 1}, 120, 100, 0},
        // Horizon cut-off: the 50 s minimum of ParallelOvertaking cut at 20 s: (-20, -100 + 40).
        CpaCase{"HorizonCutOff", {0, 0}, 0, 3, Track{{20, 100}, 0, 1}, 20, std::sqrt(4000.0), 20},
        // Minimum exactly at the horizon.
        CpaCase{"HorizonAtMinimum", {0, 0}, 0, 3, Track{{20, 100}, 0, 1}, 50, 20, 50},
        // Zero horizon: the current range, sqrt(20^2 + 100^2).
        CpaCase{"ZeroHorizon", {0, 0}, 0, 3, Track{{20, 100}, 0, 1}, 0, std::sqrt(10400.0), 0},
        // No cut-off at all.
        CpaCase{"InfiniteHorizon", {0, 0}, 0, 3, Track{{20, 100}, 0, 1}, kInf, 20, 50},
        // A course outside [0, 360) wraps: 450 = 90, as StationaryContact.
        CpaCase{"CourseWraps", {0, 0}, 450, 5, Track{{100, 30}, 45, 0}, 120, 30, 20},
        // Fractional course, exact trig (MOOS would evaluate 45 instead of 45.5). Stationary contact
        // on the 45.5 deg ray at 100 m: a direct hit at t = 100/2 = 50.
        CpaCase{"FractionalCourseIsExact", {0, 0}, 45.5, 2,
                Track{{100 * std::sin(geom::deg_to_rad(45.5)), 100 * std::cos(geom::deg_to_rad(45.5))}, 0, 0},
                120, 0, 50}),
    [](const auto& tp) { return std::string(tp.param.name); });

struct RocCase {
  const char* name;
  geom::Vec2 own;
  double course, speed;
  Track cn;
  double roc;  // m/s, + closing
};

class CpaRateOfClosure : public ::testing::TestWithParam<RocCase> {};

TEST_P(CpaRateOfClosure, SignAndMagnitude) {
  const auto& c = GetParam();
  const CpaEngine e(c.own, c.cn);
  EXPECT_NEAR(e.rate_of_closure(c.course, c.speed), c.roc, 1e-9);
}

// ROC = -rel.w / |rel|.
INSTANTIATE_TEST_SUITE_P(
    Golden, CpaRateOfClosure,
    ::testing::Values(RocCase{"HeadOnClosing", {0, 0}, 0, 2, Track{{0, 200}, 180, 2}, 4},
                      RocCase{"OpeningIsNegative", {0, 0}, 180, 2, Track{{0, 100}, 0, 1}, -3},
                      // rel = (-100,-100), w = (2,2): 400 / 141.42 = 2 sqrt 2.
                      RocCase{"Crossing", {0, 0}, 0, 2, Track{{100, 100}, 270, 2}, 2 * std::sqrt(2.0)},
                      // Square to the line of sight: exactly 0 (not rounding noise of either sign).
                      RocCase{"Perpendicular", {0, 0}, 90, 2, Track{{0, 100}, 0, 0}, 0},
                      RocCase{"IdenticalVelocities", {0, 0}, 0, 2, Track{{50, 0}, 0, 2}, 0},
                      // Contact overtaking us from astern at 3 vs our 1: closing at 2.
                      RocCase{"OvertakenFromAstern", {0, 0}, 0, 1, Track{{0, -50}, 0, 3}, 2},
                      // Coincident: the range can only open, at |w| = |(0,2) - (2,0)| = 2 sqrt 2.
                      RocCase{"ZeroRange", {5, 5}, 0, 2, Track{{5, 5}, 90, 2}, -2 * std::sqrt(2.0)}),
    [](const auto& tp) { return std::string(tp.param.name); });

TEST(CpaBearingRate, ContactAbeamDrawsAft) {
  // Stationary contact 100 m due east while we steam north at 2: the bearing grows (clockwise)
  // at v / R = 0.02 rad/s.
  const CpaEngine e({0, 0}, Track{{100, 0}, 0, 0});
  EXPECT_NEAR(e.bearing_rate(0, 2), geom::rad_to_deg(0.02), 1e-12);
  EXPECT_NEAR(e.bearing_rate(180, 2), -geom::rad_to_deg(0.02), 1e-12);
  EXPECT_NEAR(e.bearing_rate(90, 2), 0, 1e-12);  // steaming straight at it
}

TEST(CpaBearingRate, ZeroAtZeroRange) { EXPECT_EQ(CpaEngine({1, 1}, Track{{1, 1}, 0, 3}).bearing_rate(90, 2), 0); }

struct CrossCase {
  const char* name;
  double course, speed;
  Track cn;
  bool crosses, bow;
  double time, along;
};

class CpaLineCrossing : public ::testing::TestWithParam<CrossCase> {};

TEST_P(CpaLineCrossing, BowOrStern) {
  const auto& c = GetParam();
  const LineCrossing x = CpaEngine({0, 0}, c.cn).line_crossing(c.course, c.speed);
  EXPECT_EQ(x.crosses, c.crosses);
  EXPECT_EQ(x.bow(), c.crosses && c.bow);
  EXPECT_EQ(x.stern(), c.crosses && !c.bow);
  if (c.crosses) {
    EXPECT_NEAR(x.time, c.time, 1e-9);
    EXPECT_NEAR(x.along, c.along, 1e-9);
    EXPECT_NEAR(x.bow_dist(), c.bow ? c.along : -1.0, 1e-9);
  } else {
    EXPECT_EQ(x.bow_dist(), -1.0);
  }
}

// Ownship at the origin heading north at 2; the contact heads west along y = 100, so we reach its
// line at t = 50, when it has moved 100 m west.
INSTANTIATE_TEST_SUITE_P(
    Golden, CpaLineCrossing,
    ::testing::Values(CrossCase{"Bow", 0, 2, Track{{120, 100}, 270, 2}, true, true, 50, 20},     // at x=20 vs 0
                      CrossCase{"Stern", 0, 2, Track{{80, 100}, 270, 2}, true, false, 50, -20},  // at x=-20
                      CrossCase{"AtTheContactIsBow", 0, 2, Track{{100, 100}, 270, 2}, true, true, 50, 0},
                      CrossCase{"TurnedAway", 180, 2, Track{{120, 100}, 270, 2}, false, false, 0, 0},
                      CrossCase{"Parallel", 270, 2, Track{{120, 100}, 270, 2}, false, false, 0, 0},
                      // Stopped: only our own motion closes the line, so no crossing.
                      CrossCase{"Stopped", 0, 0, Track{{120, 100}, 270, 2}, false, false, 0, 0},
                      // On the contact's track line 50 m astern of it now: crossing "now", astern.
                      CrossCase{"OnTheSternLine", 0, 2, Track{{0, 50}, 0, 2}, true, false, 0, -50}),
    [](const auto& tp) { return std::string(tp.param.name); });

struct PassCase {
  const char* name;
  double course, speed;
  Track cn;
  bool passes;
  double time, lateral;
};

class CpaBeamPassing : public ::testing::TestWithParam<PassCase> {};

TEST_P(CpaBeamPassing, Side) {
  const auto& c = GetParam();
  const BeamPassing p = CpaEngine({0, 0}, c.cn).beam_passing(c.course, c.speed);
  EXPECT_EQ(p.passes, c.passes);
  if (c.passes) {
    EXPECT_NEAR(p.time, c.time, 1e-9);
    EXPECT_NEAR(p.lateral, c.lateral, 1e-9);
    EXPECT_EQ(p.port(), c.lateral < 0);
    EXPECT_EQ(p.starboard(), c.lateral > 0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Golden, CpaBeamPassing,
    ::testing::Values(
        // Overtaking a contact 100 m ahead, 20 m to starboard, closing 2 m/s: pass its port side.
        PassCase{"OvertakeToPort", 0, 3, Track{{20, 100}, 0, 1}, true, 50, -20},
        // Veering 90 -> 0: heading 10 deg adds lateral 3 sin10 per s over t = 100 / (3 cos10 - 1).
        PassCase{"OvertakeVeering", 10, 3, Track{{20, 100}, 0, 1}, true,
                 100 / (3 * std::cos(geom::deg_to_rad(10.0)) - 1),
                 -20 + 3 * std::sin(geom::deg_to_rad(10.0)) * 100 / (3 * std::cos(geom::deg_to_rad(10.0)) - 1)},
        PassCase{"TooSlowToOvertake", 0, 0.5, Track{{20, 100}, 0, 1}, false, 0, 0},
        PassCase{"SameSpeedNeverPasses", 0, 1, Track{{20, 100}, 0, 1}, false, 0, 0},
        // Meeting on reciprocal courses 30 m apart. It heads south, so its starboard side is west,
        // where we are: we pass its beam at t = 200/5 = 40 with lateral +30 (starboard to starboard).
        PassCase{"MeetingStarboardToStarboard", 0, 2, Track{{30, 200}, 180, 3}, true, 40, 30}),
    [](const auto& tp) { return std::string(tp.param.name); });

TEST(CpaHorizon, NegativeOrNanThrows) {
  const CpaEngine e({0, 0}, Track{{0, 100}, 180, 2});
  EXPECT_THROW((void)e.approach(0, 2, -1), std::invalid_argument);
  EXPECT_THROW((void)e.approach(0, 2, std::nan("")), std::invalid_argument);
  EXPECT_THROW((void)e.cpa_grid(ivp::Domain{}, -1), std::invalid_argument);
}

TEST(CpaCurrentApproach, UsesOwnHeadingAndSpeed) {
  const Approach a = current_approach(Track{{0, 0}, 0, 3}, Track{{20, 100}, 0, 1}, 120);
  EXPECT_NEAR(a.distance, 20, 1e-9);
  EXPECT_NEAR(a.time, 50, 1e-9);
}

TEST(CpaSpeedInHeading, ProjectsOntoHeading) {
  EXPECT_NEAR(speed_in_heading(0, 2, 0), 2, 1e-12);
  EXPECT_NEAR(speed_in_heading(0, 2, 180), -2, 1e-12);
  EXPECT_NEAR(speed_in_heading(0, 2, 60), 1, 1e-12);
  EXPECT_NEAR(speed_in_heading(90, 2, 0), 0, 1e-12);
}

TEST(CpaCourseTable, UnitVectorsPerCourse) {
  const CourseTable t(ivp::Axis{0, 359, 360});
  ASSERT_EQ(t.size(), 360);
  EXPECT_NEAR(t.unit(0).x(), 0, 1e-15);
  EXPECT_NEAR(t.unit(0).y(), 1, 1e-15);
  EXPECT_NEAR(t.unit(90).x(), 1, 1e-15);
  EXPECT_NEAR(t.unit(30).x(), 0.5, 1e-15);
  EXPECT_NEAR(t.unit(270).x(), -1, 1e-15);
}

struct GridCase {
  const char* name;
  geom::Vec2 own;
  Track cn;
  double horizon;
};

class CpaGridMatchesScalar : public ::testing::TestWithParam<GridCase> {};

TEST_P(CpaGridMatchesScalar, EveryCell) {
  const auto& c = GetParam();
  const ivp::Domain d;  // 360 x 26
  const CpaEngine e(c.own, c.cn);
  const ivp::Grid g = e.cpa_grid(d, c.horizon);
  ASSERT_EQ(g.rows(), d.course.n);
  ASSERT_EQ(g.cols(), d.speed.n);
  double worst = 0;
  for (int ci = 0; ci < d.course.n; ++ci) {
    for (int si = 0; si < d.speed.n; ++si) {
      worst = std::max(worst, std::fabs(g(ci, si) - e.cpa_distance(d.course.value(ci), d.speed.value(si), c.horizon)));
    }
  }
  EXPECT_LT(worst, 1e-9);
}

// The grid's single vectorised pass (CPA and its square root) against approach() for the same
// unit vectors, cell by cell and bit for bit: the same operations in the same order.
TEST_P(CpaGridMatchesScalar, EveryCellBitForBit) {
  const auto& c = GetParam();
  const ivp::Domain d;
  const CourseTable courses(d.course);
  const CpaEngine e(c.own, c.cn);
  const ivp::Grid g = e.cpa_grid(courses, d.speed, c.horizon);
  int differing = 0;
  for (int ci = 0; ci < d.course.n; ++ci) {
    for (int si = 0; si < d.speed.n; ++si) {
      differing += g(ci, si) != e.approach(courses.unit(ci), d.speed.value(si), c.horizon).distance;
    }
  }
  EXPECT_EQ(differing, 0);
}

INSTANTIATE_TEST_SUITE_P(Sampled, CpaGridMatchesScalar,
                         ::testing::Values(GridCase{"HeadOn", {0, 0}, Track{{0, 200}, 180, 2}, 120},
                                           GridCase{"Crossing", {10, -5}, Track{{120, 100}, 270, 2}, 120},
                                           GridCase{"Stationary", {0, 0}, Track{{100, 30}, 45, 0}, 120},
                                           GridCase{"ShortHorizon", {0, 0}, Track{{20, 100}, 0, 1}, 7.5},
                                           GridCase{"NoCutOff", {-40, 3}, Track{{250, -80}, 300, 4.2}, kInf},
                                           GridCase{"Coincident", {5, 5}, Track{{5, 5}, 90, 2}, 120}),
                         [](const auto& tp) { return std::string(tp.param.name); });

TEST(CpaGridMatchesScalar, GoldenCells) {
  // Cells of the default domain (course = index deg, speed = index * 0.2 m/s) against the golden
  // crossing: course 0 at 2 m/s (speed index 10) is CrossingMiss, sqrt(200).
  const ivp::Domain d;
  const ivp::Grid g = CpaEngine({0, 0}, Track{{120, 100}, 270, 2}).cpa_grid(d, 120);
  EXPECT_NEAR(g(0, 10), std::sqrt(200.0), 1e-9);
  // Speed 0 (index 0): w = (2, 0), rel = (-120,-100): t* = 240/4 = 60, rel + 60 w = (0, -100).
  EXPECT_NEAR(g(123, 0), 100, 1e-9);
  // Course 180 at any speed opens the range: the current range sqrt(120^2 + 100^2).
  EXPECT_NEAR(g(180, 25), std::sqrt(24400.0), 1e-9);
}

TEST(CpaGrid, OtherAxes) {
  // A coarse domain: 4 courses 0..270 by 90, speeds 0..3 by 1.
  const ivp::Domain d{ivp::Axis{0, 270, 4}, ivp::Axis{0, 3, 4}};
  const CpaEngine e({0, 0}, Track{{100, 30}, 45, 0});  // stationary
  const ivp::Grid g = e.cpa_grid(d, 120);
  EXPECT_NEAR(g(1, 3), 30, 1e-9);                        // course 90 passes 30 m off
  EXPECT_NEAR(g(0, 0), std::sqrt(100.0 * 100 + 30 * 30), 1e-9);  // stopped: current range
  EXPECT_NEAR(g(0, 3), 100, 1e-9);                       // course 0 passes 100 m off at t = 10
}

}  // namespace
}  // namespace forehand::cpa
