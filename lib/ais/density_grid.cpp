#include "ais/density_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace forehand::ais {

double DensityGrid::total() const {
  double s = 0;
  for (const double v : seconds) s += v;
  return s;
}
double DensityGrid::peak() const { return seconds.empty() ? 0 : *std::max_element(seconds.begin(), seconds.end()); }

namespace {
// Every replayed position of every ship, in time order per ship.
template <class F>
void each_sample(const Traffic& t, const ReplayParams& p, double step, F f) {
  for (const auto& tr : t.tracks) {
    size_t cursor = 0;
    const double end = tr.fixes.back().t + p.dead_reckon_limit;
    for (double s = tr.fixes.front().t; s <= end; s += step) {
      if (const auto st = state_at(tr, s, p, &cursor)) f(*st);
    }
  }
}
}  // namespace

DensityGrid density_grid(const Traffic& t, double cell, const ReplayParams& p, double step, size_t max_cells) {
  if (!(cell > 0)) throw std::invalid_argument("the cell size must be above 0 m");
  if (!(step > 0)) throw std::invalid_argument("the time step must be above 0 s");
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin, xmax = -xmin, ymax = -xmin;
  each_sample(t, p, step, [&](const ShipState& s) {
    xmin = std::min(xmin, s.x), xmax = std::max(xmax, s.x), ymin = std::min(ymin, s.y), ymax = std::max(ymax, s.y);
  });
  DensityGrid g;
  g.cell = cell;
  if (!(xmin <= xmax)) return g;
  g.x0 = std::floor(xmin / cell) * cell;
  g.y0 = std::floor(ymin / cell) * cell;
  const double nx = std::floor((xmax - g.x0) / cell) + 1, ny = std::floor((ymax - g.y0) / cell) + 1;
  if (nx * ny > static_cast<double>(max_cells)) {
    throw std::invalid_argument("a " + std::to_string(static_cast<long long>(nx)) + " x " + std::to_string(static_cast<long long>(ny)) +
                                " grid of " + std::to_string(cell) + " m cells is over the limit of " + std::to_string(max_cells) +
                                " cells; give a larger --cell or a smaller --box");
  }
  g.nx = static_cast<int>(nx);
  g.ny = static_cast<int>(ny);
  g.seconds.assign(static_cast<size_t>(g.nx) * static_cast<size_t>(g.ny), 0.0);
  each_sample(t, p, step, [&](const ShipState& s) {
    const int ix = std::min(g.nx - 1, static_cast<int>((s.x - g.x0) / cell));
    const int iy = std::min(g.ny - 1, static_cast<int>((s.y - g.y0) / cell));
    g.seconds[static_cast<size_t>(iy) * static_cast<size_t>(g.nx) + static_cast<size_t>(ix)] += step;
  });
  return g;
}

}  // namespace forehand::ais
