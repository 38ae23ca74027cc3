#pragma once
// MOOS-IvP's ZAIC_PEAK: a single-peaked utility over one decision axis, the shape most behaviors
// use to say "this value, or near it" (spec 4.4).

#include "ivp/domain.hpp"
#include "ivp/objective.hpp"

namespace forehand::ivp {

/// Shape of one peak, in the axis' units (degrees for course, m/s for speed) and utility units.
/// Preconditions (checked by zaic_peak): every field finite, peakwidth, basewidth and summitdelta
/// >= 0, minutil < maxutil, summitdelta <= maxutil - minutil.
struct ZaicPeak {
  double summit = 0;       // axis value of the peak; may lie between or outside grid points
  double peakwidth = 0;    // half-width of the plateau-ish top, where utility falls by summitdelta
  double basewidth = 0;    // width of the flank below the top, where utility falls to minutil
  double summitdelta = 0;  // utility lost across the top; ignored when peakwidth == 0
  double minutil = 0;      // utility outside peak + base
  double maxutil = 100;    // utility at the summit
  bool wrap = false;       // distance to the summit is circular over a 360 span (course)
};

/// Values of MOOS's ZAIC_PEAK at every point of `axis` (spec 4.4). With d = |v - summit|, or the
/// circular distance over a 360 span when `wrap` (regardless of the axis' high end):
///   f = maxutil - summitdelta * d / peakwidth                        for d <= peakwidth (peakwidth > 0)
///   f = linear from maxutil - summitdelta at peakwidth to minutil at peakwidth + basewidth
///   f = minutil                                                      beyond
/// peakwidth == 0 ignores summitdelta, so the flank starts at maxutil at d = 0. Values are clipped
/// to maxutil. "Summit insist": when every point equals minutil (the peak fell between grid points),
/// the point nearest the summit (circularly when `wrap`, lowest index on a tie) gets maxutil.
/// Throws std::invalid_argument naming the field when a precondition of ZaicPeak fails or the axis
/// has no points.
Line zaic_peak(const Axis& axis, const ZaicPeak& z);

}  // namespace forehand::ivp
