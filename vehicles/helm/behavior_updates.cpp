#include "vehicles/helm/behavior_updates.hpp"

#include <regex>
#include <stdexcept>

#include "mission/config_error.hpp"
#include "vehicles/helm/behaviors/registry.hpp"

namespace forehand::vehicles {

namespace {

// The file name errors of a rebuilt entry carry: its lines are those of the mission file or of
// the poked value, so the line number means nothing to whoever poked and is dropped.
constexpr const char* kPokeFile = "poke";

std::string without_location(const std::string& what) {
  static const std::regex location(std::string("^") + kPokeFile + ":[0-9]+: ");
  return std::regex_replace(what, location, "");
}

std::string text_of(const YAML::Node& n) {
  if (!n) return "(default)";
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

struct Parsed {
  std::string name;
  std::vector<std::string> key;  // the key path inside the entry
  YAML::Node value;
};

// "helm.behaviors.NAME.KEY=VALUE"; throws std::invalid_argument saying what is wrong.
Parsed parse(const std::string& arg) {
  const auto eq = arg.find('=');
  const std::string form = "helm.behaviors.NAME.KEY=VALUE";
  if (eq == std::string::npos) throw std::invalid_argument("'" + arg + "': expected " + form);
  std::vector<std::string> parts;
  const std::string key = arg.substr(0, eq);
  for (size_t start = 0;;) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (parts.size() < 4 || parts[0] != "helm" || parts[1] != "behaviors") {
    throw std::invalid_argument("'" + key + "': only the helm's behaviors take live updates (" + form +
                                "); to put the vessel somewhere, RESET (forehand reset)");
  }
  for (const auto& p : parts)
    if (p.empty()) throw std::invalid_argument("'" + key + "': an empty key");
  Parsed out{parts[2], {parts.begin() + 3, parts.end()}, {}};
  if (out.key.size() == 1 && (out.key[0] == "type" || out.key[0] == "name")) {
    throw std::invalid_argument("'" + key + "': a behavior's type and name cannot change while it runs");
  }
  try {
    out.value = YAML::Load(arg.substr(eq + 1));  // as the mission file would write it: 180, [[0, 0], [10, 5]], true
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("'" + key + "': the value is not YAML: " + e.msg);
  }
  return out;
}

// The map holding the last part of `key` inside `entry`, made (as maps) where missing.
YAML::Node at(const YAML::Node& entry, const std::vector<std::string>& key) {
  YAML::Node n = entry;
  for (size_t i = 0; i + 1 < key.size(); ++i) {
    if (!n[key[i]] || !n[key[i]].IsMap()) n[key[i]] = YAML::Node(YAML::NodeType::Map);
    n.reset(n[key[i]]);  // rebinds: yaml-cpp's operator= would overwrite the parent's content
  }
  return n;
}

std::string joined(const std::vector<std::string>& key) {
  std::string out;
  for (const auto& k : key) out += (out.empty() ? "" : ".") + k;
  return out;
}

}  // namespace

BehaviorEntries::BehaviorEntries(const mission::Mission& m, const mission::VesselSpec& v, const YAML::Node& list,
                                 const std::string& path) {
  auto poked = std::make_shared<mission::Mission>(m);
  poked->file = kPokeFile;
  mission_ = poked;
  vessel_ = std::make_shared<mission::VesselSpec>(v);
  if (!list || !list.IsSequence()) return;
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node name = list[i]["name"];
    if (name && name.IsScalar()) entries_[name.Scalar()] = {YAML::Clone(list[i]), path + "[" + std::to_string(i) + "]"};
  }
}

BehaviorUpdate BehaviorEntries::prepare(const std::vector<std::string>& args) const {
  BehaviorUpdate u;
  if (!mission_) {
    u.detail = "this helm was not built from a mission file: nothing to update";
    return u;
  }
  if (args.empty()) {
    u.detail = "nothing to update: give helm.behaviors.NAME.KEY=VALUE";
    return u;
  }
  std::vector<std::string> clauses;
  try {
    for (const auto& arg : args) {
      const Parsed p = parse(arg);
      const auto it = entries_.find(p.name);
      if (it == entries_.end()) {
        std::string names;
        for (const auto& [n, e] : entries_) names += (names.empty() ? "" : ", ") + n;
        throw std::invalid_argument("no behavior '" + p.name + "' in this helm; allowed: " + (names.empty() ? "(none)" : names));
      }
      auto [entry, fresh] = u.entries.try_emplace(p.name);
      if (fresh) entry->second = YAML::Clone(it->second.node);
      YAML::Node parent = at(entry->second, p.key);
      const std::string before = text_of(parent[p.key.back()]);
      parent[p.key.back()] = p.value;
      clauses.push_back(p.name + "." + joined(p.key) + ": " + before + " -> " + text_of(p.value));
    }
    for (const auto& [name, node] : u.entries) {
      const BehaviorEntry e{node, *mission_, *vessel_, entries_.at(name).path};
      make_one(e, u.rebuilt[name]);  // the mission file's checks, every one
    }
  } catch (const std::invalid_argument& e) {
    u.detail = e.what();
    u.rebuilt.clear();
    u.entries.clear();
    return u;
  } catch (const mission::ConfigError& e) {
    u.detail = without_location(e.what());
    u.rebuilt.clear();
    u.entries.clear();
    return u;
  }
  u.ok = true;
  for (const auto& c : clauses) u.detail += (u.detail.empty() ? "" : "; ") + c;
  return u;
}

void BehaviorEntries::commit(const BehaviorUpdate& u) {
  for (const auto& [name, node] : u.entries) entries_.at(name).node = node;
}

}  // namespace forehand::vehicles
