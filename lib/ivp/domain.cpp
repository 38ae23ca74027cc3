#include "ivp/domain.hpp"

#include <cmath>
#include <stdexcept>

#include "ivp/domain_limits.hpp"
#include "mission/number_text.hpp"

namespace forehand::ivp {

Axis Axis::from_step(const std::string& name, double low, double high, double step) {
  using Part = AxisError::Part;
  if (!(step > 0)) throw AxisError(Part::step, name, "step must be > 0");
  if (!(high >= low)) throw AxisError(Part::high, name, "high must be >= low");
  const double intervals = (high - low) / step;
  // Checked in double, before any conversion to int can overflow.
  if (!(intervals + 1 <= kMaxAxisPoints)) {
    throw AxisError(Part::step, name,
                    "step " + mission::format_number(step) + " gives " + mission::format_number(std::floor(intervals) + 1) +
                        " points from " + mission::format_number(low) + " to " + mission::format_number(high) +
                        ", over the limit of " + std::to_string(kMaxAxisPoints) + " (use a larger step)");
  }
  const double rounded = std::round(intervals);
  if (std::fabs(intervals - rounded) > 1e-9 * std::max(1.0, intervals)) {
    throw AxisError(Part::step, name, "step must divide high - low exactly");
  }
  return Axis{low, high, static_cast<int>(rounded) + 1};
}

int Axis::nearest(double v) const {
  if (n <= 1) return 0;
  const int i = static_cast<int>(std::lround((v - low) / delta()));
  return i < 0 ? 0 : (i >= n ? n - 1 : i);
}

Domain domain_of(const Axis& course, const Axis& speed) {
  const long long cells = static_cast<long long>(course.n) * speed.n;
  if (cells > kMaxDomainCells) {
    throw std::invalid_argument("course x speed: " + std::to_string(course.n) + " x " + std::to_string(speed.n) + " = " +
                                std::to_string(cells) + " cells, over the limit of " + std::to_string(kMaxDomainCells) +
                                " (use larger steps)");
  }
  return Domain{course, speed};
}

}  // namespace forehand::ivp
