#pragma once

#include <stdexcept>
#include <string>

namespace forehand::mission {

/// A mission-file error. what() is one line a user can act on:
/// "<file>:<line>: <key path>: <problem>; allowed: <what is allowed>".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace forehand::mission
