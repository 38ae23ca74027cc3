#pragma once

#include <memory>
#include <vector>

#include "mission/mission.hpp"
#include "vehicles/helm/behaviors/behavior.hpp"

namespace forehand::vehicles {

/// Builds the behaviors of helm.behaviors (a list of mappings with a `type`). Throws
/// mission::ConfigError naming the file, line and key of the first bad entry.
std::vector<std::unique_ptr<Behavior>> make_behaviors(const YAML::Node& list, const mission::Mission& m,
                                                      const mission::VesselSpec& v, const std::string& path);

/// Prints an example behaviors list (for forehand-helm --example).
void print_behavior_examples(std::ostream& os, int indent);

}  // namespace forehand::vehicles
