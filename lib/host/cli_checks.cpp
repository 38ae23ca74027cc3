#include "host/cli_checks.hpp"

#include <cmath>

#include "mission/number_text.hpp"

namespace forehand::host {

namespace {

std::string check(const std::string& text, const mission::Limits& lim, bool whole) {
  const std::string kind = whole ? "a whole number" : "a number";
  const auto v = mission::parse_number(text);
  if (!v) return "'" + text + "' is not " + kind;
  if (!std::isfinite(*v)) return "'" + text + "' is not a finite number";
  if (whole && *v != std::floor(*v)) return "'" + text + "' is not " + kind;
  if (!lim.contains(*v)) {
    return mission::format_number(*v) + " is out of range; allowed: " + (whole ? mission::describe_whole(lim) : lim.describe());
  }
  return "";
}

}  // namespace

CLI::Validator number_in(mission::Limits lim) {
  return CLI::Validator([lim](std::string& text) { return check(text, lim, false); }, lim.describe());
}

CLI::Validator whole_number_in(mission::Limits lim) {
  return CLI::Validator([lim](std::string& text) { return check(text, lim, true); }, mission::describe_whole(lim));
}

}  // namespace forehand::host
