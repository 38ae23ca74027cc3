// Statistics against values worked out by hand. Where a value needs a t-distribution integral
// it was computed with python3's standard library only: Simpson's rule with 200000 intervals
// over the t density exp(lgamma((df+1)/2) - lgamma(df/2)) / sqrt(df pi) (1 + x^2/df)^(-(df+1)/2),
// p = 1 - 2 * integral_0^|t|; closed forms are used where they exist (df = 1: Cauchy,
// p = 1 - (2/pi) atan|t|; df = 2: p = 1 - |t| / sqrt(2 + t^2), t_q = (2q-1) / sqrt(2q(1-q))).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stats/descriptive.hpp"
#include "stats/student_t.hpp"
#include "stats/two_sample.hpp"

namespace forehand::stats {
namespace {

using V = std::vector<double>;

TEST(StatsDescriptive, MeanSdPercentQuantile) {
  const V x{2, 4, 4, 4, 5, 5, 7, 9};  // sum 40, mean 5; squared deviations sum 32; var 32/7
  EXPECT_DOUBLE_EQ(*mean(x), 5.0);
  EXPECT_NEAR(*sample_variance(x), 32.0 / 7, 1e-12);
  EXPECT_NEAR(*sample_sd(x), std::sqrt(32.0 / 7), 1e-12);
  EXPECT_NEAR(*percent_change(8, 6), -25.0, 1e-12);   // (6-8)/8
  EXPECT_NEAR(*percent_change(-4, -2), 50.0, 1e-12);  // (-2+4)/|-4|
  const V s{1, 2, 3, 4};
  EXPECT_NEAR(*quantile_sorted(s, 0.25), 1.75, 1e-12);  // h = 0.75: 1 + 0.75 (2-1)
  EXPECT_NEAR(*quantile_sorted(s, 0.5), 2.5, 1e-12);
  EXPECT_NEAR(*quantile_sorted(s, 1.0), 4.0, 1e-12);
}

TEST(StatsDescriptive, UndefinedQuantitiesAreEmpty) {
  EXPECT_FALSE(mean(V{}));
  EXPECT_FALSE(sample_sd(V{3}));       // n = 1: no spread
  EXPECT_DOUBLE_EQ(*mean(V{3}), 3.0);
  EXPECT_DOUBLE_EQ(*sample_sd(V{3, 3, 3}), 0.0);
  EXPECT_FALSE(percent_change(0, 5));  // against a zero control
  EXPECT_FALSE(quantile_sorted(V{}, 0.5));
}

TEST(StatsStudentT, IncompleteBetaClosedForms) {
  struct Case {
    double a, b, x, want;
  };
  const Case cases[] = {
      {1, 1, 0.37, 0.37},             // uniform CDF
      {2, 1, 0.6, 0.36},              // x^a for b = 1
      {3.5, 1, 0.8, std::pow(0.8, 3.5)},
      {4.2, 4.2, 0.5, 0.5},           // symmetry
      {2, 3, 0.3, 0.3483},            // binomial: P(Bin(4, 0.3) >= 2) = 0.2646 + 0.0756 + 0.0081
      {2, 3, 0.9, 0.9963},            // binomial: P(Bin(4, 0.9) >= 2) = 1 - 0.0001 - 0.0036
      {0.5, 0.5, 0.25, 1.0 / 3},      // arcsine law: (2/pi) asin(sqrt x) = (2/pi)(pi/6)
      {1, 1, 0, 0},
      {1, 1, 1, 1},
  };
  for (const auto& c : cases) EXPECT_NEAR(incomplete_beta(c.a, c.b, c.x), c.want, 1e-12) << c.a << "," << c.b << "," << c.x;
}

TEST(StatsStudentT, TwoSidedPAndQuantile) {
  EXPECT_NEAR(student_t_two_sided_p(1, 1), 0.5, 1e-12);                                // Cauchy
  EXPECT_NEAR(student_t_two_sided_p(-3, 1), 1 - 2 / M_PI * std::atan(3.0), 1e-12);
  EXPECT_NEAR(student_t_two_sided_p(2, 2), 1 - 2 / std::sqrt(6.0), 1e-12);             // df = 2
  EXPECT_NEAR(student_t_two_sided_p(0, 7), 1.0, 1e-12);
  EXPECT_EQ(student_t_two_sided_p(INFINITY, 3), 0.0);
  EXPECT_NEAR(student_t_two_sided_p(1.8973665961010275, 5.882352941176471), 0.10753119493063312, 1e-9);  // Simpson
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.302652729749464, 1e-9);  // 0.95 / sqrt(2 x 0.975 x 0.025)
  EXPECT_NEAR(student_t_quantile(0.975, 1), std::tan(M_PI * 0.475), 1e-8);  // Cauchy: tan(pi (q - 1/2))
  EXPECT_NEAR(student_t_quantile(0.025, 2), -4.302652729749464, 1e-9);
  EXPECT_NEAR(student_t_quantile(0.975, 1e6), 1.959966, 1e-5);  // -> normal 1.959964
}

TEST(StatsWelch, HandComputedCases) {
  struct Case {
    V a, b;
    double t, df, p, lo, hi;
  };
  const Case cases[] = {
      // means 1 and 4, variances 2 and 2: se^2 = 2/2 + 2/2 = 2, t = 3/sqrt 2 = 2.12132;
      // df = 2^2 / (1^2/1 + 1^2/1) = 2; p = 1 - t / sqrt(2 + t^2) = 0.16795;
      // CI = 3 -+ 4.302653 sqrt 2 = [-3.084870, 9.084870].
      {{0, 2}, {3, 5}, 3 / std::sqrt(2.0), 2, 0.1679497056621564, -3.084869844593311, 9.08486984459331},
      // means 3 and 6, variances 2.5 and 10: se^2 = 0.5 + 2 = 2.5, t = 3 / sqrt 2.5 = 1.897367;
      // df = 2.5^2 / (0.5^2/4 + 2^2/4) = 6.25 / 1.0625 = 5.882353; p (Simpson) = 0.107531;
      // t_0.975,df (bisection on the Simpson p) = 2.458824, CI = 3 -+ 2.458824 sqrt 2.5.
      {{1, 2, 3, 4, 5}, {2, 4, 6, 8, 10}, 1.8973665961010275, 5.882352941176471, 0.10753119493063312,
       -0.8877416437369097, 6.887741643736909},
  };
  for (const auto& c : cases) {
    const auto w = welch_t_test(c.a, c.b);
    ASSERT_TRUE(w);
    EXPECT_NEAR(w->diff, 3.0, 1e-12);
    EXPECT_NEAR(w->t, c.t, 1e-12);
    EXPECT_NEAR(w->df, c.df, 1e-12);
    EXPECT_NEAR(w->p, c.p, 1e-9);
    EXPECT_NEAR(w->ci_lo, c.lo, 1e-7);
    EXPECT_NEAR(w->ci_hi, c.hi, 1e-7);
  }
  // Swapping the groups flips the sign of t and the interval, not p.
  const auto w = welch_t_test(V{3, 5}, V{0, 2});
  EXPECT_NEAR(w->t, -3 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(w->p, 0.1679497056621564, 1e-9);
  EXPECT_NEAR(w->ci_hi, 3.084869844593311, 1e-7);
}

TEST(StatsWelch, EqualGroupsZeroVarianceAndTooFewValues) {
  const auto same = welch_t_test(V{1, 2, 3}, V{1, 2, 3});
  EXPECT_EQ(same->t, 0.0);
  EXPECT_NEAR(same->p, 1.0, 1e-12);
  EXPECT_LT(same->ci_lo, 0.0);
  EXPECT_GT(same->ci_hi, 0.0);

  const auto flat_equal = welch_t_test(V{2, 2, 2}, V{2, 2});
  EXPECT_EQ(flat_equal->t, 0.0);
  EXPECT_EQ(flat_equal->p, 1.0);
  EXPECT_EQ(flat_equal->ci_lo, 0.0);
  EXPECT_EQ(flat_equal->df, 3.0);

  const auto flat_apart = welch_t_test(V{1, 1}, V{3, 3, 3});
  EXPECT_TRUE(std::isinf(flat_apart->t) && flat_apart->t > 0);
  EXPECT_EQ(flat_apart->p, 0.0);
  EXPECT_EQ(flat_apart->ci_lo, 2.0);
  EXPECT_EQ(flat_apart->ci_hi, 2.0);

  // One group without spread, the other with: se comes from the other group alone;
  // a = {5, 5}, b = {4, 6}: se^2 = 0 + 2/2 = 1, t = 0, df = 1 / (1/1) = 1.
  const auto half_flat = welch_t_test(V{5, 5}, V{4, 6});
  EXPECT_NEAR(half_flat->df, 1.0, 1e-12);
  EXPECT_NEAR(half_flat->p, 1.0, 1e-12);

  EXPECT_FALSE(welch_t_test(V{1}, V{2, 3}));
  EXPECT_FALSE(welch_t_test(V{1, 2}, V{}));
}

TEST(StatsMannWhitney, HandComputedCases) {
  struct Case {
    V a, b;
    double u, z, p;
  };
  const Case cases[] = {
      // No overlap: ranks of a 1,2,3, sum 6, U_a = 6 - 3x4/2 = 0; mean 4.5; var 3x3/12 x 7 = 5.25;
      // z = (4.5 - 0.5) / sqrt 5.25 = 1.745743, p = erfc(z / sqrt 2) = 0.080856.
      {{1, 2, 3}, {4, 5, 6}, 0, 1.7457431218879391, 0.0808555983700523},
      // Ties: sorted 1a 2a 2a 2b 3a 3b 4b 4b 5b, mean ranks 1, 3,3,3, 5.5,5.5, 7.5,7.5, 9;
      // rank sum of a = 1 + 3 + 3 + 5.5 = 12.5, U_a = 12.5 - 4x5/2 = 2.5; mean 10;
      // tie groups of 3, 2, 2: sum(t^3 - t) = 24 + 6 + 6 = 36;
      // var = 4x5/12 x (10 - 36 / (9x8)) = 15.8333; z = (7.5 - 0.5) / 3.979112 = 1.759186.
      {{1, 2, 2, 3}, {2, 3, 4, 4, 5}, 2.5, 1.759186414825121, 0.0785458509511907},
      // One value each: U_a = 0, var = 1/12 x 3 = 0.25, z = (0.5 - 0.5) / 0.5 = 0, p = 1.
      {{1}, {2}, 0, 0, 1},
  };
  for (const auto& c : cases) {
    const auto r = mann_whitney_u(c.a, c.b);
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->u_a, c.u, 1e-12);
    EXPECT_NEAR(r->z, c.z, 1e-12);
    EXPECT_NEAR(r->p, c.p, 1e-12);
  }
  // The reverse comparison has U_b = n_a n_b - U_a and the same p.
  const auto rev = mann_whitney_u(V{4, 5, 6}, V{1, 2, 3});
  EXPECT_NEAR(rev->u_a, 9, 1e-12);
  EXPECT_NEAR(rev->p, 0.0808555983700523, 1e-12);
}

TEST(StatsMannWhitney, AllTiedEqualGroupsAndEmpty) {
  const auto tied = mann_whitney_u(V{1, 1}, V{1, 1, 1});
  EXPECT_EQ(tied->p, 1.0);
  EXPECT_EQ(tied->z, 0.0);
  EXPECT_NEAR(tied->u_a, 3.0, 1e-12);  // every rank 3: 2 x 3 - 3
  const auto equal = mann_whitney_u(V{1, 2, 3}, V{1, 2, 3});
  EXPECT_NEAR(equal->u_a, 4.5, 1e-12);
  EXPECT_EQ(equal->p, 1.0);
  EXPECT_FALSE(mann_whitney_u(V{}, V{1}));
}

}  // namespace
}  // namespace forehand::stats
