#include "waypoint/waypoint_engine.hpp"

#include <gtest/gtest.h>

#include "unit/support/expect_invalid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace forehand::waypoint {
namespace {

using geom::Vec2;

// Two legs due north: (0,100) then (0,200).
WaypointParams two_points() {
  WaypointParams p;
  p.points = {Vec2(0, 100), Vec2(0, 200)};
  return p;
}

void expect_point(const Vec2& got, const Vec2& want) {
  EXPECT_NEAR(got.x(), want.x(), 1e-9);
  EXPECT_NEAR(got.y(), want.y(), 1e-9);
}

struct CaptureCase {
  const char* name;
  double own_y;  // ownship at (0, own_y); the point is at (0, 100)
  bool reached;
};

class WaypointEngineCapture : public ::testing::TestWithParam<CaptureCase> {};

TEST_P(WaypointEngineCapture, RadiusIsStrict) {
  auto p = two_points();
  p.slip_radius = 0;  // isolate the capture radius
  WaypointEngine e(p);
  const auto& c = GetParam();
  const Progress r = e.update(Vec2(0, c.own_y));
  EXPECT_EQ(r, c.reached ? Progress::advanced : Progress::running);
  EXPECT_EQ(e.last_arrival(), c.reached ? Arrival::captured : Arrival::none);
  EXPECT_EQ(e.captures(), c.reached ? 1 : 0);
  EXPECT_EQ(e.index(), c.reached ? 1 : 0);
}

INSTANTIATE_TEST_SUITE_P(Golden, WaypointEngineCapture,
                         ::testing::Values(CaptureCase{"ExactlyAtRadius", 97, false},  // dist 3, not < 3
                                           CaptureCase{"JustInside", 97.5, true},       // dist 2.5
                                           CaptureCase{"OnThePoint", 100, true},
                                           CaptureCase{"Outside", 90, false}),
                         [](const auto& tp) { return std::string(tp.param.name); });

TEST(WaypointEngineSlip, AdvancesWhenMovingAwayInsideSlipRadius) {
  // Passing 10 m abeam of (0,100): closest approach 10 <= 15, then the distance grows.
  WaypointEngine e(two_points());
  EXPECT_EQ(e.update(Vec2(10, 80)), Progress::running);   // 22.4
  EXPECT_EQ(e.update(Vec2(10, 95)), Progress::running);   // 11.2, still closing
  EXPECT_EQ(e.update(Vec2(10, 100)), Progress::running);  // 10.0, the minimum
  EXPECT_EQ(e.update(Vec2(10, 100)), Progress::running);  // equal, not increasing
  EXPECT_EQ(e.update(Vec2(10, 105)), Progress::advanced); // 11.2 > 10
  EXPECT_EQ(e.last_arrival(), Arrival::slipped);
  EXPECT_EQ(e.slips(), 1);
  EXPECT_EQ(e.captures(), 0);
  EXPECT_EQ(e.index(), 1);
}

TEST(WaypointEngineSlip, NotWhenClosestApproachOutsideSlipRadius) {
  WaypointEngine e(two_points());
  EXPECT_EQ(e.update(Vec2(20, 100)), Progress::running);  // 20 > 15
  EXPECT_EQ(e.update(Vec2(20, 110)), Progress::running);  // moving away, but never came close
  EXPECT_EQ(e.slips(), 0);
}

TEST(WaypointEngineSlip, DisabledWhenNotLargerThanCaptureRadius) {
  auto p = two_points();
  p.capture_radius = 12;
  p.slip_radius = 12;
  WaypointEngine e(p);
  EXPECT_EQ(e.update(Vec2(12, 100)), Progress::running);  // 12, not < 12
  EXPECT_EQ(e.update(Vec2(12, 105)), Progress::running);  // moving away: no slip with slip <= capture
}

TEST(WaypointEngineSlip, MinimumRestartsForEachPoint) {
  // After reaching (0,100) the closest approach to (0,200) starts afresh: the first distance to
  // it is the minimum, so moving slightly away from (0,200) right after cannot slip from a stale
  // value, and a later increase inside 15 m does.
  auto p = two_points();
  p.points = {Vec2(0, 100), Vec2(0, 110)};
  WaypointEngine e(p);
  EXPECT_EQ(e.update(Vec2(0, 99)), Progress::advanced);  // captured; 11 from the next point
  EXPECT_EQ(e.update(Vec2(0, 98)), Progress::running);    // 12 > 11 but 11 was never recorded
  EXPECT_EQ(e.update(Vec2(0, 97)), Progress::completed);  // 13 > 12 <= 15: slip on the last point
  EXPECT_EQ(e.slips(), 1);
}

TEST(WaypointEngineCaptureLine, CrossingThePerpendicularAdvances) {
  auto p = two_points();
  p.capture_line = true;
  WaypointEngine e(p);
  EXPECT_EQ(e.update(Vec2(0, 0)), Progress::running);     // start recorded as the previous point
  EXPECT_EQ(e.update(Vec2(30, 99)), Progress::running);   // 30 m off, short of the line y = 100
  EXPECT_EQ(e.update(Vec2(30, 101)), Progress::advanced); // past it: outside both radii
  EXPECT_EQ(e.last_arrival(), Arrival::crossed_line);
  EXPECT_EQ(e.line_crossings(), 1);
  EXPECT_EQ(e.captures(), 0);
  EXPECT_EQ(e.slips(), 0);
}

TEST(WaypointEngineCaptureLine, OnTheLineCounts) {
  // 90 degrees exactly at the waypoint is a crossing.
  auto p = two_points();
  p.capture_line = true;
  WaypointEngine e(p);
  e.update(Vec2(0, 0));
  EXPECT_EQ(e.update(Vec2(30, 100)), Progress::advanced);
}

TEST(WaypointEngineCaptureLine, NextLegStartsAtTheReachedWaypoint) {
  // The second leg's line is perpendicular to (0,100)->(0,200), i.e. y = 200. Had the leg started
  // at ownship's position when the first point was reached, (30,101), the angle at (0,200) to
  // (40,201) would be below 90 and nothing would happen.
  auto p = two_points();
  p.capture_line = true;
  WaypointEngine e(p);
  e.update(Vec2(0, 0));
  ASSERT_EQ(e.update(Vec2(30, 101)), Progress::advanced);
  EXPECT_EQ(e.update(Vec2(40, 150)), Progress::running);
  EXPECT_EQ(e.update(Vec2(40, 201)), Progress::completed);
  EXPECT_EQ(e.line_crossings(), 2);
}

TEST(WaypointEngineCaptureLine, OffByDefault) {
  WaypointEngine e(two_points());
  e.update(Vec2(0, 0));
  EXPECT_EQ(e.update(Vec2(30, 101)), Progress::running);
}

TEST(WaypointEngineUpdate, AtMostOneAdvancePerIteration) {
  // Ownship sits within the capture radius of every point; each call still moves on by one.
  WaypointParams p;
  p.points = {Vec2(0, 0), Vec2(0, 1), Vec2(0, 2)};
  WaypointEngine e(p);
  EXPECT_EQ(e.update(Vec2(0, 1)), Progress::advanced);
  EXPECT_EQ(e.index(), 1);
  EXPECT_EQ(e.update(Vec2(0, 1)), Progress::advanced);
  EXPECT_EQ(e.index(), 2);
  EXPECT_EQ(e.update(Vec2(0, 1)), Progress::completed);
  EXPECT_EQ(e.captures(), 3);
}

// Drives ownship over both points of a two-point route once; returns the result at the last one.
Progress traverse(WaypointEngine& e) {
  EXPECT_EQ(e.update(Vec2(0, 0)), Progress::advanced);
  return e.update(Vec2(100, 0));
}

class WaypointEngineRepeat : public ::testing::TestWithParam<int> {};

TEST_P(WaypointEngineRepeat, NPlusOneTraversalsThenCompleted) {
  const int n = GetParam();
  WaypointParams p;
  p.points = {Vec2(0, 0), Vec2(100, 0)};
  p.repeat = n;
  WaypointEngine e(p);
  for (int t = 1; t <= n; ++t) {
    EXPECT_EQ(traverse(e), Progress::cycled) << "traversal " << t;
    EXPECT_EQ(e.cycles(), t);
    EXPECT_EQ(e.index(), 0);
  }
  EXPECT_EQ(traverse(e), Progress::completed);
  EXPECT_EQ(e.cycles(), n + 1);
  EXPECT_EQ(e.index(), 0);
  // Reset for a new traversal: the same count of traversals again; the cycle count keeps going.
  for (int t = 1; t <= n; ++t) EXPECT_EQ(traverse(e), Progress::cycled);
  EXPECT_EQ(traverse(e), Progress::completed);
  EXPECT_EQ(e.cycles(), 2 * (n + 1));
}

INSTANTIATE_TEST_SUITE_P(Counts, WaypointEngineRepeat, ::testing::Values(0, 1, 3));

TEST(WaypointEngineRepeat, ForeverNeverCompletesAndCountsCycles) {
  WaypointParams p;
  p.points = {Vec2(0, 0), Vec2(100, 0)};
  p.forever = true;
  p.repeat = 2;  // ignored: forever wins
  WaypointEngine e(p);
  for (int t = 1; t <= 10; ++t) {
    EXPECT_EQ(traverse(e), Progress::cycled) << "traversal " << t;
    EXPECT_EQ(e.cycles(), t);
  }
}

struct LeadCase {
  const char* name;
  double damper;  // -1 = off
  Vec2 ownship;
  Vec2 expected;
};

class WaypointEngineLead : public ::testing::TestWithParam<LeadCase> {};

TEST_P(WaypointEngineLead, PointAheadOfThePerpendicularFoot) {
  // Leg (0,0) -> (0,100), lead 10. Reaching (0,0) makes it the anchor.
  const auto& c = GetParam();
  WaypointParams p;
  p.points = {Vec2(0, 0), Vec2(0, 100)};
  p.lead = 10;
  p.lead_damper = c.damper;
  WaypointEngine e(p);
  ASSERT_EQ(e.update(Vec2(0, 0)), Progress::advanced);
  expect_point(e.track_point(c.ownship), c.expected);
}

INSTANTIATE_TEST_SUITE_P(
    Golden, WaypointEngineLead,
    ::testing::Values(
        LeadCase{"MidLeg", -1, Vec2(5, 30), Vec2(0, 40)},            // foot (0,30) + 10
        LeadCase{"OnTheLine", -1, Vec2(0, 30), Vec2(0, 40)},
        LeadCase{"ClampedAtNext", -1, Vec2(5, 95), Vec2(0, 100)},    // only 5 m left
        LeadCase{"PastTheEnd", -1, Vec2(5, 120), Vec2(0, 100)},      // foot clamped to (0,100)
        LeadCase{"BeforeTheStart", -1, Vec2(5, -20), Vec2(0, 10)},   // foot clamped to (0,0)
        LeadCase{"DamperTriplesOnLine", 20, Vec2(0, 30), Vec2(0, 60)},      // factor 3
        LeadCase{"DamperHalfway", 20, Vec2(10, 30), Vec2(0, 50)},           // 1 + 2 (1 - 10/20) = 2
        LeadCase{"DamperBeyond", 20, Vec2(25, 30), Vec2(0, 40)},            // 25 >= 20: factor 1
        LeadCase{"DamperStillClamped", 20, Vec2(0, 90), Vec2(0, 100)}),     // 30 wanted, 10 left
    [](const auto& tp) { return std::string(tp.param.name); });

TEST(WaypointEngineLead, NoAnchorSteersAtTheNextWaypoint) {
  WaypointParams p = two_points();
  p.lead = 10;
  WaypointEngine e(p);
  expect_point(e.track_point(Vec2(5, 0)), Vec2(0, 100));  // before any update
  e.update(Vec2(5, 0));
  ASSERT_EQ(e.index(), 0);
  expect_point(e.track_point(Vec2(5, 0)), Vec2(0, 100));
}

TEST(WaypointEngineLead, OffSteersAtTheNextWaypoint) {
  WaypointParams p = two_points();
  p.lead = 0;
  WaypointEngine e(p);
  ASSERT_EQ(e.update(Vec2(0, 100)), Progress::advanced);
  expect_point(e.track_point(Vec2(5, 150)), Vec2(0, 200));
}

TEST(WaypointEngineLead, AfterACycleTheLastPointIsTheAnchor) {
  WaypointParams p;
  p.points = {Vec2(0, 0), Vec2(0, 100)};
  p.lead = 10;
  p.forever = true;
  WaypointEngine e(p);
  ASSERT_EQ(e.update(Vec2(0, 0)), Progress::advanced);
  ASSERT_EQ(e.update(Vec2(0, 100)), Progress::cycled);
  ASSERT_EQ(e.index(), 0);
  // Leg (0,100) -> (0,0): foot (0,70), 10 m further south.
  expect_point(e.track_point(Vec2(5, 70)), Vec2(0, 60));
}

TEST(WaypointEngineQueries, NextPointAndDistance) {
  WaypointEngine e(two_points());
  expect_point(e.next_point(), Vec2(0, 100));
  EXPECT_NEAR(e.distance_to_next(Vec2(30, 60)), 50, 1e-12);  // 3-4-5
  EXPECT_EQ(e.params().points.size(), 2u);
}

struct BadParams {
  const char* name;
  WaypointParams p;
  const char* field;
};

WaypointParams with(void (*edit)(WaypointParams&)) {
  WaypointParams p = two_points();
  edit(p);
  return p;
}

class WaypointEngineValidate : public ::testing::TestWithParam<BadParams> {};

TEST_P(WaypointEngineValidate, NamesTheField) {
  const auto& c = GetParam();
  testing_support::expect_invalid_naming([&] { validate(c.p); }, c.field);
  EXPECT_THROW(WaypointEngine{c.p}, std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(
    Bad, WaypointEngineValidate,
    ::testing::Values(
        BadParams{"NoPoints", with([](WaypointParams& p) { p.points.clear(); }), "points"},
        BadParams{"NanPoint", with([](WaypointParams& p) { p.points[1].x() = std::nan(""); }), "points"},
        BadParams{"NegativeSpeed", with([](WaypointParams& p) { p.speed = -1; }), "speed"},
        BadParams{"ZeroCapture", with([](WaypointParams& p) { p.capture_radius = 0; }), "capture_radius"},
        BadParams{"NegativeSlip", with([](WaypointParams& p) { p.slip_radius = -1; }), "slip_radius"},
        BadParams{"NegativeRepeat", with([](WaypointParams& p) { p.repeat = -1; }), "repeat"},
        BadParams{"ZeroDamper", with([](WaypointParams& p) { p.lead_damper = 0; }), "lead_damper"},
        BadParams{"NegativeDamper", with([](WaypointParams& p) { p.lead_damper = -2; }), "lead_damper"}),
    [](const auto& tp) { return std::string(tp.param.name); });

TEST(WaypointEngineValidate, DefaultsWithPointsAreValid) {
  EXPECT_NO_THROW(validate(two_points()));
  WaypointParams p = two_points();
  p.slip_radius = 0;
  p.lead = -3;  // any value <= 0 is "off"
  p.lead_damper = 5;
  EXPECT_NO_THROW(validate(p));
}

}  // namespace
}  // namespace forehand::waypoint
