// COLREGS encounters on the in-process host, both vessels running AvdColregs spawned by their
// helms' contact tracking from relayed NODE_REPORTs (vessel bridges, in-memory fleet link,
// shoreside comms). Parameters: the thesis's batch 5/6 values (pwt 300, completed 70,
// max_util_cpa 30, min_util_cpa 10, pwt_inner 20, pwt_outer 60).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "colregs/evaluation.hpp"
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


// Thesis batch 6 (control, 756 s): nelson at 2.3 m/s heading east gives way to deb, a 4.4 m/s
// ship from its starboard bow (relative bearing 70 deg, ownship 20 deg on deb's port bow, 60 m,
// straight-line CPA 7 m), in the suite's kinematics; `crosser_avoids`: deb avoids too. (The round
// turn itself needs batch 6's kinematics and deb's own in-extremis turn: the test after this one.)
struct FastCrosser {
  colregs::Encounter own_view;  // ownship's encounter with the crosser, from the evaluator
  EncounterResult run;
};

FastCrosser slow_giveway_fast_crosser(bool crosser_avoids) {
  // At t = 43.5 s ownship is at (0, 0) and the crosser at (20.7, -56.3), as at nelson's alert.
  const EncounterVessel own{"nelson", {-100, 0}, 90, {400, 0}, 2.3, true, 2.3};
  const EncounterVessel deb{"deb", {20.7, -56.3 - 4.4 * 43.5}, 0, {20.7, 400}, 4.4, crosser_avoids, 4.4};
  FastCrosser out;
  out.run = run_encounter({own, deb}, 160);
  colregs::Tracks tracks;
  const char* names[] = {"nelson", "deb"};
  for (size_t i = 0; i < 2; ++i) {
    for (const auto& s : out.run.tracks[i]) tracks[names[i]].push_back({s.t, s.pos.x(), s.pos.y(), s.heading, s.speed});
  }
  colregs::EvalParams ep;
  ep.alert_range = 60;
  ep.safe_cpa = 30;
  ep.encounter_ownships = {"nelson"};
  const colregs::EvalReport rep = colregs::evaluate(tracks, ep);
  for (const auto& e : rep.encounters) {
    if (e.contact == "deb") out.own_view = e;
  }
  return out;
}

TEST(ColregsScenario, SlowGiveWayVesselMakesNoRoundTurnForAFastCrosser) {
  for (const bool avoids : {false, true}) {
    const FastCrosser f = slow_giveway_fast_crosser(avoids);
    const colregs::Encounter& e = f.own_view;
    EXPECT_EQ(e.situation, colregs::Situation::crossing_giveway) << avoids;
    EXPECT_FALSE(e.round_turn) << "crosser avoids " << avoids << ": " << describe(f.run);
    EXPECT_GE(e.cpa, 20) << "crosser avoids " << avoids << ": " << describe(f.run);
    ASSERT_TRUE(e.starboard_first.has_value()) << avoids;
    EXPECT_TRUE(*e.starboard_first) << avoids;
    std::printf("fast crosser (%s): CPA %.1f m, largest turn %+.0f deg, speed %+.0f %%\n",
                avoids ? "avoids" : "holds", e.cpa, e.manoeuvre ? e.manoeuvre->course_change : 0.0,
                e.manoeuvre ? 100 * e.manoeuvre->speed_change : 0.0);
  }
}

// Nelson's encounter with deb in thesis batch 6 (control, the first 800 s), evaluated as
// `forehand colregs` does; `max_alteration` (< 0: the mission's, i.e. the default, off) set on nelson.
colregs::Encounter batch6_nelson_deb(double max_alteration) {
  std::ifstream f(std::string(FOREHAND_SOURCE_DIR) + "/missions/thesis/batch6_control.yaml");
  std::stringstream text;
  text << f.rdbuf();
  std::string yaml = text.str();
  if (max_alteration >= 0) {  // nelson's is the first avd_colregs template of the file
    const std::string key = "pwt_outer_dist: 60}";
    const auto at = yaml.find(key);
    if (at == std::string::npos) throw std::runtime_error("batch6_control.yaml: no avd_colregs template found");
    yaml.insert(at + key.size() - 1, ", max_alteration: " + std::to_string(max_alteration));
  }
  const std::vector<std::string> names = {"nelson", "abe", "ben", "cal", "deb"};
  const EncounterResult r = run_mission_text(yaml, names, 800);
  colregs::Tracks tracks;
  for (size_t i = 0; i < names.size(); ++i) {
    for (const auto& s : r.tracks[i]) tracks[names[i]].push_back({s.t, s.pos.x(), s.pos.y(), s.heading, s.speed});
  }
  colregs::EvalParams ep;
  ep.alert_range = 60;
  ep.safe_cpa = 30;
  ep.encounter_ownships = {"nelson"};
  for (const auto& e : colregs::evaluate(tracks, ep).encounters) {
    if (e.contact == "deb" && e.t_alert > 700) return e;
  }
  throw std::runtime_error("batch 6: no encounter of nelson with deb after 700 s");
}

TEST(ColregsScenario, Batch6SlowGiveWayVesselBoundedAt180MakesNoRoundTurnForTheFastShip) {
  // nelson (2.3 m/s) gives way to deb (4.5 m/s, from its starboard bow, 756 s): unbounded (the
  // default) it turns 180 deg to starboard and, deb acting in extremis, on round through north: a
  // 306 deg round turn (README, "COLREGS evaluation"). With max_alteration 180 it unwinds instead.
  const colregs::Encounter e = batch6_nelson_deb(180);
  EXPECT_EQ(e.situation, colregs::Situation::crossing_giveway);
  EXPECT_FALSE(e.round_turn);
  EXPECT_GE(e.cpa, 20);
  ASSERT_TRUE(e.starboard_first.has_value());
  EXPECT_TRUE(*e.starboard_first);
  EXPECT_TRUE(batch6_nelson_deb(-1).round_turn);
}

}  // namespace
}  // namespace forehand::scenario
