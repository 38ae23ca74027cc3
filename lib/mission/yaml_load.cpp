#include "mission/yaml_load.hpp"

#include <sys/stat.h>

#include <fstream>
#include <map>
#include <set>

#include "mission/config_error.hpp"
#include "mission/number_text.hpp"

namespace forehand::mission {

namespace {

std::string line_of(const YAML::Node& n) { return std::to_string(n.Mark().line + 1); }

// Also rejects keys that are not scalars, so every later reader may take a key as a string.
// `seen` holds the text positions of the collections already checked: an alias (*a) is the
// anchored node itself, and nested aliases ("billion laughs") would make a plain walk exponential.
void reject_duplicate_keys(const YAML::Node& n, const std::string& file, const std::string& path, std::set<int>& seen) {
  if (!n.IsSequence() && !n.IsMap()) return;
  if (!seen.insert(n.Mark().pos).second) return;
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) reject_duplicate_keys(n[i], file, path + "[" + std::to_string(i) + "]", seen);
    return;
  }
  std::map<std::string, YAML::Node> first_of;
  for (const auto& kv : n) {
    // YAML allows a list or a mapping as a key ("? [a, b]"); no Forehand file has one, and every
    // reader takes keys as strings.
    if (!kv.first.IsScalar()) {
      throw ConfigError(file + ":" + line_of(kv.first) + ": " + (path.empty() ? "" : path + ": ") +
                        "a key must be a plain name, not a list or mapping; allowed: name: value");
    }
    const std::string key = kv.first.Scalar();
    const std::string key_path = path.empty() ? key : path + "." + key;
    const auto [it, first] = first_of.emplace(key, kv.first);
    if (!first) {
      throw ConfigError(file + ":" + line_of(kv.first) + ": " + key_path + ": duplicate key (first at line " +
                        line_of(it->second) + "); allowed: each key once in a mapping");
    }
    reject_duplicate_keys(kv.second, file, key_path, seen);
  }
}

}  // namespace

std::string read_yaml_text(const std::string& path, const std::string& what, std::size_t limit) {
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0) throw ConfigError(path + ": cannot read the " + what + " (missing or unreadable)");
  // A device or a FIFO never ends (/dev/zero) or blocks; a mission is a file on disk.
  if (!S_ISREG(st.st_mode)) throw ConfigError(path + ": the " + what + " is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot read the " + what + " (missing or unreadable)");
  // Read at most limit + 1 bytes: enough to know it is too big, whatever the size stat gave.
  std::string text(limit + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > limit) {
    throw ConfigError(path + ": the " + what + " is larger than " + format_number(static_cast<double>(limit) / (1 << 20)) +
                      " MiB; allowed: at most " + std::to_string(limit) + " bytes");
  }
  return text;
}

YAML::Node parse_yaml(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  std::set<int> seen;
  reject_duplicate_keys(root, file, "", seen);
  return root;
}

YAML::Node load_yaml_file(const std::string& path, const std::string& what) { return parse_yaml(read_yaml_text(path, what), path); }

}  // namespace forehand::mission
