#pragma once
// Student's t distribution and the regularized incomplete beta function, from Boost.Math
// (header-only, Debian libboost-dev): well-kept numerics in place of a hand-written continued
// fraction and bisection. For t >= 0, P(|T| > t) = I_x(df/2, 1/2) with x = df / (df + t^2).

namespace forehand::stats {

/// The regularized incomplete beta function I_x(a, b), a, b > 0, 0 <= x <= 1
/// (boost::math::ibeta). Throws std::domain_error outside that domain.
double incomplete_beta(double a, double b, double x);

/// P(|T| >= |t|) for T ~ Student t with df > 0 degrees of freedom (two-sided p-value).
/// An infinite t gives 0.
double student_t_two_sided_p(double t, double df);

/// The q-quantile of Student's t, 0 < q < 1 (used for q = 0.975).
double student_t_quantile(double q, double df);

}  // namespace forehand::stats
