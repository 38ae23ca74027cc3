#include "stats/power.hpp"

#include <boost/math/distributions/non_central_t.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <exception>

namespace forehand::stats {

std::optional<double> welch_power(double delta, double sd_a, double sd_b, int n_a, int n_b, double alpha) {
  if (n_a < 2 || n_b < 2 || !(sd_a >= 0) || !(sd_b >= 0) || (sd_a == 0 && sd_b == 0) || !(alpha > 0 && alpha < 1) ||
      !std::isfinite(delta)) {
    return std::nullopt;
  }
  const double va = sd_a * sd_a / n_a, vb = sd_b * sd_b / n_b;
  const double se2 = va + vb;
  const double df = se2 * se2 / (va * va / (n_a - 1) + vb * vb / (n_b - 1));
  const double ncp = std::fabs(delta) / std::sqrt(se2);
  const double crit = boost::math::quantile(boost::math::complement(boost::math::students_t(df), alpha / 2));
  try {
    const boost::math::non_central_t t(df, ncp);
    return boost::math::cdf(boost::math::complement(t, crit)) + boost::math::cdf(t, -crit);
  } catch (const std::exception&) {
    // Boost's series gives up for a very large ncp (e.g. 109 at df 2: a mean CPA of two runs per
    // group with sds of hundredths of a metre). The power is then 1 to double precision, and the
    // normal approximation says so: Phi(ncp - crit) + Phi(-ncp - crit).
    const boost::math::normal z;
    return boost::math::cdf(boost::math::complement(z, crit - ncp)) + boost::math::cdf(z, -ncp - crit);
  }
}

std::optional<int> runs_per_group(double delta, double sd_a, double sd_b, double power, double alpha, int max_n) {
  if (delta == 0 || !(power > 0 && power < 1)) return std::nullopt;
  const auto reaches = [&](int n) {
    const auto p = welch_power(delta, sd_a, sd_b, n, n, alpha);
    return p && *p >= power;
  };
  if (!welch_power(delta, sd_a, sd_b, 2, 2, alpha) || !reaches(max_n)) return std::nullopt;
  // Power rises with n: double to a bracket, then bisect to the smallest n that reaches it.
  int lo = 1, hi = 2;
  while (!reaches(hi)) {
    lo = hi;
    hi = hi > max_n / 2 ? max_n : 2 * hi;
  }
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    (reaches(mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace forehand::stats
