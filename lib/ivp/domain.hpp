#pragma once
// The helm's decision domain: a regular grid over course (degrees) and speed (m/s).

#include <stdexcept>
#include <string>
#include <utility>

namespace forehand::ivp {

/// A bad axis: which of its parameters is at fault, so a caller can name its own key for it
/// (the density app's sweep_speed_step, say) without reading the message.
struct AxisError : std::invalid_argument {
  enum class Part { step, high };
  AxisError(Part p, const std::string& axis, std::string why)
      : std::invalid_argument(axis + ": " + why), part(p), detail(std::move(why)) {}
  Part part;
  std::string detail;  // the message without the axis name
};

/// One decision variable sampled at n points low, low+delta, ..., high.
struct Axis {
  double low = 0;
  double high = 0;
  int n = 1;

  /// Builds an axis from low, high and step; throws AxisError (a std::invalid_argument) when the
  /// step does not divide the range (within 1e-9), gives too many points, or the range is empty.
  static Axis from_step(const std::string& name, double low, double high, double step);

  double delta() const { return n > 1 ? (high - low) / (n - 1) : 0.0; }
  double value(int i) const { return low + i * delta(); }
  /// Index of the grid point nearest to v, clamped to the axis.
  int nearest(double v) const;
};

/// Course x speed. Course values are compass degrees; course wraps at 360.
struct Domain {
  Axis course{0, 359, 360};
  Axis speed{0, 5, 26};

  int size() const { return course.n * speed.n; }
};

}  // namespace forehand::ivp
