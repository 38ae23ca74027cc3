#pragma once
// Power and sample size of the two-sided two-sample t-test that the batch summary reports
// (Welch's): with group sds s_a, s_b and n_a, n_b runs, the statistic is non-central t with
//   se = sqrt(s_a^2 / n_a + s_b^2 / n_b),  ncp = delta / se,
//   df = se^4 / ((s_a^2/n_a)^2 / (n_a - 1) + (s_b^2/n_b)^2 / (n_b - 1))   (Welch-Satterthwaite),
// and power = P(T' > t_{1-alpha/2, df}) + P(T' < -t_{1-alpha/2, df}) (Boost.Math non_central_t).
// With s_a = s_b and n_a = n_b this is exactly R's power.t.test (two.sample, two.sided, strict).
// Where Boost's non-central t gives up (an ncp of ~100 and more) the normal approximation is used;
// the power is 1 to double precision there.

#include <optional>

namespace forehand::stats {

/// Power to detect a true difference of means `delta` at two-sided level `alpha`.
/// Needs n_a, n_b >= 2, sds >= 0 not both 0, 0 < alpha < 1 (else empty). delta = 0 gives alpha.
std::optional<double> welch_power(double delta, double sd_a, double sd_b, int n_a, int n_b, double alpha = 0.05);

/// The smallest n (runs per group, the same in both) whose welch_power reaches `power`, searched
/// up to `max_n`; empty when delta == 0, the inputs are out of range, or max_n is not enough.
std::optional<int> runs_per_group(double delta, double sd_a, double sd_b, double power = 0.8, double alpha = 0.05,
                                  int max_n = 1000000);

}  // namespace forehand::stats
