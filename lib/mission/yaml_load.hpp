#pragma once
// Reading a YAML file the way every Forehand loader does (missions, experiments): a regular
// file of bounded size, parsed with errors naming file and line, and no duplicated keys.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>

namespace forehand::mission {

/// The largest mission or experiment file accepted. The biggest shipped mission is a few KiB;
/// yaml-cpp needs ~50 bytes of memory per byte of text, so this bounds a load to ~50 MiB.
inline constexpr std::size_t kMaxYamlFileBytes = 1 << 20;

/// The text of `path`, which must be a regular file (not a directory, FIFO or /dev/zero) of at
/// most `limit` bytes. Throws ConfigError naming the file and `what` ("mission file").
std::string read_yaml_text(const std::string& path, const std::string& what, std::size_t limit = kMaxYamlFileBytes);

/// Parses `text` (`file` names it in errors) and rejects a key repeated in one mapping, naming
/// both lines (yaml-cpp keeps both entries and every lookup finds the first, so the second
/// would be silently ignored), and a key that is a list or a mapping. Throws ConfigError.
YAML::Node parse_yaml(const std::string& text, const std::string& file);

/// read_yaml_text + parse_yaml.
YAML::Node load_yaml_file(const std::string& path, const std::string& what);

}  // namespace forehand::mission
