#pragma once
// Descriptive statistics of one sample. Quantities that a sample cannot define (the mean of no
// values, the spread of one value, a change against a zero control) are empty optionals rather
// than NaN, so a table shows "-" instead of a number that poisons every sum it enters.

#include <optional>
#include <span>

namespace forehand::stats {

/// Arithmetic mean; empty for an empty sample.
std::optional<double> mean(std::span<const double> x);

/// Sample variance with the n - 1 (Bessel) divisor; empty for fewer than two values.
std::optional<double> sample_variance(std::span<const double> x);

/// Square root of sample_variance.
std::optional<double> sample_sd(std::span<const double> x);

/// 100 x (value - control) / |control|; empty when the control is zero (no finite change).
std::optional<double> percent_change(double control, double value);

/// The q-quantile (0..1) by linear interpolation between order statistics (R's type 7, numpy's
/// default); `sorted` must be in ascending order. Empty for an empty sample.
std::optional<double> quantile_sorted(std::span<const double> sorted, double q);

}  // namespace forehand::stats
