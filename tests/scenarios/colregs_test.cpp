// COLREGS encounters on the in-process host, both vessels running AvdColregs spawned by their
// helms' contact tracking from relayed NODE_REPORTs (vessel bridges, in-memory fleet link,
// shoreside comms). Parameters: the thesis's batch 5/6 values (pwt 300, completed 70,
// max_util_cpa 30, min_util_cpa 10, pwt_inner 20, pwt_outer 60).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geom/angles.hpp"
#include "scenarios/support/encounter_run.hpp"

namespace forehand::scenario {
namespace {

constexpr double kMinUtilCpa = 10;

// Signed lateral offset of a track from the straight line start -> goal (m, + = to starboard).
double max_starboard_offset(const std::vector<Sample>& track, geom::Vec2 start, geom::Vec2 goal) {
  const geom::Vec2 along = (goal - start).normalized();
  const geom::Vec2 starboard{along.y(), -along.x()};  // compass: starboard is clockwise of ahead
  double best = -1e9;
  for (const auto& s : track) best = std::max(best, (s.pos - start).dot(starboard));
  return best;
}

double max_port_offset(const std::vector<Sample>& track, geom::Vec2 start, geom::Vec2 goal) {
  const geom::Vec2 along = (goal - start).normalized();
  const geom::Vec2 port{-along.y(), along.x()};
  double best = -1e9;
  for (const auto& s : track) best = std::max(best, (s.pos - start).dot(port));
  return best;
}

std::string describe(const EncounterResult& r) {
  std::string s = "cpa " + std::to_string(r.cpa) + " m at t=" + std::to_string(r.cpa_time) + " s; spawned:";
  for (const auto& n : r.spawned) s += " " + n;
  s += "; allstops:";
  for (const auto& a : r.allstops) s += " [" + a + "]";
  return s;
}

TEST(ColregsScenario, HeadOnBothAlterToStarboard) {
  const EncounterVessel a{"alder", {0, -200}, 0, {0, 300}, 2};
  const EncounterVessel b{"birch", {0, 200}, 180, {0, -300}, 2};
  const EncounterResult r = run_encounter({a, b}, 220);
  EXPECT_GE(r.cpa, kMinUtilCpa) << describe(r);
  // Each moves off the collision line to its own starboard side, and not to port.
  EXPECT_GT(max_starboard_offset(r.tracks[0], a.start, a.goal), 5) << describe(r);
  EXPECT_GT(max_starboard_offset(r.tracks[1], b.start, b.goal), 5) << describe(r);
  EXPECT_LT(max_port_offset(r.tracks[0], a.start, a.goal), 2) << describe(r);
  EXPECT_LT(max_port_offset(r.tracks[1], b.start, b.goal), 2) << describe(r);
  EXPECT_EQ(r.spawned.size(), 2u) << describe(r);
  EXPECT_TRUE(r.allstops.empty()) << describe(r);
  std::printf("head-on: CPA %.1f m\n", r.cpa);
}

TEST(ColregsScenario, CrossingGiveWayPassesAsternStandOnHoldsCourseAndSpeed) {
  // birch comes from alder's starboard side: alder gives way, birch stands on. Unaltered, both
  // would reach the origin at t = 100 s.
  const EncounterVessel a{"alder", {0, -200}, 0, {0, 600}, 2};
  const EncounterVessel b{"birch", {200, 0}, 270, {-600, 0}, 2};
  const EncounterResult r = run_encounter({a, b}, 250);
  EXPECT_TRUE(r.allstops.empty()) << describe(r);
  EXPECT_GE(r.cpa, kMinUtilCpa) << describe(r);
  // Astern: when alder crosses birch's track line (y = 0), birch is already past alder's x.
  bool crossed = false;
  for (size_t i = 1; i < r.tracks[0].size() && i < r.tracks[1].size(); ++i) {
    if (r.tracks[0][i - 1].pos.y() < 0 && r.tracks[0][i].pos.y() >= 0) {
      crossed = true;
      EXPECT_LT(r.tracks[1][i].pos.x(), r.tracks[0][i].pos.x() - kMinUtilCpa)
          << "alder crossed ahead of birch; " << describe(r);
    }
  }
  EXPECT_TRUE(crossed) << "alder never crossed birch's track; " << describe(r);
  // Stand-on: birch's heading and speed stay within tolerance once under way.
  double worst_heading = 0, worst_speed = 0;
  for (const auto& s : r.tracks[1]) {
    if (s.t < 30) continue;  // accelerating from rest
    worst_heading = std::max(worst_heading, std::fabs(geom::heading_diff(s.heading, 270)));
    worst_speed = std::max(worst_speed, std::fabs(s.speed - 2));
  }
  EXPECT_LT(worst_heading, 5) << describe(r);
  EXPECT_LT(worst_speed, 0.25) << describe(r);
  std::printf("crossing: CPA %.1f m, stand-on worst heading change %.1f deg, speed change %.2f m/s\n", r.cpa,
              worst_heading, worst_speed);
}

TEST(ColregsScenario, OvertakingPassesClear) {
  // alder at 3 m/s comes up from astern on birch at 1 m/s, both northbound on x = 0.
  const EncounterVessel a{"alder", {0, -150}, 0, {0, 600}, 3};
  const EncounterVessel b{"birch", {0, 0}, 0, {0, 600}, 1};
  const EncounterResult r = run_encounter({a, b}, 200);
  EXPECT_GE(r.cpa, kMinUtilCpa) << describe(r);
  // alder ends up ahead of birch.
  EXPECT_GT(r.tracks[0].back().pos.y(), r.tracks[1].back().pos.y() + 50) << describe(r);
  EXPECT_TRUE(r.allstops.empty()) << describe(r);
  std::printf("overtaking: CPA %.1f m\n", r.cpa);
}

TEST(ColregsScenario, WithoutAvoidanceTheSameGeometriesCollide) {
  // The control: the geometries above are real collision courses.
  EncounterVessel a{"alder", {0, -200}, 0, {0, 300}, 2, false};
  EncounterVessel b{"birch", {0, 200}, 180, {0, -300}, 2, false};
  EXPECT_LT(run_encounter({a, b}, 150).cpa, 5);
  b = {"birch", {200, 0}, 270, {-300, 0}, 2, false};
  EXPECT_LT(run_encounter({a, b}, 150).cpa, 5);
}

}  // namespace
}  // namespace forehand::scenario
