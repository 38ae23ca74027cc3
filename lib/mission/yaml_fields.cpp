#include "mission/yaml_fields.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <string_view>

#include "mission/number_text.hpp"

namespace forehand::mission {

namespace {

std::string scalar_text(const YAML::Node& n) { return n.IsScalar() ? n.Scalar() : std::string("(not a scalar)"); }

bool parse_double(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<double>();
  } catch (const YAML::Exception&) {
    return false;
  }
  return std::isfinite(out);  // YAML's .nan and .inf are numbers to yaml-cpp, never to a mission
}

bool parse_point(const YAML::Node& n, geom::Vec2& out) {
  if (n.IsSequence() && n.size() == 2) {
    double x = 0, y = 0;
    if (!parse_double(n[0], x) || !parse_double(n[1], y)) return false;
    out = {x, y};
    return true;
  }
  if (n.IsMap() && n["x"] && n["y"] && n.size() == 2) {
    double x = 0, y = 0;
    if (!parse_double(n["x"], x) || !parse_double(n["y"], y)) return false;
    out = {x, y};
    return true;
  }
  return false;
}

// "x1,y1:x2,y2" (MOOS seglist) into points; every number must be the whole of its field.
bool parse_seglist(const std::string& s, std::vector<geom::Vec2>& out) {
  std::vector<geom::Vec2> pts;
  std::stringstream ss(s);
  std::string pair;
  while (std::getline(ss, pair, ':')) {
    const auto comma = pair.find(',');
    if (comma == std::string::npos) return false;
    const std::string_view p(pair);
    const auto x = parse_number(p.substr(0, comma));
    const auto y = parse_number(p.substr(comma + 1));
    if (!x || !y || !std::isfinite(*x) || !std::isfinite(*y)) return false;  // std::stod took "60abc" as 60
    pts.emplace_back(*x, *y);
  }
  if (pts.empty()) return false;
  out = std::move(pts);
  return true;
}

}  // namespace

YamlReader::YamlReader(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {}

std::string YamlReader::key_path(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + "." + key;
}

void YamlReader::fail(const YAML::Node& at, const std::string& key, const std::string& problem,
                      const std::string& allowed) const {
  std::string where = file_;
  const YAML::Mark m = at.IsDefined() ? at.Mark() : node_.Mark();
  if (m.line >= 0) where += ":" + std::to_string(m.line + 1);
  const std::string kp = key_path(key);
  std::string msg = where + ": " + (kp.empty() ? "" : kp + ": ") + problem;  // the root has no key path
  if (!allowed.empty()) msg += "; allowed: " + allowed;
  throw ConfigError(msg);
}

YAML::Node YamlReader::get(const char* key) {
  known_.emplace_back(key);
  return node_[key];
}

bool YamlReader::has(const char* key) const { return static_cast<bool>(node_[key]); }

YAML::Node YamlReader::child(const char* key) { return get(key); }

void YamlReader::operator()(const char* key, double& v, const char*, Limits lim) {
  const YAML::Node n = get(key);
  if (!n) return;
  double x = 0;
  if (!parse_double(n, x) || !std::isfinite(x)) fail(n, key, "'" + scalar_text(n) + "' is not a number", lim.describe());
  if (!lim.contains(x)) fail(n, key, format_number(x) + " is out of range", lim.describe());
  v = x;
}

void YamlReader::operator()(const char* key, int& v, const char*, Limits lim) {
  const YAML::Node n = get(key);
  if (!n) return;
  double x = 0;
  if (!parse_double(n, x) || !std::isfinite(x) || x != std::floor(x)) {
    fail(n, key, "'" + scalar_text(n) + "' is not a whole number", describe_whole(lim));
  }
  // The whole int range: run seeds of forehand batch go up to 2^31 - 1.
  const bool fits = x >= static_cast<double>(std::numeric_limits<int>::min()) && x <= static_cast<double>(std::numeric_limits<int>::max());
  if (!fits) fail(n, key, scalar_text(n) + " is out of range", describe_whole(lim) + " (a 32-bit int)");
  if (!lim.contains(x)) fail(n, key, format_number(x) + " is out of range", describe_whole(lim));
  v = static_cast<int>(x);
}

void YamlReader::operator()(const char* key, bool& v, const char*) {
  const YAML::Node n = get(key);
  if (!n) return;
  try {
    if (n.IsScalar()) {
      v = n.as<bool>();
      return;
    }
  } catch (const YAML::Exception&) {
  }
  fail(n, key, "'" + scalar_text(n) + "' is not a boolean", "true | false");
}

void YamlReader::operator()(const char* key, std::string& v, const char*) {
  const YAML::Node n = get(key);
  if (!n) return;
  if (!n.IsScalar()) fail(n, key, "expected a string", "a string");
  v = n.Scalar();
}

void YamlReader::operator()(const char* key, std::string& v, const char*, const Choices& choices) {
  const YAML::Node n = get(key);
  if (!n) return;
  if (!n.IsScalar() || !choices.contains(n.Scalar())) {
    fail(n, key, "'" + scalar_text(n) + "' is not a known value", choices.describe());
  }
  v = n.Scalar();
}

void YamlReader::operator()(const char* key, geom::Vec2& v, const char*) {
  const YAML::Node n = get(key);
  if (!n) return;
  if (!parse_point(n, v)) fail(n, key, "expected a point", "[x, y] in metres");
}

void YamlReader::operator()(const char* key, std::vector<geom::Vec2>& v, const char*) {
  const YAML::Node n = get(key);
  if (!n) return;
  if (n.IsScalar()) {
    if (!parse_seglist(n.Scalar(), v)) fail(n, key, "'" + n.Scalar() + "' is not a point list", "[[x, y], ...] or \"x1,y1:x2,y2\"");
    return;
  }
  if (!n.IsSequence()) fail(n, key, "expected a list of points", "[[x, y], ...] or \"x1,y1:x2,y2\"");
  std::vector<geom::Vec2> pts;
  for (const auto& item : n) {
    geom::Vec2 p;
    if (!parse_point(item, p)) fail(item, key, "expected a point", "[x, y] in metres");
    pts.push_back(p);
  }
  v = std::move(pts);
}

void YamlReader::operator()(const char* key, std::vector<double>& v, const char*, Limits lim) {
  const YAML::Node n = get(key);
  if (!n) return;
  if (!n.IsSequence()) fail(n, key, "expected a list of numbers", "[a, b, ...] each " + lim.describe());
  std::vector<double> out;
  for (const auto& item : n) {
    double x = 0;
    if (!parse_double(item, x) || !std::isfinite(x)) fail(item, key, "'" + scalar_text(item) + "' is not a number", lim.describe());
    if (!lim.contains(x)) fail(item, key, format_number(x) + " is out of range", lim.describe());
    out.push_back(x);
  }
  v = std::move(out);
}

void YamlReader::operator()(const char* key, std::vector<std::string>& v, const char*) {
  const YAML::Node n = get(key);
  if (!n) return;
  if (!n.IsSequence()) fail(n, key, "expected a list of strings", "[a, b, ...]");
  std::vector<std::string> out;
  for (const auto& item : n) {
    if (!item.IsScalar()) fail(item, key, "expected a string, not a list or mapping", "a quoted string");
    out.push_back(item.Scalar());
  }
  v = std::move(out);
}

void YamlReader::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "(a list or mapping as a key)";
    if (std::find(known_.begin(), known_.end(), k) == known_.end()) {
      std::string allowed;
      for (size_t i = 0; i < known_.size(); ++i) allowed += (i ? ", " : "") + known_[i];
      fail(kv.first, k, "unknown key", allowed.empty() ? "no keys here" : allowed);
    }
  }
}

void YamlWriter::operator()(const char* key, const geom::Vec2& v, const char*) {
  YAML::Node p(YAML::NodeType::Sequence);
  p.push_back(v.x());
  p.push_back(v.y());
  p.SetStyle(YAML::EmitterStyle::Flow);
  out_[key] = p;
}

void YamlWriter::operator()(const char* key, const std::vector<geom::Vec2>& v, const char*) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (const auto& pt : v) {
    YAML::Node p(YAML::NodeType::Sequence);
    p.push_back(pt.x());
    p.push_back(pt.y());
    list.push_back(p);
  }
  list.SetStyle(YAML::EmitterStyle::Flow);
  out_[key] = list;
}

void ExamplePrinter::line(const char* key, const std::string& value, const std::string& comment) {
  std::ostringstream kv;
  kv << std::string(static_cast<size_t>(indent_), ' ') << key << ": " << value;
  os_ << std::left << std::setw(40) << kv.str() << " # " << comment << "\n";
}

void ExamplePrinter::operator()(const char* key, double v, const char* doc, Limits lim) {
  line(key, format_number(v), std::string(doc) + " (" + lim.describe() + ")");
}
void ExamplePrinter::operator()(const char* key, int v, const char* doc, Limits lim) {
  line(key, std::to_string(v), std::string(doc) + " (" + describe_whole(lim) + ")");
}
void ExamplePrinter::operator()(const char* key, bool v, const char* doc) {
  line(key, v ? "true" : "false", doc);
}
void ExamplePrinter::operator()(const char* key, const std::string& v, const char* doc) {
  line(key, v.empty() ? "\"\"" : v, doc);
}
void ExamplePrinter::operator()(const char* key, const std::string& v, const char* doc, const Choices& c) {
  line(key, v.empty() ? "\"\"" : v, std::string(doc) + " (" + c.describe() + ")");
}
void ExamplePrinter::operator()(const char* key, const geom::Vec2& v, const char* doc) {
  std::string s = "[";  // built step by step: GCC 12's -Wrestrict misfires on "[" + format_number(...) here
  s += format_number(v.x());
  s += ", ";
  s += format_number(v.y());
  s += "]";
  line(key, s, doc);
}
void ExamplePrinter::operator()(const char* key, const std::vector<geom::Vec2>& v, const char* doc) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", [" : "[") + format_number(v[i].x()) + ", " + format_number(v[i].y()) + "]";
  line(key, s + "]", doc);
}

void ExamplePrinter::operator()(const char* key, const std::vector<double>& v, const char* doc, Limits lim) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) s += ", ";
    s += format_number(v[i]);
  }
  line(key, s + "]", std::string(doc) + " (each " + lim.describe() + ")");
}

void ExamplePrinter::operator()(const char* key, const std::vector<std::string>& v, const char* doc) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", \"" : "\"") + v[i] + "\"";
  line(key, s + "]", doc);
}

}  // namespace forehand::mission
