#include "ivp/zaic_peak.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "geom/angles.hpp"
#include "util/clones.hpp"

namespace forehand::ivp {

namespace {

[[noreturn]] void reject(const std::string& field, const std::string& rule, double got) {
  std::ostringstream msg;
  msg << "ZaicPeak." << field << " " << rule << " (got " << got << ")";
  throw std::invalid_argument(msg.str());
}

// MOOS clamps a bad summitdelta silently; we refuse it so a misconfigured behavior is noticed.
void check(const Axis& axis, const ZaicPeak& z) {
  if (axis.n < 1) throw std::invalid_argument("zaic_peak: axis must have at least one point");
  const auto finite = [](const char* field, double v) {
    if (!std::isfinite(v)) reject(field, "must be finite", v);
  };
  finite("summit", z.summit);
  finite("peakwidth", z.peakwidth);
  finite("basewidth", z.basewidth);
  finite("summitdelta", z.summitdelta);
  finite("minutil", z.minutil);
  finite("maxutil", z.maxutil);
  if (z.peakwidth < 0) reject("peakwidth", "must be >= 0", z.peakwidth);
  if (z.basewidth < 0) reject("basewidth", "must be >= 0", z.basewidth);
  if (z.summitdelta < 0) reject("summitdelta", "must be >= 0", z.summitdelta);
  if (!(z.minutil < z.maxutil)) reject("minutil", "must be < maxutil", z.minutil);
  if (z.summitdelta > z.maxutil - z.minutil) {
    reject("summitdelta", "must be <= maxutil - minutil", z.summitdelta);
  }
}

double distance_to_summit(double v, const ZaicPeak& z) {
  // A course axis 0..359 is a circle of 360 degrees whatever its last grid point, so the wrap
  // span is fixed at 360 rather than derived from the axis.
  return z.wrap ? geom::heading_diff(v, z.summit) : std::fabs(v - z.summit);
}

// The peak at distance d, with branches written as selects so that the loops over a line
// vectorise (the helm builds several lines per iteration): the same arithmetic as the
// piecewise definition.
inline double peak_at(double d, const ZaicPeak& z, double delta, double edge, bool peaked, bool flanked) {
  double f = z.minutil;
  // With basewidth == 0 the flank is reached only at d == peakwidth == 0, where it is the edge.
  // Both sides of each select are computed (a unit divisor stands in for a zero width).
  const double flank_value = edge - (edge - z.minutil) * (d - z.peakwidth) / (flanked ? z.basewidth : 1.0);
  const double top_value = z.maxutil - delta * d / (peaked ? z.peakwidth : 1.0);
  const double flank = flanked ? flank_value : edge;
  f = d <= z.peakwidth + z.basewidth ? flank : f;
  f = peaked && d <= z.peakwidth ? top_value : f;
  return std::min(f, z.maxutil);
}

}  // namespace

// Built for AVX2 and for any x86-64 (same bits), as the CPA grid: the Waypoint behavior builds
// two course lines per helm iteration.
FOREHAND_AVX2_CLONES
Line zaic_peak(const Axis& axis, const ZaicPeak& z) {
  check(axis, z);
  const bool peaked = z.peakwidth > 0;
  const bool flanked = z.basewidth > 0;
  const double delta = peaked ? z.summitdelta : 0.0;
  const double edge = z.maxutil - delta;
  const double low = axis.low;
  const double step = axis.delta();
  Line out(axis.n);
  double* o = out.data();
  if (z.wrap && low >= 0 && axis.value(axis.n - 1) <= 360 && axis.high <= 360) {
    // Points on the circle: fold the summit into [0, 360) once instead of an fmod per point.
    const double summit = geom::angle360(z.summit);
    for (int i = 0; i < axis.n; ++i) {
      double d = std::fabs((low + i * step) - summit);
      d = d > 180 ? 360 - d : d;
      o[i] = peak_at(d, z, delta, edge, peaked, flanked);
    }
  } else {
    for (int i = 0; i < axis.n; ++i) o[i] = peak_at(distance_to_summit(axis.value(i), z), z, delta, edge, peaked, flanked);
  }

  // Without the insist, a narrow peak between grid points would vanish and the behavior would
  // express no preference at all.
  if ((out == z.minutil).all()) {
    int best = 0;
    double best_d = distance_to_summit(axis.value(0), z);
    for (int i = 1; i < axis.n; ++i) {
      const double di = distance_to_summit(axis.value(i), z);
      if (di < best_d) {
        best_d = di;
        best = i;
      }
    }
    out(best) = z.maxutil;
  }
  return out;
}

}  // namespace forehand::ivp
