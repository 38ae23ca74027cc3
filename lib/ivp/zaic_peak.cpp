#include "ivp/zaic_peak.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "geom/angles.hpp"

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

// The peak over a whole line of distances, as array operations (the helm builds several of these
// per iteration): the same arithmetic as the piecewise definition, branch by branch.
Line peak_values(const Line& d, const ZaicPeak& z) {
  const double delta = z.peakwidth > 0 ? z.summitdelta : 0.0;
  const double edge = z.maxutil - delta;
  // basewidth > 0 for the flank; with basewidth == 0 it is reached only at d == peakwidth == 0.
  const Line flank = z.basewidth > 0 ? Line(edge - (edge - z.minutil) * (d - z.peakwidth) / z.basewidth)
                                     : Line(Line::Constant(d.size(), edge));
  Line f = (d <= z.peakwidth + z.basewidth).select(flank, z.minutil);
  if (z.peakwidth > 0) f = (d <= z.peakwidth).select(z.maxutil - delta * d / z.peakwidth, f);
  return f.min(z.maxutil);
}

}  // namespace

Line zaic_peak(const Axis& axis, const ZaicPeak& z) {
  check(axis, z);
  Line d(axis.n);
  for (int i = 0; i < axis.n; ++i) d(i) = axis.value(i);
  if (z.wrap && d.minCoeff() >= 0 && d.maxCoeff() <= 360) {
    // Points on the circle: fold the summit into [0, 360) once instead of an fmod per point.
    d = (d - geom::angle360(z.summit)).abs();
    d = (d > 180).select(360 - d, d);
  } else {
    for (int i = 0; i < axis.n; ++i) d(i) = distance_to_summit(d(i), z);
  }
  Line out = peak_values(d, z);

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
