#include "fleet/report.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace forehand::fleet {
namespace {

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

void require_finite(const Report& r, const char* field, double value) {
  if (std::isfinite(value)) return;
  std::ostringstream msg;
  msg << "Report." << field << " of vessel '" << r.name << "' = " << value << " is invalid: must be finite";
  throw std::invalid_argument(msg.str());
}

}  // namespace

void validate(const Report& r) {
  if (r.name.empty()) throw std::invalid_argument("Report.name is empty: every report must name its vessel");
  require_finite(r, "t", r.t);
  require_finite(r, "x", r.x);
  require_finite(r, "y", r.y);
  require_finite(r, "heading", r.heading);
  require_finite(r, "speed", r.speed);
}

geom::Vec2 position(const Report& r) { return {r.x, r.y}; }

bool same_group(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

bool group_in(std::string_view group, const std::vector<std::string>& groups) {
  for (const auto& g : groups) {
    if (same_group(group, g)) return true;
  }
  return false;
}

}  // namespace forehand::fleet
