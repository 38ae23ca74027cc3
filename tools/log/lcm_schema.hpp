#pragma once
// The project's LCM message types read from their own .lcm definitions, so a log tool can name and
// decode any message of any channel without code per type (what alog2csv does for MOOS's untyped
// variables). The definitions are embedded at build time from lcmtypes/ (lcm_schema_texts.cpp), the
// same files lcm-gen reads; each struct's fingerprint is computed by LCM's own rule, so a message is
// recognised by the 8 bytes it starts with, whatever channel it came on.
//
// Written by hand because lcm-gen's C++ has no reflection and Debian ships no LCM schema library:
// the grammar here is the subset the project's types use (primitives, nested structs, fixed and
// member-sized arrays of any rank, comments); anything else is a SchemaError naming the file and line.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace forehand::logtools {

struct SchemaError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct LcmDimension {
  bool constant = true;  // a number; else the name of an earlier integer member
  std::string size;
};

struct LcmMember {
  std::string name;
  std::string type;  // a primitive ("double") or a struct's full name ("fhmsg.node_report_t")
  std::vector<LcmDimension> dims;
  std::string comment;  // the // comment on its line ("metres per second (>= 0)"), "" when none
};

struct LcmStruct {
  std::string name;  // full: "fhmsg.nav_t"
  std::vector<LcmMember> members;
  int64_t base_hash = 0;    // LCM's hash of the member names, primitive types and dimensions
  uint64_t fingerprint = 0;  // what an encoded message starts with (getHash() of the generated code)
};

class LcmSchema {
 public:
  /// Parses .lcm texts (`name` for messages only). Throws SchemaError.
  void add(const std::string& text, const std::string& name);
  /// Computes every fingerprint; call after the last add(). Throws SchemaError for an unknown
  /// member type or a recursive struct.
  void finish();

  /// The project's types, from the embedded lcmtypes/*.lcm.
  static const LcmSchema& project();

  const LcmStruct* find(const std::string& full_name) const;
  const LcmStruct* by_fingerprint(uint64_t fingerprint) const;
  /// The type an encoded message is (by its first 8 bytes), or nullptr.
  const LcmStruct* type_of(const uint8_t* data, int size) const;

  /// Decodes a whole message (fingerprint included) into fields in declaration order; nullopt,
  /// with why in `error`, when the bytes are not exactly one message of a known type.
  std::optional<nlohmann::ordered_json> decode(const uint8_t* data, int size, std::string& error) const;

  const std::map<std::string, LcmStruct>& structs() const { return structs_; }

 private:
  std::map<std::string, LcmStruct> structs_;
  std::map<uint64_t, std::string> by_fingerprint_;
};

/// LCM's fingerprint rule, exposed for tests against lcm-gen's getHash().
int64_t lcm_hash_update(int64_t v, char c);
int64_t lcm_hash_string(int64_t v, const std::string& s);

}  // namespace forehand::logtools
