#include "ivp/objective.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <cmath>
#include <string>
#include <vector>

namespace forehand::ivp {
namespace {

// Course 0..3 (4 points) x speed 0..1 (2 points): small enough to write every value by hand.
const Domain kSmall{Axis{0, 3, 4}, Axis{0, 1, 2}};

Line line(std::initializer_list<double> v) {
  Line out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

// A grid that is zero except for one point.
Grid spike(int ci, int si, double value) {
  Grid g = Grid::Zero(kSmall.course.n, kSmall.speed.n);
  g(ci, si) = value;
  return g;
}

struct NormCase {
  const char* name;
  std::vector<double> in;
  double lo, hi;
  std::vector<double> out;
};

class IvpObjectiveNormalized : public ::testing::TestWithParam<NormCase> {};

TEST_P(IvpObjectiveNormalized, RescalesLine) {
  const auto& c = GetParam();
  const Line in = Eigen::Map<const Line>(c.in.data(), static_cast<Eigen::Index>(c.in.size()));
  const Line out = normalized(in, c.lo, c.hi);
  ASSERT_EQ(out.size(), in.size());
  for (Eigen::Index i = 0; i < out.size(); ++i) EXPECT_NEAR(out(i), c.out[static_cast<std::size_t>(i)], 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    Golden, IvpObjectiveNormalized,
    ::testing::Values(NormCase{"Stretch", {1, 2, 3}, 0, 10, {0, 5, 10}},
                      NormCase{"Shift", {-2, 0, 2}, 0, 100, {0, 50, 100}},
                      NormCase{"Shrink", {0, 400, 1000}, 0, 100, {0, 40, 100}},
                      NormCase{"FlatIsUnchanged", {5, 5, 5}, 0, 100, {5, 5, 5}}),
    [](const auto& tp) { return std::string(tp.param.name); });

TEST(IvpObjectiveNormalized, RescalesGrid) {
  Grid g(2, 2);
  g << 0, 1, 2, 4;
  const Grid n = normalized(g, 0, 100);  // (x - 0) * 100/4
  EXPECT_NEAR(n(0, 0), 0, 1e-12);
  EXPECT_NEAR(n(0, 1), 25, 1e-12);
  EXPECT_NEAR(n(1, 0), 50, 1e-12);
  EXPECT_NEAR(n(1, 1), 100, 1e-12);
}

TEST(IvpObjectiveLift, FromCourseIsConstantAlongSpeed) {
  const Grid g = from_course(kSmall, line({1, 2, 3, 4}));
  ASSERT_EQ(g.rows(), 4);
  ASSERT_EQ(g.cols(), 2);
  for (int ci = 0; ci < 4; ++ci) {
    EXPECT_EQ(g(ci, 0), ci + 1);
    EXPECT_EQ(g(ci, 1), ci + 1);
  }
}

TEST(IvpObjectiveLift, FromSpeedIsConstantAlongCourse) {
  const Grid g = from_speed(kSmall, line({7, 9}));
  ASSERT_EQ(g.rows(), 4);
  ASSERT_EQ(g.cols(), 2);
  for (int ci = 0; ci < 4; ++ci) {
    EXPECT_EQ(g(ci, 0), 7);
    EXPECT_EQ(g(ci, 1), 9);
  }
}

TEST(IvpObjectiveCouple, EvenSplit) {
  // course {0,10,20,10} -> {0,25,50,25}; speed {0,4} -> {0,50}; the sum already spans 0..100.
  const Grid g = couple(kSmall, line({0, 10, 20, 10}), line({0, 4}), 50);
  EXPECT_NEAR(g(0, 0), 0, 1e-12);
  EXPECT_NEAR(g(2, 1), 100, 1e-12);
  EXPECT_NEAR(g(1, 1), 75, 1e-12);
  EXPECT_NEAR(g(2, 0), 50, 1e-12);
  EXPECT_NEAR(g(3, 1), 75, 1e-12);
}

TEST(IvpObjectiveCouple, CoursePercentSetsTheSplit) {
  // course -> {0,40,80,40}; speed -> {0,20}.
  const Grid g = couple(kSmall, line({0, 10, 20, 10}), line({0, 4}), 80);
  EXPECT_NEAR(g(1, 1), 60, 1e-12);
  EXPECT_NEAR(g(2, 0), 80, 1e-12);
  EXPECT_NEAR(g(2, 1), 100, 1e-12);
}

TEST(IvpObjectiveCouple, FlatPartIsLeftAloneThenSumIsNormalised) {
  // speed {3,3} stays {3,3}; sum = {3,28,53,28} per row, rescaled (x - 3) * 2.
  const Grid g = couple(kSmall, line({0, 10, 20, 10}), line({3, 3}), 50);
  EXPECT_NEAR(g(0, 0), 0, 1e-12);
  EXPECT_NEAR(g(1, 0), 50, 1e-12);
  EXPECT_NEAR(g(2, 1), 100, 1e-12);
}

class IvpObjectiveSolveDropsWeight : public ::testing::TestWithParam<double> {};

TEST_P(IvpObjectiveSolveDropsWeight, NonPositiveOrNanWeightIsIgnored) {
  // The dropped function would win (1000 * 100 at (3,1) against 10 * 50 at (1,0)) if counted.
  const std::vector<Objective> ofs{{"a", 10, spike(1, 0, 50)}, {"b", GetParam(), spike(3, 1, 100)}};
  const Decision r = solve(kSmall, ofs);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.course_index, 1);
  EXPECT_EQ(r.speed_index, 0);
  EXPECT_NEAR(r.utility, 500, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Weights, IvpObjectiveSolveDropsWeight, ::testing::Values(0.0, -5.0, std::nan("")));

TEST(IvpObjectiveSolve, NothingToSolveIsNotOk) {
  EXPECT_FALSE(solve(kSmall, {}).ok);
  EXPECT_FALSE(solve(kSmall, {{"a", 0, spike(0, 0, 1)}}).ok);
}

TEST(IvpObjectiveSolve, RangeAbove100IsNormalised) {
  // a spans 0..1000 -> 0..100, so (1,0) becomes 95; b adds 10 there: 105 beats a's 100 at (0,0).
  // Unnormalised, (0,0) = 1000 would beat (1,0) = 960.
  Grid a = spike(0, 0, 1000);
  a(1, 0) = 950;
  const Decision r = solve(kSmall, {{"a", 1, a}, {"b", 1, spike(1, 0, 10)}});
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.course_index, 1);
  EXPECT_EQ(r.speed_index, 0);
  EXPECT_NEAR(r.utility, 105, 1e-9);
}

TEST(IvpObjectiveSolve, RangeOf100IsKeptAsIs) {
  // 50..150 spans exactly 100: left alone, so the utility at (0,0) is 150, not 100.
  const Grid a = Grid::Constant(4, 2, 50) + spike(0, 0, 100);
  const Decision r = solve(kSmall, {{"a", 1, a}, {"b", 1, spike(1, 0, 60)}});  // (1,0) = 110
  EXPECT_EQ(r.course_index, 0);
  EXPECT_EQ(r.speed_index, 0);
  EXPECT_NEAR(r.utility, 150, 1e-9);
}

TEST(IvpObjectiveSolve, ExactArgmax) {
  Grid g(4, 2);
  g << 10, 20,   // course 0
      30, 40,    // course 1
      99.5, 70,  // course 2: the single maximum
      99.4, 1;   // course 3
  const Decision r = solve(kSmall, {{"a", 2, g}});
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.course_index, 2);
  EXPECT_EQ(r.speed_index, 0);
  EXPECT_DOUBLE_EQ(r.course, 2);
  EXPECT_DOUBLE_EQ(r.speed, 0);
  EXPECT_NEAR(r.utility, 199, 1e-9);
}

TEST(IvpObjectiveSolve, FlatTieGoesToHighestIndex) {
  const Decision r = solve(kSmall, {{"a", 1, Grid(Grid::Constant(4, 2, 7))}});
  EXPECT_EQ(r.course_index, 3);
  EXPECT_EQ(r.speed_index, 1);
}

TEST(IvpObjectiveSolve, TieBreakIsCourseMajor) {
  // Flattened course-major, (1,1) is 1*2+1 = 3 and (2,0) is 2*2+0 = 4: (2,0) wins. Speed-major
  // flattening would have picked (1,1).
  const Grid g = spike(1, 1, 80) + spike(2, 0, 80);
  const Decision ab = solve(kSmall, {{"a", 1, g}, {"b", 1, Grid(Grid::Zero(4, 2))}});
  const Decision ba = solve(kSmall, {{"b", 1, Grid(Grid::Zero(4, 2))}, {"a", 1, g}});
  EXPECT_EQ(ab.course_index, 2);
  EXPECT_EQ(ab.speed_index, 0);
  EXPECT_EQ(ba.course_index, ab.course_index);
  EXPECT_EQ(ba.speed_index, ab.speed_index);
}

TEST(IvpObjectiveSolve, FastArgmaxMatchesTheCellByCellRule) {
  // Random grids with many ties (values on a coarse lattice): the solver's answer is the last
  // maximum in course-major order, as a plain scan of every cell finds it.
  const Domain d;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> level(0, 4);
  for (int trial = 0; trial < 200; ++trial) {
    Grid g(d.course.n, d.speed.n);
    for (int ci = 0; ci < d.course.n; ++ci)
      for (int si = 0; si < d.speed.n; ++si) g(ci, si) = 25.0 * level(rng);
    int want_c = 0, want_s = 0;
    double best = -1;
    for (int ci = 0; ci < d.course.n; ++ci)
      for (int si = 0; si < d.speed.n; ++si)
        if (g(ci, si) >= best) {
          best = g(ci, si);
          want_c = ci;
          want_s = si;
        }
    const Decision r = solve(d, {{"g", 1, g}});
    ASSERT_EQ(r.course_index, want_c) << "trial " << trial;
    ASSERT_EQ(r.speed_index, want_s) << "trial " << trial;
  }
  Grid nan = Grid::Constant(d.course.n, d.speed.n, 50);
  nan(3, 4) = std::nan("");
  nan(2, 1) = 60;
  const Decision r = solve(d, {{"n", 1, nan}});
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.course_index, 2);  // NaN cells are skipped
  EXPECT_EQ(r.speed_index, 1);
}

TEST(IvpObjectiveCouple, PartsSumToTheCoupledGrid) {
  const Line c = line({0, 10, 20, 10});
  for (const Line& s : {line({0, 4}), line({3, 3})}) {
    const Grid want = couple(kSmall, c, s, 50);
    const Function f = couple_parts(c, s, 50);
    ASSERT_TRUE(f.separable());
    EXPECT_LT((f.grid() - want).abs().maxCoeff(), 1e-12);
  }
}

TEST(IvpObjectiveSolve, SeparableFunctionsGiveTheGridAnswer) {
  // Separable functions on a coarse lattice (many ties, exact sums): solved line by line they
  // give the same point and utility as the same functions handed over as grids, with the same
  // weights and the normalisation of a range above 100.
  const Domain d;
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> level(0, 4);
  auto lattice = [&](int n, double step) {
    Line v(n);
    for (int i = 0; i < n; ++i) v(i) = step * level(rng);
    return v;
  };
  for (int trial = 0; trial < 200; ++trial) {
    const Separable a{lattice(d.course.n, 25), lattice(d.speed.n, 25)};  // range up to 200: normalised
    const Separable b = speed_only(d, lattice(d.speed.n, 10));
    const Separable c{lattice(d.course.n, 5), Line::Zero(d.speed.n)};
    const std::vector<Objective> parts{{"a", 2, a}, {"b", 1, b}, {"c", 4, c}};
    const std::vector<Objective> grids{{"a", 2, Function(a).grid()}, {"b", 1, Function(b).grid()}, {"c", 4, Function(c).grid()}};
    const Decision fast = solve(d, parts);
    const Decision full = solve(d, grids);
    ASSERT_TRUE(fast.ok);
    ASSERT_EQ(fast.course_index, full.course_index) << "trial " << trial;
    ASSERT_EQ(fast.speed_index, full.speed_index) << "trial " << trial;
    ASSERT_NEAR(fast.utility, full.utility, 1e-9) << "trial " << trial;
  }
}

TEST(IvpObjectiveSolve, SeparableAndGridFunctionsMix) {
  // A grid function (a spike) beside a separable one: the sum is not separable, and the spike wins.
  const Grid spike_at = spike(1, 0, 100);
  const Separable flat_ish{line({0, 10, 20, 30}), line({0, 5})};
  const Decision r = solve(kSmall, {{"spike", 1, spike_at}, {"wpt", 1, flat_ish}});
  EXPECT_EQ(r.course_index, 1);
  EXPECT_EQ(r.speed_index, 0);
  EXPECT_NEAR(r.utility, 110, 1e-9);
  const Decision alone = solve(kSmall, {{"wpt", 1, flat_ish}});
  EXPECT_EQ(alone.course_index, 3);
  EXPECT_EQ(alone.speed_index, 1);
}

struct TradeCase {
  const char* name;
  double pwt_a, pwt_b;
  int course_index;
};

class IvpObjectiveSolveTradeOff : public ::testing::TestWithParam<TradeCase> {};

TEST_P(IvpObjectiveSolveTradeOff, WeightsDecide) {
  // a likes course 0 (100) and tolerates 1 (80); b likes course 2 (100) and tolerates 1 (80).
  // Equal weights: course 1 scores 160 against 100. Weights 5:1: course 0 = 500, 1 = 480.
  const auto& c = GetParam();
  const Grid a = from_course(kSmall, line({100, 80, 0, 0}));
  const Grid b = from_course(kSmall, line({0, 80, 100, 0}));
  const Decision r = solve(kSmall, {{"a", c.pwt_a, a}, {"b", c.pwt_b, b}});
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.course_index, c.course_index);
  EXPECT_EQ(r.speed_index, 1);  // speed is flat in both: the upper index
}

INSTANTIATE_TEST_SUITE_P(Golden, IvpObjectiveSolveTradeOff,
                         ::testing::Values(TradeCase{"Compromise", 1, 1, 1}, TradeCase{"AWins", 5, 1, 0},
                                           TradeCase{"BWins", 1, 5, 2},
                                           TradeCase{"StillCompromise", 3, 1, 1}),  // 300 vs 320
                         [](const auto& tp) { return std::string(tp.param.name); });

}  // namespace
}  // namespace forehand::ivp
