#pragma once
// Comparing event rates of two groups of runs: the exact conditional test of two Poisson rates
// (R's poisson.test with two counts). Given the total K = k_a + k_b, under equal rates k_b is
// Binomial(K, p0) with p0 = e_b / (e_a + e_b); the two-sided p-value sums the binomial
// probabilities no larger than that of the observed k_b (as binom.test, with its relative
// tolerance 1 + 1e-7). The rate ratio's interval is Clopper-Pearson's for p, mapped by
// ratio = p / (1 - p) x e_a / e_b. Counts of events per run are often over-dispersed (the
// variance across runs far above the mean: the runs differ in their draws), and then this test's
// p-value is too small; dispersion() measures it so the summary can say so.

#include <optional>
#include <span>

namespace forehand::stats {

struct RateTest {
  double rate_a = 0, rate_b = 0;  // k / e
  std::optional<double> ratio;    // rate_b / rate_a; empty when rate_a == 0
  double ci_lo = 0;               // confidence interval of the ratio; ci_hi may be +inf
  double ci_hi = 0;
  double p = 1;                   // two-sided
};

/// Counts k_a, k_b >= 0 over exposures e_a, e_b > 0 (runs, transits, km, hours); empty otherwise.
std::optional<RateTest> poisson_rate_test(double k_a, double e_a, double k_b, double e_b, double level = 0.95);

/// Index of dispersion var / mean of per-run counts (1 for Poisson counts); empty for fewer than
/// two values or a zero mean.
std::optional<double> dispersion(std::span<const double> counts);

}  // namespace forehand::stats
