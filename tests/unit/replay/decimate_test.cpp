#include "tools/replay/decimate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace forehand::replay {
namespace {

// 10 Hz poses of a vessel moving with velocity (vx, vy) from the last pose for `seconds`.
void sail(std::vector<Pose>& p, double seconds, double vx, double vy) {
  Pose q = p.empty() ? Pose{} : p.back();
  for (int i = 0; i < static_cast<int>(std::lround(seconds * 10)); ++i) {
    q.t += 0.1;
    q.x += 0.1 * vx;
    q.y += 0.1 * vy;
    p.push_back(q);
  }
}

// A turning circle of radius r at speed v, starting at the last pose.
void circle(std::vector<Pose>& p, double seconds, double r, double v) {
  const Pose o = p.back();
  for (int i = 1; i <= static_cast<int>(std::lround(seconds * 10)); ++i) {
    const double a = v * 0.1 * i / r;
    p.push_back({o.t + 0.1 * i, o.x + r * std::sin(a), o.y + r * (1 - std::cos(a)), 0, v});
  }
}

std::vector<Pose> evenly(const std::vector<Pose>& p, size_t n) {
  std::vector<Pose> out;
  for (size_t k = 0; k < n; ++k) out.push_back(p[k * (p.size() - 1) / (n - 1)]);
  return out;
}

void expect_subsequence_with_ends(const std::vector<Pose>& all, const std::vector<Pose>& kept) {
  ASSERT_GE(kept.size(), 2u);
  EXPECT_DOUBLE_EQ(kept.front().t, all.front().t);
  EXPECT_DOUBLE_EQ(kept.back().t, all.back().t);
  for (size_t i = 1; i < kept.size(); ++i) EXPECT_GT(kept[i].t, kept[i - 1].t);
}

TEST(ReplayDecimate, StraightRunAtConstantSpeedNeedsTwoPoses) {
  std::vector<Pose> p{{0, 0, 0, 90, 2}};
  sail(p, 1000, 2, 0);
  const auto kept = decimate(p, 4000);
  EXPECT_EQ(kept.size(), 2u);
  expect_subsequence_with_ends(p, kept);
  EXPECT_LT(interpolation_error(p, kept), 0.01);
}

TEST(ReplayDecimate, AStopKeepsItsStartAndEndInTime) {
  std::vector<Pose> p{{0, 0, 0, 90, 1}};
  sail(p, 100, 1, 0);
  sail(p, 100, 0, 0);  // stopped at (100, 0)
  sail(p, 100, 0, 1);
  const auto kept = decimate(p, 10);
  ASSERT_EQ(kept.size(), 4u);
  EXPECT_NEAR(kept[1].t, 100, 1e-6);
  EXPECT_NEAR(kept[2].t, 200, 1e-6);
  EXPECT_LT(interpolation_error(p, kept), 0.01);
}

TEST(ReplayDecimate, SpendsTheBudgetWhereTheTrackBendsBetterThanEvenSpacing) {
  std::vector<Pose> p{{0, 0, 0, 90, 2}};
  sail(p, 300, 2, 0);
  circle(p, 100, 15, 2);
  sail(p, 200, 0, 0);
  sail(p, 300, 0, -2);
  const size_t budget = 120;
  const auto kept = decimate(p, budget);
  EXPECT_LE(kept.size(), budget);
  expect_subsequence_with_ends(p, kept);
  const double ours = interpolation_error(p, kept), even = interpolation_error(p, evenly(p, budget));
  EXPECT_LT(ours, 0.25);
  EXPECT_LT(ours, even / 4) << "ours " << ours << " m, evenly spaced " << even << " m";
}

TEST(ReplayDecimate, NeverExceedsTheBudgetOnANoisyTrack) {
  std::mt19937 rng(5);
  std::normal_distribution<double> step(0, 1);
  std::vector<Pose> p;
  Pose q{};
  for (int i = 0; i < 20000; ++i) {
    q.t += 0.1;
    q.x += step(rng);
    q.y += step(rng);
    p.push_back(q);
  }
  for (size_t budget : {2u, 3u, 100u, 5000u}) {
    const auto kept = decimate(p, budget);
    EXPECT_EQ(kept.size(), budget);
    expect_subsequence_with_ends(p, kept);
  }
}

TEST(ReplayDecimate, ShortTracksAreUntouchedAndABudgetBelowTwoIsRejected) {
  std::vector<Pose> p{{0, 0, 0, 0, 0}, {1, 5, 5, 0, 0}};
  EXPECT_EQ(decimate(p, 2).size(), 2u);
  EXPECT_EQ(decimate({p[0]}, 2).size(), 1u);
  EXPECT_TRUE(decimate({}, 5).empty());
  EXPECT_THROW(decimate(p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace forehand::replay
