#pragma once
// MOOS-IvP's ZAIC_Vector: a one-axis utility given as (value, utility) pairs, linear between
// them. The DensityCount behavior turns DENSITY's speed -> utility table into one.

#include <span>

#include "ivp/domain.hpp"
#include "ivp/objective.hpp"

namespace forehand::ivp {

/// Values at every point of `axis` of the piecewise-linear function through (xs[i], ys[i]),
/// held flat at ys.front() below xs.front() and at ys.back() above xs.back() (ZAIC_Vector pads
/// its ends the same way). Unlike MOOS it interpolates instead of snapping each pair to the
/// nearest grid point and averaging, so a grid point between two pairs gets the value between.
/// Throws std::invalid_argument when the spans differ in size or are empty, a value is not
/// finite, or xs is not strictly increasing.
Line zaic_vector(const Axis& axis, std::span<const double> xs, std::span<const double> ys);

}  // namespace forehand::ivp
