#include "stats/descriptive.hpp"

#include <cmath>

namespace forehand::stats {

std::optional<double> mean(std::span<const double> x) {
  if (x.empty()) return std::nullopt;
  double s = 0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

std::optional<double> sample_variance(std::span<const double> x) {
  if (x.size() < 2) return std::nullopt;
  const double m = *mean(x);
  double ss = 0;  // two passes: no cancellation for large, nearly equal values
  for (double v : x) ss += (v - m) * (v - m);
  return ss / static_cast<double>(x.size() - 1);
}

std::optional<double> sample_sd(std::span<const double> x) {
  auto v = sample_variance(x);
  if (!v) return std::nullopt;
  return std::sqrt(*v);
}

std::optional<double> percent_change(double control, double value) {
  if (control == 0) return std::nullopt;
  return 100.0 * (value - control) / std::fabs(control);
}

std::optional<double> quantile_sorted(std::span<const double> sorted, double q) {
  if (sorted.empty()) return std::nullopt;
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace forehand::stats
