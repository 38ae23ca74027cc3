#include "tools/batch/experiment.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <set>

#include "density/lane.hpp"
#include "mission/yaml_fields.hpp"
#include "mission/yaml_load.hpp"
#include "shoreside/shoreside_apps.hpp"
#include "vehicles/vessel_apps.hpp"

namespace forehand::tools {

namespace fs = std::filesystem;
using mission::ConfigError;
using mission::Limits;
using mission::YamlReader;

namespace {

// splitmix64's finaliser: a bijective mixer whose output bits all depend on every input bit.
uint64_t mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

// A uniform number in [0, 1) from (seed, name, index) alone: our own generator, because the
// standard library's distributions differ between implementations.
double unit_draw(int seed, const std::string& name, int index) {
  const uint64_t h = mix(mix(mix(static_cast<uint64_t>(seed)) ^ fnv1a(name)) ^ static_cast<uint64_t>(index));
  return static_cast<double>(h >> 11) * 0x1p-53;
}

// Shortest text that reads back as `v` to 12 significant digits, so the mission, the CSV and
// the JSON all hold the same number (2.3, not 2.3000000000000003).
std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::vector<std::string> string_list(YamlReader& r, const YAML::Node& n, const char* key) {
  std::vector<std::string> out;
  if (n.IsScalar()) {
    out.push_back(n.Scalar());
  } else if (n.IsSequence()) {
    for (const auto& e : n) {
      if (!e.IsScalar()) r.fail(e, key, "expected a path", "a dotted path or a list of them");
      out.push_back(e.Scalar());
    }
  }
  if (out.empty()) r.fail(n, key, "expected at least one path", "a dotted path such as vessels.nelson.start.heading, or a list of them");
  return out;
}

void read_bounds(YamlReader& r, const YAML::Node& n, const char* key, Draw& d) {
  if (!n.IsSequence() || n.size() != 2) r.fail(n, key, "expected [lo, hi]", "two numbers lo < hi");
  try {
    d.lo = n[0].as<double>();
    d.hi = n[1].as<double>();
  } catch (const YAML::Exception&) {
    r.fail(n, key, "expected two numbers", "two numbers lo < hi");
  }
  if (!(std::isfinite(d.lo) && std::isfinite(d.hi) && d.lo < d.hi)) r.fail(n, key, "lo must be below hi", "two numbers lo < hi");
  if (d.kind == "integer" && (d.lo != std::floor(d.lo) || d.hi != std::floor(d.hi))) {
    r.fail(n, key, "bounds must be whole numbers", "two whole numbers lo < hi");
  }
}

Draw read_draw(const YAML::Node& n, const std::string& file, const std::string& name) {
  const std::string path = "draws." + name;
  YamlReader r(n, file, path);
  if (!n.IsMap()) r.fail(n, "", "expected a mapping", "uniform: [lo, hi] | integer: [lo, hi] | choice: [...], at: path(s)");
  Draw d;
  d.name = name;
  for (const char* key : {"uniform", "integer", "choice", "at"}) r.child(key);  // claimed: allowed in errors
  r("round", d.round, "round a uniform draw to a multiple of this", Limits::at_least(0));
  for (const char* kind : {"uniform", "integer", "choice"}) {
    if (!r.has(kind)) continue;
    if (!d.kind.empty()) r.fail(n[kind], kind, "a draw has one distribution; it already has " + d.kind, "one of uniform, integer, choice");
    d.kind = kind;
    const YAML::Node v = r.child(kind);
    if (d.kind == "choice") {
      if (!v.IsSequence() || v.size() == 0) r.fail(v, kind, "expected a list of values", "a non-empty list of scalars");
      for (const auto& c : v) {
        if (!c.IsScalar()) r.fail(c, kind, "every choice must be a single value", "a non-empty list of scalars");
        d.choices.push_back(c);
      }
    } else {
      read_bounds(r, v, kind, d);
    }
  }
  if (d.kind.empty()) r.fail(n, "", "a draw needs a distribution", "uniform: [lo, hi], integer: [lo, hi] or choice: [...]");
  if (d.round > 0 && d.kind != "uniform") r.fail(n["round"], "round", "only a uniform draw is rounded", "no round with " + d.kind);
  if (!r.has("at")) r.fail(n, "at", "missing: where the value goes", "a dotted mission path or a list of them");
  d.at = string_list(r, r.child("at"), "at");
  r.finish();
  bool valid = !name.empty();
  for (char c : name) valid = valid && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!valid) r.fail(n, "", "'" + name + "' is not a valid draw name", "letters, digits and '_' (it names a CSV column)");
  return d;
}

Group read_group(const YAML::Node& n, const std::string& file, const std::string& name) {
  const std::string path = "groups." + name;
  YamlReader r(n, file, path);
  if (!n.IsMap()) r.fail(n, "", "expected a mapping", "runs, mission, set, unset");
  Group g;
  g.name = name;
  if (!r.has("runs")) r.fail(n, "runs", "missing: how many runs the group has", "a whole number >= 1");
  r("runs", g.runs, "runs of the group", Limits::at_least(1));
  r("mission", g.mission, "the group's base mission instead of the experiment's");
  const YAML::Node s = r.child("set");
  const YAML::Node u = r.child("unset");  // claimed before any check, so errors list every allowed key
  if (s) {
    if (!s.IsMap()) r.fail(s, "set", "expected a mapping of path: value", "dotted.mission.path: value lines");
    for (const auto& kv : s) g.set.emplace_back(kv.first.Scalar(), kv.second);
  }
  if (u) g.unset = string_list(r, u, "unset");
  r.finish();
  bool valid = !name.empty();
  for (char c : name) valid = valid && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!valid) r.fail(n, "", "'" + name + "' is not a valid group name", "letters, digits and '_' (it names run directories)");
  return g;
}

std::string resolve(const std::string& experiment_file, const std::string& mission) {
  const fs::path p(mission);
  return p.is_absolute() ? mission : (fs::path(experiment_file).parent_path() / p).lexically_normal().string();
}

}  // namespace

Experiment load_experiment(const std::string& path) {
  const YAML::Node root = mission::load_yaml_file(path, "experiment file");
  Experiment e;
  e.file = path;
  e.name = fs::path(path).stem().string();
  YamlReader top(root.IsMap() ? root : YAML::Node(YAML::NodeType::Map), path, "");
  if (!root.IsMap()) top.fail(root, "", "an experiment file must be a mapping", "mission, seed, draws, groups, ...");
  if (!top.has("mission")) top.fail(root, "mission", "missing: the base mission", "a mission file, relative to the experiment");
  top("mission", e.mission, "the base mission, relative to this file");
  top("seed", e.seed, "seed of every draw and run seed", Limits::at_least(0));
  double duration = 0;
  top("duration", duration, "mission seconds of every run", Limits::above(0));
  if (top.has("duration")) e.duration = duration;
  top.child("draws");
  top.child("groups");
  top("ownship", e.ownship, "the vessel whose transits are counted (default: the vessel of group own)");
  top("control", e.control, "the group every other is compared against (default: the first)");
  top("lane", e.lane, "the traffic lane of the exposure metrics (default: the ownship's density_count polygon)");
  if (top.has("draws")) {
    const YAML::Node d = top.child("draws");
    if (!d.IsMap()) top.fail(d, "draws", "expected a mapping of name: draw", "name: {uniform: [lo, hi], at: path}");
    for (const auto& kv : d) e.draws.push_back(read_draw(kv.second, path, kv.first.Scalar()));
  }
  const YAML::Node groups = top.child("groups");
  if (!groups || !groups.IsMap() || groups.size() == 0) {
    top.fail(groups ? groups : root, "groups", "an experiment needs at least one group", "name: {runs: N, set: {...}}");
  }
  for (const auto& kv : groups) e.groups.push_back(read_group(kv.second, path, kv.first.Scalar()));
  top.finish();
  e.mission = resolve(path, e.mission);
  for (auto& g : e.groups)
    if (!g.mission.empty()) g.mission = resolve(path, g.mission);
  if (e.control.empty()) e.control = e.groups.front().name;
  bool found = false;
  for (const auto& g : e.groups) found = found || g.name == e.control;
  if (!found) top.fail(root["control"], "control", "no group named '" + e.control + "'", "the name of one of the groups");
  return e;
}

std::vector<DrawnValue> draw_values(const Experiment& e, int index) {
  std::vector<DrawnValue> out;
  for (const auto& d : e.draws) {
    const double u = unit_draw(e.seed, d.name, index);
    DrawnValue v;
    v.name = d.name;
    if (d.kind == "choice") {
      const auto i = std::min(d.choices.size() - 1, static_cast<size_t>(u * static_cast<double>(d.choices.size())));
      v.value = YAML::Clone(d.choices[i]);
      v.text = d.choices[i].Scalar();
    } else {
      double x = d.kind == "integer" ? std::min(d.hi, d.lo + std::floor(u * (d.hi - d.lo + 1))) : d.lo + u * (d.hi - d.lo);
      if (d.round > 0) x = std::round(x / d.round) * d.round;
      v.text = number_text(x);
      v.value = YAML::Node(v.text);
    }
    out.push_back(std::move(v));
  }
  return out;
}

int run_seed(const Experiment& e, int index) {
  const uint64_t h = mix(mix(static_cast<uint64_t>(e.seed) ^ 0x5eed5eed5eedULL) ^ static_cast<uint64_t>(index));
  return static_cast<int>(h & 0x7fffffff);
}

std::vector<PlannedRun> plan_runs(const Experiment& e, std::optional<int> max_runs) {
  std::vector<PlannedRun> runs;
  for (const auto& g : e.groups) {
    const std::string base_file = g.mission.empty() ? e.mission : g.mission;
    const YAML::Node base = mission::load_yaml_file(base_file, "base mission of " + e.file + " group " + g.name);
    if (!base.IsMap()) throw ConfigError(base_file + ": a mission file must be a mapping");
    const int n = max_runs ? std::min(*max_runs, g.runs) : g.runs;
    for (int i = 0; i < n; ++i) {
      PlannedRun r;
      r.group = g.name;
      r.index = i;
      r.seed = run_seed(e, i);
      r.draws = draw_values(e, i);
      YAML::Node doc = YAML::Clone(base);
      auto apply = [&](const std::string& key, const std::string& path, auto&& f) {
        try {
          f();
        } catch (const std::invalid_argument& ex) {
          throw ConfigError(e.file + ": " + key + ": " + path + ": " + ex.what() + " in " + base_file);
        }
      };
      for (const auto& [path, value] : g.set)
        apply("groups." + g.name + ".set", path, [&] { set_at_path(doc, path, value); });
      for (size_t k = 0; k < e.draws.size(); ++k)
        for (const auto& path : e.draws[k].at)
          apply("draws." + e.draws[k].name + ".at", path, [&] { set_at_path(doc, path, r.draws[k].value); });
      for (const auto& path : g.unset) apply("groups." + g.name + ".unset", path, [&] { unset_at_path(doc, path); });
      doc["seed"] = r.seed;
      if (e.duration) doc["duration"] = *e.duration;
      try {
        r.mission = mission::parse_mission(YAML::Dump(doc), base_file);
        vehicles::validate_vessels(r.mission);
        shoreside::validate_shoreside(r.mission);
      } catch (const ConfigError& ex) {
        // The line number is of the changed document, not of the base file: leave it out.
        std::string msg = ex.what();
        if (msg.rfind(base_file + ":", 0) == 0) {
          const size_t digits = base_file.size() + 1;
          const size_t end = msg.find_first_not_of("0123456789", digits);
          if (end != std::string::npos && end > digits && msg[end] == ':') msg = base_file + msg.substr(end);
        }
        throw ConfigError(e.file + ": run " + r.id() + ": " + msg);
      }
      runs.push_back(std::move(r));
    }
  }
  return runs;
}

std::string ownship_of(const Experiment& e, const mission::Mission& m) {
  if (!e.ownship.empty()) {
    if (!m.find(e.ownship)) throw ConfigError(e.file + ": ownship: no vessel named '" + e.ownship + "' in " + m.file);
    return e.ownship;
  }
  for (const auto& v : m.vessels)
    if (v.group == "own") return v.name;
  throw ConfigError(e.file + ": ownship: missing, and " + m.file + " has no vessel of group 'own'; name one");
}

}  // namespace forehand::tools

namespace forehand::tools {

std::vector<geom::Vec2> lane_of(const Experiment& e, const std::string& ownship) {
  std::vector<geom::Vec2> lane = e.lane;
  std::string where = e.file + ": lane";
  if (lane.empty()) {
    const YAML::Node base = mission::load_yaml_file(e.mission, "base mission of " + e.file);
    for (const auto& v : base["vessels"]) {
      if (!v.IsMap() || !v["name"] || v["name"].Scalar() != ownship || !v["helm"] || !v["helm"]["behaviors"]) continue;
      for (const auto& b : v["helm"]["behaviors"]) {
        if (!b.IsMap() || !b["type"] || b["type"].Scalar() != "density_count" || !b["polygon"]) continue;
        YamlReader r(b, e.mission, "vessels." + ownship + ".helm.behaviors.density_count");
        r("polygon", lane, "the traffic lane");
        where = e.mission + ": vessels." + ownship + ".helm.behaviors.density_count.polygon";
      }
    }
  }
  if (lane.empty()) return lane;
  try {
    density::ConvexPolygon check(lane);
  } catch (const std::invalid_argument& ex) {
    throw ConfigError(where + ": " + ex.what());
  }
  return lane;
}

}  // namespace forehand::tools
