#include "mission/mission_digest.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <cstdio>

namespace forehand::mission {

std::string mission_text(const Mission& m) {
  YAML::Emitter e;
  e << m.root;
  return e.c_str();
}

std::string text_digest(const std::string& text) {
  uint64_t h = 14695981039346656037ull;  // FNV-1a 64-bit offset basis and prime
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

std::string mission_digest(const Mission& m) { return text_digest(mission_text(m)); }

}  // namespace forehand::mission
