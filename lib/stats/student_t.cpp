#include "stats/student_t.hpp"

#include <boost/math/distributions/students_t.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <cmath>

namespace forehand::stats {

double incomplete_beta(double a, double b, double x) { return boost::math::ibeta(a, b, x); }

double student_t_two_sided_p(double t, double df) {
  if (std::isinf(t)) return 0.0;
  // The upper tail through the complement keeps full precision for tiny p (1 - cdf would not).
  const boost::math::students_t dist(df);
  return 2.0 * boost::math::cdf(boost::math::complement(dist, std::fabs(t)));
}

double student_t_quantile(double q, double df) { return boost::math::quantile(boost::math::students_t(df), q); }

}  // namespace forehand::stats
