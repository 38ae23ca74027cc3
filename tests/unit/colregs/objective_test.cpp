#include "colregs/objective.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "colregs/avd_colregs.hpp"
#include "ivp/zaic_peak.hpp"

namespace forehand::colregs {
namespace {

using cpa::Track;

const ivp::Domain kDomain{};  // course 0..359 by 1 deg, speed 0..5 by 0.2 m/s
const cpa::CourseTable kCourses(kDomain.course);
const ColregsParams kDefaults{};  // outer 100, inner 90, min_util 10, max_util 75

// The helm's choice when this is the only objective.
ivp::Decision argmax(const ivp::Grid& g) { return ivp::solve(kDomain, {ivp::Objective{"avd", 100, g, {}}}); }
ivp::Decision argmax(const ModeObjective& of) {
  return ivp::solve(kDomain, {ivp::Objective{"avd", 100, of.values, of.constraints}});
}

// True when every constraint of `tier` allows grid point (course index, speed index).
bool allows(const ModeObjective& of, ivp::Tier tier, int ci, int si) {
  for (const auto& c : of.constraints) {
    if (c.tier == tier && !c.allowed(ci, si)) return false;
  }
  return true;
}

// Classifies one iteration and builds the objective.
struct Built {
  ModeClassifier modes{kDefaults};
  ContactState s;
  ModeObjective of;
};

Built build(const Track& os, const Track& cn) {
  Built b;
  b.s = contact_state(os, cn);
  b.modes.update(b.s);
  b.of = mode_objective(kDomain, kCourses, kDefaults, b.modes, b.s);
  return b;
}

struct UtilCase {
  const char* name;
  double cpa, cpa_util, overtaking_util;
};

class ColregsCpaUtility : public ::testing::TestWithParam<UtilCase> {};

TEST_P(ColregsCpaUtility, Metric) {
  const auto& c = GetParam();
  EXPECT_NEAR(cpa_utility(c.cpa, 10, 75), c.cpa_util, 1e-9);
  EXPECT_NEAR(overtaking_utility(c.cpa, 10, 75), c.overtaking_util, 1e-9);
}

// min_u 10, max_u 75: frac = (cpa - 10) / 65; 25 + 75 frac and 15 + 85 frac.
INSTANTIATE_TEST_SUITE_P(Golden, ColregsCpaUtility,
                         ::testing::Values(UtilCase{"Collision", 0, 0, 0}, UtilCase{"JustInside", 9.999, 0, 0},
                                           UtilCase{"AtMin", 10, 25, 15}, UtilCase{"Mid", 42.5, 62.5, 57.5},
                                           UtilCase{"AtMax", 75, 100, 100}, UtilCase{"Clear", 80, 100, 100}),
                         [](const auto& tp) { return std::string(tp.param.name); });

TEST(ColregsCpaUtility, EffectiveMinUtilHalvesRangeWhenClose) {
  EXPECT_DOUBLE_EQ(effective_min_util(11, kDefaults), 10);
  EXPECT_DOUBLE_EQ(effective_min_util(10, kDefaults), 5);  // range <= min_util: range / 2
  EXPECT_DOUBLE_EQ(effective_min_util(8, kDefaults), 4);
}

struct RelCase {
  const char* name;
  double range;
  PwtGrade grade;
  double relevance;
};

class ColregsRelevance : public ::testing::TestWithParam<RelCase> {};

TEST_P(ColregsRelevance, Graded) {
  const auto& c = GetParam();
  ColregsParams p;
  p.pwt_grade = c.grade;
  EXPECT_NEAR(relevance(c.range, p), c.relevance, 1e-12);
}

// Inner 90, outer 100: p = (100 - R) / 10.
INSTANTIATE_TEST_SUITE_P(
    Golden, ColregsRelevance,
    ::testing::Values(RelCase{"BeyondOuter", 105, PwtGrade::linear, 0}, RelCase{"AtOuter", 100, PwtGrade::linear, 0},
                      RelCase{"AtInner", 90, PwtGrade::linear, 1}, RelCase{"WithinInner", 50, PwtGrade::quadratic, 1},
                      RelCase{"MidLinear", 95, PwtGrade::linear, 0.5},
                      RelCase{"MidQuadratic", 95, PwtGrade::quadratic, 0.25},
                      RelCase{"MidQuasi", 95, PwtGrade::quasi, std::pow(0.5, 1.5)},  // 0.35355
                      RelCase{"ThreeQuarterLinear", 92.5, PwtGrade::linear, 0.75},
                      RelCase{"ThreeQuarterQuadratic", 92.5, PwtGrade::quadratic, 0.5625},
                      RelCase{"ThreeQuarterQuasi", 92.5, PwtGrade::quasi, std::pow(0.75, 1.5)}),  // 0.6495
    [](const auto& tp) { return std::string(tp.param.name); });

TEST(ColregsRelevance, InnerEqualsOuterIsAStep) {
  ColregsParams p;
  p.pwt_inner_dist = 100;
  EXPECT_EQ(relevance(99.9, p), 1);
  EXPECT_EQ(relevance(100, p), 0);
}

TEST(ColregsCompletion, AtElevenTenthsOfCompletedDist) {
  // 1.1 x 100 is 110.00000000000001 in binary (as in MOOS), so probe either side of it.
  EXPECT_FALSE(is_complete(109.999, kDefaults));
  EXPECT_TRUE(is_complete(110.001, kDefaults));
  EXPECT_FALSE(is_complete(kDefaults.completed_dist, kDefaults));
}

TEST(ColregsObjective, HeadOnArgmaxTurnsToStarboard) {
  // Reciprocal courses, 90 m apart, both at 2 m/s.
  const Track os{{0, 0}, 0, 2};
  const Built b = build(os, Track{{0, 90}, 180, 2});
  ASSERT_EQ(b.modes.mode(), Mode::headon);
  ASSERT_EQ(b.of.status, ObjectiveStatus::ok);
  ASSERT_EQ(b.of.values.rows(), kDomain.course.n);
  EXPECT_NEAR(b.of.values.maxCoeff(), 100, 1e-9);
  EXPECT_NEAR(b.of.values.minCoeff(), 0, 1e-9);
  const ivp::Decision best = argmax(b.of);
  EXPECT_GT(geom::angle180(best.course - os.heading), 0) << "course " << best.course;
  EXPECT_LT(geom::angle180(best.course - os.heading), 180) << "course " << best.course;
  // The chosen candidate clears min_util and passes the contact port to port.
  const cpa::CpaEngine e(os.pos, b.s.cn);
  EXPECT_GE(e.cpa_distance(best.course, best.speed, kDefaults.time_on_leg), kDefaults.min_util_cpa_dist);
  EXPECT_FALSE(e.beam_passing(best.course, best.speed).starboard());
  // A port turn that would clear it by a wide CPA is still ruled out: 300 at 5 m/s passes its
  // starboard side (starboard to starboard).
  ASSERT_TRUE(e.beam_passing(300, 5).starboard());
  EXPECT_FALSE(allows(b.of, ivp::Tier::rule, 300, 25));
  // A port turn of 3 deg is within port_turn_tolerance; 10 deg to port is not.
  EXPECT_FALSE(allows(b.of, ivp::Tier::rule, 350, 10));
  // Among equally clear starboard turns the bearing-rate term prefers the sharper, faster ones.
  EXPECT_GT(b.of.values(60, 25), b.of.values(20, 10));
}

// What the Waypoint behavior adds in the helm: a mild wish to keep heading `course` at `speed`.
ivp::Grid keep_going(double course, double speed) {
  return ivp::couple(kDomain, ivp::zaic_peak(kDomain.course, ivp::ZaicPeak{course, 0, 180, 0, 0, 100, true}),
                     ivp::zaic_peak(kDomain.speed, ivp::ZaicPeak{speed, 0, 3, 0, 0, 100, false}), 50);
}

TEST(ColregsObjective, GiveWayPassesAstern) {
  // Crossing collision course: the contact 60 m east and north of us heading west, both 3 m/s.
  const Track os{{0, 0}, 0, 3};
  const Built b = build(os, Track{{60, 60}, 270, 3});
  ASSERT_EQ(b.modes.mode(), Mode::giveway);
  ASSERT_EQ(b.modes.submode(), Submode::stern);
  ASSERT_EQ(b.of.status, ObjectiveStatus::ok);
  // Every opening candidate keeps CPA = the current range, so alone the function is flat on top;
  // with the waypoint's wish to keep going north (pwt 20 against 100), the helm's choice is the
  // safe candidate nearest that wish.
  const ivp::Decision best = ivp::solve(kDomain, {ivp::Objective{"avd", 100, b.of.values, b.of.constraints},
                                                  ivp::Objective{"wpt", 20, keep_going(0, 3), {}}});
  const cpa::CpaEngine e(os.pos, b.s.cn);
  const cpa::LineCrossing x = e.line_crossing(best.course, best.speed);
  EXPECT_FALSE(x.bow()) << "course " << best.course << " speed " << best.speed;
  // Relative to the contact we drop back past its beam on its port side, the side we are on:
  // it goes ahead of us and we pass astern of it.
  EXPECT_TRUE(e.beam_passing(best.course, best.speed).port()) << "course " << best.course << " speed " << best.speed;
  EXPECT_GE(e.cpa_distance(best.course, best.speed, kCpaHorizon), kDefaults.min_util_cpa_dist);
  // The alteration is to starboard (Rule 16: early and substantial; here 125 deg at 3 m/s).
  EXPECT_GT(geom::angle180(best.course - os.heading), 0);
  // Holding course at 3 m/s crosses ahead (ruled out); every alteration to port is ruled out.
  EXPECT_FALSE(allows(b.of, ivp::Tier::rule, 0, 15));
  EXPECT_FALSE(allows(b.of, ivp::Tier::rule, 330, 25));
  EXPECT_FALSE(allows(b.of, ivp::Tier::rule, 330, 2));
}

TEST(ColregsObjective, GiveWayRuleNeverAllowsAnAlterationToPort) {
  // Measured from the encounter's reference course (here 20 deg), not the current heading.
  const Track os{{0, 0}, 0, 3};
  const ContactState s = contact_state(os, Track{{60, 60}, 270, 3});
  const cpa::CpaEngine e(os.pos, s.cn);
  for (Submode sub : {Submode::stern, Submode::bow}) {
    const ivp::Mask m = giveway_rule(kDomain, kCourses, s, sub, 20, 5, kCpaHorizon);
    for (int c : {300, 340, 10, 14}) {
      for (int v : {0, 5, 15, 25}) EXPECT_FALSE(m(c, v)) << c << " " << v;
    }
    for (int c : {15, 25, 90, 170}) {
      for (int v : {0, 5, 15, 25}) {
        const cpa::LineCrossing x = e.line_crossing(c, kDomain.speed.value(v));
        const bool ahead = x.bow() && x.time <= kCpaHorizon;
        EXPECT_EQ(m(c, v), sub == Submode::bow || !ahead) << c << " " << v;
      }
    }
  }
}

TEST(ColregsObjective, StandOnHoldsCourseAndSpeed) {
  // Contact on our port bow crossing; we hold 37 deg at 2.4 m/s (speed index 12).
  ModeClassifier modes(kDefaults);
  const Track os{{0, 0}, 37, 2.4};
  const Track cn{95 * geom::heading_vector(37 + 315), geom::angle360(37 + 315 + 180 - 45), 2};
  const ContactState s = contact_state(os, cn);
  modes.update(s);
  ASSERT_EQ(modes.mode(), Mode::standon);
  ASSERT_NE(modes.submode(), Submode::inextremis);
  const ModeObjective of = mode_objective(kDomain, kCourses, kDefaults, modes, s);
  ASSERT_EQ(of.status, ObjectiveStatus::ok);
  const ivp::Decision best = argmax(of);
  EXPECT_EQ(best.course_index, 37);
  EXPECT_EQ(best.speed_index, 12);
}

struct StandOnCell {
  const char* name;
  int course, speed_index;
  double value;
};

class ColregsStandOnGolden : public ::testing::TestWithParam<StandOnCell> {};

TEST_P(ColregsStandOnGolden, Cells) {
  const auto& c = GetParam();
  const ivp::Grid g = standon_objective(kDomain, 37, 2.4);
  EXPECT_NEAR(g(c.course, c.speed_index), c.value, 1e-9);
}

// Course part (100 at 37, 25 at +/-20, 0 at 217) is scaled to [0, 50]; speed part (0 at 0, 50 at
// 0.1, 100 at 2.4, 50 at 2.8, 0 at 5) to [0, 50]; the sum spans [0, 100] already.
INSTANTIATE_TEST_SUITE_P(
    Golden, ColregsStandOnGolden,
    ::testing::Values(StandOnCell{"Summit", 37, 12, 100},
                      StandOnCell{"Course20Off", 57, 12, 12.5 + 50},
                      StandOnCell{"Course20OffPort", 17, 12, 12.5 + 50},
                      StandOnCell{"Course10Off", 47, 12, 0.5 * 62.5 + 50},      // 100 - 75 * 10/20
                      StandOnCell{"Reciprocal", 217, 12, 50},
                      StandOnCell{"SpeedPlus04", 37, 14, 50 + 25},             // 2.8 m/s: 50
                      StandOnCell{"Stopped", 37, 0, 50},
                      StandOnCell{"Crawl", 37, 1, 50 + 0.5 * (50 + 50 * 0.1 / 2.3)},  // 0.2 m/s
                      StandOnCell{"Fast", 37, 20, 50 + 0.5 * 50 * (1 - 1.2 / 2.2)},  // 4.0 m/s
                      StandOnCell{"Flat out", 37, 25, 50}),
    [](const auto& tp) {
      std::string n = tp.param.name;
      std::erase(n, ' ');
      return n;
    });

TEST(ColregsStandOnGolden, StoppedVesselKeepsStopped) {
  // Stand-on speed 0: 100 at 0, 50 at 0.4, 0 at 5 (the 0.1 knot is left out).
  const ivp::Grid g = standon_objective(kDomain, 0, 0);
  EXPECT_NEAR(g(0, 0), 100, 1e-9);
  EXPECT_NEAR(g(0, 2), 50 + 25, 1e-9);
  EXPECT_EQ(argmax(g).speed_index, 0);
}

TEST(ColregsObjective, CpaModeGoldenCells) {
  // Stationary contact 60 m due north, ownship stopped. Course 90 at 5 m/s is square to the line of
  // sight (ROC 0): CPA = the current 60 m. Course 0 at any speed hits it -> 0. Course 10 at 5 m/s
  // passes 60 sin 10 = 10.42 m off (t = 60 cos 10 / 5 = 11.8 s < 120): 25 + 75 (10.42 - 10) / 65.
  const ContactState s = contact_state(Track{{0, 0}, 0, 0}, Track{{0, 60}, 0, 0});
  const ivp::Grid g = cpa_objective(kDomain, kCourses, s, 10, 75, kCpaHorizon);
  EXPECT_NEAR(g(90, 25), 25 + 75 * (60 - 10) / 65.0, 1e-9);  // range 60 kept: opening
  EXPECT_EQ(g(0, 25), 0);
  const double pass = 60 * std::sin(geom::deg_to_rad(10));
  EXPECT_NEAR(g(10, 25), 25 + 75 * (pass - 10) / 65, 1e-9);
  EXPECT_NEAR(g(10, 0), 25 + 75 * (60 - 10) / 65.0, 1e-9);  // stopped: the current range
}

TEST(ColregsObjective, OvertakingRulesOutTheWrongSideAndFollowing) {
  // Overtaking a slow contact dead ahead: from dead astern the pass is on its starboard side.
  const Track os{{0, 0}, 0, 3};
  const Built b = build(os, Track{{0, 60}, 0, 1});
  ASSERT_EQ(b.modes.mode(), Mode::overtaking);
  ASSERT_EQ(b.modes.submode(), Submode::starboard);
  ASSERT_EQ(b.of.status, ObjectiveStatus::ok);
  const cpa::CpaEngine e(os.pos, b.s.cn);
  ASSERT_TRUE(e.beam_passing(340, 5).port());
  EXPECT_FALSE(allows(b.of, ivp::Tier::rule, 340, 25));
  ASSERT_TRUE(e.beam_passing(20, 5).starboard());
  EXPECT_TRUE(allows(b.of, ivp::Tier::rule, 20, 25));
  // Following at the contact's speed never passes it: ruled out. Stopping is allowed.
  EXPECT_FALSE(allows(b.of, ivp::Tier::rule, 0, 5));
  EXPECT_TRUE(allows(b.of, ivp::Tier::rule, 0, 0));
  // With the waypoint's wish to keep going (stopping would also be safe), the pass is to starboard.
  const ivp::Decision best = ivp::solve(kDomain, {ivp::Objective{"avd", 100, b.of.values, b.of.constraints},
                                                  ivp::Objective{"wpt", 20, keep_going(0, 3)}});
  EXPECT_GT(geom::angle180(best.course), 0) << best.course << " at " << best.speed;
  EXPECT_GT(best.speed, 1);
}

TEST(ColregsObjective, TotalTurnBoundUnwindsInsteadOfGoingRound) {
  // Heading 270 after a 180 deg turn to starboard: going on to 031 (+121 the short way) would make
  // 301 in all; 200 (-70) unwinds to 110. Before any turn every course is within 180.
  const ivp::Mask m = within_total_turn(kDomain, 270, 180, 180);
  EXPECT_FALSE(m(31, 0));
  EXPECT_FALSE(m(0, 3));
  EXPECT_TRUE(m(270, 0));
  EXPECT_TRUE(m(200, 5));
  EXPECT_TRUE(m(95, 2));  // 175 to port the short way: nearly back to the reference
  EXPECT_FALSE(m(90, 2));  // dead astern counts as +180 (angle180's (-180, 180]): 360 in all
  EXPECT_TRUE(within_total_turn(kDomain, 90, 0, 180).all());
  EXPECT_TRUE(within_total_turn(kDomain, 270, 180, 360).all());
  // -90 turned (to port), bound 90: only courses that turn back to starboard, up to +180.
  const ivp::Mask port = within_total_turn(kDomain, 270, -90, 90);
  EXPECT_FALSE(port(269, 0));
  EXPECT_TRUE(port(0, 0));
  EXPECT_TRUE(port(90, 0));
}

TEST(ColregsObjective, TotalTurnBoundComesAfterTheMarginAndNotForStandOn) {
  // Give way to a crosser from starboard: the margin, then the total turn (both ample, the margin
  // dropped first), then the rule, then safety. The bound is off by default (360); 180 here.
  ColregsParams bounded = kDefaults;
  bounded.max_alteration = 180;
  ModeClassifier modes(kDefaults);
  modes.update(contact_state(Track{{0, 0}, 0, 2}, Track{80 * geom::heading_vector(45), 270, 2}));
  ASSERT_EQ(modes.mode(), Mode::giveway);
  // Not yet turned: no course can take the total turn beyond 180, so no bound is handed over.
  EXPECT_EQ(mode_objective(kDomain, kCourses, bounded, modes,
                           contact_state(Track{{0, 0}, 0, 2}, Track{80 * geom::heading_vector(45), 270, 2}))
                .constraints.size(),
            3u);
  // Turned 10 deg to starboard: the bound rules courses out and comes with the others.
  const ContactState s = contact_state(Track{{0, 0}, 10, 2}, Track{78 * geom::heading_vector(45), 270, 2});
  modes.update(s);
  ASSERT_EQ(modes.mode(), Mode::giveway);
  ASSERT_NEAR(modes.turned(), 10, 1e-9);
  const ModeObjective of = mode_objective(kDomain, kCourses, bounded, modes, s);
  ASSERT_EQ(of.constraints.size(), 4u);
  EXPECT_EQ(of.constraints[0].tier, ivp::Tier::ample);
  EXPECT_NE(of.constraints[0].what.find("CPA"), std::string::npos) << of.constraints[0].what;
  EXPECT_EQ(of.constraints[1].tier, ivp::Tier::ample);
  EXPECT_NE(of.constraints[1].what.find("total turn"), std::string::npos) << of.constraints[1].what;
  EXPECT_EQ(of.constraints[2].tier, ivp::Tier::rule);
  EXPECT_EQ(of.constraints[3].tier, ivp::Tier::safety);
  // Off at 360, the default.
  EXPECT_EQ(mode_objective(kDomain, kCourses, kDefaults, modes, s).constraints.size(), 3u);
  // Standing on: course and speed kept, no constraint at all.
  ModeClassifier standon(kDefaults);
  const ContactState p = contact_state(Track{{0, 0}, 0, 2}, Track{95 * geom::heading_vector(315), 90, 2});
  standon.update(p);
  ASSERT_EQ(standon.mode(), Mode::standon);
  EXPECT_TRUE(mode_objective(kDomain, kCourses, kDefaults, standon, p).constraints.empty());
}

TEST(ColregsObjective, NoSafeOptionIsAnError) {
  // A contact 12 m ahead closing at 20 m/s: within 0.6 s it is on us, and at <= 5 m/s we cannot
  // open 10 m in time on any course.
  const Built b = build(Track{{0, 0}, 0, 2}, Track{{0, 12}, 180, 20});
  EXPECT_EQ(b.of.status, ObjectiveStatus::no_safe_option);
  EXPECT_EQ(b.of.values.size(), 0);
  EXPECT_NE(b.of.reason.find("no safe option"), std::string::npos) << b.of.reason;

  AvdColregs avd(kDefaults);
  const StepResult r = avd.step(kDomain, Track{{0, 0}, 0, 2}, Track{{0, 12}, 180, 20}, 0);
  EXPECT_EQ(r.outcome, StepOutcome::no_safe_option);
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(r.values.size(), 0);
}

TEST(ColregsObjective, RuleShapeRelaxedToCpaWhenItLeavesNothing) {
  // Forced head-on with the contact 30 m abeam to port on a parallel course (2.13 vs our 2 m/s):
  // we are on its beam, on its starboard side, so every moving candidate "passes" it starboard to
  // starboard and head-on rules them all out. Plain CPA still has safe options (turn away east).
  ModeClassifier modes(kDefaults);
  modes.set(Mode::headon);
  const ContactState s = contact_state(Track{{0, 0}, 0, 2}, Track{{-30, 0}, 0, 2.13});
  const ivp::Mask rule = headon_rule(kDomain, kCourses, s, 0, 5, kDefaults.time_on_leg);
  ASSERT_FALSE(rule.any());
  const ModeObjective of = mode_objective(kDomain, kCourses, kDefaults, modes, s);
  EXPECT_EQ(of.status, ObjectiveStatus::relaxed_to_cpa);
  EXPECT_NEAR(of.values.maxCoeff(), 100, 1e-9);
  // The solver drops the rule (and the ample margin) and keeps the safety constraint.
  const ivp::Decision best = argmax(of);
  EXPECT_GE(cpa::CpaEngine(s.os.pos, s.cn).cpa_distance(best.course, best.speed, kCpaHorizon), 10);
  ASSERT_EQ(best.relaxed.size(), 2u);
  EXPECT_NE(best.relaxed[1].find("head-on"), std::string::npos) << best.relaxed[1];
}

TEST(ColregsObjective, ModeNoneGivesNoObjective) {
  const ModeClassifier modes(kDefaults);  // never updated: none
  const ContactState s = contact_state(Track{{0, 0}, 0, 2}, Track{{0, 50}, 180, 2});
  const ModeObjective of = mode_objective(kDomain, kCourses, kDefaults, modes, s);
  EXPECT_EQ(of.status, ObjectiveStatus::no_mode);
  EXPECT_EQ(of.values.size(), 0);
}

TEST(ColregsObjective, CourseTableMustMatchDomain) {
  const ContactState s = contact_state(Track{{0, 0}, 0, 2}, Track{{0, 50}, 180, 2});
  const cpa::CourseTable coarse(ivp::Axis{0, 350, 36});
  EXPECT_THROW((void)cpa_objective(kDomain, coarse, s, 10, 75, 120), std::invalid_argument);
}

TEST(ColregsAvdColregs, PwtIsRelevanceTimesPwt) {
  AvdColregs avd(kDefaults);
  // Head-on at 95 m: mid-way between inner 90 and outer 100, linear grade: relevance 0.5.
  const StepResult r = avd.step(kDomain, Track{{0, 0}, 0, 2}, Track{{0, 95}, 180, 2}, 0);
  EXPECT_EQ(r.outcome, StepOutcome::objective);
  EXPECT_EQ(r.mode, Mode::headon);
  EXPECT_NEAR(r.relevance, 0.5, 1e-12);
  EXPECT_NEAR(r.pwt, 50, 1e-9);
  EXPECT_EQ(r.values.rows(), kDomain.course.n);
  EXPECT_EQ(r.values.cols(), kDomain.speed.n);
  EXPECT_GE(r.values.minCoeff(), 0);
  EXPECT_LE(r.values.maxCoeff(), 100);
}

TEST(ColregsAvdColregs, BeyondOuterHasNoObjectiveButKeepsTheMode) {
  AvdColregs avd(kDefaults);
  const StepResult r = avd.step(kDomain, Track{{0, 0}, 0, 2}, Track{{0, 105}, 180, 2}, 0);
  EXPECT_EQ(r.outcome, StepOutcome::no_objective);
  EXPECT_EQ(r.mode, Mode::headon);  // head-on is entered below 2 x outer
  EXPECT_EQ(r.relevance, 0);
  EXPECT_EQ(r.values.size(), 0);
}

TEST(ColregsAvdColregs, CompletesAndStaysComplete) {
  AvdColregs avd(kDefaults);
  EXPECT_EQ(avd.step(kDomain, Track{{0, 0}, 0, 2}, Track{{0, 109}, 0, 2}, 0).outcome, StepOutcome::no_objective);
  const StepResult done = avd.step(kDomain, Track{{0, 0}, 0, 2}, Track{{0, 110.5}, 0, 2}, 1);
  EXPECT_EQ(done.outcome, StepOutcome::completed);
  EXPECT_TRUE(avd.completed());
  EXPECT_EQ(avd.step(kDomain, Track{{0, 0}, 0, 2}, Track{{0, 20}, 180, 2}, 2).outcome, StepOutcome::completed);
}

// A contact on the port bow (crossing, ownship stand-on) when ownship is heading `h`: beyond
// pwt_outer_dist (mode none) before step 4, at 95 m (stand-on) from step 4, when the heading
// history spans the 4 s a turn rate needs.
Track port_crosser_for(double h, int k) {
  return Track{(k < 4 ? 105 : 95) * geom::heading_vector(h - 45), geom::angle360(h + 90), 2};
}

TEST(ColregsAvdColregs, StandOnMidTurnKeepsTheCourseBeingTurnedTo) {
  // Ownship swinging to port at 5 deg/s towards a steered 20 deg: stand-on begins at heading 40,
  // keeps 20 (where the turn goes), not 40.
  AvdColregs avd(kDefaults);
  StepResult r;
  for (int k = 0; k <= 4; ++k) {
    const double h = 60 - 5 * k;
    r = avd.step(kDomain, Track{{0, 0}, h, 2}, port_crosser_for(h, k), k, Steering{20, 2});
  }
  ASSERT_EQ(r.mode, Mode::standon);
  EXPECT_DOUBLE_EQ(avd.classifier().standon_heading(), 20);
}

TEST(ColregsAvdColregs, StandOnOnASteadyHeadingKeepsTheHeading) {
  // On a steady 40 deg, a new decision (342 deg, e.g. the first iteration of some objective) is
  // not a course ownship is on: stand-on keeps 40. Turning away from the decision: the same.
  for (const double rate : {0.0, 5.0}) {
    AvdColregs avd(kDefaults);
    StepResult r;
    for (int k = 0; k <= 4; ++k) {
      const double h = 20 + rate * k;
      r = avd.step(kDomain, Track{{0, 0}, h, 2}, port_crosser_for(h, k), k, Steering{342, 2.2});
    }
    ASSERT_EQ(r.mode, Mode::standon) << rate;
    EXPECT_DOUBLE_EQ(avd.classifier().standon_heading(), 20 + 4 * rate) << rate;
    EXPECT_DOUBLE_EQ(avd.classifier().standon_speed(), 2) << rate;
  }
}

TEST(ColregsAvdColregs, ZeroPwtContributesNothing) {
  ColregsParams p;
  p.pwt = 0;
  AvdColregs avd(p);
  EXPECT_EQ(avd.step(kDomain, Track{{0, 0}, 0, 2}, Track{{0, 50}, 180, 2}, 0).outcome, StepOutcome::no_objective);
}

}  // namespace
}  // namespace forehand::colregs
