#include "ivp/domain.hpp"

#include <cmath>
#include <stdexcept>

namespace forehand::ivp {

Axis Axis::from_step(const std::string& name, double low, double high, double step) {
  if (!(step > 0)) throw std::invalid_argument(name + ": step must be > 0");
  if (!(high >= low)) throw std::invalid_argument(name + ": high must be >= low");
  const double intervals = (high - low) / step;
  const double rounded = std::round(intervals);
  if (std::fabs(intervals - rounded) > 1e-9 * std::max(1.0, intervals)) {
    throw std::invalid_argument(name + ": step must divide high - low exactly");
  }
  return Axis{low, high, static_cast<int>(rounded) + 1};
}

int Axis::nearest(double v) const {
  if (n <= 1) return 0;
  const int i = static_cast<int>(std::lround((v - low) / delta()));
  return i < 0 ? 0 : (i >= n ? n - 1 : i);
}

}  // namespace forehand::ivp
