#include "mission/mission_digest.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <cstdio>
#include <mutex>

namespace forehand::mission {

std::string mission_text(const Mission& m) {
  YAML::Emitter e;
  e << m.root;
  return e.c_str();
}

namespace {

std::string fnv1a_hex(const std::string& text) {
  uint64_t h = 14695981039346656037ull;  // FNV-1a 64-bit offset basis and prime
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

}  // namespace

std::string text_digest(const std::string& text) {
  // Every vessel's bridge checks the MISSION text that the shoreside sends to all, and that text
  // is O(vessels) long: 1000 bridges hashed 0.5 GB byte by byte. The same text again costs a
  // compare (memcmp, an order of magnitude faster) with the last one hashed.
  static std::mutex mutex;
  static std::string last_text, last_digest;
  const std::lock_guard<std::mutex> lock(mutex);
  if (!last_digest.empty() && text == last_text) return last_digest;
  last_digest = fnv1a_hex(text);
  last_text = text;
  return last_digest;
}

std::string mission_digest(const Mission& m) {
  // Every vessel's bridge asks for the digest when a host builds it, and emitting the document
  // costs O(vessels): without this, building a 1000-vessel mission emitted it 1000 times (most
  // of a short run's CPU). The root is never changed after parse_mission (a batch run parses a
  // new Mission), so the last root's digest is kept, keyed by node identity (the copy held here
  // keeps that node alive, so its identity cannot be reused).
  static std::mutex mutex;
  static YAML::Node last_root;
  static std::string last_digest;
  const std::lock_guard<std::mutex> lock(mutex);
  if (!last_digest.empty() && last_root.is(m.root)) return last_digest;
  last_digest = text_digest(mission_text(m));
  last_root.reset(m.root);  // rebinds; operator= would overwrite the previous root's content
  return last_digest;
}

}  // namespace forehand::mission
