// Power, sample size and the exact Poisson rate test against values worked out by hand.
// Power: python3's standard library only, power = E_V[P(Z > c sqrt(V/df) - ncp) + P(Z < -c sqrt(V/df) - ncp)]
// over V ~ chi2(df) by Simpson's rule (20000 intervals), c the t quantile found the same way;
// n = 20, delta = sd = 1 gives 0.868953 (R's power.t.test(n = 20, delta = 1): 0.8689528).
// Rate test: exact binomial sums in python3 fractions.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stats/power.hpp"
#include "stats/rate_test.hpp"

namespace forehand::stats {
namespace {

TEST(StatsPower, TwoSampleTAgainstSimpson) {
  EXPECT_NEAR(*welch_power(1, 1, 1, 20, 20), 0.8689528, 1e-6);
  EXPECT_NEAR(*welch_power(-1, 1, 1, 20, 20), 0.8689528, 1e-6);  // two-sided: the sign does not matter
  EXPECT_NEAR(*welch_power(1, 1, 1, 16, 16), 0.781398, 1e-5);
  EXPECT_NEAR(*welch_power(1, 1, 1, 17, 17), 0.807037, 1e-5);
  EXPECT_NEAR(*welch_power(0, 1, 1, 10, 10), 0.05, 1e-9);        // no effect: the test's level
  EXPECT_NEAR(*welch_power(2, 2, 2, 20, 20), 0.8689528, 1e-6);   // only delta / sd matters
  // ncp 108.9 at df ~2 (batch 3's mean collision CPA, 2 + 2 runs): Boost's series gives up; the
  // power is 1 (T' < 4.3 needs chi2(2) > ~1270: probability ~exp(-635)).
  EXPECT_NEAR(*welch_power(-0.5514, 0.003263, 0.006368, 2, 2), 1.0, 1e-12);
  EXPECT_FALSE(welch_power(1, 1, 1, 1, 20));
  EXPECT_FALSE(welch_power(1, 0, 0, 20, 20));
}

TEST(StatsPower, RunsPerGroupIsTheSmallestReachingThePower) {
  EXPECT_EQ(*runs_per_group(1, 1, 1), 17);       // 16 gives 0.781, 17 gives 0.807
  EXPECT_EQ(*runs_per_group(1, 1, 1, 0.9), 23);  // R: power.t.test(power = .90, delta = 1): n = 22.02
  EXPECT_FALSE(runs_per_group(0, 1, 1));
  EXPECT_FALSE(runs_per_group(1e-9, 1, 1, 0.8, 0.05, 1000));  // not reachable within max_n
  // Unequal spreads (Welch): more runs than with the smaller sd alone, fewer than with the larger.
  const int mixed = *runs_per_group(1, 1, 2);
  EXPECT_GT(mixed, *runs_per_group(1, 1, 1));
  EXPECT_LT(mixed, *runs_per_group(1, 2, 2));
}

TEST(StatsRateTest, ExactConditionalPoisson) {
  // 10 events in 10 runs against 2 in 10: K = 12, p0 = 1/2; P(X <= 2) = (1 + 12 + 66) / 4096,
  // doubled by symmetry: 79/2048 = 0.0385742.
  const auto a = *poisson_rate_test(10, 10, 2, 10);
  EXPECT_NEAR(a.p, 79.0 / 2048, 1e-12);
  EXPECT_DOUBLE_EQ(a.rate_a, 1);
  EXPECT_DOUBLE_EQ(a.rate_b, 0.2);
  EXPECT_DOUBLE_EQ(*a.ratio, 0.2);
  // Clopper-Pearson for 2 of 12: [0.0208625, 0.4841377]; ratio = p / (1 - p) x 10 / 10.
  EXPECT_NEAR(a.ci_lo, 0.0213070, 1e-6);
  EXPECT_NEAR(a.ci_hi, 0.9385020, 1e-6);
  // Unequal exposures: 10 in 1 against 2 in 2, p0 = 2/3: P(0) + P(1) + P(2) = 0.000543804.
  EXPECT_NEAR(poisson_rate_test(10, 1, 2, 2)->p, 0.000543804486, 1e-10);
  // Equal rates (2 in 1, 6 in 3): the observed count is the most likely one, p = 1.
  EXPECT_NEAR(poisson_rate_test(2, 1, 6, 3)->p, 1.0, 1e-12);
  // Batch-6-like near misses: 5 in 44 runs against 1 in 46: 0.117130.
  EXPECT_NEAR(poisson_rate_test(5, 44, 1, 46)->p, 0.117129632, 1e-8);
}

TEST(StatsRateTest, EdgeCases) {
  const auto none = *poisson_rate_test(0, 10, 0, 10);
  EXPECT_EQ(none.p, 1.0);
  EXPECT_FALSE(none.ratio);  // 0 / 0
  EXPECT_TRUE(std::isinf(none.ci_hi));
  const auto zero_a = *poisson_rate_test(0, 10, 3, 10);
  EXPECT_FALSE(zero_a.ratio);
  EXPECT_TRUE(std::isinf(zero_a.ci_hi));
  EXPECT_NEAR(zero_a.p, 0.25, 1e-12);  // K = 3, p0 = 1/2: P(3) + P(0) = 2/8
  EXPECT_FALSE(poisson_rate_test(1.5, 10, 3, 10));  // counts are whole
  EXPECT_FALSE(poisson_rate_test(1, 0, 3, 10));     // exposure > 0
}

TEST(StatsRateTest, Dispersion) {
  const std::vector<double> poissonish{2, 4, 3, 3};  // mean 3, var 2/3
  EXPECT_NEAR(*dispersion(poissonish), 2.0 / 9, 1e-12);
  const std::vector<double> spread{0, 10, 0, 10};  // mean 5, var 100/3
  EXPECT_NEAR(*dispersion(spread), 20.0 / 3, 1e-12);
  EXPECT_FALSE(dispersion(std::vector<double>{0, 0}));
  EXPECT_FALSE(dispersion(std::vector<double>{4}));
}

}  // namespace
}  // namespace forehand::stats
