#pragma once
// Hand-written, self-contained SVG: one box-and-strip plot of each group's distribution.

#include <string>
#include <utility>
#include <vector>

namespace forehand::tools {

struct PlotGroup {
  std::string name;
  std::vector<double> values;
};

/// A box plot per group (box: quartiles, line: median, whiskers: min and max) with every value
/// drawn as a dot beside it, spread sideways by a fixed pattern (no randomness: same input, same file).
std::string box_strip_svg(const std::string& title, const std::string& y_label, const std::vector<PlotGroup>& groups);

}  // namespace forehand::tools
