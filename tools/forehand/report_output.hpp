#pragma once
// What the report subcommands (encounters, colregs) print besides the report itself, one way.

#include <nlohmann/json.hpp>

#include <iostream>
#include <string>
#include <vector>

namespace forehand::cli {

/// Each error and warning on stderr, one line each: "forehand <command>: ..." and
/// "forehand <command>: warning: ...".
inline void print_problems(const char* command, const std::vector<std::string>& errors,
                           const std::vector<std::string>& warnings) {
  for (const auto& e : errors) std::cerr << "forehand " << command << ": " << e << "\n";
  for (const auto& w : warnings) std::cerr << "forehand " << command << ": warning: " << w << "\n";
}

/// `j` on stdout, indented. A garbled name in a log must not stop the report: invalid UTF-8 is
/// replaced, not thrown.
inline void print_json(const nlohmann::json& j) {
  std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
}

}  // namespace forehand::cli
