#pragma once
// A traffic-density grid drawn as a self-contained SVG: one square a cell, its colour by
// vessel-seconds (log scale), a legend, a scale bar and the frame's origin.

#include <ostream>
#include <string>

#include "ais/density_grid.hpp"

namespace forehand::aistools {

struct SvgOptions {
  std::string title;   // e.g. the input file
  int max_px = 800;    // the longer side of the map, pixels
};

/// The colour scale of every density map (the SVG and the replay page's layer): light yellow,
/// orange, dark red for u from 0 to 1 (u = log(1 + v) / log(1 + peak)), "#rrggbb".
std::string density_colour(double u);

void write_density_svg(std::ostream& out, const ais::DensityGrid& g, const ais::LatLon& origin, const SvgOptions& o);

}  // namespace forehand::aistools
