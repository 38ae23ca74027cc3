#pragma once
// Two-sample comparisons of a treatment group b against a control group a.

#include <optional>
#include <span>

namespace forehand::stats {

/// Welch's unequal-variance t-test of mean(b) - mean(a) and its confidence interval.
struct Welch {
  double diff = 0;   // mean(b) - mean(a)
  double t = 0;      // diff / sqrt(var_a/n_a + var_b/n_b)
  double df = 0;     // Welch-Satterthwaite degrees of freedom
  double p = 1;      // two-sided, from Student's t with df degrees of freedom
  double ci_lo = 0;  // confidence interval of diff: diff -+ t_{(1+level)/2, df} x se
  double ci_hi = 0;
};

/// Needs at least two values in each group (else empty). When both groups have zero variance
/// the standard error is 0: equal means give t = 0, p = 1, a zero-width interval at 0; different
/// means give t = +-inf, p = 0 and a zero-width interval at diff; df is then n_a + n_b - 2.
std::optional<Welch> welch_t_test(std::span<const double> a, std::span<const double> b, double level = 0.95);

/// Mann-Whitney U (Wilcoxon rank-sum) test. Ties share their mean rank. The p-value is the
/// two-sided normal approximation with the tie-corrected variance
///   var U = n_a n_b / 12 x ((n + 1) - sum(t^3 - t) / (n (n - 1))),  n = n_a + n_b,
/// t the size of each tie group, and a continuity correction of 0.5:
///   z = max(0, |U_a - n_a n_b / 2| - 0.5) / sqrt(var U),  p = erfc(z / sqrt 2).
/// (The normal approximation is what scipy's mannwhitneyu(method="asymptotic") computes; it is
/// close to exact from about 8 values per group; the thesis batches have 6 to 46.)
struct MannWhitney {
  double u_a = 0;  // U of group a: rank sum of a - n_a (n_a + 1) / 2; U_b = n_a n_b - U_a
  double z = 0;    // continuity-corrected, >= 0
  double p = 1;    // two-sided; 1 when every value is tied (var U = 0)
};

/// Needs at least one value in each group (else empty).
std::optional<MannWhitney> mann_whitney_u(std::span<const double> a, std::span<const double> b);

}  // namespace forehand::stats
