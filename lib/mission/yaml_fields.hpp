#pragma once
// The three visitors over parameter descriptions (see fields.hpp): read, write, example.

#include <yaml-cpp/yaml.h>

#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "geom/angles.hpp"
#include "mission/config_error.hpp"
#include "mission/fields.hpp"

namespace forehand::mission {

/// Reads fields from one YAML mapping, validating type and range, and rejects unknown keys
/// in finish(). Every error is a ConfigError naming the file, line, key path and what is allowed.
class YamlReader {
 public:
  /// `path` is the key path of `node` inside the file, e.g. "vessels[0].sim"; "" for the root.
  YamlReader(const YAML::Node& node, std::string file, std::string path);

  void operator()(const char* key, double& v, const char* doc, Limits lim = {});
  void operator()(const char* key, int& v, const char* doc, Limits lim = {});
  void operator()(const char* key, bool& v, const char* doc);
  void operator()(const char* key, std::string& v, const char* doc);
  void operator()(const char* key, std::string& v, const char* doc, const Choices& choices);
  void operator()(const char* key, geom::Vec2& v, const char* doc);
  /// Points as a YAML list of [x, y] pairs or a MOOS seglist string "x1,y1:x2,y2:...".
  void operator()(const char* key, std::vector<geom::Vec2>& v, const char* doc);
  /// Numbers as a YAML list [a, b, ...], each within `lim`.
  void operator()(const char* key, std::vector<double>& v, const char* doc, Limits lim = {});
  /// Strings as a YAML list [a, b, ...] of scalars.
  void operator()(const char* key, std::vector<std::string>& v, const char* doc);

  /// The node under `key` (marked as known); an undefined node when absent.
  YAML::Node child(const char* key);
  bool has(const char* key) const;
  /// Throws for the first key that no field claimed, listing the allowed keys.
  void finish() const;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& problem,
                         const std::string& allowed) const;
  std::string key_path(const std::string& key) const;
  const std::string& file() const { return file_; }

 private:
  YAML::Node get(const char* key);

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::vector<std::string> known_;
};

/// Writes every field's current value into a YAML mapping: the "resolved" configuration.
class YamlWriter {
 public:
  explicit YamlWriter(YAML::Node& out) : out_(out) {}
  template <class T, class... Rest>
  void operator()(const char* key, const T& v, const char*, Rest&&...) {
    out_[key] = v;
  }
  void operator()(const char* key, const geom::Vec2& v, const char*);
  void operator()(const char* key, const std::vector<geom::Vec2>& v, const char*);

 private:
  YAML::Node& out_;
};

/// Prints "key: default   # doc (allowed)" lines, the body of an app's --example.
class ExamplePrinter {
 public:
  explicit ExamplePrinter(std::ostream& os, int indent) : os_(os), indent_(indent) {}
  void operator()(const char* key, double v, const char* doc, Limits lim = {});
  void operator()(const char* key, int v, const char* doc, Limits lim = {});
  void operator()(const char* key, bool v, const char* doc);
  void operator()(const char* key, const std::string& v, const char* doc);
  void operator()(const char* key, const std::string& v, const char* doc, const Choices& choices);
  void operator()(const char* key, const geom::Vec2& v, const char* doc);
  void operator()(const char* key, const std::vector<geom::Vec2>& v, const char* doc);
  void operator()(const char* key, const std::vector<double>& v, const char* doc, Limits lim = {});
  void operator()(const char* key, const std::vector<std::string>& v, const char* doc);

 private:
  void line(const char* key, const std::string& value, const std::string& comment);
  std::ostream& os_;
  int indent_;
};

/// Reads a whole parameter struct from `node` (absent node = all defaults) and checks for unknown keys.
template <class P>
void read_block(const YAML::Node& node, const std::string& file, const std::string& path, P& params) {
  if (node && !node.IsNull() && !node.IsMap()) {
    YamlReader(YAML::Node(YAML::NodeType::Map), file, path)
        .fail(node, "", "expected a mapping of keys", "key: value lines");
  }
  YamlReader reader(node ? node : YAML::Node(YAML::NodeType::Map), file, path);
  visit(reader, params);
  reader.finish();
}

/// read_block, then `check(params)` for rules across fields; a std::invalid_argument from the
/// check becomes a ConfigError at the block, pointing the user at `hint`.
template <class P, class Check>
P read_checked_block(const YAML::Node& node, const std::string& file, const std::string& path, P params, Check check,
                     const std::string& hint) {
  read_block(node, file, path, params);
  try {
    check(params);
  } catch (const std::invalid_argument& e) {
    YamlReader(node ? node : YAML::Node(YAML::NodeType::Map), file, path).fail(node, "", e.what(), hint);
  }
  return params;
}

template <class P>
YAML::Node write_block(const P& params) {
  YAML::Node out(YAML::NodeType::Map);
  YamlWriter w(out);
  visit(w, const_cast<P&>(params));
  return out;
}

template <class P>
void print_example(std::ostream& os, int indent, const P& params) {
  ExamplePrinter p(os, indent);
  visit(p, const_cast<P&>(params));
}

}  // namespace forehand::mission
