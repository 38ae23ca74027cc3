// The solver's hard constraints (ivp::Constraint): the argmax is limited to the points every
// constraint allows; when none is allowed, constraints are dropped weakest tier first and, within
// a tier, from the lowest-priority objective up, and the decision lists what it dropped.

#include <gtest/gtest.h>

#include "ivp/objective.hpp"

namespace forehand::ivp {
namespace {

const Domain kSmall{Axis{0, 3, 4}, Axis{0, 1, 2}};  // courses 0..3, speeds 0, 1: 8 points

// Utility rising with the flattened index: unconstrained, the last point (3, 1) wins.
Grid rising() {
  Grid g(4, 2);
  for (int c = 0; c < 4; ++c)
    for (int s = 0; s < 2; ++s) g(c, s) = 10 * c + s;
  return g;
}

Grid zero() { return Grid::Zero(4, 2); }

Mask only(int c, int s) {
  Mask m = Mask::Constant(4, 2, false);
  m(c, s) = true;
  return m;
}

Mask all_but(int c, int s) {
  Mask m = Mask::Constant(4, 2, true);
  m(c, s) = false;
  return m;
}

TEST(IvpSolverConstraints, ArgmaxStaysInsideTheAllowedPoints) {
  const Decision d = solve(kSmall, {Objective{"a", 100, rising(), {{Tier::rule, all_but(3, 1), "not (3,1)"}}}});
  ASSERT_TRUE(d.ok);
  EXPECT_EQ(d.course_index, 3);
  EXPECT_EQ(d.speed_index, 0);
  EXPECT_DOUBLE_EQ(d.utility, 100 * 30);  // pwt x value
  EXPECT_TRUE(d.relaxed.empty());
}

TEST(IvpSolverConstraints, ConstraintsOfDifferentObjectivesAllHold) {
  // One objective forbids course 3, another course 2: the best point left is (1, 1).
  Mask no3 = Mask::Constant(4, 2, true), no2 = Mask::Constant(4, 2, true);
  no3.row(3).setConstant(false);
  no2.row(2).setConstant(false);
  const Decision d = solve(kSmall, {Objective{"a", 100, rising(), {{Tier::rule, no3, "no 3"}}},
                                    Objective{"b", 50, zero(), {{Tier::safety, no2, "no 2"}}}});
  EXPECT_EQ(d.course_index, 1);
  EXPECT_EQ(d.speed_index, 1);
}

TEST(IvpSolverConstraints, ConflictDropsTheWeakestTierFirst) {
  // A rule allows only (0, 0), a safety constraint only (2, 1): the rule goes.
  const Decision d = solve(kSmall, {Objective{"a", 300, rising(), {{Tier::rule, only(0, 0), "left"}}},
                                    Objective{"b", 10, rising(), {{Tier::safety, only(2, 1), "safe"}}}});
  EXPECT_EQ(d.course_index, 2);
  EXPECT_EQ(d.speed_index, 1);
  ASSERT_EQ(d.relaxed.size(), 1u);
  EXPECT_EQ(d.relaxed[0], "a: left");
}

TEST(IvpSolverConstraints, WithinATierTheLowestPriorityGoesFirst) {
  // Two rules that exclude each other: the one of the lower-priority objective is dropped.
  for (double pwt_b : {50.0, 500.0}) {
    const Decision d = solve(kSmall, {Objective{"a", 100, rising(), {{Tier::rule, only(1, 0), "a's"}}},
                                      Objective{"b", pwt_b, rising(), {{Tier::rule, only(2, 0), "b's"}}}});
    ASSERT_EQ(d.relaxed.size(), 1u);
    if (pwt_b < 100) {
      EXPECT_EQ(d.course_index, 1);
      EXPECT_EQ(d.relaxed[0], "b: b's");
    } else {
      EXPECT_EQ(d.course_index, 2);
      EXPECT_EQ(d.relaxed[0], "a: a's");
    }
  }
}

TEST(IvpSolverConstraints, NothingAllowedAtAllFallsBackToTheUnconstrainedArgmax) {
  const Decision d = solve(kSmall, {Objective{"a", 100, rising(), {{Tier::safety, Mask::Constant(4, 2, false), "none"}}}});
  EXPECT_EQ(d.course_index, 3);
  EXPECT_EQ(d.speed_index, 1);
  EXPECT_EQ(d.relaxed.size(), 1u);
}

TEST(IvpSolverConstraints, SeparableObjectivesAreConstrainedToo) {
  // A separable function alone takes the line-by-line path; with a constraint it must not.
  Separable parts{Line::LinSpaced(4, 0, 3), Line::LinSpaced(2, 0, 1)};
  const Decision d = solve(kSmall, {Objective{"wpt", 100, parts}, Objective{"avd", 0.0, zero(), {}},
                                    Objective{"lim", 1, zero(), {{Tier::rule, all_but(3, 1), "x"}}}});
  EXPECT_EQ(d.course_index, 3);
  EXPECT_EQ(d.speed_index, 0);
}

TEST(IvpSolverConstraints, AWrongSizedMaskOrAZeroWeightObjectiveIsIgnored) {
  const Decision a = solve(kSmall, {Objective{"a", 100, rising(), {{Tier::rule, Mask::Constant(3, 2, false), "bad"}}}});
  EXPECT_EQ(a.course_index, 3);
  EXPECT_EQ(a.speed_index, 1);
  const Decision b = solve(kSmall, {Objective{"a", 100, rising()}, Objective{"off", 0, rising(), {{Tier::rule, only(0, 0), "x"}}}});
  EXPECT_EQ(b.course_index, 3);
  EXPECT_EQ(b.speed_index, 1);
}

}  // namespace
}  // namespace forehand::ivp
