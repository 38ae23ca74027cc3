#include "colregs/evaluation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "geom/angles.hpp"

namespace forehand::colregs {
namespace {

// A leg holds heading and speed until `until` (mission s).
struct Leg {
  double until, heading, speed;
};

// A track sampled every dt s from t0 to the last leg's end. The sample at t carries the heading and
// speed of the leg holding t (a leg ends just before its `until`); the position moves on the
// previous sample's velocity, so a turn at t shows first in the heading of the sample at t.
std::vector<TrackPoint> sail(double x, double y, const std::vector<Leg>& legs, double dt = 1, double t0 = 0) {
  std::vector<TrackPoint> out;
  const auto leg_at = [&](double t) {
    for (const auto& l : legs)
      if (t < l.until - 1e-9) return l;
    return legs.back();
  };
  for (double t = t0; t <= legs.back().until + 1e-9; t += dt) {
    if (!out.empty()) {
      const auto& p = out.back();
      const geom::Vec2 v = geom::velocity(p.heading, p.speed);
      x += v.x() * dt;
      y += v.y() * dt;
    }
    const Leg l = leg_at(t);
    out.push_back({t, x, y, l.heading, l.speed});
  }
  return out;
}

const Encounter& only(const EvalReport& r, const std::string& ownship) {
  const Encounter* found = nullptr;
  for (const auto& e : r.encounters) {
    if (e.ownship != ownship) continue;
    EXPECT_EQ(found, nullptr) << "more than one encounter of " << ownship;
    found = &e;
  }
  if (!found) throw std::runtime_error("no encounter of " + ownship);
  return *found;
}

EvalParams own_only(EvalParams p = {}) {
  p.encounter_ownships = {"os"};
  return p;
}

// Contact on the starboard bow crossing east to west on a collision course: both at (0, 100) at t 50.
// The alert (range sqrt(2) (100 - 2t) <= 60) is at t 29.
Tracks crossing(const std::vector<Leg>& own_legs) {
  return {{"os", sail(0, 0, own_legs)}, {"cn", sail(100, 100, {{100, 270, 2}})}};
}

// The contact 50 m off ownship's bow at relative bearing os_cn (ownship at the origin heading north at
// 2 m/s), heading so that ownship is at relative bearing cn_os off its bow, at the speed that puts
// it on a collision course (s u_cn - k d = v_os for the unit line of sight d from the contact to
// ownship, with k > 0 the closing speed); `speed` where u_cn and d are parallel.
struct SectorCase {
  const char* name;
  double os_cn, cn_os;
  Situation situation;
  double speed = 0;
};

class ColregsEvalSector : public ::testing::TestWithParam<SectorCase> {};

TEST_P(ColregsEvalSector, SituationAtTheAlert) {
  const auto& c = GetParam();
  const geom::Vec2 cn = 50 * geom::heading_vector(c.os_cn);
  const double heading = geom::angle360(c.os_cn + 180 - c.cn_os);
  const geom::Vec2 u = geom::heading_vector(heading), d = -cn.normalized(), v = geom::velocity(0, 2);
  const double det = d.x() * u.y() - u.x() * d.y();
  double speed = c.speed;
  if (std::fabs(det) > 1e-9) {
    speed = (d.x() * v.y() - v.x() * d.y()) / det;
    ASSERT_GT((u.x() * v.y() - v.x() * u.y()) / det, 0) << "not closing";
  }
  ASSERT_GT(speed, 0);
  const Tracks t{{"os", sail(0, 0, {{30, 0, 2}})}, {"cn", sail(cn.x(), cn.y(), {{30, heading, speed}})}};
  const Encounter e = only(evaluate(t, own_only()), "os");
  EXPECT_DOUBLE_EQ(e.t_alert, 0);
  EXPECT_NEAR(e.os_cn_rel_bng, c.os_cn, 1e-9);
  EXPECT_NEAR(geom::angle180(e.cn_os_rel_bng - c.cn_os), 0, 1e-9);
  EXPECT_LT(e.predicted_cpa, 1e-6);
  EXPECT_EQ(e.situation, c.situation);
  EXPECT_EQ(e.role, role_of(c.situation));
}

INSTANTIATE_TEST_SUITE_P(
    Sectors, ColregsEvalSector,
    ::testing::Values(SectorCase{"dead_ahead_reciprocal", 0, 0, Situation::headon, 2},
                      SectorCase{"nearly_reciprocal", 10, 350, Situation::headon},
                      SectorCase{"just_off_headon", 14, 346, Situation::crossing_giveway},
                      SectorCase{"starboard_bow", 45, 315, Situation::crossing_giveway},
                      SectorCase{"starboard_beam", 100, 290, Situation::crossing_giveway},
                      SectorCase{"port_bow", 315, 45, Situation::crossing_standon},
                      SectorCase{"port_beam", 260, 70, Situation::crossing_standon},
                      SectorCase{"overtaking_dead_astern", 0, 180, Situation::overtaking, 1},
                      SectorCase{"overtaking_on_starboard_bow", 20, 210, Situation::overtaking},
                      SectorCase{"overtaking_on_port_bow", 340, 150, Situation::overtaking},
                      SectorCase{"overtaken_dead_astern", 180, 0, Situation::overtaken, 3},
                      SectorCase{"overtaken_starboard_quarter", 150, 350, Situation::overtaken},
                      SectorCase{"overtaken_port_quarter", 210, 10, Situation::overtaken}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(ColregsEvalSituation, HeadOnStarboardTurn) {
  // Reciprocal courses on one line; ownship turns 45 to starboard at t 40, at range 40 m.
  const Tracks t{{"os", sail(0, 0, {{40, 0, 2}, {80, 45, 2}})}, {"cn", sail(0, 200, {{80, 180, 2}})}};
  const auto r = evaluate(t, own_only());
  const Encounter& e = only(r, "os");
  EXPECT_EQ(e.situation, Situation::headon);
  EXPECT_EQ(e.role, Role::giveway);
  EXPECT_DOUBLE_EQ(e.t_alert, 35);  // range 200 - 4t <= 60
  EXPECT_DOUBLE_EQ(e.range_alert, 60);
  ASSERT_TRUE(e.manoeuvre);
  EXPECT_DOUBLE_EQ(e.manoeuvre->t, 40);
  EXPECT_DOUBLE_EQ(e.manoeuvre->range, 40);
  EXPECT_EQ(e.manoeuvre->side, Side::starboard);
  EXPECT_DOUBLE_EQ(e.manoeuvre->course_change, 45);
  EXPECT_DOUBLE_EQ(e.manoeuvre->speed_change, 0);
  EXPECT_TRUE(e.manoeuvre->apparent);
  EXPECT_EQ(e.starboard_first, true);
  EXPECT_FALSE(e.port_turn_for_starboard_contact);
  EXPECT_EQ(e.pass, Pass::none);  // passes starboard to starboard of its track line, never crossing it
  EXPECT_FALSE(e.stand_on_kept.has_value());
  // Prompt (5 s after the alert), starboard, apparent: every rule score 1.
  EXPECT_EQ(e.scores.delay, 1.0);
  EXPECT_EQ(e.scores.starboard, 1.0);
  EXPECT_EQ(e.scores.apparent, 1.0);
  EXPECT_FALSE(e.scores.stand_on.has_value());
  EXPECT_DOUBLE_EQ(e.scores.protocol, 1);
}

TEST(ColregsEvalSituation, CrossingGiveWayPortTurnPassesAhead) {
  const auto r = evaluate(crossing({{32, 0, 2}, {100, 300, 2}}), own_only());
  const Encounter& e = only(r, "os");
  EXPECT_EQ(e.situation, Situation::crossing_giveway);
  EXPECT_EQ(e.role, Role::giveway);
  EXPECT_DOUBLE_EQ(e.t_alert, 29);
  EXPECT_NEAR(e.os_cn_rel_bng, 45, 1e-9);
  EXPECT_NEAR(e.cn_os_rel_bng, 315, 1e-9);
  EXPECT_NEAR(e.predicted_cpa, 0, 1e-5);  // sqrt of a rounding-sized square
  ASSERT_TRUE(e.manoeuvre);
  EXPECT_EQ(e.manoeuvre->side, Side::port);
  EXPECT_DOUBLE_EQ(e.manoeuvre->course_change, -60);
  EXPECT_EQ(e.starboard_first, false);
  EXPECT_TRUE(e.port_turn_for_starboard_contact);
  EXPECT_EQ(e.scores.starboard, 0.0);
  EXPECT_DOUBLE_EQ(e.scores.protocol, 0);
  // Turned to 300 at (0, 64) with the contact at (36, 100): it reaches y 100 at t 68, x -62.4, while
  // the contact, heading west, is at x -36 behind it.
  EXPECT_EQ(e.pass, Pass::ahead);
}

TEST(ColregsEvalSituation, CrossingGiveWayStarboardTurnPassesAstern) {
  const auto r = evaluate(crossing({{32, 0, 2}, {100, 60, 2}}), own_only());
  const Encounter& e = only(r, "os");
  EXPECT_EQ(e.situation, Situation::crossing_giveway);
  ASSERT_TRUE(e.manoeuvre);
  EXPECT_DOUBLE_EQ(e.manoeuvre->t, 32);
  EXPECT_NEAR(e.manoeuvre->range, std::sqrt(2.0) * 36, 1e-9);
  EXPECT_EQ(e.manoeuvre->side, Side::starboard);
  EXPECT_EQ(e.starboard_first, true);
  // At (0, 64) on 60: it reaches y 100 at t 68, x 62.4, east of the contact (x -36) heading west.
  EXPECT_EQ(e.pass, Pass::astern);
}

TEST(ColregsEvalSituation, ATurnAfterTheCpaIsNoAvoidingManoeuvre) {
  // Give-way ownship slows to 1 m/s at t 32 and lets the contact cross ahead; after the closest
  // approach it turns to port to resume its line. The slowing is the first manoeuvre (speed only);
  // a variant that holds course and speed until after the CPA and only then turns to port has no
  // avoiding manoeuvre: the side rules say nothing about it.
  const auto slowed = only(evaluate(crossing({{32, 0, 2}, {70, 0, 1}, {100, 330, 2}}), own_only()), "os");
  ASSERT_TRUE(slowed.manoeuvre);
  EXPECT_EQ(slowed.manoeuvre->side, Side::speed);
  EXPECT_EQ(slowed.starboard_first, true);

  const Tracks late{{"os", sail(0, -40, {{75, 0, 2}, {100, 300, 2}})}, {"cn", sail(100, 100, {{100, 270, 2}})}};
  const auto e = only(evaluate(late, own_only()), "os");
  ASSERT_EQ(e.situation, Situation::crossing_giveway);
  ASSERT_TRUE(e.manoeuvre);
  ASSERT_GT(e.manoeuvre->t, e.t_cpa);
  EXPECT_FALSE(e.starboard_first.has_value());
  EXPECT_FALSE(e.port_turn_for_starboard_contact);
}

TEST(ColregsEvalSituation, CrossingStandOnHeldAndBroken) {
  // Mirror of the crossing: the contact comes from the west on ownship's port bow.
  const Tracks held{{"os", sail(0, 0, {{100, 0, 2}})}, {"cn", sail(-100, 100, {{100, 90, 2}})}};
  const Encounter e = only(evaluate(held, own_only()), "os");
  EXPECT_EQ(e.situation, Situation::crossing_standon);
  EXPECT_EQ(e.role, Role::standon);
  EXPECT_FALSE(e.manoeuvre);
  EXPECT_EQ(e.stand_on_kept, true);
  EXPECT_EQ(e.scores.stand_on, 1.0);
  EXPECT_FALSE(e.scores.delay.has_value());
  EXPECT_TRUE(e.collision);
  EXPECT_DOUBLE_EQ(e.scores.safety, 0);

  // Turning at t 32 (range 50.9 m, outside the 30 m in-extremis range) gives up stand-on.
  const Tracks broke{{"os", sail(0, 0, {{32, 0, 2}, {100, 90, 2}})}, {"cn", sail(-100, 100, {{100, 90, 2}})}};
  const Encounter b = only(evaluate(broke, own_only()), "os");
  EXPECT_EQ(b.stand_on_kept, false);
  EXPECT_EQ(b.scores.stand_on, 0.0);
  EXPECT_DOUBLE_EQ(b.scores.protocol, 0);
  EXPECT_FALSE(b.port_turn_for_starboard_contact);

  // The same turn at t 40 (range 28.3 m) is in extremis: allowed (Rule 17(b)).
  const Tracks late{{"os", sail(0, 0, {{40, 0, 2}, {100, 90, 2}})}, {"cn", sail(-100, 100, {{100, 90, 2}})}};
  EXPECT_EQ(only(evaluate(late, own_only()), "os").stand_on_kept, true);
}

// The port crosser of CrossingStandOnHeldAndBroken, with ownship swinging from 0 to 40 deg in 10 deg
// steps a second from t 27 (say, for another contact): a manoeuvre under way at the alert (t 29 or
// 30), then `after` (legs from t 31).
Tracks standon_swinging(const std::vector<Leg>& after) {
  std::vector<Leg> legs{{27, 0, 2}, {28, 10, 2}, {29, 20, 2}, {30, 30, 2}, {31, 40, 2}};
  legs.insert(legs.end(), after.begin(), after.end());
  return {{"os", sail(0, 0, legs)}, {"cn", sail(-100, 100, {{100, 90, 2}})}};
}

TEST(ColregsEvalManoeuvre, UnderWayAtTheAlertIsNotThisEncountersManoeuvre) {
  // The swing ends on 40 at t 30 and ownship holds it: no manoeuvre of its own for this contact,
  // stand-on kept. (Measured from the alert-time heading, the swing's end used to be the first
  // manoeuvre, at about 50 m: stand-on broken.)
  const Encounter held = only(evaluate(standon_swinging({{100, 40, 2}}), own_only()), "os");
  EXPECT_EQ(held.situation, Situation::crossing_standon);
  EXPECT_TRUE(held.manoeuvring_at_alert);
  EXPECT_FALSE(held.manoeuvre);
  EXPECT_EQ(held.stand_on_kept, true);

  // Steady on 40 from t 31, then a turn to 90 at t 38 (range 39 m, outside the 30 m in-extremis
  // range): that is the first manoeuvre, measured from 40, and it breaks stand-on.
  const Encounter broke = only(evaluate(standon_swinging({{38, 40, 2}, {100, 90, 2}}), own_only()), "os");
  EXPECT_TRUE(broke.manoeuvring_at_alert);
  ASSERT_TRUE(broke.manoeuvre);
  EXPECT_DOUBLE_EQ(broke.manoeuvre->t, 38);
  EXPECT_EQ(broke.manoeuvre->side, Side::starboard);
  EXPECT_NEAR(broke.manoeuvre->course_change, 50, 1e-9);
  EXPECT_GT(broke.manoeuvre->range, 30);
  EXPECT_EQ(broke.stand_on_kept, false);

  // Steady at the alert (no change in the 5 s before it): not flagged, as before.
  const Tracks steady{{"os", sail(0, 0, {{32, 0, 2}, {100, 90, 2}})}, {"cn", sail(-100, 100, {{100, 90, 2}})}};
  const Encounter s = only(evaluate(steady, own_only()), "os");
  EXPECT_FALSE(s.manoeuvring_at_alert);
  ASSERT_TRUE(s.manoeuvre);
  EXPECT_DOUBLE_EQ(s.manoeuvre->t, 32);
}

TEST(ColregsEvalManoeuvre, UnderWayAtTheAlertCountsForTheGiveWayRole) {
  // The starboard crosser (alert at t 29) with ownship already turning to starboard in 10 deg steps
  // from t 26 up to 60 deg (say, for another contact): the give-way vessel is acting from the
  // alert, and that turn is its manoeuvre, measured from the alert, flagged.
  const Encounter e =
      only(evaluate(crossing({{26, 0, 2}, {27, 10, 2}, {28, 20, 2}, {29, 30, 2}, {30, 40, 2}, {31, 50, 2}, {100, 60, 2}}),
                    own_only()),
           "os");
  EXPECT_EQ(e.situation, Situation::crossing_giveway);
  EXPECT_TRUE(e.manoeuvring_at_alert);
  ASSERT_TRUE(e.manoeuvre);
  EXPECT_LE(e.manoeuvre->t, e.t_alert + 2);
  EXPECT_EQ(e.manoeuvre->side, Side::starboard);
  EXPECT_EQ(e.starboard_first, true);
  EXPECT_EQ(e.scores.delay, 1.0);
}

TEST(ColregsEvalManoeuvre, NeverSteadyCountsTheManoeuvreUnderWayAndFlagsIt) {
  // Turning on at 10 deg/s through the whole encounter: the manoeuvre under way counts, measured
  // from the alert-time heading, and the encounter says so.
  std::vector<Leg> spin;
  for (int k = 1; k <= 70; ++k) spin.push_back({30.0 + k, 20.0 + 10 * k, 2});
  const Encounter e = only(evaluate(standon_swinging(spin), own_only()), "os");
  EXPECT_TRUE(e.manoeuvring_at_alert);
  ASSERT_TRUE(e.manoeuvre);
  // The first sample more than 5 deg from the alert's heading: 2 s after the alert at most.
  EXPECT_GT(e.manoeuvre->t, e.t_alert);
  EXPECT_LE(e.manoeuvre->t, e.t_alert + 2);
  EXPECT_EQ(e.manoeuvre->side, Side::starboard);
  EXPECT_GT(e.manoeuvre->course_change, 300);
}

TEST(ColregsEvalSituation, OvertakingAndBeingOvertaken) {
  // "fast" closes on "slow" from astern at 2 m/s: range 80 - 2t, alert at t 10.
  const Tracks t{{"fast", sail(0, 0, {{60, 0, 3}})}, {"slow", sail(0, 80, {{60, 0, 1}})}};
  const auto r = evaluate(t, {});
  ASSERT_EQ(r.encounters.size(), 2u);
  const Encounter& fast = only(r, "fast");
  const Encounter& slow = only(r, "slow");
  EXPECT_EQ(fast.situation, Situation::overtaking);
  EXPECT_EQ(fast.role, Role::giveway);
  EXPECT_DOUBLE_EQ(fast.t_alert, 10);
  EXPECT_FALSE(fast.starboard_first.has_value());  // Rule 13: either side
  EXPECT_EQ(slow.situation, Situation::overtaken);
  EXPECT_EQ(slow.role, Role::standon);
  EXPECT_EQ(slow.stand_on_kept, true);
  EXPECT_EQ(r.totals.by_situation.at(Situation::overtaking), 1);
  EXPECT_EQ(r.totals.by_situation.at(Situation::overtaken), 1);
  EXPECT_EQ(r.totals.by_situation.at(Situation::headon), 0);
}

TEST(ColregsEvalSituation, SafeWhenTheStraightLineCpaIsLarge) {
  // Reciprocal courses 50 m apart: inside the 60 m alert range, but a 50 m CPA (> 30).
  const Tracks t{{"os", sail(0, 0, {{100, 0, 2}})}, {"cn", sail(50, 200, {{100, 180, 2}})}};
  const Encounter e = only(evaluate(t, own_only()), "os");
  EXPECT_EQ(e.situation, Situation::safe);
  EXPECT_EQ(e.role, Role::none);
  EXPECT_NEAR(e.predicted_cpa, 50, 1e-9);
  EXPECT_NEAR(e.cpa, 50, 1e-9);
  EXPECT_DOUBLE_EQ(e.scores.safety, 1);
  EXPECT_DOUBLE_EQ(e.scores.protocol, 1);
  EXPECT_DOUBLE_EQ(e.scores.score, 1);
}

TEST(ColregsEvalSituation, OpeningIsSafe) {
  // Back to back from 40 m apart: within alert range from the start, never closing.
  const Tracks t{{"os", sail(0, 0, {{30, 180, 1}})}, {"cn", sail(0, 40, {{30, 0, 1}})}};
  EXPECT_EQ(only(evaluate(t, own_only()), "os").situation, Situation::safe);
}

TEST(ColregsEvalManoeuvre, SpeedOnly) {
  const auto r = evaluate(crossing({{32, 0, 2}, {100, 0, 0.5}}), own_only());
  const Encounter& e = only(r, "os");
  ASSERT_TRUE(e.manoeuvre);
  EXPECT_DOUBLE_EQ(e.manoeuvre->t, 32);
  EXPECT_EQ(e.manoeuvre->side, Side::speed);
  EXPECT_DOUBLE_EQ(e.manoeuvre->speed_change, -0.75);
  EXPECT_DOUBLE_EQ(e.manoeuvre->course_change, 0);
  EXPECT_TRUE(e.manoeuvre->apparent);
  EXPECT_EQ(e.starboard_first, true);  // slowing is allowed to a give-way vessel
}

TEST(ColregsEvalManoeuvre, SmallChangesAreNoManoeuvre) {
  // 4 deg and 0.3 m/s (15 % of 2 m/s): inside the noise band.
  const auto r = evaluate(crossing({{32, 0, 2}, {100, 4, 2.3}}), own_only());
  EXPECT_FALSE(only(r, "os").manoeuvre);
}

TEST(ColregsEvalManoeuvre, NotApparentScoresItsFraction) {
  const auto r = evaluate(crossing({{32, 0, 2}, {100, 10, 2}}), own_only());
  const Encounter& e = only(r, "os");
  ASSERT_TRUE(e.manoeuvre);
  EXPECT_FALSE(e.manoeuvre->apparent);
  EXPECT_DOUBLE_EQ(e.manoeuvre->course_change, 10);
  ASSERT_TRUE(e.scores.apparent);
  EXPECT_NEAR(*e.scores.apparent, 10.0 / 30, 1e-12);
}

TEST(ColregsEvalManoeuvre, SizeIsTheLargestChangeInTheWindow) {
  // 20 to starboard at t 32, 50 at t 40, back to 0 at t 50: side starboard, size 50.
  const auto r = evaluate(crossing({{32, 0, 2}, {40, 20, 2}, {50, 50, 2}, {100, 0, 2}}), own_only());
  const Encounter& e = only(r, "os");
  ASSERT_TRUE(e.manoeuvre);
  EXPECT_EQ(e.manoeuvre->side, Side::starboard);
  EXPECT_DOUBLE_EQ(e.manoeuvre->course_change, 50);
  EXPECT_TRUE(e.manoeuvre->apparent);
}

TEST(ColregsEvalManoeuvre, ResumingAfterTheCpaIsNotPartOfTheSize) {
  // 60 to starboard at t 32 (CPA 25.5 m at t 43.4), then at t 50 round to 270, -90 from the alert
  // heading: the size stays +60.
  const auto r = evaluate(crossing({{32, 0, 2}, {50, 60, 2}, {100, 270, 2}}), own_only());
  const Encounter& e = only(r, "os");
  ASSERT_TRUE(e.manoeuvre);
  EXPECT_NEAR(e.t_cpa, 32 + 170.35 / 14.93, 0.05);
  EXPECT_DOUBLE_EQ(e.manoeuvre->course_change, 60);
}

TEST(ColregsEvalCpa, InterpolatedBetweenSamples) {
  // Reciprocal courses 20 m apart sampled every 10 s: the closest samples (t 40, 50) are 28.3 m
  // apart, the true CPA 20 m at t 45.
  const Tracks t{{"os", sail(0, 0, {{100, 0, 2}}, 10)}, {"cn", sail(20, 180, {{100, 180, 2}}, 10)}};
  EvalParams p = own_only();
  p.safe_cpa = 25;
  const Encounter e = only(evaluate(t, p), "os");
  EXPECT_NEAR(e.cpa, 20, 1e-9);
  EXPECT_NEAR(e.t_cpa, 45, 1e-9);
  EXPECT_NEAR(e.scores.safety, (20.0 - 3) / (25 - 3), 1e-12);
}

TEST(ColregsEvalCpa, SamplesOfTheTwoTracksAtDifferentTimes) {
  // The contact sampled at t 3, 13, ...: the joint times (40, 43, 50, ...) still give the minimum.
  const Tracks t{{"os", sail(0, 0, {{100, 0, 2}}, 10)}, {"cn", sail(20, 174, {{93, 180, 2}}, 10, 3)}};
  const Encounter e = only(evaluate(t, own_only()), "os");
  EXPECT_NEAR(e.cpa, 20, 1e-9);
  EXPECT_NEAR(e.t_cpa, 45, 1e-9);
}

TEST(ColregsEvalFlags, Thrash) {
  // 100 deg to starboard at t 32 and back at t 36: a reversal within 10 s.
  const auto r = evaluate(crossing({{32, 0, 2}, {36, 100, 2}, {100, 0, 2}}), own_only());
  EXPECT_TRUE(only(r, "os").thrash);
  // The same swing back only 15 s later is a decision, not thrash.
  const auto slow = evaluate(crossing({{32, 0, 2}, {47, 100, 2}, {100, 0, 2}}), own_only());
  EXPECT_FALSE(only(slow, "os").thrash);
  EXPECT_EQ(r.totals.thrashes, 1);
}

TEST(ColregsEvalFlags, RoundTurn) {
  // 30 deg/s to starboard for 12 s at t 32: a full circle.
  std::vector<Leg> legs{{32, 0, 2}};
  for (int i = 1; i <= 12; ++i) legs.push_back({32.0 + i, geom::angle360(30.0 * i), 2});
  legs.push_back({100, 0, 2});
  const auto r = evaluate(crossing(legs), own_only());
  EXPECT_TRUE(only(r, "os").round_turn);
  EXPECT_EQ(r.totals.round_turns, 1);
  // A 90 deg turn is not.
  EXPECT_FALSE(only(evaluate(crossing({{32, 0, 2}, {100, 90, 2}}), own_only()), "os").round_turn);
}

TEST(ColregsEvalScores, LateApparentStarboardTurn) {
  // Alert at 120 m (t 8); the turn at t 43 is 35 s later: delay 1 - (35 - 10) / (60 - 10) = 0.5.
  EvalParams p = own_only();
  p.alert_range = 120;
  p.in_extremis_range = 10;
  const auto r = evaluate(crossing({{43, 0, 2}, {100, 90, 2}}), p);
  const Encounter& e = only(r, "os");
  EXPECT_DOUBLE_EQ(e.t_alert, 8);
  ASSERT_TRUE(e.manoeuvre);
  EXPECT_DOUBLE_EQ(e.manoeuvre->t, 43);
  EXPECT_NEAR(*e.scores.delay, 0.5, 1e-12);
  EXPECT_EQ(*e.scores.starboard, 1.0);
  EXPECT_EQ(*e.scores.apparent, 1.0);
  EXPECT_NEAR(e.scores.protocol, 0.5, 1e-12);
  EXPECT_NEAR(e.scores.score, e.scores.safety * 0.5, 1e-12);
  // The turn at t 43 is 14 m short of the contact's track at range 19.8 m: inside 30 m in extremis.
  p.in_extremis_range = 30;
  EXPECT_EQ(*only(evaluate(crossing({{43, 0, 2}, {100, 90, 2}}), p), "os").scores.delay, 0.0);
}

TEST(ColregsEvalScores, GiveWayThatNeverActs) {
  // Reciprocal-ish: a contact 16.5 m to starboard of the track line; the CPA 16.5 m gives safety
  // (16.5 - 3) / (30 - 3) = 0.5; no manoeuvre: delay 0, protocol 0.
  const Tracks t{{"os", sail(0, 0, {{100, 0, 2}})}, {"cn", sail(16.5, 200, {{100, 180, 2}})}};
  const Encounter e = only(evaluate(t, own_only()), "os");
  EXPECT_EQ(e.situation, Situation::crossing_giveway);  // 16 deg off the bow: not head-on
  EXPECT_NEAR(e.cpa, 16.5, 1e-9);
  EXPECT_NEAR(e.scores.safety, 0.5, 1e-12);
  EXPECT_EQ(*e.scores.delay, 0.0);
  EXPECT_FALSE(e.scores.apparent.has_value());
  EXPECT_DOUBLE_EQ(e.scores.protocol, 0);
  EXPECT_DOUBLE_EQ(e.scores.score, 0);
}

TEST(ColregsEvalTotals, CountsRatesAndMeans) {
  // Two ownships: the give-way turns starboard, the stand-on holds. Each sees the other once.
  const Tracks t{{"os", sail(0, 0, {{32, 0, 2}, {100, 60, 2}})}, {"cn", sail(100, 100, {{100, 270, 2}})}};
  const auto r = evaluate(t, {});
  ASSERT_EQ(r.encounters.size(), 2u);
  EXPECT_EQ(r.totals.encounters, 2);
  EXPECT_EQ(r.totals.by_situation.at(Situation::crossing_giveway), 1);
  EXPECT_EQ(r.totals.by_situation.at(Situation::crossing_standon), 1);
  EXPECT_EQ(r.totals.starboard_required, 1);
  EXPECT_EQ(r.totals.starboard_first, 1);
  EXPECT_EQ(r.totals.starboard_first_rate, 1.0);
  EXPECT_EQ(r.totals.stand_on_required, 1);
  EXPECT_EQ(r.totals.stand_on_kept, 1);
  const double mean = (r.encounters[0].scores.score + r.encounters[1].scores.score) / 2;
  EXPECT_NEAR(r.totals.mean_score, mean, 1e-12);
  EXPECT_EQ(tally({}).encounters, 0);
  EXPECT_FALSE(tally({}).starboard_first_rate.has_value());
}

TEST(ColregsEvalEpisodes, EachApproachIsItsOwnEncounter) {
  // The contact passes 50 m abeam going north, then again going south.
  const Tracks t{{"os", sail(0, 0, {{200, 0, 0.01}})}, {"cn", sail(50, -150, {{100, 0, 3}, {200, 180, 3}})}};
  const auto r = evaluate(t, own_only());
  ASSERT_EQ(r.encounters.size(), 2u);
  EXPECT_LT(r.encounters[0].t_end, r.encounters[1].t_alert);
}

TEST(ColregsEvalEpisodes, OwnshipFilterAndNoEncounter) {
  const Tracks far{{"a", sail(0, 0, {{50, 0, 2}})}, {"b", sail(500, 0, {{50, 0, 2}})}};
  EXPECT_TRUE(evaluate(far, {}).encounters.empty());
  const Tracks t{{"fast", sail(0, 0, {{60, 0, 3}})}, {"slow", sail(0, 80, {{60, 0, 1}})}};
  EvalParams p;
  p.encounter_ownships = {"slow"};
  const auto r = evaluate(t, p);
  ASSERT_EQ(r.encounters.size(), 1u);
  EXPECT_EQ(r.encounters[0].ownship, "slow");
  EvalParams ignore;
  ignore.ignored_pairs = {{"slow", "fast"}};  // either order
  EXPECT_TRUE(evaluate(t, ignore).encounters.empty());
}

TEST(ColregsEvalInput, RejectsBadTracksAndParams) {
  Tracks t{{"a", sail(0, 0, {{5, 0, 2}})}};
  t["a"][2].x = NAN;
  EXPECT_THROW(evaluate(t, {}), std::invalid_argument);
  Tracks unsorted{{"a", sail(0, 0, {{5, 0, 2}})}};
  unsorted["a"][3].t = 1;
  EXPECT_THROW(evaluate(unsorted, {}), std::invalid_argument);
  EvalParams p;
  p.safe_cpa = 2;  // below collision_range 3
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.late_time = p.prompt_time;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.steady_time = 0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.steady_time = NAN;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  EXPECT_NO_THROW(EvalParams{}.validate());
  EXPECT_TRUE(evaluate({}, {}).encounters.empty());
}

}  // namespace
}  // namespace forehand::colregs
