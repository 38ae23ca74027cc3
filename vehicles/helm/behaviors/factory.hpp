#pragma once

#include <memory>
#include <vector>

#include "mission/mission.hpp"
#include "vehicles/helm/behaviors/avd_colregs.hpp"
#include "vehicles/helm/behaviors/behavior.hpp"

namespace forehand::vehicles {

/// What helm.behaviors describes: behaviors that exist from the start, and templates the helm
/// spawns one instance of per alerted contact (every avd_colregs entry is a template).
struct HelmBehaviors {
  std::vector<std::unique_ptr<Behavior>> fixed;
  std::vector<AvdColregsConfig> templates;
};

/// Builds the behaviors of helm.behaviors (a list of mappings with a `type`). Throws
/// mission::ConfigError naming the file, line and key of the first bad entry.
HelmBehaviors make_behaviors(const YAML::Node& list, const mission::Mission& m, const mission::VesselSpec& v,
                             const std::string& path);

struct BehaviorEntry;
/// Builds one entry of helm.behaviors into `out` (a behavior, or an avd_colregs template), checked
/// as make_behaviors checks each; returns its name. Throws mission::ConfigError.
std::string make_one(const BehaviorEntry& e, HelmBehaviors& out);

/// Prints an example behaviors list (for forehand-helm --example).
void print_behavior_examples(std::ostream& os, int indent);

}  // namespace forehand::vehicles
