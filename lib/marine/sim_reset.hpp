#pragma once
// uSimMarine's USM_RESET: put the vessel at a pose and speed ("x=..,y=..,heading=..,speed=..").
// Fields not given keep their value. No bus code here.

#include <string>
#include <vector>

#include "marine/sim_model.hpp"

namespace forehand::marine {

/// `fields`: "x=10", "y=-20", "heading=90", "speed=1.5", each item also a ','-separated list of
/// them (MOOS's form). Returns the new state; throws std::invalid_argument naming the field for an
/// unknown or repeated field, a value that is not a finite number, or a negative speed, and when
/// nothing is given. Heading is taken modulo 360.
SimState reset_state(const SimState& now, const std::vector<std::string>& fields);

/// "x=10.00 y=-20.00 heading=90.0 speed=1.50".
std::string describe_pose(const SimState& s);

}  // namespace forehand::marine
