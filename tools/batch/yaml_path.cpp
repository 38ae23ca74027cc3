// Dotted paths into a mission document: "vessels.nelson.helm.behaviors.waypt_shuttle.points.0.1".
// A step into a mapping is a key; a step into a list is an index or the `name` of an entry, so a
// path keeps meaning the same vessel or behavior when the list is reordered.
#include <stdexcept>
#include <string>
#include <vector>

#include "tools/batch/experiment.hpp"

namespace forehand::tools {

namespace {

std::vector<std::string> split(const std::string& path) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    out.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  for (const auto& s : out)
    if (s.empty()) throw std::invalid_argument("'" + path + "' has an empty step");
  return out;
}

bool all_digits(const std::string& s) { return s.find_first_not_of("0123456789") == std::string::npos; }

std::string prefix(const std::vector<std::string>& steps, size_t n) {
  std::string p;
  for (size_t i = 0; i < n; ++i) p += (i ? "." : "") + steps[i];
  return p.empty() ? "(the document)" : p;
}

// The position of `step` in the list `seq`: an index, or the entry with that name; -1 if none.
long list_position(const YAML::Node& seq, const std::string& step) {
  if (all_digits(step)) {
    const long i = std::stol(step);
    return i < static_cast<long>(seq.size()) ? i : -1;
  }
  for (size_t i = 0; i < seq.size(); ++i) {
    const YAML::Node entry = seq[i];
    if (entry.IsMap()) {
      const YAML::Node& ce = entry;
      const YAML::Node name = ce["name"];
      if (name && name.IsScalar() && name.Scalar() == step) return static_cast<long>(i);
    }
  }
  return -1;
}

// The node at steps[0..n); throws naming the first step that does not exist.
YAML::Node walk(const YAML::Node& root, const std::vector<std::string>& steps, size_t n) {
  YAML::Node cur;
  cur.reset(root);  // reset, not assignment: assigning to a node handle rewrites the tree
  for (size_t i = 0; i < n; ++i) {
    YAML::Node next;
    if (cur.IsMap()) {
      const YAML::Node& cc = cur;
      if (!cc[steps[i]]) throw std::invalid_argument("'" + prefix(steps, i) + "' has no key '" + steps[i] + "'");
      next.reset(cur[steps[i]]);
    } else if (cur.IsSequence()) {
      const long pos = list_position(cur, steps[i]);
      if (pos < 0) {
        throw std::invalid_argument("'" + prefix(steps, i) + "' is a list without entry '" + steps[i] +
                                    "' (an index below " + std::to_string(cur.size()) + " or an entry's name)");
      }
      next.reset(cur[static_cast<size_t>(pos)]);
    } else {
      throw std::invalid_argument("'" + prefix(steps, i) + "' is a value, not a mapping or list, so it has no '" +
                                  steps[i] + "'");
    }
    cur.reset(next);
  }
  return cur;
}

}  // namespace

void set_at_path(YAML::Node root, const std::string& path, const YAML::Node& value) {
  const auto steps = split(path);
  YAML::Node parent = walk(root, steps, steps.size() - 1);
  const std::string& last = steps.back();
  if (parent.IsMap()) {
    parent[last] = YAML::Clone(value);
    return;
  }
  if (parent.IsSequence()) {
    const long pos = list_position(parent, last);
    if (pos < 0) {
      throw std::invalid_argument("'" + prefix(steps, steps.size() - 1) + "' is a list without entry '" + last + "'");
    }
    parent[static_cast<size_t>(pos)] = YAML::Clone(value);
    return;
  }
  throw std::invalid_argument("'" + prefix(steps, steps.size() - 1) + "' is a value, not a mapping or list");
}

void unset_at_path(YAML::Node root, const std::string& path) {
  const auto steps = split(path);
  YAML::Node parent = walk(root, steps, steps.size() - 1);
  walk(root, steps, steps.size());  // the target must exist
  const std::string& last = steps.back();
  if (parent.IsMap()) {
    parent.remove(last);
    return;
  }
  const long pos = list_position(parent, last);
  YAML::Node kept(YAML::NodeType::Sequence);
  for (size_t i = 0; i < parent.size(); ++i)
    if (static_cast<long>(i) != pos) kept.push_back(YAML::Clone(parent[i]));
  parent = kept;  // assignment through the handle replaces the list in the tree
}

}  // namespace forehand::tools
