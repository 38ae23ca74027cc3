#include "vehicles/helm/behaviors/factory.hpp"

#include <set>

#include "vehicles/helm/behaviors/avd_colregs.hpp"
#include "vehicles/helm/behaviors/density_count.hpp"
#include "vehicles/helm/behaviors/station_keep.hpp"
#include "vehicles/helm/behaviors/waypoint.hpp"

namespace forehand::vehicles {

namespace {

// repeat is a string ("forever" or N); checked here so the error names its own line and key.
bool valid_repeat(const std::string& s) {
  if (s == "forever") return true;
  if (s.empty()) return false;
  for (char ch : s)
    if (ch < '0' || ch > '9') return false;
  return s.size() <= 9;
}

template <class Config>
Config read(const YAML::Node& node, const std::string& file, const std::string& path, Config c) {
  mission::YamlReader r(node, file, path);
  visit(r, c);
  r.finish();
  return c;
}

// One entry: a behavior, or (avd_colregs) a template added to `templates` with nullptr returned.
std::unique_ptr<Behavior> make_one(const YAML::Node& node, const mission::Mission& m, const mission::VesselSpec& v,
                                   const std::string& path, std::vector<AvdColregsConfig>& templates) {
  mission::YamlReader probe(node, m.file, path);
  if (!node.IsMap()) probe.fail(node, "", "expected a behavior mapping", "type, name, mode, ...");
  const YAML::Node type = node["type"];
  const std::string kind = type && type.IsScalar() ? type.Scalar() : "";
  const geom::Vec2 home{v.start.x, v.start.y};
  try {
    if (kind == "waypoint" || kind == "return") {
      WaypointConfig c;
      c.go_home = kind == "return";
      c.has_point = c.go_home && node["point"];
      if (c.go_home) c.common.on_complete = "STATION";
      c = read(node, m.file, path, c);
      if (!c.go_home && !valid_repeat(c.repeat)) {
        probe.fail(node["repeat"], "repeat", "'" + c.repeat + "' is not a whole number >= 0 or forever",
                   "a whole number >= 0 | forever");
      }
      return std::make_unique<WaypointBehavior>(c, home);
    }
    if (kind == "station_keep") {
      return std::make_unique<StationKeepBehavior>(read(node, m.file, path, StationKeepConfig{}));
    }
    if (kind == "density_count") {
      return std::make_unique<DensityCountBehavior>(read(node, m.file, path, DensityCountConfig{}));
    }
    if (kind == "avd_colregs") {
      AvdColregsConfig c;
      c = read(node, m.file, path, c);
      c.finish();
      templates.push_back(c);
      return nullptr;
    }
  } catch (const std::invalid_argument& e) {
    // A parameter combination the behavior rejects (e.g. repeat: -1): name it like a key error.
    probe.fail(node, "", e.what(), "see forehand-helm --example");
  }
  probe.fail(type, "type", kind.empty() ? "missing behavior type" : "unknown behavior type '" + kind + "'",
             "waypoint | return | station_keep | density_count | avd_colregs");
}

}  // namespace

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
    auto b = make_one(list[i], m, v, p, out.templates);
    const std::string name = b ? b->name() : out.templates.back().common.name;
    if (name.empty()) {
      mission::YamlReader(list[i], m.file, p).fail(list[i], "name", "a behavior needs a name", "a unique name");
    }
    if (!names.insert(name).second) {
      mission::YamlReader(list[i], m.file, p).fail(list[i]["name"], "name", "duplicate behavior name '" + name + "'",
                                                   "a name no other behavior of this helm uses");
    }
    if (b) out.fixed.push_back(std::move(b));
  }
  return out;
}

void print_behavior_examples(std::ostream& os, int indent) {
  const std::string pad(static_cast<size_t>(indent), ' ');
  os << pad << "- # type: waypoint | return | station_keep | density_count | avd_colregs\n";
  WaypointConfig w;
  w.common.type = "waypoint";
  w.common.name = "waypt_survey";
  w.common.mode = "SURVEYING";
  w.common.on_complete = "RETURN";
  w.params.points = {{60, -40}, {60, -160}, {150, -160}, {180, -100}, {150, -40}};
  w.params.speed = 2;
  w.repeat = "2";
  mission::print_example(os, indent + 2, w);
  os << pad << "- # a return leg: a waypoint to home (the start position unless point is given)\n";
  WaypointConfig r;
  r.go_home = true;
  r.common.type = "return";
  r.common.name = "waypt_return";
  r.common.mode = "RETURNING";
  r.common.on_complete = "STATION";
  r.params.speed = 2;
  mission::print_example(os, indent + 2, r);
  os << pad << "-\n";
  StationKeepConfig s;
  s.common.type = "station_keep";
  s.common.name = "station";
  s.common.mode = "STATION-KEEPING";
  mission::print_example(os, indent + 2, s);
  os << pad << "- # the planned phase before a traffic lane (needs the density app's DENSITY)\n";
  DensityCountConfig dc;
  dc.common.type = "density_count";
  dc.common.name = "density_count";
  dc.common.pwt = 200;
  dc.polygon = {{60, 90}, {110, 90}, {110, -270}, {60, -270}};
  dc.transition_distance = 70;
  dc.transition_period = 120;
  mission::print_example(os, indent + 2, dc);
  os << pad << "- # COLREGS avoidance: a template, spawned as avdcol_<contact> for each alerted contact\n";
  AvdColregsConfig av;
  av.common.type = "avd_colregs";
  av.common.name = "avdcol_";
  av.common.pwt = 300;
  av.common.mode = "SURVEYING";
  av.params.completed_dist = 70;
  av.params.max_util_cpa_dist = 30;
  av.params.min_util_cpa_dist = 10;
  av.params.pwt_inner_dist = 20;
  av.params.pwt_outer_dist = 60;
  mission::print_example(os, indent + 2, av);
}

}  // namespace forehand::vehicles
