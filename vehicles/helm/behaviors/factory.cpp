#include "vehicles/helm/behaviors/factory.hpp"

#include <ostream>
#include <set>

#include "vehicles/helm/behaviors/registry.hpp"

namespace forehand::vehicles {

namespace {

std::string kinds_text(const char* separator) {
  std::string out;
  for (const auto* k : behavior_kinds()) out += (out.empty() ? "" : separator) + k->type;
  return out;
}

}  // namespace

// One entry: a behavior, or a template (avd_colregs), added to `out`; returns its name.
std::string make_one(const BehaviorEntry& e, HelmBehaviors& out) {
  if (!e.node.IsMap()) e.fail("", "expected a behavior mapping", "type, name, mode, ...");
  const YAML::Node type = e.node["type"];
  const std::string name = type && type.IsScalar() ? type.Scalar() : "";
  const BehaviorKind* kind = find_behavior_kind(name);
  if (!kind) e.fail("type", name.empty() ? "missing behavior type" : "unknown behavior type '" + name + "'", kinds_text(" | "));
  const size_t fixed = out.fixed.size();
  try {
    kind->make(e, out);
  } catch (const std::invalid_argument& ex) {
    // A parameter combination the behavior rejects (e.g. repeat: -1): name it like a key error.
    e.fail("", ex.what(), "see forehand-helm --example");
  }
  return out.fixed.size() > fixed ? out.fixed.back()->name() : out.templates.back().common.name;
}

HelmBehaviors make_behaviors(const YAML::Node& list, const mission::Mission& m, const mission::VesselSpec& v,
                             const std::string& path) {
  HelmBehaviors out;
  if (!list) return out;
  if (!list.IsSequence()) {
    mission::YamlReader(YAML::Node(YAML::NodeType::Map), m.file, path).fail(list, "", "expected a list of behaviors", "- type: waypoint ...");
  }
  std::set<std::string> names;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    const YAML::Node node = list[i];
    const BehaviorEntry entry{node, m, v, p};
    const std::string name = make_one(entry, out);
    if (name.empty()) entry.fail("name", "a behavior needs a name", "a unique name");
    if (!names.insert(name).second) entry.fail("name", "duplicate behavior name '" + name + "'", "a name no other behavior of this helm uses");
  }
  return out;
}

void print_behavior_examples(std::ostream& os, int indent) {
  const std::string pad(static_cast<size_t>(indent), ' ');
  os << pad << "# type: " << kinds_text(" | ") << "\n";
  for (const auto* k : behavior_kinds()) k->example(os, indent);
}

}  // namespace forehand::vehicles
