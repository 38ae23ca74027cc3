#pragma once
// Whether every value of an Eigen array is finite, in one vectorised pass.

namespace forehand::ivp {

/// The same answer as Eigen's allFinite(), which compares cell by cell to stop at the first value
/// that is not finite: x - x is +0 for a finite x and NaN for an infinite or NaN one, and a sum of
/// +0s and NaNs is 0 exactly when there is no NaN, whatever the order of the additions, so Eigen's
/// packet sum can do it. The solver checks every grid it sums (almost always finite), where one
/// full pass is the cheaper one.
template <class A>
bool all_finite(const A& v) {
  return (v - v).sum() == 0;
}

}  // namespace forehand::ivp
