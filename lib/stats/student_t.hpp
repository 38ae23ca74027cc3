#pragma once
// Student's t distribution through the regularized incomplete beta function:
// for t >= 0, P(|T| > t) = I_x(df/2, 1/2) with x = df / (df + t^2).

namespace forehand::stats {

/// The regularized incomplete beta function I_x(a, b), a, b > 0, 0 <= x <= 1, evaluated with
/// the continued fraction of its power series (modified Lentz), using the symmetry
/// I_x(a, b) = 1 - I_{1-x}(b, a) where the fraction converges slowly. Accurate to ~1e-14.
double incomplete_beta(double a, double b, double x);

/// P(|T| >= |t|) for T ~ Student t with df > 0 degrees of freedom (two-sided p-value).
/// An infinite t gives 0.
double student_t_two_sided_p(double t, double df);

/// The q-quantile of Student's t, 0 < q < 1, by bisection of the CDF (used for q = 0.975).
double student_t_quantile(double q, double df);

}  // namespace forehand::stats
