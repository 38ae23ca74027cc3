#pragma once

#include <optional>
#include <string>

#include "mission/mission.hpp"

namespace forehand::cli {

/// Loads and fully validates a mission (every app block of every vessel) and applies the
/// command-line overrides. Prints the one-line error and returns nullopt on a bad mission.
std::optional<mission::Mission> load_checked(const std::string& file, std::optional<double> duration,
                                             std::optional<int> seed, std::optional<double> warp);

}  // namespace forehand::cli
