#include "mission/fields.hpp"

#include <algorithm>
#include <cmath>

#include "mission/number_text.hpp"

namespace forehand::mission {

bool Limits::contains(double v) const {
  if (std::isnan(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Limits::describe() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("a number in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + (hi_open ? ")" : "]");
  }
  if (has_lo) return std::string("a number ") + (lo_open ? "> " : ">= ") + format_number(lo);
  if (has_hi) return std::string("a number ") + (hi_open ? "< " : "<= ") + format_number(hi);
  return "a number";
}

bool Choices::contains(const std::string& v) const {
  return std::find(values.begin(), values.end(), v) != values.end();
}

std::string Choices::describe() const {
  std::string out = "one of ";
  for (size_t i = 0; i < values.size(); ++i) out += (i ? " | " : "") + (values[i].empty() ? "\"\"" : values[i]);
  return out;
}

}  // namespace forehand::mission
