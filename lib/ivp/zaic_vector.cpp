#include "ivp/zaic_vector.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace forehand::ivp {

Line zaic_vector(const Axis& axis, std::span<const double> xs, std::span<const double> ys) {
  if (xs.empty() || xs.size() != ys.size()) throw std::invalid_argument("zaic_vector: needs as many utilities as values, at least one");
  for (size_t i = 0; i < xs.size(); ++i) {
    if (!std::isfinite(xs[i]) || !std::isfinite(ys[i])) throw std::invalid_argument("zaic_vector: values and utilities must be finite");
    if (i > 0 && !(xs[i] > xs[i - 1])) throw std::invalid_argument("zaic_vector: values must be strictly increasing");
  }
  Line out(axis.n);
  for (int k = 0; k < axis.n; ++k) {
    const double v = axis.value(k);
    if (v <= xs.front()) {
      out(k) = ys.front();
    } else if (v >= xs.back()) {
      out(k) = ys.back();
    } else {
      const size_t hi = static_cast<size_t>(std::upper_bound(xs.begin(), xs.end(), v) - xs.begin());
      const size_t lo = hi - 1;
      const double f = (v - xs[lo]) / (xs[hi] - xs[lo]);
      out(k) = ys[lo] + f * (ys[hi] - ys[lo]);
    }
  }
  return out;
}

}  // namespace forehand::ivp
