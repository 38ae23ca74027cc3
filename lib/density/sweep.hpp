#pragma once
// Density over the helm's whole course x speed domain (the thesis's "continuous density
// analysis", section 5.2.1): for every grid point, ownship runs straight along that course at
// that speed, and the exact counter predicts the peak and the closest approach.

#include <Eigen/Core>

#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include "density/counter.hpp"
#include "ivp/domain.hpp"

namespace forehand::density {

/// How far each simulated run goes: `distance` metres along the course, but never longer than
/// `max_time` seconds (which also bounds speed 0, where ownship waits where it is).
struct SweepParams {
  double range_limit = 100;  // metres
  double distance = 500;     // metres, > 0
  double max_time = 600;     // seconds, > 0
  UtilityParams utility;
};

/// A bad SweepParams field, named apart from the message so a caller can put its own key on it.
struct SweepParamError : std::invalid_argument {
  SweepParamError(std::string f, const std::string& why) : std::invalid_argument(f + " " + why), field(std::move(f)), detail(why) {}
  std::string field;   // "range_limit", "distance" or "max_time"
  std::string detail;  // e.g. "must be > 0"
};

/// Throws SweepParamError naming the field (std::invalid_argument from validate(UtilityParams)).
void validate(const SweepParams& p);

/// Rows are course indices and columns speed indices of the domain, as ivp::Grid.
struct Sweep {
  Eigen::ArrayXXi peak;
  Eigen::ArrayXXd min_range;  // metres, infinite when there are no contacts
  Eigen::ArrayXXi closest;    // contact index, -1 when none
  Eigen::ArrayXXd utility;    // per UtilityParams; usable directly as a helm objective
};

Sweep sweep(const ivp::Domain& d, const geom::Vec2& own, std::span<const ContactState> contacts, const SweepParams& p);

}  // namespace forehand::density
