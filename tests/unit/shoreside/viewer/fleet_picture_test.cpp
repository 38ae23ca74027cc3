#include "shoreside/viewer/fleet_picture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "shoreside/viewer/page/page_colours.hpp"

namespace forehand::shoreside {
namespace {

PictureMission two_vessels() {
  PictureMission m;
  m.name = "m";
  m.id = "m";
  m.comms_range = 500;
  m.vessels = {{"henry", "kayak", "ownship"}, {"abe", "ship", "contacts"}};
  return m;
}

fhmsg::node_report_t report(const std::string& name, double t, double x, double y) {
  fhmsg::node_report_t r{};
  r.utime = static_cast<int64_t>(std::llround(t * 1e6));
  r.name = name;
  r.type = "kayak";
  r.x = x;
  r.y = y;
  r.heading = 90;
  r.speed = 1.5;
  r.mode = "ACTIVE:SURVEYING";
  r.allstop = "clear";
  return r;
}

TEST(FleetPicture, SnapshotListsTheMissionsVesselsInOrderWithTheirColoursBeforeAnyReport) {
  FleetPicture p(ViewerConfig{}, two_vessels());
  const auto s = p.snapshot(10);
  ASSERT_EQ(s["vessels"].size(), 2u);
  EXPECT_EQ(s["vessels"][0]["name"], "henry");
  EXPECT_EQ(s["vessels"][0]["colour"], track_colour(0));
  EXPECT_EQ(s["vessels"][1]["colour"], track_colour(1));
  EXPECT_EQ(s["vessels"][1]["type"], "ship");
  EXPECT_FALSE(s["vessels"][0]["heard"].get<bool>());
  EXPECT_TRUE(s["vessels"][0]["t"].empty());
  EXPECT_TRUE(s["vessels"][0]["last_t"].is_null());
  EXPECT_EQ(s["comms_range"], 500);
  EXPECT_TRUE(p.take_delta(10, true).is_null());
}

TEST(FleetPicture, DeltaCarriesEachMovedVesselsLatestReportOnceThenNothing) {
  FleetPicture p(ViewerConfig{}, two_vessels());
  p.add_report(report("henry", 1.0, 10, 20));
  p.add_report(report("henry", 1.25, 10.5, 20));
  const auto d = p.take_delta(1.3, false);
  ASSERT_EQ(d["reports"].size(), 1u);
  EXPECT_EQ(d["reports"][0]["name"], "henry");
  EXPECT_DOUBLE_EQ(d["reports"][0]["x"].get<double>(), 10.5);
  EXPECT_DOUBLE_EQ(d["reports"][0]["t"].get<double>(), 1.25);
  EXPECT_TRUE(p.take_delta(1.4, false).is_null());
}

TEST(FleetPicture, TrailKeepsOnePointPerSpacingAndEndsAtTheLatestReport) {
  ViewerConfig c;
  c.trail_spacing = 1;
  FleetPicture p(c, two_vessels());
  for (int i = 0; i <= 40; ++i) p.add_report(report("henry", i * 0.25, i, 0));  // 0 .. 10 s at 4 Hz
  const auto v = p.snapshot(10)["vessels"][0];
  ASSERT_EQ(v["t"].size(), 11u);  // 0, 1, ..., 10 s
  EXPECT_DOUBLE_EQ(v["t"][1].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(v["x"].back().get<double>(), 40.0);
  EXPECT_DOUBLE_EQ(v["last_t"].get<double>(), 10.0);
}

TEST(FleetPicture, TrailDropsPointsOlderThanTheTrailAndBeyondItsCount) {
  ViewerConfig c;
  c.trail_spacing = 0;
  c.trail = 5;
  FleetPicture p(c, two_vessels());
  for (int i = 0; i <= 20; ++i) p.add_report(report("henry", i, i, 0));
  auto v = p.snapshot(20)["vessels"][0];
  EXPECT_DOUBLE_EQ(v["t"][0].get<double>(), 15.0);  // 20 - 5
  c.trail = 1000;
  c.trail_points = 3;
  FleetPicture q(c, two_vessels());
  for (int i = 0; i <= 20; ++i) q.add_report(report("henry", i, i, 0));
  v = q.snapshot(20)["vessels"][0];
  ASSERT_EQ(v["t"].size(), 3u);
  EXPECT_DOUBLE_EQ(v["t"][0].get<double>(), 18.0);
}

TEST(FleetPicture, NonFiniteReportsAreCountedAndNeverShown) {
  FleetPicture p(ViewerConfig{}, two_vessels());
  auto r = report("henry", 1, std::numeric_limits<double>::quiet_NaN(), 0);
  p.add_report(r);
  r = report("henry", 1, 0, std::numeric_limits<double>::infinity());
  p.add_report(r);
  EXPECT_EQ(p.rejected_reports(), 2);
  EXPECT_EQ(p.reports(), 0);
  EXPECT_TRUE(p.take_delta(1, false).is_null());
  EXPECT_FALSE(p.snapshot(1)["vessels"][0]["heard"].get<bool>());
}

TEST(FleetPicture, AnOlderReportArrivingLateChangesNothing) {
  FleetPicture p(ViewerConfig{}, two_vessels());
  p.add_report(report("henry", 5, 50, 0));
  p.take_delta(5, false);
  p.add_report(report("henry", 4, 40, 0));
  EXPECT_TRUE(p.take_delta(5, false).is_null());
  EXPECT_DOUBLE_EQ(p.snapshot(5)["vessels"][0]["x"].back().get<double>(), 50.0);
}

TEST(FleetPicture, AVesselNotInTheMissionIsAddedWithTheNextColour) {
  FleetPicture p(ViewerConfig{}, two_vessels());
  p.add_report(report("stranger", 1, 0, 0));
  const auto s = p.snapshot(1);
  ASSERT_EQ(s["vessels"].size(), 3u);
  EXPECT_EQ(s["vessels"][2]["name"], "stranger");
  EXPECT_EQ(s["vessels"][2]["colour"], track_colour(2));
  EXPECT_EQ(p.take_delta(1, false)["reports"][0]["colour"], track_colour(2));
}

fhmsg::visual_t shape(const std::string& label, bool active) {
  fhmsg::visual_t v{};
  v.vessel = "henry";
  v.source = "density";
  v.label = label;
  v.kind = "polygon";
  v.active = active;
  if (active) {
    v.n = 3;
    v.xs = {0, 10, 0};
    v.ys = {0, 0, 10};
  }
  return v;
}

TEST(FleetPicture, ShapesAreKeptPerVesselSourceAndLabelAndAnErasureIsADelta) {
  FleetPicture p(ViewerConfig{}, two_vessels());
  p.add_visual(shape("lane", true));
  auto d = p.take_delta(1, false);
  ASSERT_EQ(d["visuals"].size(), 1u);
  EXPECT_EQ(d["visuals"][0]["x"].size(), 3u);
  EXPECT_EQ(p.snapshot(1)["visuals"].size(), 1u);
  p.add_visual(shape("lane", false));
  d = p.take_delta(2, false);
  ASSERT_EQ(d["visuals"].size(), 1u);
  EXPECT_FALSE(d["visuals"][0]["active"].get<bool>());
  EXPECT_TRUE(p.snapshot(2)["visuals"].empty());
  p.add_visual(shape("never_shown", false));
  EXPECT_TRUE(p.take_delta(3, false).is_null());
}

TEST(FleetPicture, AppcastsWaitForAFrameThatCarriesThem) {
  FleetPicture p(ViewerConfig{}, two_vessels());
  fhmsg::appcast_t a{};
  a.node = "henry";
  a.app = "helm";
  a.lines = {"state: DRIVE"};
  a.num_lines = 1;
  a.warnings = {"something"};
  a.num_warnings = 1;
  p.add_appcast(a);
  EXPECT_TRUE(p.take_delta(1, false).is_null());
  const auto d = p.take_delta(1, true);
  ASSERT_EQ(d["appcasts"].size(), 1u);
  EXPECT_EQ(d["appcasts"][0]["warnings"][0], "something");
  EXPECT_TRUE(p.take_delta(1, true).is_null());
  EXPECT_EQ(p.snapshot(1)["appcasts"].size(), 1u);
}

TEST(FleetPicture, EncountersCarryTheDetectorsRunningTotals) {
  FleetPicture p(ViewerConfig{}, two_vessels());
  fhmsg::encounter_t e{};
  e.utime = 3'000'000;
  e.a = "abe";
  e.b = "henry";
  e.cpa = 12.345;
  e.event_class = "near_miss";
  e.encounters = 4;
  e.near_misses = 1;
  p.add_encounter(e);
  const auto d = p.take_delta(3, false);
  ASSERT_EQ(d["encounters"].size(), 1u);
  EXPECT_DOUBLE_EQ(d["encounters"][0]["cpa"].get<double>(), 12.35);
  EXPECT_EQ(d["totals"]["encounters"], 4);
  EXPECT_EQ(d["totals"]["near_misses"], 1);
  EXPECT_EQ(p.snapshot(3)["encounters"].size(), 1u);
}

}  // namespace
}  // namespace forehand::shoreside
