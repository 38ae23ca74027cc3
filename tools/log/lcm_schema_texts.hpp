#pragma once
// The text of every lcmtypes/*.lcm file, embedded at build time (embed_schemas.cmake).

#include <string>
#include <vector>

namespace forehand::logtools {

struct SchemaText {
  const char* file;  // "nav_t.lcm"
  const char* text;
};

const std::vector<SchemaText>& schema_texts();

}  // namespace forehand::logtools
