#include "ivp/zaic_peak.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "geom/angles.hpp"

namespace forehand::ivp {
namespace {

const Axis kSpeed{0, 5, 26};     // 0.2 m/s steps
const Axis kCourse{0, 359, 360};  // 1 degree steps

// The Waypoint behavior's speed peak at 2 m/s: peakwidth 1, basewidth 1.6, summitdelta 20.
const ZaicPeak kSpeedPeak{2, 1, 1.6, 20, 0, 100, false};
// Course component A of the Waypoint behavior, summit 90: f = 100 - (100/180) d.
const ZaicPeak kTrack90{90, 0, 180, 0, 0, 100, true};
// Course component B, heading 0: 20 - (5/30) d up to 30, then 15 - (15/180)(d - 30).
const ZaicPeak kHeading0{0, 30, 180, 5, 0, 20, true};

struct PointCase {
  const char* name;
  ZaicPeak z;
  Axis axis;
  int index;
  double expected;
};

class ZaicPeakValues : public ::testing::TestWithParam<PointCase> {};

TEST_P(ZaicPeakValues, MatchesHandComputedValue) {
  const auto& c = GetParam();
  const Line v = zaic_peak(c.axis, c.z);
  ASSERT_EQ(v.size(), c.axis.n);
  EXPECT_NEAR(v(c.index), c.expected, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    Golden, ZaicPeakValues,
    ::testing::Values(
        PointCase{"SpeedSummit", kSpeedPeak, kSpeed, 10, 100},             // v=2, d=0
        PointCase{"SpeedInPeak", kSpeedPeak, kSpeed, 8, 92},               // v=1.6: 100 - 20*0.4/1
        PointCase{"SpeedPeakEdge", kSpeedPeak, kSpeed, 15, 80},            // v=3: 100 - 20
        PointCase{"SpeedInBase", kSpeedPeak, kSpeed, 17, 60},              // v=3.4: 80 - 80*0.4/1.6
        PointCase{"SpeedInBaseBelow", kSpeedPeak, kSpeed, 0, 30},          // v=0: 80 - 50*1
        PointCase{"SpeedBaseEdge", kSpeedPeak, kSpeed, 23, 0},             // v=4.6: d=2.6, 80 - 50*1.6
        PointCase{"SpeedBeyondBase", kSpeedPeak, kSpeed, 25, 0},           // v=5: d=3 > 2.6
        // peakwidth 0 ignores summitdelta: the flank starts at 100: f = 100 - (100/1.6) d.
        PointCase{"NoPeakSummit", ZaicPeak{0, 0, 1.6, 20, 0, 100, false}, kSpeed, 0, 100},
        PointCase{"NoPeakFlank", ZaicPeak{0, 0, 1.6, 20, 0, 100, false}, kSpeed, 2, 75},  // v=0.4
        PointCase{"NoPeakBaseEdge", ZaicPeak{0, 0, 1.6, 20, 0, 100, false}, kSpeed, 8, 0},
        // basewidth 0: minutil right after the peak (1 m/s steps keep d exact at the edge).
        PointCase{"NoBasePeakEdge", ZaicPeak{2, 1, 0, 20, 0, 100, false}, Axis{0, 4, 5}, 3, 80},
        PointCase{"NoBaseBeyond", ZaicPeak{2, 1, 0, 20, 0, 100, false}, Axis{0, 4, 5}, 4, 0},
        // summitdelta 0 makes a flat top across the peak.
        PointCase{"FlatTopEdge", ZaicPeak{2, 1, 1.6, 0, 0, 100, false}, kSpeed, 15, 100},
        // A non-zero minutil is the floor beyond the base and the foot of the flank.
        PointCase{"MinUtilFloor", ZaicPeak{2, 1, 1.6, 20, 10, 100, false}, kSpeed, 25, 10},
        PointCase{"MinUtilFlank", ZaicPeak{2, 1, 1.6, 20, 10, 100, false}, kSpeed, 17, 62.5},  // 80 - 70*0.25
        // Component A, summit 90.
        PointCase{"TrackSummit", kTrack90, kCourse, 90, 100},
        PointCase{"TrackQuarter", kTrack90, kCourse, 0, 50},                // d=90
        PointCase{"TrackOpposite", kTrack90, kCourse, 270, 0},              // d=180
        PointCase{"TrackWrapsNorth", kTrack90, kCourse, 300, 100 - 150 / 1.8},  // d=150, not 210
        PointCase{"TrackAcrossZero", ZaicPeak{350, 0, 180, 0, 0, 100, true}, kCourse, 10,
                  100 - 20 / 1.8},                                          // d=20 through north
        PointCase{"NoWrapIsLinear", ZaicPeak{350, 0, 180, 0, 0, 100, false}, kCourse, 10, 0},  // d=340
        // Component B, heading 0.
        PointCase{"HeadingSummit", kHeading0, kCourse, 0, 20},
        PointCase{"HeadingInPeak", kHeading0, kCourse, 12, 18},             // 20 - 12/6
        PointCase{"HeadingPeakEdgeStbd", kHeading0, kCourse, 30, 15},
        PointCase{"HeadingPeakEdgePort", kHeading0, kCourse, 330, 15},
        PointCase{"HeadingBeam", kHeading0, kCourse, 90, 10},               // 15 - 60/12
        PointCase{"HeadingAstern", kHeading0, kCourse, 180, 2.5},           // 15 - 150/12
        // A summit off the grid still measures distance from the summit itself.
        PointCase{"SummitOutsideWrap", ZaicPeak{-10, 0, 180, 0, 0, 100, true}, kCourse, 350, 100},
        PointCase{"SummitAboveSpeedAxis", ZaicPeak{6, 0, 1.6, 0, 0, 100, false}, kSpeed, 25, 37.5}),
    [](const auto& tp) { return std::string(tp.param.name); });

struct InsistCase {
  const char* name;
  ZaicPeak z;
  Axis axis;
  int index;  // the only point raised to maxutil
};

class ZaicPeakSummitInsist : public ::testing::TestWithParam<InsistCase> {};

TEST_P(ZaicPeakSummitInsist, RaisesOnlyTheNearestPoint) {
  const auto& c = GetParam();
  const Line v = zaic_peak(c.axis, c.z);
  EXPECT_EQ(v(c.index), c.z.maxutil);
  EXPECT_EQ((v == c.z.maxutil).count(), 1);
  EXPECT_EQ((v == c.z.minutil).count(), c.axis.n - 1);
}

INSTANTIATE_TEST_SUITE_P(
    Golden, ZaicPeakSummitInsist,
    ::testing::Values(
        InsistCase{"BetweenPoints", ZaicPeak{2.05, 0, 0, 0, 0, 100, false}, kSpeed, 10},  // 2.0 is 0.05 away
        InsistCase{"BelowAxis", ZaicPeak{-1, 0, 0.5, 0, 0, 100, false}, kSpeed, 0},
        InsistCase{"AboveAxis", ZaicPeak{7, 0, 0.5, 0, 0, 100, false}, kSpeed, 25},
        InsistCase{"NonZeroMinUtil", ZaicPeak{2.05, 0, 0, 0, 10, 50, false}, kSpeed, 10},
        // 359.7 is 0.3 from 0 around north but 0.7 from 359.
        InsistCase{"WrapNearestIsCircular", ZaicPeak{359.7, 0, 0, 0, 0, 100, true}, kCourse, 0},
        InsistCase{"NoWrapNearestIsLinear", ZaicPeak{359.7, 0, 0, 0, 0, 100, false}, kCourse, 359}),
    [](const auto& tp) { return std::string(tp.param.name); });

TEST(ZaicPeakSummitInsist, NotAppliedWhenAnyPointIsAboveMin) {
  // The flank reaches 2.0 and 2.2 at 100 - (100/0.2)*0.1 = 50: no insisting on top of that.
  const Line v = zaic_peak(kSpeed, ZaicPeak{2.1, 0, 0.2, 0, 0, 100, false});
  EXPECT_NEAR(v(10), 50, 1e-9);
  EXPECT_NEAR(v(11), 50, 1e-9);
  EXPECT_EQ((v == 100).count(), 0);
}

TEST(ZaicPeakShape, NeverExceedsMaxUtilOrDropsBelowMinUtil) {
  const Line v = zaic_peak(kCourse, ZaicPeak{123.4, 30, 90, 5, 7, 20, true});
  EXPECT_LE(v.maxCoeff(), 20.0);
  EXPECT_GE(v.minCoeff(), 7.0);
}

// The piecewise definition written out plainly, branch by branch, with the same operations in
// the same order as the spec's formulas: zaic_peak selects operands and divides once per point
// (and vectorises), which must give these values bit for bit.
double plain_peak(double d, const ZaicPeak& z) {
  const double edge = z.maxutil - (z.peakwidth > 0 ? z.summitdelta : 0.0);
  double f = z.minutil;
  if (z.peakwidth > 0 && d <= z.peakwidth) {
    f = z.maxutil - z.summitdelta * d / z.peakwidth;
  } else if (d <= z.peakwidth + z.basewidth) {
    f = z.basewidth > 0 ? edge - (edge - z.minutil) * (d - z.peakwidth) / z.basewidth : edge;
  }
  return std::min(f, z.maxutil);
}

Line plain_line(const Axis& axis, const ZaicPeak& z) {
  Line out(axis.n);
  const double summit = z.wrap ? geom::angle360(z.summit) : z.summit;
  for (int i = 0; i < axis.n; ++i) {
    double d = std::fabs(axis.value(i) - summit);
    if (z.wrap && d > 180) d = 360 - d;
    out(i) = plain_peak(d, z);
  }
  return out;
}

struct BitCase {
  const char* name;
  ZaicPeak z;
  Axis axis;
};

class ZaicPeakBitForBit : public ::testing::TestWithParam<BitCase> {};

TEST_P(ZaicPeakBitForBit, EqualsThePlainPiecewiseComputation) {
  const auto& c = GetParam();
  const Line fast = zaic_peak(c.axis, c.z);
  const Line plain = plain_line(c.axis, c.z);
  ASSERT_EQ(fast.size(), plain.size());
  for (int i = 0; i < c.axis.n; ++i) EXPECT_EQ(fast(i), plain(i)) << "point " << i << " (" << c.axis.value(i) << ")";
}

// The Waypoint behavior's three peaks at fractional summits (as from a bearing or a heading), and
// every shape corner: no top, no flank, a flat top, a minutil floor, odd axes with and without wrap.
INSTANTIATE_TEST_SUITE_P(
    Shapes, ZaicPeakBitForBit,
    ::testing::Values(BitCase{"TrackPeak", ZaicPeak{137.61803398875, 0, 180, 0, 0, 100, true}, kCourse},
                      BitCase{"TrackPeakNearNorth", ZaicPeak{359.9271, 0, 180, 0, 0, 100, true}, kCourse},
                      BitCase{"TrackPeakNegativeSummit", ZaicPeak{-33.3, 0, 180, 0, 0, 100, true}, kCourse},
                      BitCase{"HeadingPeak", ZaicPeak{88.123456789, 30, 180, 5, 0, 20, true}, kCourse},
                      BitCase{"HeadingPeakOnGrid", ZaicPeak{270, 30, 180, 5, 0, 20, true}, kCourse},
                      BitCase{"SpeedPeak", ZaicPeak{2.7, 1.35, 1.6, 20, 0, 100, false}, kSpeed},
                      BitCase{"SpeedPeakAtTop", ZaicPeak{5, 2.5, 1.6, 20, 0, 100, false}, kSpeed},
                      BitCase{"NarrowFlankFloor", ZaicPeak{123.4, 3.3, 7.7, 5, 7, 20, true}, kCourse},
                      BitCase{"NoFlank", ZaicPeak{2.1, 0.7, 0, 20, 0, 100, false}, kSpeed},
                      BitCase{"FlatTop", ZaicPeak{1.9, 1, 1.6, 0, 0, 100, false}, kSpeed},
                      BitCase{"StandOnCourse", ZaicPeak{211.75, 20, 160, 75, 0, 100, true}, kCourse},
                      BitCase{"FineCourseAxis", ZaicPeak{45.05, 10, 60, 5, 0, 100, true}, Axis{0, 359.5, 720}},
                      BitCase{"OddLengthAxis", ZaicPeak{0.333, 0.1, 0.25, 10, 1, 99, false}, Axis{-1, 1.2, 23}},
                      BitCase{"OnePoint", ZaicPeak{0.5, 1, 1, 10, 0, 100, false}, Axis{0.25, 0.25, 1}}),
    [](const auto& tp) { return std::string(tp.param.name); });

struct BadCase {
  const char* name;
  ZaicPeak z;
  const char* field;
};

class ZaicPeakRejects : public ::testing::TestWithParam<BadCase> {};

TEST_P(ZaicPeakRejects, NamesTheField) {
  const auto& c = GetParam();
  try {
    (void)zaic_peak(kSpeed, c.z);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Bad, ZaicPeakRejects,
    ::testing::Values(BadCase{"NegativePeak", ZaicPeak{2, -1, 1, 0, 0, 100, false}, "peakwidth"},
                      BadCase{"NegativeBase", ZaicPeak{2, 1, -1, 0, 0, 100, false}, "basewidth"},
                      BadCase{"NegativeDelta", ZaicPeak{2, 1, 1, -1, 0, 100, false}, "summitdelta"},
                      BadCase{"DeltaAboveRange", ZaicPeak{2, 1, 1, 30, 0, 20, false}, "summitdelta"},
                      BadCase{"MinNotBelowMax", ZaicPeak{2, 1, 1, 0, 100, 100, false}, "minutil"},
                      BadCase{"NanSummit", ZaicPeak{std::nan(""), 1, 1, 0, 0, 100, false}, "summit"}),
    [](const auto& tp) { return std::string(tp.param.name); });

TEST(ZaicPeakRejects, EmptyAxis) { EXPECT_THROW((void)zaic_peak(Axis{0, 0, 0}, ZaicPeak{}), std::invalid_argument); }

}  // namespace
}  // namespace forehand::ivp
