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

// A peak's constants, copied out of ZaicPeak so that the per-point loops read only locals: with
// the output written through a pointer the compiler could not otherwise keep them in registers,
// and the loops would not vectorise.
struct Shape {
  double minutil, maxutil, peakwidth;
  double reach;       // peakwidth + basewidth: beyond it, minutil
  double top_drop;    // utility lost across the top (summitdelta, or 0 without a top)
  double edge;        // utility where the top meets the flank: maxutil - top_drop
  double flank_drop;  // edge - minutil
  double flank_div;   // basewidth, or 1 standing in for a zero width
  bool peaked, flanked;
};

Shape shape_of(const ZaicPeak& z) {
  Shape s{};
  s.minutil = z.minutil;
  s.maxutil = z.maxutil;
  s.peakwidth = z.peakwidth;
  s.reach = z.peakwidth + z.basewidth;
  s.peaked = z.peakwidth > 0;
  s.flanked = z.basewidth > 0;
  s.top_drop = s.peaked ? z.summitdelta : 0.0;
  s.edge = z.maxutil - s.top_drop;
  s.flank_drop = s.edge - z.minutil;
  s.flank_div = s.flanked ? z.basewidth : 1.0;
  return s;
}

// The peak at distance d: on the top maxutil - top_drop * d / peakwidth, on the flank
// edge - flank_drop * (d - peakwidth) / basewidth (basewidth == 0 reaches the flank only at
// d == peakwidth == 0, where it is the edge). Both are "head - num / div" and a point is on one
// of them, so the operands are selected first and divided once: the same operations, and so the
// same bits, as evaluating the branch the point is on, with one division per point instead of
// two. Every branch is a select, so the loops over a line vectorise.
inline double peak_at(double d, const Shape& s) {
  const bool on_top = s.peaked && d <= s.peakwidth;
  const double head = on_top ? s.maxutil : s.edge;
  const double num = on_top ? s.top_drop * d : s.flank_drop * (d - s.peakwidth);
  const double div = on_top ? s.peakwidth : s.flank_div;
  const double value = head - num / div;
  const double flank = s.flanked ? value : s.edge;
  const double below_top = d <= s.reach ? flank : s.minutil;
  return std::min(on_top ? value : below_top, s.maxutil);
}

}  // namespace

// Built for AVX2 and for any x86-64 (same bits), as the CPA grid: the Waypoint behavior builds
// two course lines per helm iteration.
FOREHAND_AVX2_CLONES
Line zaic_peak(const Axis& axis, const ZaicPeak& z) {
  check(axis, z);
  const Shape shape = shape_of(z);
  const double low = axis.low;
  const double step = axis.delta();
  const int n = axis.n;
  Line out(n);
  double* o = out.data();
  if (z.wrap && low >= 0 && axis.value(n - 1) <= 360 && axis.high <= 360) {
    // Points on the circle: fold the summit into [0, 360) once instead of an fmod per point.
    const double summit = geom::angle360(z.summit);
    for (int i = 0; i < n; ++i) {
      double d = std::fabs((low + i * step) - summit);
      d = d > 180 ? 360 - d : d;
      o[i] = peak_at(d, shape);
    }
  } else if (!z.wrap) {
    const double summit = z.summit;
    for (int i = 0; i < n; ++i) o[i] = peak_at(std::fabs((low + i * step) - summit), shape);
  } else {
    for (int i = 0; i < n; ++i) o[i] = peak_at(distance_to_summit(axis.value(i), z), shape);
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
