// The COLREGS evaluator on the in-process host's own encounters (the geometries of
// colregs_test.cpp, both vessels running AvdColregs): it must recognise what the helm did - the
// situation, the starboard turns, the astern pass, the stand-on vessel holding on - and flag the
// same geometries without avoidance as collisions with a give-way vessel that never acted.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "colregs/evaluation.hpp"
#include "scenarios/support/encounter_run.hpp"

namespace forehand::scenario {
namespace {

using colregs::Encounter;
using colregs::Situation;

colregs::EvalReport evaluate_run(const std::vector<EncounterVessel>& vessels, double duration) {
  const EncounterResult r = run_encounter(vessels, duration);
  colregs::Tracks tracks;
  for (size_t i = 0; i < vessels.size(); ++i)
    for (const auto& s : r.tracks[i]) tracks[vessels[i].name].push_back({s.t, s.pos.x(), s.pos.y(), s.heading, s.speed});
  return colregs::evaluate(tracks, {});  // the defaults are the thesis template's (alert 60 m, safe CPA 30 m)
}

const Encounter& of(const colregs::EvalReport& r, const std::string& ownship) {
  for (const auto& e : r.encounters)
    if (e.ownship == ownship) return e;
  throw std::runtime_error("no encounter of " + ownship);
}

std::string describe(const Encounter& e) {
  std::string s = e.ownship + ": " + std::string(to_string(e.situation)) + ", cpa " + std::to_string(e.cpa);
  if (e.manoeuvre) {
    s += ", manoeuvre at " + std::to_string(e.manoeuvre->t) + " s, range " + std::to_string(e.manoeuvre->range) + ", " +
         std::string(to_string(e.manoeuvre->side)) + " " + std::to_string(e.manoeuvre->course_change) + " deg";
  }
  return s + ", pass " + std::string(to_string(e.pass)) + ", score " + std::to_string(e.scores.score);
}

TEST(ColregsEvaluationScenario, HeadOnBothTurnToStarboard) {
  const auto r = evaluate_run({{"alder", {0, -200}, 0, {0, 300}, 2}, {"birch", {0, 200}, 180, {0, -300}, 2}}, 220);
  ASSERT_EQ(r.encounters.size(), 2u);
  for (const char* name : {"alder", "birch"}) {
    const Encounter& e = of(r, name);
    EXPECT_EQ(e.situation, Situation::headon) << describe(e);
    EXPECT_EQ(e.starboard_first, true) << describe(e);
    EXPECT_FALSE(e.collision) << describe(e);
    EXPECT_FALSE(e.thrash || e.round_turn) << describe(e);
    std::printf("%s\n", describe(e).c_str());
  }
  EXPECT_EQ(r.totals.starboard_first_rate, 1.0);
}

TEST(ColregsEvaluationScenario, CrossingGiveWayAsternStandOnHolds) {
  const auto r = evaluate_run({{"alder", {0, -200}, 0, {0, 600}, 2}, {"birch", {200, 0}, 270, {-600, 0}, 2}}, 250);
  const Encounter& give = of(r, "alder");
  const Encounter& stand = of(r, "birch");
  EXPECT_EQ(give.situation, Situation::crossing_giveway) << describe(give);
  EXPECT_EQ(give.starboard_first, true) << describe(give);
  EXPECT_EQ(give.pass, colregs::Pass::astern) << describe(give);
  EXPECT_FALSE(give.port_turn_for_starboard_contact) << describe(give);
  EXPECT_EQ(stand.situation, Situation::crossing_standon) << describe(stand);
  EXPECT_EQ(stand.stand_on_kept, true) << describe(stand);
  EXPECT_EQ(stand.pass, colregs::Pass::ahead) << describe(stand);
  std::printf("%s\n%s\n", describe(give).c_str(), describe(stand).c_str());
}

TEST(ColregsEvaluationScenario, OvertakingAndOvertaken) {
  const auto r = evaluate_run({{"alder", {0, -150}, 0, {0, 600}, 3}, {"birch", {0, 0}, 0, {0, 600}, 1}}, 200);
  EXPECT_EQ(of(r, "alder").situation, Situation::overtaking) << describe(of(r, "alder"));
  EXPECT_EQ(of(r, "birch").situation, Situation::overtaken) << describe(of(r, "birch"));
  EXPECT_EQ(of(r, "birch").stand_on_kept, true) << describe(of(r, "birch"));
  EXPECT_EQ(r.totals.collisions, 0);
}

TEST(ColregsEvaluationScenario, WithoutAvoidanceCollisionsAndNoAction) {
  const auto r = evaluate_run(
      {{"alder", {0, -200}, 0, {0, 300}, 2, false}, {"birch", {200, 0}, 270, {-300, 0}, 2, false}}, 150);
  const Encounter& give = of(r, "alder");
  EXPECT_EQ(give.situation, Situation::crossing_giveway) << describe(give);
  EXPECT_TRUE(give.collision) << describe(give);
  EXPECT_FALSE(give.manoeuvre) << describe(give);
  EXPECT_EQ(give.scores.delay, 0.0);
  EXPECT_DOUBLE_EQ(give.scores.score, 0);
  EXPECT_EQ(r.totals.collisions, 2);  // one record per ownship
}

}  // namespace
}  // namespace forehand::scenario
