#include "vehicles/helm/behaviors/registry.hpp"

namespace forehand::vehicles {

const std::vector<const BehaviorKind*>& behavior_kinds() {
  static const std::vector<const BehaviorKind*> kinds{&waypoint_kind(),    &return_kind(),           &station_keep_kind(),
                                                      &density_count_kind(), &avd_colregs_kind(),    &constant_heading_kind(),
                                                      &constant_speed_kind(), &timer_kind(),           &loiter_kind(),
                                                      &op_region_kind()};
  return kinds;
}

const BehaviorKind* find_behavior_kind(const std::string& type) {
  for (const auto* k : behavior_kinds())
    if (k->type == type) return k;
  return nullptr;
}

std::vector<std::string> behavior_types() {
  std::vector<std::string> out;
  for (const auto* k : behavior_kinds()) out.push_back(k->type);
  return out;
}

void BehaviorEntry::fail(const std::string& key, const std::string& problem, const std::string& allowed) const {
  mission::YamlReader r(node, mission.file, path);
  r.fail(key.empty() ? node : node[key], key, problem, allowed);
}

}  // namespace forehand::vehicles
