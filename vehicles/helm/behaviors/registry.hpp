#pragma once
// The behavior set, in one list. A behavior type is one BehaviorKind: its `type:` name, the
// MOOS-IvP behavior it mirrors, how an entry of helm.behaviors becomes one (validated, with errors
// naming the key) and its --example block. The factory, the type check of every entry and
// forehand-helm --example all read this list; adding a behavior is its own files plus one line in
// registry.cpp.

#include <functional>
#include <ostream>
#include <memory>
#include <string>
#include <vector>

#include "mission/mission.hpp"
#include "mission/yaml_fields.hpp"
#include "vehicles/helm/behaviors/factory.hpp"

namespace forehand::vehicles {

/// One entry of helm.behaviors being built: where it is, and the helpers every kind uses.
struct BehaviorEntry {
  const YAML::Node& node;
  const mission::Mission& mission;
  const mission::VesselSpec& vessel;
  const std::string& path;  // e.g. "vessels[0].helm.behaviors[2]"

  /// The entry read into `c` (its defaults first): unknown keys, wrong types and out-of-range values
  /// are mission::ConfigError naming the file, line and key.
  template <class Config>
  Config read(Config c) const {
    mission::YamlReader r(node, mission.file, path);
    visit(r, c);
    r.finish();
    return c;
  }
  /// A ConfigError at `key` of this entry ("" = the entry itself).
  [[noreturn]] void fail(const std::string& key, const std::string& problem, const std::string& allowed) const;
};

struct BehaviorKind {
  std::string type;       // the mission's `type:` value, e.g. "constant_heading"
  std::string moos_name;  // e.g. "BHV_ConstantHeading"
  std::string synopsis;
  /// Builds the entry into `out`: a behavior into out.fixed, or (a spawning kind) a template into
  /// out.templates. Throws mission::ConfigError, or std::invalid_argument for a combination of
  /// parameters the behavior rejects (named at the entry).
  std::function<void(const BehaviorEntry&, HelmBehaviors& out)> make;
  /// A valid entry, as a YAML list item at `indent`, with a comment line.
  std::function<void(std::ostream&, int indent)> example;
};

/// An --example entry: "- # comment" and the block of `c`.
template <class Config>
void print_entry(std::ostream& os, int indent, const std::string& comment, const Config& c) {
  os << std::string(static_cast<size_t>(indent), ' ') << "- # " << comment << "\n";
  mission::print_example(os, indent + 2, c);
}

/// Every behavior kind, in the order --example prints them.
const std::vector<const BehaviorKind*>& behavior_kinds();
/// The kind of a `type:` value; nullptr when there is none.
const BehaviorKind* find_behavior_kind(const std::string& type);

/// Each kind, defined beside its behavior.
const BehaviorKind& waypoint_kind();
const BehaviorKind& return_kind();
const BehaviorKind& station_keep_kind();
const BehaviorKind& density_count_kind();
const BehaviorKind& avd_colregs_kind();
const BehaviorKind& constant_heading_kind();
const BehaviorKind& constant_speed_kind();
const BehaviorKind& timer_kind();
const BehaviorKind& loiter_kind();
const BehaviorKind& op_region_kind();

}  // namespace forehand::vehicles
