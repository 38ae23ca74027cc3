// Lane exposure on hand-built tracks through the square lane x 0..10, y 0..10.
#include "density/lane_exposure.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace forehand::density {
namespace {

using geom::Vec2;

ConvexPolygon square() { return ConvexPolygon({{0, 0}, {10, 0}, {10, 10}, {0, 10}}); }

TEST(LaneExposure, OnePassAlongAHalfInsideEdgeRule) {
  // Along y = 5 at 2 m/s, a sample a second: x = -4, -2, 0, ..., 14 (t = 0..9). Inside (boundary
  // included) at x = 0..10, t = 2..7: five whole pieces (5 s, 10 m) and the two edge pieces by
  // half (0.5 s, 1 m each): 6 s and 12 m inside; 9 pieces of 2 m in all.
  LaneExposure e(square());
  for (int k = 0; k < 7; ++k) e.add(k, Vec2(-4 + 2 * k, 5));
  EXPECT_EQ(e.transits(), 0);  // still inside at x = 8: not through yet
  EXPECT_EQ(e.visits(), 1);
  for (int k = 7; k < 10; ++k) e.add(k, Vec2(-4 + 2 * k, 5));
  EXPECT_EQ(e.transits(), 1);  // in at (0, 5), out at (12, 5): 12 m >= half the width, 5 m
  EXPECT_DOUBLE_EQ(e.time_inside_s(), 6);
  EXPECT_DOUBLE_EQ(e.distance_inside_m(), 12);
  EXPECT_DOUBLE_EQ(e.distance_m(), 18);
}

TEST(LaneExposure, ReentryWithinRejoinTimeIsTheSameVisit) {
  LaneExposure e(square(), 30);
  e.add(0, {5, 5});    // starts inside: transit 1
  e.add(1, {12, 5});   // leaves at t = 1
  e.add(20, {8, 5});   // back after 19 s <= 30: the same visit
  e.add(21, {12, 5});  // leaves at t = 21
  e.add(52, {8, 5});   // back after 31 s > 30: transit 2
  e.add(52, {-50, 5}); // not newer: ignored
  // Two visits; the first (in at (5, 5), last out at (12, 5): 7 m) went through, the second is
  // still inside at the end.
  EXPECT_EQ(e.visits(), 2);
  EXPECT_EQ(e.transits(), 1);
  // Inside time: pieces 0-1 half (0.5), 1-20 half (9.5), 20-21 half (0.5), 21-52 half (15.5).
  EXPECT_DOUBLE_EQ(e.time_inside_s(), 26);
  EXPECT_DOUBLE_EQ(e.distance_m(), 7 + 4 + 4 + 4);
}

TEST(LaneExposure, TurningBackIsAVisitNotATransit) {
  // In at (0, 5), 3 m in, and back out west at (-2, 5): 2 m from the entry, under half the width.
  LaneExposure e(square());
  e.add(0, {-2, 5});
  e.add(1, {0, 5});
  e.add(2, {3, 5});
  e.add(3, {-2, 5});
  EXPECT_EQ(e.visits(), 1);
  EXPECT_EQ(e.transits(), 0);
  // A long, thin lane: the half width (not the length) decides. 50 x 360 m like the thesis lane,
  // crossed east-west: 25 m is enough.
  LaneExposure thin(ConvexPolygon({{60, 90}, {110, 90}, {110, -270}, {60, -270}}));
  thin.add(0, {50, -75});
  thin.add(1, {70, -75});
  thin.add(2, {95, -75});
  thin.add(3, {115, -75});
  EXPECT_EQ(thin.transits(), 1);
}

TEST(LaneExposure, NeverInsideAndBadRejoin) {
  LaneExposure e(square());
  e.add(0, {-5, -5});
  e.add(1, {-5, 20});
  EXPECT_EQ(e.transits(), 0);
  EXPECT_DOUBLE_EQ(e.time_inside_s(), 0);
  EXPECT_DOUBLE_EQ(e.distance_m(), 25);
  EXPECT_THROW(LaneExposure(square(), -1), std::invalid_argument);
}

}  // namespace
}  // namespace forehand::density
