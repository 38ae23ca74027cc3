#include "marine/step_response.hpp"

#include <gtest/gtest.h>

namespace forehand::marine {
namespace {

// A ramp 90 -> 190 over 0..10 s then back to 180: crossings interpolate, overshoot is 10.
std::vector<Sample> ramp() {
  std::vector<Sample> s;
  for (int i = 0; i <= 10; ++i) s.push_back({static_cast<double>(i), 90 + 10.0 * i});
  s.push_back({11, 180});
  return s;
}

TEST(StepResponse, FirstCrossingInterpolatesBetweenSamples) {
  const auto s = ramp();
  EXPECT_DOUBLE_EQ(*first_crossing(s, 0, 170, true), 8.0);
  EXPECT_DOUBLE_EQ(*first_crossing(s, 0, 175, true), 8.5);
  EXPECT_DOUBLE_EQ(*first_crossing(s, 9.5, 175, true), 10.0);  // from inside the window: the first sample that has it
  EXPECT_DOUBLE_EQ(*first_crossing(s, 0, 185, false), 0.0);    // falling: 90 is already below
  EXPECT_DOUBLE_EQ(*first_crossing(s, 10, 185, false), 10.5);  // 190 at 10 -> 180 at 11 crosses 185 halfway
  EXPECT_DOUBLE_EQ(*first_crossing(s, 10.5, 185, false), 11.0);  // no sample before it inside the window
  EXPECT_FALSE(first_crossing(s, 0, 200, true));
}

TEST(StepResponse, OvershootIsHowFarPastTheTarget) {
  const auto s = ramp();
  EXPECT_DOUBLE_EQ(overshoot(s, 0, 180, true), 10.0);
  EXPECT_DOUBLE_EQ(overshoot(s, 0, 200, true), 0.0);
  EXPECT_DOUBLE_EQ(overshoot(s, 0, 100, false), 10.0);  // falling: below 100 by 10 at t = 0
}

TEST(StepResponse, MeanRateBetweenTwoLevels) {
  // 4 m/s, then down at 0.5 m/s^2 from t = 2 to 1 m/s at t = 8.
  std::vector<Sample> s;
  for (int i = 0; i <= 120; ++i) {
    const double t = 0.1 * i;
    s.push_back({t, t < 2 ? 4 : std::max(1.0, 4 - 0.5 * (t - 2))});
  }
  EXPECT_NEAR(*mean_rate(s, 0, 3.9, 1.1), -0.5, 1e-9);
  EXPECT_FALSE(mean_rate(s, 0, 3.9, 0.5));
}

TEST(StepResponse, PathLength) {
  EXPECT_DOUBLE_EQ(path_length({{0, 0}, {3, 4}, {3, 10}}), 11.0);
  EXPECT_DOUBLE_EQ(path_length({{1, 1}}), 0.0);
}

}  // namespace
}  // namespace forehand::marine
