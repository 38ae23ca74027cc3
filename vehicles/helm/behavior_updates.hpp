#pragma once
// Live parameter updates of the helm's behaviors (MOOS `updates = VAR`; here the POKE command):
// "helm.behaviors.NAME.KEY=VALUE". Each update sets KEY in a copy of the behavior's entry of the
// mission and builds that entry again exactly as the mission file's entry was built - the same
// checks, the same messages - so a poke can set nothing a mission file could not. The updates of
// one poke are applied all or none (MOOS rejects a bad update as a whole).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mission/mission.hpp"
#include "vehicles/helm/behaviors/factory.hpp"

namespace forehand::vehicles {

/// A poke checked and built, not yet applied.
struct BehaviorUpdate {
  bool ok = false;
  /// "const_hdg.heading: 90 -> 180" (one clause per key, "; "-joined), or why nothing changed.
  std::string detail;
  /// Per behavior name: the rebuilt behavior (in .fixed) or avd_colregs template (in .templates).
  std::map<std::string, HelmBehaviors> rebuilt;
  std::map<std::string, YAML::Node> entries;  // the updated entries, for BehaviorEntries::commit
};

/// The mission entries of one helm's behaviors, by name: what a poke updates.
class BehaviorEntries {
 public:
  /// A helm built without a mission file: every poke is refused, saying so.
  BehaviorEntries() = default;
  /// `list`: the vessel's helm.behaviors; `path` its key path ("vessels[0].helm.behaviors").
  BehaviorEntries(const mission::Mission& m, const mission::VesselSpec& v, const YAML::Node& list, const std::string& path);

  /// Checks and builds `args` ("helm.behaviors.NAME.KEY=VALUE" each); changes nothing here.
  BehaviorUpdate prepare(const std::vector<std::string>& args) const;
  /// Keeps the entries of a successful prepare, so the next poke builds on them.
  void commit(const BehaviorUpdate& u);

 private:
  struct Entry {
    YAML::Node node;
    std::string path;  // "vessels[0].helm.behaviors[2]"
  };
  std::shared_ptr<const mission::Mission> mission_;
  std::shared_ptr<const mission::VesselSpec> vessel_;
  std::map<std::string, Entry> entries_;
};

}  // namespace forehand::vehicles
