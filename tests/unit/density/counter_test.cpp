#include "density/counter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace forehand::density {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRange = 10;

// Ownship at the origin heading for (100, 0) unless the case says otherwise: at speed u it is
// at (u t, 0) until t = 100 / u.
struct Case {
  const char* name;
  std::vector<ContactState> contacts;
  geom::Vec2 goal;
  double speed;
  int peak;              // both methods
  double exact_min;      // metres; kInf for none
  double stepped_min;    // step 1 s: sampled at t = 1, 2, ... < T
  int closest;
};

class DensityCounterTable : public ::testing::TestWithParam<Case> {};

TEST_P(DensityCounterTable, ExactAndSteppedAgreeWithHandValues) {
  const Case& c = GetParam();
  const Transit t({0, 0}, c.goal, c.contacts);
  const SpeedCount e = make_exact(kRange)->count(t, c.speed);
  const SpeedCount s = make_stepped(kRange, 1.0)->count(t, c.speed);
  EXPECT_EQ(e.peak, c.peak) << "exact";
  EXPECT_EQ(s.peak, c.peak) << "stepped";
  EXPECT_EQ(e.closest, c.closest);
  EXPECT_EQ(s.closest, c.closest);
  if (std::isinf(c.exact_min)) {
    EXPECT_TRUE(std::isinf(e.min_range));
  } else {
    EXPECT_NEAR(e.min_range, c.exact_min, 1e-5);  // a square root of a cancelled difference
  }
  if (std::isinf(c.stepped_min)) {
    EXPECT_TRUE(std::isinf(s.min_range));
  } else {
    EXPECT_NEAR(s.min_range, c.stepped_min, 1e-9);
  }
  EXPECT_DOUBLE_EQ(e.speed, c.speed);
}

const geom::Vec2 kEast{100, 0};

INSTANTIATE_TEST_SUITE_P(
    DensityGolden, DensityCounterTable,
    ::testing::Values(
        Case{"NoContacts", {}, kEast, 1, 0, kInf, kInf, -1},
        // Due south at 1 m/s from (50, 50): at t = 50 both are at (50, 0).
        Case{"CrossingAheadCollides", {{{50, 50}, 180, 1}}, kEast, 1, 1, 0, 0, 0},
        // The same contact at 2 m/s: r0 = (50, 50), w = (-2, -1), closest at s = 30: (-10, 20).
        Case{"CrossingAheadFastPassesClear", {{{50, 50}, 180, 1}}, kEast, 2, 0, std::sqrt(500.0), std::sqrt(500.0), 0},
        // Slower contact ahead on the track: |20 - 0.5 s| < 10 for s in (20, 60).
        Case{"Overtaking", {{{20, 0}, 90, 0.5}}, kEast, 1, 1, 0, 0, 0},
        // Astern and opening: 20 m at s = 0, 22 m at the first step.
        Case{"Receding", {{{-20, 0}, 270, 1}}, kEast, 1, 0, 20, 22, 0},
        // Three contacts abreast crossing at once: 0, 3 and 6 m off at t = 50.
        Case{"ManyAtOnce", {{{50, 50}, 180, 1}, {{50, 53}, 180, 1}, {{50, 56}, 180, 1}}, kEast, 1, 3, 0, 0, 0},
        // Two contacts in range at different times: the peak counts simultaneous contacts only.
        Case{"ManyOneAtATime", {{{20, 20}, 180, 1}, {{80, 83}, 180, 1}}, kEast, 1, 1, 0, 0, 0},
        // The goal is behind ownship: it runs west, away from the crossing contact.
        Case{"GoalBehind", {{{50, 50}, 180, 1}}, geom::Vec2{-100, 0}, 1, 0, std::sqrt(50.0 * 50 + 50 * 50),
             std::sqrt(51.0 * 51 + 49 * 49), 0},
        // Already at the goal: no transit, nothing predicted.
        Case{"ZeroDistanceToGoal", {{{5, 0}, 0, 0}}, geom::Vec2{0, 0}, 1, 0, kInf, kInf, -1},
        // The slowest candidate speed: 1000 s to the goal; the contact waits at (50, 0).
        Case{"SlowestSpeed", {{{50, 0}, 0, 0}}, kEast, 0.1, 1, 0, 0, 0},
        // The fastest: T = 20 s, 5 m/s meets the stationary contact at (50, 0) at t = 10.
        Case{"FastestSpeed", {{{50, 0}, 0, 0}}, kEast, 5, 1, 0, 0, 0},
        // Arrival before anything happens: fastest speed reaches (100, 0) at t = 20, the contact at (150, 0) never closer than 50.
        Case{"ArrivesFirst", {{{150, 0}, 0, 0}}, kEast, 5, 0, 50, 55, 0}),
    [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

TEST(DensityCounter, RejectsBadSpeedsAndParameters) {
  const Transit t({0, 0}, {100, 0}, {});
  EXPECT_THROW(make_exact(kRange)->count(t, 0), std::invalid_argument);
  EXPECT_THROW(make_stepped(kRange, 1)->count(t, -1), std::invalid_argument);
  EXPECT_THROW(make_exact(0), std::invalid_argument);
  EXPECT_THROW(make_stepped(10, 0), std::invalid_argument);
  EXPECT_THROW(method_from_string("exakt"), std::invalid_argument);
  CounterParams p;
  p.speed_step = 6;
  EXPECT_THROW(DensityCounter{p}, std::invalid_argument);
}

TEST(DensityCounter, CandidateSpeedsAreTheThesisGrid) {
  const auto s = candidate_speeds(5, 0.1);
  ASSERT_EQ(s.size(), 50u);
  EXPECT_DOUBLE_EQ(s.front(), 0.1);
  EXPECT_DOUBLE_EQ(s[29], 3.0);
  EXPECT_DOUBLE_EQ(s.back(), 5.0);
  EXPECT_EQ(candidate_speeds(15, 0.1).size(), 150u);
}

TEST(DensityCounter, ClosestIsTheContactGivingTheMinimumRange) {
  // The thesis app named the contact nearest at the last step; here it is the one of min_range.
  const std::vector<ContactState> c{{{50, 50}, 180, 1}, {{99, 5}, 0, 0}};
  const DensityCounter counter({Method::stepped, 10, 1, 1, 1, {}});
  const auto t = counter.count({0, 0}, {100, 0}, c);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].closest, 0);
  EXPECT_NEAR(t[0].min_range, 0, 1e-9);
  EXPECT_EQ(t[0].peak, 1);  // in range at different times
}

TEST(DensityUtility, ThesisDefaultsFloorAndScaling) {
  UtilityParams u;
  EXPECT_EQ(utility(u, 0, 4), 100);
  EXPECT_EQ(utility(u, 1, 4), 80);
  EXPECT_EQ(utility(u, 4, 4), 20);
  // Ten contacts: 20 each would go below 0, so each costs 10.
  EXPECT_EQ(utility(u, 3, 10), 70);
  EXPECT_EQ(utility(u, 10, 10), 0);
  u.scale_with_contacts = false;
  EXPECT_EQ(utility(u, 7, 10), 0);  // floored, not -40
  u.floor = 30;
  EXPECT_EQ(utility(u, 3, 10), 40);
  EXPECT_EQ(utility(u, 4, 10), 30);
  u.penalty = 25;
  u.floor = 0;
  EXPECT_EQ(utility(u, 2, 4), 50);
  UtilityParams bad;
  bad.floor = 100;
  EXPECT_THROW(validate(bad), std::invalid_argument);
}

// A contact crossing fast enough that it is inside 10 m for 0.2 s, between two whole seconds:
// closest approach 9.95 m at s = 50.5 with relative velocity w = (-1, -10).
std::vector<ContactState> grazing_contact() {
  const geom::Vec2 w{-1, -10};
  const geom::Vec2 normal = geom::Vec2{10, -1} / std::sqrt(101.0);
  const geom::Vec2 at_cpa = 9.95 * normal;
  const geom::Vec2 r0 = at_cpa - w * 50.5;
  return {{r0, 180, 10}};  // velocity (0, -10) = w + ownship's (1, 0)
}

TEST(DensityCounter, GrazingPassMissedBySteppedIsCaughtByExact) {
  const auto c = grazing_contact();
  const Transit t({0, 0}, {1000, 0}, c);
  const SpeedCount e = make_exact(kRange)->count(t, 1);
  const SpeedCount s = make_stepped(kRange, 1)->count(t, 1);
  EXPECT_EQ(e.peak, 1);
  EXPECT_NEAR(e.min_range, 9.95, 1e-9);
  EXPECT_NEAR(e.peak_time, 50.5 - std::sqrt(100 - 9.95 * 9.95) / std::sqrt(101.0), 1e-9);
  EXPECT_EQ(s.peak, 0) << "the stepped method samples t = 50 and 51 only";
  EXPECT_GT(s.min_range, kRange);
}

TEST(DensityCounter, SteppedConvergesToExactAsTheStepShrinks) {
  // Thesis geometry: nelson (-250,-75) -> (420,-75), four contacts shuttling in the lane.
  const std::vector<ContactState> c{{{67, 80}, 180, 1.6}, {{97, 85}, 180, 1.8}, {{61, -260}, 0, 1.5}, {{91, -255}, 0, 4.5}};
  const geom::Vec2 own{-250, -75}, goal{420, -75};
  CounterParams p;
  p.range_limit = 70;
  const auto exact = DensityCounter(p).count(own, goal, c);
  double prev_err = kInf;
  for (double step : {1.0, 0.1, 0.01}) {
    p.method = Method::stepped;
    p.step = step;
    const auto stepped = DensityCounter(p).count(own, goal, c);
    ASSERT_EQ(stepped.size(), exact.size());
    double err = 0;
    int peak_diff = 0;
    for (size_t i = 0; i < exact.size(); ++i) {
      err = std::max(err, std::fabs(stepped[i].min_range - exact[i].min_range));
      peak_diff += std::abs(stepped[i].peak - exact[i].peak);
      EXPECT_LE(stepped[i].peak, exact[i].peak) << "sampling can only miss overlaps, speed " << exact[i].speed;
      EXPECT_GE(stepped[i].min_range, exact[i].min_range - 1e-9);
    }
    // The sampled minimum is at most half a step of relative motion (< 10 m/s) away.
    EXPECT_LE(err, 10 * step) << "step " << step;
    EXPECT_LE(err, prev_err);
    prev_err = err;
    if (step == 0.01) {
      EXPECT_EQ(peak_diff, 0);
    }
  }
  int any = 0;
  for (const auto& s : exact) any += s.peak;
  EXPECT_GT(any, 0) << "the geometry should put some contact in range at some speed";
}

}  // namespace
}  // namespace forehand::density
