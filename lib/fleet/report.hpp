#pragma once
// One vessel's node report, reduced to what the shoreside math needs (the comms relay and the
// encounter detector). The apps convert fhmsg::node_report_t to and from this; no bus code here.

#include <string>
#include <string_view>
#include <vector>

#include "geom/angles.hpp"

namespace forehand::fleet {

/// A vessel's pose at one instant (pNodeReporter's NODE_REPORT, spec section 8).
struct Report {
  std::string name;   // vessel name, unique in the mission; non-empty
  std::string group;  // group name (comms groups, collision ignore groups); may be empty
  double t = 0;       // mission time of the pose, s
  double x = 0;       // metres east (local frame)
  double y = 0;       // metres north
  double heading = 0; // compass degrees, 0 = north, 90 = east
  double speed = 0;   // m/s
};

/// Throws std::invalid_argument naming the field when `r` has an empty name or a non-finite
/// t, x, y, heading or speed. Garbled bus input is expected to be caught here.
void validate(const Report& r);

/// The reported position (x, y), metres.
geom::Vec2 position(const Report& r);

/// Group names compare ASCII case-insensitively ("Contacts" is "contacts"). MOOS lower-cases
/// only the list side, so mixed-case names never match there (spec 10.2); we fix that.
bool same_group(std::string_view a, std::string_view b);

/// True when `group` is one of `groups` (by same_group).
bool group_in(std::string_view group, const std::vector<std::string>& groups);

}  // namespace forehand::fleet
