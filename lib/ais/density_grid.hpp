#pragma once
// Traffic density from recorded tracks: vessel-seconds per square cell of the local frame (each
// ship, sampled at `step` seconds along its replayed path, adds `step` to the cell it is in).

#include <vector>

#include "ais/traffic.hpp"

namespace forehand::ais {

struct DensityGrid {
  double x0 = 0, y0 = 0;  // south-west corner, metres
  double cell = 50;       // metres
  int nx = 0, ny = 0;
  std::vector<double> seconds;  // row-major from the south-west, nx * ny
  double at(int ix, int iy) const { return seconds[static_cast<size_t>(iy) * static_cast<size_t>(nx) + static_cast<size_t>(ix)]; }
  double total() const;
  double peak() const;
};

/// The grid covering every replayed position (whole cells). Throws std::invalid_argument when
/// `cell` <= 0, `step` <= 0, or the grid would exceed `max_cells` (a larger cell is the fix).
DensityGrid density_grid(const Traffic& t, double cell, const ReplayParams& p, double step = 1, size_t max_cells = 4'000'000);

}  // namespace forehand::ais
