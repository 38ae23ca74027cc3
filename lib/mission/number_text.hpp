#pragma once
// Numbers as text, both ways, for the mission reader, the example printer and the command-line
// checks: one formatter and one strict parser.

#include <optional>
#include <string>
#include <string_view>

#include "mission/fields.hpp"

namespace forehand::mission {

/// Whole numbers below 1e15 in full ("2147483647"), others to 6 significant digits ("0.2",
/// "1e+308": never a 309-digit bound).
std::string format_number(double v);

/// Limits::describe() for whole-number fields: "a whole number >= 0".
std::string describe_whole(const Limits& lim);

/// The number that is the whole of `text` (spaces around it and a leading '+' allowed); nullopt
/// for anything else ("60abc", "abc", ""). "nan" and "inf" parse, and a value beyond double's
/// range gives +-inf, so the caller can say "not a finite number" rather than "not a number".
std::optional<double> parse_number(std::string_view text);

}  // namespace forehand::mission
