#pragma once
// The listening half of the launch's mission isolation check (tools/launcher/isolation.hpp):
// real LCM buses and a DDS monitor of the mission's partition. In the CLI, the one place that
// links both LCM and Cyclone DDS besides the bridges.

#include <string>
#include <vector>

#include "mission/mission.hpp"

namespace forehand::cli {

/// Listens `seconds` of wall time on the LCM bus of every group in `starts` and on the mission's
/// DDS partition, and returns why the launch must not start (empty: it may).
/// Throws std::runtime_error when a bus or the DDS monitor cannot be opened.
std::vector<std::string> check_isolation(const mission::Mission& m, const std::vector<std::string>& starts, double seconds);

}  // namespace forehand::cli
