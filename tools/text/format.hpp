#pragma once
// The small text formatters every report of the CLI shares (one copy, not one per report).

#include <cstdio>
#include <string>

namespace forehand::tools::text {

/// `v` with exactly `decimals` digits after the point ("%.*f").
inline std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

/// RFC 4180: a field holding a comma, a quote or a line break is quoted, quotes doubled.
inline std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace forehand::tools::text
