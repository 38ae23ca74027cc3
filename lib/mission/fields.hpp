#pragma once
// One description of each parameter block, used three ways: read from YAML with validation,
// written back out resolved (every default filled in), and printed as an --example block.
//
// A parameter struct gets a free function `template <class V> void visit(V& v, Params& p)`
// that calls v(key, member, doc, limits) for every field. The visitors below implement the
// three uses, so a key, its default, its documentation and its allowed range live in one place.

#include <limits>
#include <string>
#include <vector>

namespace forehand::mission {

/// Allowed range of a numeric field (inclusive unless marked open).
struct Limits {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Limits any() { return {}; }
  static Limits at_least(double v) { return {v, std::numeric_limits<double>::infinity(), false, false}; }
  static Limits above(double v) { return {v, std::numeric_limits<double>::infinity(), true, false}; }
  static Limits between(double a, double b) { return {a, b, false, false}; }

  bool contains(double v) const;
  /// e.g. "a number >= 0", "a number in [0, 100]", "a number > 0".
  std::string describe() const;
};

/// A closed set of allowed strings, for enumerations such as "exact | stepped".
struct Choices {
  std::vector<std::string> values;
  bool contains(const std::string& v) const;
  std::string describe() const;
};

}  // namespace forehand::mission
