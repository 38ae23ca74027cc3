#include "geom/angles.hpp"

#include <gtest/gtest.h>

namespace forehand::geom {
namespace {

struct WrapCase {
  double in, wrap360, wrap180;
};

class AngleWrap : public ::testing::TestWithParam<WrapCase> {};

TEST_P(AngleWrap, WrapsToBothRanges) {
  const auto& c = GetParam();
  EXPECT_NEAR(angle360(c.in), c.wrap360, 1e-12);
  EXPECT_NEAR(angle180(c.in), c.wrap180, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Golden, AngleWrap,
                         ::testing::Values(WrapCase{0, 0, 0}, WrapCase{360, 0, 0}, WrapCase{-1, 359, -1},
                                           WrapCase{180, 180, 180}, WrapCase{-180, 180, 180},
                                           WrapCase{540, 180, 180}, WrapCase{725, 5, 5},
                                           WrapCase{190, 190, -170}, WrapCase{-1e-17, 0, 0}));

TEST(Bearing, CompassConvention) {
  const Vec2 o{0, 0};
  EXPECT_NEAR(bearing(o, {0, 10}), 0, 1e-12);
  EXPECT_NEAR(bearing(o, {10, 0}), 90, 1e-12);
  EXPECT_NEAR(bearing(o, {0, -10}), 180, 1e-12);
  EXPECT_NEAR(bearing(o, {-10, 0}), 270, 1e-12);
  EXPECT_EQ(bearing(o, o), 0.0);
}

TEST(RelativeBearing, MeasuredFromTheBow) {
  // Heading east, a target due north is on the port side at 270.
  EXPECT_NEAR(relative_bearing({0, 0}, 90, {0, 10}), 270, 1e-12);
  EXPECT_NEAR(relative_bearing({0, 0}, 350, {10, 10}), 55, 1e-9);
}

TEST(HeadingDiff, AcrossNorth) {
  EXPECT_NEAR(heading_diff(359, 1), 2, 1e-12);
  EXPECT_NEAR(heading_diff(90, 270), 180, 1e-12);
}

TEST(Segment, ClosestPointIsClamped) {
  const Vec2 a{0, 0}, b{10, 0};
  EXPECT_TRUE(closest_point_on_segment(a, b, {5, 3}).isApprox(Vec2(5, 0)));
  EXPECT_TRUE(closest_point_on_segment(a, b, {-5, 3}).isApprox(Vec2(0, 0)));
  EXPECT_TRUE(closest_point_on_segment(a, b, {15, -3}).isApprox(Vec2(10, 0)));
}

}  // namespace
}  // namespace forehand::geom
