#include "density/sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "density/counter.hpp"

namespace forehand::density {
namespace {

TEST(DensitySweep, MatchesTheTransitCounterAlongEachCourse) {
  const ivp::Domain d;  // 360 x 26
  const std::vector<ContactState> c{{{50, 50}, 180, 1}, {{-40, 10}, 90, 0.5}, {{0, 80}, 200, 2}};
  SweepParams p;
  p.range_limit = 10;
  p.distance = 100;
  p.max_time = 1000;
  const Sweep s = sweep(d, {0, 0}, c, p);
  ASSERT_EQ(s.peak.rows(), 360);
  ASSERT_EQ(s.peak.cols(), 26);
  const auto exact = make_exact(10);
  for (int ci : {0, 45, 90, 180, 271}) {
    const geom::Vec2 goal = geom::heading_vector(d.course.value(ci)) * 100;
    const Transit t({0, 0}, goal, c);
    for (int si = 1; si < d.speed.n; ++si) {
      const SpeedCount e = exact->count(t, d.speed.value(si));
      EXPECT_EQ(s.peak(ci, si), e.peak) << "course " << ci << " speed " << d.speed.value(si);
      EXPECT_NEAR(s.min_range(ci, si), e.min_range, 1e-9);
      EXPECT_EQ(s.closest(ci, si), e.closest);
      EXPECT_DOUBLE_EQ(s.utility(ci, si), 100 - 20 * e.peak);
    }
  }
  // Heading east at 1 m/s meets the crossing contact; the same run west does not.
  EXPECT_EQ(s.peak(90, 5), 1);
  EXPECT_EQ(s.peak(270, 5), 0);
}

TEST(DensitySweep, SpeedZeroWaitsForMaxTime) {
  ivp::Domain d;
  d.course = {0, 0, 1};
  SweepParams p;
  p.range_limit = 10;
  p.distance = 100;
  p.max_time = 60;
  // A contact 50 m north heading south at 1 m/s reaches ownship after 50 s: within max_time.
  const std::vector<ContactState> c{{{0, 50}, 180, 1}};
  EXPECT_EQ(sweep(d, {0, 0}, c, p).peak(0, 0), 1);
  p.max_time = 30;
  const Sweep s = sweep(d, {0, 0}, c, p);
  EXPECT_EQ(s.peak(0, 0), 0);
  EXPECT_NEAR(s.min_range(0, 0), 20, 1e-9);
  p.distance = 0;
  EXPECT_THROW(sweep(d, {0, 0}, c, p), std::invalid_argument);
}

TEST(DensitySweep, NoContactsIsFlat) {
  const ivp::Domain d;
  const Sweep s = sweep(d, {0, 0}, {}, SweepParams{});
  EXPECT_EQ(s.peak.maxCoeff(), 0);
  EXPECT_EQ(s.utility.minCoeff(), 100);
  EXPECT_EQ(s.closest.maxCoeff(), -1);
}

}  // namespace
}  // namespace forehand::density
