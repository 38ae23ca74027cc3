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

void write_density_svg(std::ostream& out, const ais::DensityGrid& g, const ais::LatLon& origin, const SvgOptions& o);

}  // namespace forehand::aistools
