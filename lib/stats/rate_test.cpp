#include "stats/rate_test.hpp"

#include <boost/math/distributions/binomial.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <cmath>
#include <limits>

#include "stats/descriptive.hpp"

namespace forehand::stats {

namespace {
bool whole(double k) { return k >= 0 && std::isfinite(k) && k == std::floor(k); }
}  // namespace

std::optional<RateTest> poisson_rate_test(double k_a, double e_a, double k_b, double e_b, double level) {
  if (!whole(k_a) || !whole(k_b) || !(e_a > 0) || !(e_b > 0) || !std::isfinite(e_a) || !std::isfinite(e_b) ||
      !(level > 0 && level < 1)) {
    return std::nullopt;
  }
  RateTest r;
  r.rate_a = k_a / e_a;
  r.rate_b = k_b / e_b;
  if (r.rate_a > 0) r.ratio = r.rate_b / r.rate_a;
  const double total = k_a + k_b;
  const double inf = std::numeric_limits<double>::infinity();
  if (total == 0) {  // no events at all: no evidence either way, any ratio
    r.ci_lo = 0;
    r.ci_hi = inf;
    return r;
  }
  const double p0 = e_b / (e_a + e_b);
  const boost::math::binomial_distribution<> bin(total, p0);
  const double observed = boost::math::pdf(bin, k_b) * (1 + 1e-7);
  double p = 0;
  for (double x = 0; x <= total; ++x) {
    const double px = boost::math::pdf(bin, x);
    if (px <= observed) p += px;
  }
  r.p = std::min(1.0, p);
  // Clopper-Pearson for p = k_b / total, then ratio = p / (1 - p) x e_a / e_b.
  const double alpha = 1 - level;
  const double p_lo = k_b == 0 ? 0.0 : boost::math::ibeta_inv(k_b, total - k_b + 1, alpha / 2);
  const double p_hi = k_b == total ? 1.0 : boost::math::ibeta_inv(k_b + 1, total - k_b, 1 - alpha / 2);
  r.ci_lo = p_lo / (1 - p_lo) * e_a / e_b;
  r.ci_hi = p_hi >= 1 ? inf : p_hi / (1 - p_hi) * e_a / e_b;
  return r;
}

std::optional<double> dispersion(std::span<const double> counts) {
  const auto m = mean(counts);
  const auto v = sample_variance(counts);
  if (!m || !v || *m == 0) return std::nullopt;
  return *v / *m;
}

}  // namespace forehand::stats
