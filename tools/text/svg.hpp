#pragma once
// What every hand-written SVG of the CLI shares (batch box plots, AIS density maps, forehand plot).

#include <cmath>
#include <string>

namespace forehand::tools::text {

/// `s` safe inside SVG/XML text and attribute values.
inline std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

/// Line colours told apart by most readers, in the order series take them.
inline constexpr const char* kSeriesColours[] = {"#4c72b0", "#dd8452", "#55a868", "#c44e52", "#8172b3", "#937860"};

/// A round step (1, 2 or 5 x 10^k) giving at most about `n` steps over `span` (> 0).
inline double nice_step(double span, double n) {
  const double raw = span / n;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

}  // namespace forehand::tools::text
