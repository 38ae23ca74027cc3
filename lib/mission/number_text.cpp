#include "mission/number_text.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

namespace forehand::mission {

std::string format_number(double v) {
  // Whole numbers in full (a seed bound is 2147483647, not 2.14748e+09); others to 6 digits.
  if (v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string describe_whole(const Limits& lim) {
  const std::string d = lim.describe();
  const std::string prefix = "a number";
  return d.rfind(prefix, 0) == 0 ? "a whole number" + d.substr(prefix.size()) : "a whole number, " + d;
}

std::optional<double> parse_number(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  // from_chars takes no '+', which a user may well write; "+-1" stays an error.
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ptr != end) return std::nullopt;
  if (ec == std::errc::result_out_of_range) {
    // Too large ("1e999") reads as infinite; too small ("1e-999") as zero.
    const bool huge = text.find_first_of("eE") == std::string_view::npos || text[text.find_first_of("eE") + 1] != '-';
    const double mag = huge ? std::numeric_limits<double>::infinity() : 0.0;
    return text.front() == '-' ? -mag : mag;
  }
  if (ec != std::errc()) return std::nullopt;
  return v;
}

}  // namespace forehand::mission
