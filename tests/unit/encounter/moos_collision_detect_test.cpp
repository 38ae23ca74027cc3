// uFldCollisionDetect's semantics (spec 10.2) on hand-built tracks, each beside Forehand's
// EncounterDetector on the same reports, where the two count differently. Vessel "a" stays at
// the origin; "b" reports the positions listed, one round per report time.
#include "encounter/moos_collision_detect.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "unit/support/expect_invalid.hpp"

namespace forehand::encounter {
namespace {

using geom::Vec2;

EncounterParams ranges(double enc, double near, double coll) {
  EncounterParams p;
  p.encounter_range = enc;
  p.near_miss_range = near;
  p.collision_range = coll;
  return p;
}

struct Both {
  std::vector<Event> moos, cpa;
};

// b at points[k] at t = k s, a fixed at the origin; a MOOS round after every report time.
Both run_both(const EncounterParams& p, const std::vector<Vec2>& points, const std::string& group_a = "",
              const std::string& group_b = "") {
  MoosCollisionDetect moos(p);
  EncounterDetector cpa(p);
  Both out;
  for (size_t k = 0; k < points.size(); ++k) {
    const double t = static_cast<double>(k);
    const Report ra{"a", group_a, t, 0, 0, 0, 0};
    const Report rb{"b", group_b, t, points[k].x(), points[k].y(), 0, 0};
    moos.add(ra);
    moos.add(rb);
    cpa.add(ra);
    cpa.add(rb);
    moos.examine(t);
    for (auto& e : moos.take_events()) out.moos.push_back(e);
  }
  out.cpa = cpa.take_events();
  return out;
}

// b on the x axis at these ranges: the sampled range is the true range at every report, and
// between reports it moves linearly, so both semantics see the same minimum of a dip.
std::vector<Vec2> radial(const std::vector<double>& r) {
  std::vector<Vec2> out;
  for (double x : r) out.emplace_back(x, 0);
  return out;
}

TEST(MoosCollisionDetect, PairFirstSeenInsideRangeAndClosingIsNotCounted) {
  // b passes 10 m north of a at 5 m/s, x = 25, 20, ..., -25 and back. Ranges sqrt(x^2 + 100):
  // 26.93 at x = 25, inside the ignore range 1.5 x 20 = 30. MOOS's running maximum is still 0,
  // so 0 - range is never more than the 1 m swing: the first pass never turns "closing" and gives
  // no event. Opening after it sets the maximum (26.93), so the return pass counts, cpa 10.
  std::vector<Vec2> pts;
  for (int k = 0; k <= 10; ++k) pts.emplace_back(25 - 5 * k, 10);
  for (int k = 1; k <= 10; ++k) pts.emplace_back(-25 + 5 * k, 10);
  const Both r = run_both(ranges(20, 6, 3), pts);
  ASSERT_EQ(r.moos.size(), 1u);
  EXPECT_NEAR(r.moos[0].cpa, 10, 1e-12);
  // Detected at the first opening sample beyond the swing: x = 5 (t = 16, range 11.18 > 10 + 1),
  // midpoint of a (0,0) and b (5,10) then.
  EXPECT_DOUBLE_EQ(r.moos[0].t_cpa, 16);
  EXPECT_NEAR(r.moos[0].x, 2.5, 1e-12);
  EXPECT_NEAR(r.moos[0].y, 5, 1e-12);
  EXPECT_EQ(r.moos[0].event_class, EventClass::encounter);
  ASSERT_EQ(r.cpa.size(), 2u);  // Forehand counts both passes, each at its true CPA (t = 5, 15)
  EXPECT_NEAR(r.cpa[0].cpa, 10, 1e-9);
  EXPECT_NEAR(r.cpa[0].t_cpa, 5, 1e-9);
  EXPECT_NEAR(r.cpa[1].t_cpa, 15, 1e-9);
}

TEST(MoosCollisionDetect, RangeDippingTwiceBelowThreshold) {
  // Ranges 25 (first), 26 (opening: max 26), 18 (26 - 18 > 1: closing), 15, 17 (17 - 15 > 1:
  // opening, event cpa 15), 14 (17 - 14 > 1: closing), 12, 16 (event cpa 12), 25. Both semantics:
  // two events, 15 and 12.
  const Both two = run_both(ranges(20, 6, 3), radial({25, 26, 18, 15, 17, 14, 12, 16, 25}));
  ASSERT_EQ(two.moos.size(), 2u);
  EXPECT_DOUBLE_EQ(two.moos[0].cpa, 15);
  EXPECT_DOUBLE_EQ(two.moos[1].cpa, 12);
  EXPECT_DOUBLE_EQ(two.moos[0].t_cpa, 4);
  EXPECT_DOUBLE_EQ(two.moos[1].t_cpa, 7);
  ASSERT_EQ(two.cpa.size(), 2u);
  EXPECT_NEAR(two.cpa[0].cpa, 15, 1e-9);
  EXPECT_NEAR(two.cpa[1].cpa, 12, 1e-9);

  // A rise of 0.8 m between the dips (less than the swing) keeps the pass closing: one event in
  // both. MOOS overwrites its minimum with the falling sample after the rise (14.2); Forehand
  // keeps the lowest range of the whole closing phase (14).
  const Both one = run_both(ranges(20, 6, 3), radial({25, 26, 18, 14, 14.8, 14.2, 20}));
  ASSERT_EQ(one.moos.size(), 1u);
  EXPECT_DOUBLE_EQ(one.moos[0].cpa, 14.2);
  ASSERT_EQ(one.cpa.size(), 1u);
  EXPECT_NEAR(one.cpa[0].cpa, 14, 1e-9);
}

TEST(MoosCollisionDetect, FastPassBetweenReportsIsRankedBySamples) {
  // b along y = 5 at 20 m/s: x = -20 (first), -22 (opening, max 22.56), -12 (13, closing),
  // 8 (9.43), 28 (28.44: event). The samples' minimum is sqrt(64 + 25) = 9.434 m, an
  // encounter; the true CPA is 5 m at x = 0 (t = 2.6), a near miss (<= 6).
  const Both r = run_both(ranges(20, 6, 3), {{-20, 5}, {-22, 5}, {-12, 5}, {8, 5}, {28, 5}});
  ASSERT_EQ(r.moos.size(), 1u);
  EXPECT_NEAR(r.moos[0].cpa, std::sqrt(89.0), 1e-12);
  EXPECT_EQ(r.moos[0].event_class, EventClass::encounter);
  ASSERT_EQ(r.cpa.size(), 1u);
  EXPECT_NEAR(r.cpa[0].cpa, 5, 1e-9);
  EXPECT_NEAR(r.cpa[0].t_cpa, 2.6, 1e-9);
  EXPECT_EQ(r.cpa[0].event_class, EventClass::near_miss);
}

TEST(MoosCollisionDetect, BeyondIgnoreRangeResetsButKeepsRunningMaximum) {
  // 25 (first), 26 (rising: max 26), 31 (> 30: reset, the previous range forgotten; the maximum
  // is not updated by a reset), 22 (first again: stored, not valid), 18 (valid; 26 - 18 > 1:
  // closing), 10, 13 (event cpa 10). Had the reset cleared the maximum, this pass would not count.
  const Both r = run_both(ranges(20, 6, 3), radial({25, 26, 31, 22, 18, 10, 13}));
  ASSERT_EQ(r.moos.size(), 1u);
  EXPECT_DOUBLE_EQ(r.moos[0].cpa, 10);
  EXPECT_DOUBLE_EQ(r.moos[0].t_cpa, 6);
}

TEST(MoosCollisionDetect, ThresholdsAreInclusiveAndClassifyAsMoos) {
  // Dips to exactly 20 (encounter), 6 (near miss) and 3 (collision), each after a rise of 4.
  const Both r = run_both(ranges(20, 6, 3), radial({25, 26, 20, 24, 6, 10, 3, 7}));
  ASSERT_EQ(r.moos.size(), 3u);
  EXPECT_EQ(r.moos[0].event_class, EventClass::encounter);
  EXPECT_EQ(r.moos[1].event_class, EventClass::near_miss);
  EXPECT_EQ(r.moos[2].event_class, EventClass::collision);
  const Both far = run_both(ranges(20, 6, 3), radial({25, 26, 20.5, 25}));
  EXPECT_TRUE(far.moos.empty());  // 20.5 > encounter_range
}

TEST(MoosCollisionDetect, IgnoreGroupsCompareLowerCasedEntriesWithTheRawGroup) {
  EncounterParams p = ranges(20, 6, 3);
  p.ignore_groups = {"Contacts"};
  const auto dip = radial({25, 26, 10, 15});
  EXPECT_TRUE(run_both(p, dip, "contacts", "contacts").moos.empty());      // both listed: skipped
  EXPECT_EQ(run_both(p, dip, "own", "contacts").moos.size(), 1u);          // one listed: counted
  EXPECT_EQ(run_both(p, dip, "Contacts", "Contacts").moos.size(), 1u);     // mixed case never matches
}

TEST(MoosCollisionDetect, OnlyPairsWithANewReportAreExamined) {
  // A round with no new report changes nothing: the repeated rounds at t = 2 must not count the
  // (unchanged) range again or turn the pair.
  MoosCollisionDetect d(ranges(20, 6, 3));
  const std::vector<double> rs{25, 26, 10, 15};
  for (size_t k = 0; k < rs.size(); ++k) {
    const double t = static_cast<double>(k);
    d.add({"a", "", t, 0, 0, 0, 0});
    d.add({"b", "", t, rs[k], 0, 0, 0});
    d.examine(t);
    d.examine(t + 0.25);
  }
  const auto ev = d.take_events();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_DOUBLE_EQ(ev[0].cpa, 10);
  EXPECT_EQ(d.totals().events.count, 1);
}

TEST(MoosCollisionDetect, RejectsBadParametersAndReports) {
  testing_support::expect_invalid_naming([] { MoosCollisionDetect d(ranges(5, 6, 3)); }, "encounter_range");
  MoosCollisionDetect d;
  testing_support::expect_invalid_naming([&] { d.add({"", "", 0, 0, 0, 0, 0}); }, "name");
}

}  // namespace
}  // namespace forehand::encounter
