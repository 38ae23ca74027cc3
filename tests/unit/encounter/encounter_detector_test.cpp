#include "encounter/encounter_detector.hpp"

#include <gtest/gtest.h>

#include "unit/support/expect_invalid.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace forehand::encounter {
namespace {

using geom::Vec2;

// Reports of a vessel moving in a straight line: at t_k = t0 + k dt, position p0 + v (t_k - t0).
std::vector<Report> straight(const std::string& name, const std::string& group, Vec2 p0, Vec2 v, double t0,
                             double dt, int n) {
  std::vector<Report> out;
  const double heading = geom::bearing({0, 0}, v);
  for (int k = 0; k < n; ++k) {
    const double t = t0 + k * dt;
    const Vec2 p = p0 + v * (t - t0);
    out.push_back(Report{name, group, t, p.x(), p.y(), heading, v.norm()});
  }
  return out;
}

// Reports at given times and positions (heading and speed are not used by the detector).
std::vector<Report> at_points(const std::string& name, const std::vector<double>& t, const std::vector<Vec2>& p) {
  std::vector<Report> out;
  for (std::size_t k = 0; k < t.size(); ++k) out.push_back(Report{name, "", t[k], p[k].x(), p[k].y(), 0, 0});
  return out;
}

std::vector<Report> merged(std::vector<std::vector<Report>> tracks) {
  std::vector<Report> all;
  for (auto& tr : tracks) all.insert(all.end(), tr.begin(), tr.end());
  std::stable_sort(all.begin(), all.end(), [](const Report& a, const Report& b) { return a.t < b.t; });
  return all;
}

std::vector<Event> run(EncounterDetector& d, const std::vector<Report>& reports) {
  for (const auto& r : reports) d.add(r);
  return d.take_events();
}

std::vector<Event> run(const EncounterParams& p, const std::vector<Report>& reports) {
  EncounterDetector d(p);
  return run(d, reports);
}

void expect_event(const Event& e, const char* a, const char* b, double cpa, double t_cpa, EventClass c, double x,
                  double y) {
  EXPECT_EQ(e.a, a);
  EXPECT_EQ(e.b, b);
  EXPECT_NEAR(e.cpa, cpa, 1e-9);
  EXPECT_NEAR(e.t_cpa, t_cpa, 1e-9);
  EXPECT_EQ(e.event_class, c) << to_string(e.event_class);
  EXPECT_NEAR(e.x, x, 1e-9);
  EXPECT_NEAR(e.y, y, 1e-9);
}

// ---- closest_approach -------------------------------------------------------------------------

struct ApproachCase {
  const char* name;
  Vec2 r0, r1;
  double s, range;
};

class EncounterClosestApproach : public ::testing::TestWithParam<ApproachCase> {};

TEST_P(EncounterClosestApproach, Golden) {
  const auto& c = GetParam();
  const Approach a = closest_approach(c.r0, c.r1);
  EXPECT_NEAR(a.s, c.s, 1e-12);
  EXPECT_NEAR(a.range, c.range, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    Golden, EncounterClosestApproach,
    ::testing::Values(
        // d = (0, 10); s* = -(4,-5).(0,10)/100 = 0.5; r = (4, 0).
        ApproachCase{"MidPiece", {4, -5}, {4, 5}, 0.5, 4},
        // d = (3, 4), r0.d = 25 > 0: opening from the start.
        ApproachCase{"Opening", {3, 4}, {6, 8}, 0, 5},
        // d = (-3, -4), s* = 50/25 = 2 -> clamped to the end.
        ApproachCase{"ClosingThroughout", {6, 8}, {3, 4}, 1, 5},
        ApproachCase{"NoRelativeMotion", {3, 4}, {3, 4}, 0, 5},
        // Straight through each other: s* = 2/8 ... r0.d = (-1,-1).(2,2) = -4, |d|^2 = 8 -> 0.5.
        ApproachCase{"ThroughEachOther", {-1, -1}, {1, 1}, 0.5, 0},
        // d = (0, 4), s* = 1/4: r = (2, 0).
        ApproachCase{"EarlyInPiece", {2, -1}, {2, 3}, 0.25, 2}),
    [](const auto& tp) { return std::string(tp.param.name); });

// ---- passes -----------------------------------------------------------------------------------

TEST(EncounterDetectorPass, HeadOnCpaBetweenSamplesIsFound) {
  // alpha north from (0,-50), bravo south from (4,50), both 5 m/s, reports at 0.5, 1.5, ..., 19.5.
  // They are abeam at t = 10, 4 m apart, midpoint (2, 0). The nearest samples (t = 9.5, 10.5) are
  // 5 m apart along track: sqrt(4^2 + 5^2) = 6.40 m, beyond near_miss_range 6. MOOS's minimum
  // sampled range would rank this "clear"; the true CPA is a near miss.
  const auto reports = merged({straight("alpha", "", {0, -47.5}, {0, 5}, 0.5, 1, 20),
                               straight("bravo", "", {4, 47.5}, {0, -5}, 0.5, 1, 20)});
  const auto events = run(EncounterParams{}, reports);
  ASSERT_EQ(events.size(), 1u);
  expect_event(events[0], "alpha", "bravo", 4, 10, EventClass::near_miss, 2, 0);
}

TEST(EncounterDetectorPass, HeadOnWithStaggeredReportTimes) {
  // The same pass, alpha reporting at whole seconds and bravo half a second later. Each piece is
  // cut at both vessels' report times, so the constant-velocity tracks give the same CPA.
  const auto reports = merged({straight("alpha", "", {0, -50}, {0, 5}, 0, 1, 21),
                               straight("bravo", "", {4, 47.5}, {0, -5}, 0.5, 1, 20)});
  const auto events = run(EncounterParams{}, reports);
  ASSERT_EQ(events.size(), 1u);
  expect_event(events[0], "alpha", "bravo", 4, 10, EventClass::near_miss, 2, 0);
}

TEST(EncounterDetectorPass, Crossing) {
  // bravo east from (-100,0), alpha north from (0,-80), both 5 m/s, reports every 0.7 s.
  // r = alpha - bravo = (100 - 5t, 5t - 80); d|r|^2/dt = 0 at t = 18 (not a sample time):
  // r = (10, 10), cpa = 10 sqrt 2 = 14.142; bravo (-10, 0), alpha (0, 10), midpoint (-5, 5).
  const auto reports = merged({straight("bravo", "", {-100, 0}, {5, 0}, 0, 0.7, 60),
                               straight("alpha", "", {0, -80}, {0, 5}, 0, 0.7, 60)});
  const auto events = run(EncounterParams{}, reports);
  ASSERT_EQ(events.size(), 1u);
  expect_event(events[0], "alpha", "bravo", 10 * std::sqrt(2.0), 18, EventClass::encounter, -5, 5);
}

TEST(EncounterDetectorPass, ParallelTracksNeverClose) {
  // Same velocity on a non-axis heading (37 deg, 3 m/s), 10 m apart: the range is constant up
  // to rounding, which must not count as "first seen closing".
  const Vec2 v = geom::velocity(37, 3);
  const Vec2 beam = geom::velocity(127, 10);
  const auto reports = merged({straight("alpha", "", {12.3, -45.6}, v, 0, 0.5, 200),
                               straight("bravo", "", Vec2(12.3, -45.6) + beam, v, 0, 0.5, 200)});
  EXPECT_TRUE(run(EncounterParams{}, reports).empty());
}

TEST(EncounterDetectorPass, ParallelThenDivergingIsNoEvent) {
  // Abreast 10 m apart on heading 37 at 3 m/s for 20 s, then bravo bears away (1 m/s more along
  // the beam): the range never falls. From this start the first piece's range rounds 3.6e-15 m
  // shorter; that must not make the pair "first seen closing" (it would then give a 10 m event
  // once bravo bears away).
  const Vec2 v = geom::velocity(37, 3);
  const Vec2 beam = geom::velocity(127, 10);
  const Vec2 a0(23.4, -42.3);
  const auto alpha = straight("alpha", "", a0, v, 0, 0.5, 100);
  auto bravo = straight("bravo", "", a0 + beam, v, 0, 0.5, 41);
  const Vec2 b20(bravo.back().x, bravo.back().y);
  const auto away = straight("bravo", "", b20, v + geom::velocity(127, 1), 20, 0.5, 59);
  bravo.insert(bravo.end(), away.begin() + 1, away.end());  // away[0] is bravo's t = 20 report
  EXPECT_TRUE(run(EncounterParams{}, merged({alpha, bravo})).empty());
}

TEST(EncounterDetectorPass, StationaryNeighboursThatSeparateAreNoEvent) {
  // Docked 10 m apart for 10 s, then bravo leaves: never closing, no event.
  const auto alpha = straight("alpha", "", {0, 0}, {0, 0}, 0, 0.5, 60);
  auto bravo = straight("bravo", "", {10, 0}, {0, 0}, 0, 0.5, 21);
  const auto leave = straight("bravo", "", {10, 0}, {2, 0}, 10, 0.5, 40);
  bravo.insert(bravo.end(), leave.begin() + 1, leave.end());
  EXPECT_TRUE(run(EncounterParams{}, merged({alpha, bravo})).empty());
}

TEST(EncounterDetectorFirstSight, AlreadyClosingWithinSwingIsCounted) {
  // alpha fixed at the origin; bravo north along x = 8 from y = -1 at 1 m/s, reports every 1 s.
  // First range sqrt(65) = 8.062, CPA 8 at t = 1: only 0.06 m below the first range, less than
  // swing_range, yet the first piece is closing, so the pass counts. Midpoint (4, 0).
  const auto reports = merged({straight("alpha", "", {0, 0}, {0, 0}, 0, 1, 11),
                               straight("bravo", "", {8, -1}, {0, 1}, 0, 1, 11)});
  const auto events = run(EncounterParams{}, reports);
  ASSERT_EQ(events.size(), 1u);
  expect_event(events[0], "alpha", "bravo", 8, 1, EventClass::encounter, 4, 0);
}

TEST(EncounterDetectorFirstSight, FirstSeenInsideIgnoreRangeClosingIsCounted) {
  // The MOOS pitfall of spec 10.2: first seen at 13 m (inside 1.5 x 20) and closing. bravo north
  // along x = 5 from y = -12 at 1 m/s: CPA 5 at t = 12, a near miss, midpoint (2.5, 0).
  const auto reports = merged({straight("alpha", "", {0, 0}, {0, 0}, 0, 1, 31),
                               straight("bravo", "", {5, -12}, {0, 1}, 0, 1, 31)});
  const auto events = run(EncounterParams{}, reports);
  ASSERT_EQ(events.size(), 1u);
  expect_event(events[0], "alpha", "bravo", 5, 12, EventClass::near_miss, 2.5, 0);
}

// ---- classes at the thresholds ----------------------------------------------------------------

struct ClassCase {
  const char* name;
  double offset;                   // bravo passes alpha (fixed at the origin) at this range, m
  std::optional<EventClass> want;  // none: no event
};

class EncounterDetectorClass : public ::testing::TestWithParam<ClassCase> {};

TEST_P(EncounterDetectorClass, InclusiveThresholds) {
  // Defaults 20 / 6 / 3. bravo north along x = offset from y = -30 at 1 m/s, reports each second:
  // abeam exactly at t = 30, a sample, so the CPA is exactly `offset`.
  const auto& c = GetParam();
  const auto reports = merged({straight("alpha", "", {0, 0}, {0, 0}, 0, 1, 61),
                               straight("bravo", "", {c.offset, -30}, {0, 1}, 0, 1, 61)});
  const auto events = run(EncounterParams{}, reports);
  if (!c.want) {
    EXPECT_TRUE(events.empty());
    return;
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].cpa, c.offset);
  EXPECT_EQ(events[0].t_cpa, 30);
  EXPECT_EQ(events[0].event_class, *c.want);
}

INSTANTIATE_TEST_SUITE_P(
    Golden, EncounterDetectorClass,
    ::testing::Values(ClassCase{"ThroughEachOther", 0, EventClass::collision},
                      ClassCase{"AtCollisionRange", 3, EventClass::collision},
                      ClassCase{"JustBeyondCollision", 3.001, EventClass::near_miss},
                      ClassCase{"AtNearMissRange", 6, EventClass::near_miss},
                      ClassCase{"JustBeyondNearMiss", 6.001, EventClass::encounter},
                      ClassCase{"AtEncounterRange", 20, EventClass::encounter},
                      ClassCase{"JustBeyondEncounter", 20.001, std::nullopt}),
    [](const auto& tp) { return std::string(tp.param.name); });

TEST(EncounterClassify, NamesAndRanks) {
  EncounterParams p;
  p.encounter_range = 50;
  p.near_miss_range = 10;
  p.collision_range = 5;  // MISSION.md batches 1-4
  EXPECT_EQ(classify(p, 4.99), EventClass::collision);
  EXPECT_EQ(classify(p, 5), EventClass::collision);
  EXPECT_EQ(classify(p, 10), EventClass::near_miss);
  EXPECT_EQ(classify(p, 10.01), EventClass::encounter);
  EXPECT_STREQ(to_string(EventClass::encounter), "encounter");
  EXPECT_STREQ(to_string(EventClass::near_miss), "near_miss");
  EXPECT_STREQ(to_string(EventClass::collision), "collision");
}

// ---- ignore groups ----------------------------------------------------------------------------

struct IgnoreCase {
  const char* name;
  const char* group_a;
  const char* group_b;
  std::vector<std::string> ignore;
  bool event;
};

class EncounterDetectorIgnore : public ::testing::TestWithParam<IgnoreCase> {};

TEST_P(EncounterDetectorIgnore, SkippedOnlyWhenBothGroupsIgnored) {
  const auto& c = GetParam();
  EncounterParams p;
  p.ignore_groups = c.ignore;
  EXPECT_EQ(ignored_pair(p, c.group_a, c.group_b), !c.event);
  // A 5 m pass (near miss).
  const auto reports = merged({straight("alpha", c.group_a, {0, 0}, {0, 0}, 0, 1, 41),
                               straight("bravo", c.group_b, {5, -20}, {0, 1}, 0, 1, 41)});
  EXPECT_EQ(run(p, reports).size(), c.event ? 1u : 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Golden, EncounterDetectorIgnore,
    ::testing::Values(IgnoreCase{"BothIgnored", "contacts", "contacts", {"contacts"}, false},
                      IgnoreCase{"OneIgnored", "ownship", "contacts", {"contacts"}, true},
                      IgnoreCase{"OtherOneIgnored", "contacts", "ownship", {"contacts"}, true},
                      IgnoreCase{"BothInListDifferentGroups", "red", "blue", {"blue", "red"}, false},
                      IgnoreCase{"CaseInsensitive", "Contacts", "contacts", {"CONTACTS"}, false},
                      IgnoreCase{"EmptyList", "contacts", "contacts", {}, true},
                      IgnoreCase{"NoGroups", "", "", {"contacts"}, true}),
    [](const auto& tp) { return std::string(tp.param.name); });

// ---- totals -----------------------------------------------------------------------------------

TEST(EncounterDetectorTotals, CountsAveragesAndWorst) {
  // nelson fixed at the origin; six contacts ("contacts" group, which ignores itself) pass it
  // northbound at x = -1, 2, 4, 5, 10, 15, abeam at t = 30:
  //   collisions 1, 2        -> 2, mean 1.5, worst 1 (c1)
  //   near misses 4, 5       -> 2, mean 4.5
  //   encounters 10, 15      -> 2, mean 12.5
  //   all events             -> 6, mean 37 / 6
  EncounterParams p;
  p.ignore_groups = {"contacts"};
  const double xs[] = {-1, 2, 4, 5, 10, 15};
  std::vector<std::vector<Report>> tracks{straight("nelson", "ownship", {0, 0}, {0, 0}, 0, 1, 61)};
  for (int i = 0; i < 6; ++i) {
    tracks.push_back(straight("c" + std::to_string(i + 1), "contacts", {xs[i], -30}, {0, 1}, 0, 1, 61));
  }
  EncounterDetector d(p);
  const auto events = run(d, merged(tracks));
  ASSERT_EQ(events.size(), 6u);
  for (int i = 0; i < 6; ++i) {  // sorted by (t_cpa, a, b): all at t = 30, so by name
    EXPECT_EQ(events[static_cast<std::size_t>(i)].a, "c" + std::to_string(i + 1));
    EXPECT_EQ(events[static_cast<std::size_t>(i)].b, "nelson");
  }
  const Totals& t = d.totals();
  EXPECT_EQ(t.events.count, 6);
  EXPECT_DOUBLE_EQ(t.events.mean_cpa(), 37.0 / 6);
  EXPECT_EQ(t.collisions.count, 2);
  EXPECT_DOUBLE_EQ(t.collisions.mean_cpa(), 1.5);
  EXPECT_EQ(t.near_misses.count, 2);
  EXPECT_DOUBLE_EQ(t.near_misses.mean_cpa(), 4.5);
  EXPECT_EQ(t.encounters.count, 2);
  EXPECT_DOUBLE_EQ(t.encounters.mean_cpa(), 12.5);
  ASSERT_TRUE(t.worst_collision.has_value());
  EXPECT_EQ(t.worst_collision->a, "c1");
  EXPECT_DOUBLE_EQ(t.worst_collision->cpa, 1);
  EXPECT_DOUBLE_EQ(t.worst_collision->x, -0.5);
}

TEST(EncounterDetectorTotals, EmptyIsZero) {
  const EncounterDetector d;
  EXPECT_EQ(d.totals().events.count, 0);
  EXPECT_EQ(d.totals().events.mean_cpa(), 0);  // alogcd prints 0.00
  EXPECT_EQ(d.totals().collisions.mean_cpa(), 0);
  EXPECT_FALSE(d.totals().worst_collision.has_value());
}

// ---- one event per closing -> opening ---------------------------------------------------------

TEST(EncounterDetectorOnce, OnePassOneEvent) {
  // A 5 m pass followed by 200 s of opening: one event, taken once.
  EncounterDetector d;
  const auto reports = merged({straight("alpha", "", {0, 0}, {0, 0}, 0, 1, 231),
                               straight("bravo", "", {5, -30}, {0, 1}, 0, 1, 231)});
  for (const auto& r : reports) d.add(r);
  EXPECT_EQ(d.take_events().size(), 1u);
  EXPECT_TRUE(d.take_events().empty());
  EXPECT_EQ(d.totals().events.count, 1);
}

TEST(EncounterDetectorOnce, TwoPassesTwoEvents) {
  // bravo north along x = 5 (abeam at t = 30), then back south along x = 8 (abeam at t = 95).
  const auto alpha = straight("alpha", "", {0, 0}, {0, 0}, 0, 1, 130);
  auto bravo = straight("bravo", "", {5, -30}, {0, 1}, 0, 1, 61);     // t 0..60, ends (5, 30)
  const auto back = straight("bravo", "", {8, 35}, {0, -1}, 60, 1, 70);  // t 60..129, (8, 35) at 60
  bravo.insert(bravo.end(), back.begin() + 1, back.end());
  const auto events = run(EncounterParams{}, merged({alpha, bravo}));
  ASSERT_EQ(events.size(), 2u);
  expect_event(events[0], "alpha", "bravo", 5, 30, EventClass::near_miss, 2.5, 0);
  expect_event(events[1], "alpha", "bravo", 8, 95, EventClass::encounter, 4, 0);
}

TEST(EncounterDetectorHysteresis, SmallRiseKeepsOnePassAndItsTrueMinimum) {
  // bravo on the x axis at the ranges below, alpha at the origin, one report a second.
  // 8 -> 8.8 rises 0.8 < swing (still closing); 8.5 is a new local minimum but not the pass's;
  // 9.6 is 1.6 above 8, so the pair opens: one event with CPA 8 at t = 3 (MOOS: 8.5).
  const std::vector<double> r{15, 12, 9, 8, 8.8, 8.5, 9.6, 12, 15};
  std::vector<double> t;
  std::vector<Vec2> pb, pa;
  for (std::size_t k = 0; k < r.size(); ++k) {
    t.push_back(static_cast<double>(k));
    pb.emplace_back(r[k], 0);
    pa.emplace_back(0, 0);
  }
  const auto events = run(EncounterParams{}, merged({at_points("alpha", t, pa), at_points("bravo", t, pb)}));
  ASSERT_EQ(events.size(), 1u);
  expect_event(events[0], "alpha", "bravo", 8, 3, EventClass::encounter, 4, 0);
}

TEST(EncounterDetectorHysteresis, RiseBeyondSwingSplitsPasses) {
  // 15, 8, 9.5 (+1.5: opens, event 8), 7 (falls 2.5 below the peak 9.5: closing), 15 (event 7).
  const std::vector<double> r{15, 8, 9.5, 7, 15};
  std::vector<double> t;
  std::vector<Vec2> pb, pa;
  for (std::size_t k = 0; k < r.size(); ++k) {
    t.push_back(static_cast<double>(k));
    pb.emplace_back(0, r[k]);
    pa.emplace_back(0, 0);
  }
  const auto events = run(EncounterParams{}, merged({at_points("alpha", t, pa), at_points("bravo", t, pb)}));
  ASSERT_EQ(events.size(), 2u);
  expect_event(events[0], "alpha", "bravo", 8, 1, EventClass::encounter, 0, 4);
  expect_event(events[1], "alpha", "bravo", 7, 3, EventClass::encounter, 0, 3.5);
}

// ---- gaps and bad input -----------------------------------------------------------------------

TEST(EncounterDetectorGap, PassInsideAGapIsNotGuessed) {
  // bravo's 5 m pass (abeam at t = 30) falls in a 15 s hole of its reports (t 25 -> 40).
  const auto alpha = straight("alpha", "", {0, 0}, {0, 0}, 0, 1, 61);
  auto bravo = straight("bravo", "", {5, -30}, {0, 1}, 0, 1, 61);
  bravo.erase(std::remove_if(bravo.begin(), bravo.end(), [](const Report& r) { return r.t > 25 && r.t < 40; }),
              bravo.end());
  EXPECT_TRUE(run(EncounterParams{}, merged({alpha, bravo})).empty());  // max_gap 10 < 15

  EncounterParams wide;
  wide.max_gap = 20;  // joined across the hole: the straight line still passes abeam at t = 30
  const auto events = run(wide, merged({alpha, bravo}));
  ASSERT_EQ(events.size(), 1u);
  expect_event(events[0], "alpha", "bravo", 5, 30, EventClass::near_miss, 2.5, 0);
}

TEST(EncounterDetectorInput, StaleAndDuplicateReportsAreIgnored) {
  EncounterDetector d;
  EXPECT_TRUE(d.add(Report{"alpha", "", 10, 0, 0, 0, 0}));
  EXPECT_FALSE(d.add(Report{"alpha", "", 10, 5, 5, 0, 0}));  // same time
  EXPECT_FALSE(d.add(Report{"alpha", "", 9, 5, 5, 0, 0}));   // older
  EXPECT_TRUE(d.add(Report{"alpha", "", 10.5, 0, 0, 0, 0}));
}

TEST(EncounterDetectorInput, BadReportThrows) {
  EncounterDetector d;
  EXPECT_THROW(d.add(Report{"", "", 0, 0, 0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(d.add(Report{"alpha", "", 0, std::nan(""), 0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(d.add(Report{"alpha", "", INFINITY, 0, 0, 0, 0}), std::invalid_argument);
}

struct BadParamsCase {
  const char* name;
  EncounterParams p;
  const char* field;  // must appear in the message
};

class EncounterParamsValidate : public ::testing::TestWithParam<BadParamsCase> {};

TEST_P(EncounterParamsValidate, RejectsWithTheFieldName) {
  const auto& c = GetParam();
  testing_support::expect_invalid_naming([&] { validate(c.p); }, c.field);
  EXPECT_THROW(EncounterDetector{c.p}, std::invalid_argument);
}

EncounterParams with(void (*edit)(EncounterParams&)) {
  EncounterParams p;
  edit(p);
  return p;
}

INSTANTIATE_TEST_SUITE_P(
    Golden, EncounterParamsValidate,
    ::testing::Values(
        BadParamsCase{"NegativeCollision", with([](EncounterParams& p) { p.collision_range = -1; }), "collision_range"},
        BadParamsCase{"NearMissBelowCollision", with([](EncounterParams& p) { p.near_miss_range = 2; }),
                      "near_miss_range"},
        BadParamsCase{"EncounterBelowNearMiss", with([](EncounterParams& p) { p.encounter_range = 5; }),
                      "encounter_range"},
        BadParamsCase{"NaNRange", with([](EncounterParams& p) { p.encounter_range = std::nan(""); }),
                      "encounter_range"},
        BadParamsCase{"NegativeSwing", with([](EncounterParams& p) { p.swing_range = -0.1; }), "swing_range"},
        BadParamsCase{"ZeroGap", with([](EncounterParams& p) { p.max_gap = 0; }), "max_gap"},
        BadParamsCase{"EmptyGroup", with([](EncounterParams& p) { p.ignore_groups = {""}; }), "ignore_groups"}),
    [](const auto& tp) { return std::string(tp.param.name); });

TEST(EncounterParamsValidate, DefaultsAndEqualRangesAreValid) {
  EXPECT_NO_THROW(validate(EncounterParams{}));
  EncounterParams p;
  p.encounter_range = p.near_miss_range = p.collision_range = 0;
  p.swing_range = 0;
  EXPECT_NO_THROW(validate(p));
}

// ---- arrival order ----------------------------------------------------------------------------

// Three vessels on crossing courses with different report clocks; every pair has a pass.
std::vector<std::vector<Report>> three_vessels() {
  return {straight("abe", "", {-60, 3}, {4, 0}, 0, 0.5, 80),            // east, reports on the half second
          straight("ben", "", {2, -55}, {0, 3.5}, 0.25, 0.5, 80),       // north, a quarter later
          straight("cal", "", {40, 40}, {-2.1, -2.3}, 0.1, 0.7, 57)};   // south-west, its own clock
}

void expect_same(const std::vector<Event>& got, const std::vector<Event>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].a, want[i].a);
    EXPECT_EQ(got[i].b, want[i].b);
    EXPECT_EQ(got[i].cpa, want[i].cpa);  // exactly: the same pieces, the same arithmetic
    EXPECT_EQ(got[i].t_cpa, want[i].t_cpa);
    EXPECT_EQ(got[i].event_class, want[i].event_class);
    EXPECT_EQ(got[i].x, want[i].x);
    EXPECT_EQ(got[i].y, want[i].y);
  }
}

TEST(EncounterDetectorOrder, InterleavingDoesNotChangeEvents) {
  const auto tracks = three_vessels();
  EncounterDetector reference;
  const auto want = run(reference, merged(tracks));
  ASSERT_EQ(want.size(), 3u);  // abe-ben, abe-cal, ben-cal

  // Vessel by vessel in 4 s blocks (each vessel's reports up to 4 s ahead of the others').
  std::vector<Report> blocks;
  for (double start = 0; start < 45; start += 4) {
    for (const auto& tr : {tracks[2], tracks[0], tracks[1]}) {
      for (const auto& r : tr) {
        if (r.t >= start && r.t < start + 4) blocks.push_back(r);
      }
    }
  }
  // Random delays of up to 6 s, each vessel's own order kept; three seeds.
  std::vector<std::vector<Report>> orders{blocks};
  for (unsigned seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> delay(0, 6);
    std::vector<std::pair<double, Report>> keyed;
    for (const auto& tr : tracks) {
      double last = -1e9;
      for (const auto& r : tr) {
        last = std::max(last, r.t + delay(rng));
        keyed.emplace_back(last, r);
      }
    }
    std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Report> order;
    for (const auto& kv : keyed) order.push_back(kv.second);
    orders.push_back(order);
  }

  for (std::size_t i = 0; i < orders.size(); ++i) {
    SCOPED_TRACE("order " + std::to_string(i));
    EncounterDetector d;
    expect_same(run(d, orders[i]), want);
    EXPECT_EQ(d.totals().events.count, reference.totals().events.count);
    EXPECT_DOUBLE_EQ(d.totals().events.cpa_sum, reference.totals().events.cpa_sum);
  }
}

TEST(EncounterDetectorOrder, TakingEventsMidStreamLosesNone) {
  const auto reports = merged(three_vessels());
  EncounterDetector all_at_once;
  const auto want = run(all_at_once, reports);
  EncounterDetector d;
  std::vector<Event> got;
  for (const auto& r : reports) {
    d.add(r);
    for (auto& e : d.take_events()) got.push_back(e);
  }
  // Each batch is sorted, but a later batch may hold an earlier CPA (a slower pair opens later).
  std::sort(got.begin(), got.end(),
            [](const Event& l, const Event& r) { return std::tie(l.t_cpa, l.a, l.b) < std::tie(r.t_cpa, r.a, r.b); });
  expect_same(got, want);
}

}  // namespace
}  // namespace forehand::encounter
