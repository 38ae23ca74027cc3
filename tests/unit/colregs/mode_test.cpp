#include "colregs/mode.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "colregs/contact_state.hpp"

namespace forehand::colregs {
namespace {

using cpa::Track;

// Ownship at the origin on os_heading; the contact `range` m away on relative bearing os_cn (deg off
// our bow), heading so that we lie on relative bearing cn_os off its bow:
// cn_heading = os_heading + os_cn + 180 - cn_os.
ContactState place(double os_cn, double cn_os, double range, double os_speed, double cn_speed,
                   double os_heading = 0) {
  const Track os{{0, 0}, os_heading, os_speed};
  const geom::Vec2 pos = range * geom::heading_vector(os_heading + os_cn);
  return contact_state(os, Track{pos, geom::angle360(os_heading + os_cn + 180 - cn_os), cn_speed});
}

// Defaults: pwt_outer_dist 100, min_util 10, max_util 75; head-on entry below 2 x 100 = 200 m.
const ColregsParams kDefaults{};

struct ModeCase {
  const char* name;
  double os_cn, cn_os, range, os_speed, cn_speed;
  Mode mode;
  std::optional<Submode> submode;  // nullopt: not checked
};

class ColregsModeEntry : public ::testing::TestWithParam<ModeCase> {};

TEST_P(ColregsModeEntry, FromNone) {
  const auto& c = GetParam();
  ModeClassifier m(kDefaults);
  m.update(place(c.os_cn, c.cn_os, c.range, c.os_speed, c.cn_speed));
  EXPECT_EQ(to_string(m.mode()), to_string(c.mode));
  if (c.submode) {
    EXPECT_EQ(to_string(m.submode()), to_string(*c.submode));
  }
}

// Reasoning for the "outside" cases, checks in order Overtaking, HeadOn, StandOnOT, GiveWay, StandOn,
// CPA, each noted only where it could have fired.
INSTANTIATE_TEST_SUITE_P(
    HeadOn, ColregsModeEntry,
    ::testing::Values(
        ModeCase{"DeadAhead", 0, 0, 150, 2, 2, Mode::headon, Submode::none},
        ModeCase{"OsBearingInside", 11.9, 0, 150, 2, 2, Mode::headon, Submode::none},
        ModeCase{"OsBearingOutside", 12.1, 0, 150, 2, 2, Mode::none, std::nullopt},  // and > outer: none
        ModeCase{"OsBearingPortInside", 348.1, 0, 150, 2, 2, Mode::headon, std::nullopt},
        ModeCase{"OsBearingPortOutside", 347.9, 0, 150, 2, 2, Mode::none, std::nullopt},
        ModeCase{"CnBearingInside", 0, 11.9, 150, 2, 2, Mode::headon, std::nullopt},
        ModeCase{"CnBearingOutside", 0, 12.1, 150, 2, 2, Mode::none, std::nullopt},
        ModeCase{"CnBearingPortInside", 0, 348.1, 150, 2, 2, Mode::headon, std::nullopt},
        ModeCase{"CnBearingPortOutside", 0, 347.9, 150, 2, 2, Mode::none, std::nullopt},
        ModeCase{"RangeInside", 0, 0, 199.9, 2, 2, Mode::headon, std::nullopt},
        ModeCase{"RangeAtTwiceOuter", 0, 0, 200, 2, 2, Mode::none, std::nullopt},
        // Close in, just outside the bearing test: falls through to the catch-all.
        ModeCase{"OutsideButClose", 12.1, 0, 50, 2, 2, Mode::cpa, Submode::none}),
    [](const auto& tp) { return std::string(tp.param.name); });

// Give-way: the contact at 45 on our bow heading 270 at our speed is a collision course.
INSTANTIATE_TEST_SUITE_P(
    GiveWay, ColregsModeEntry,
    ::testing::Values(
        ModeCase{"Crossing", 45, 315, 80, 2, 2, Mode::giveway, Submode::stern},
        ModeCase{"CnOsInside", 45, 247.6, 80, 2, 2, Mode::giveway, std::nullopt},
        // cn_os 247.4 is abaft the contact's beam: Overtaking could enter, but the contact (2 m/s)
        // outruns our 2 cos 22.4 along its heading, so we never pass it. Catch-all.
        ModeCase{"CnOsOutside", 45, 247.4, 80, 2, 2, Mode::cpa, std::nullopt},
        ModeCase{"OsCnInside", 112.4, 315, 80, 2, 2, Mode::giveway, std::nullopt},
        // os_cn 112.6 is abaft our beam: StandOnOT could enter, but it never passes our beam.
        ModeCase{"OsCnOutside", 112.6, 315, 80, 2, 2, Mode::cpa, std::nullopt},
        ModeCase{"RangeInside", 45, 315, 99.9, 2, 2, Mode::giveway, std::nullopt},
        ModeCase{"RangeBeyondOuter", 45, 315, 100.1, 2, 2, Mode::none, std::nullopt}),
    [](const auto& tp) { return std::string(tp.param.name); });

// Stand-on: the mirror image, the contact at 315 heading 090.
INSTANTIATE_TEST_SUITE_P(
    StandOn, ColregsModeEntry,
    ::testing::Values(
        ModeCase{"Crossing", 315, 45, 80, 2, 2, Mode::standon, std::nullopt},
        ModeCase{"OsCnInside", 247.6, 45, 80, 2, 2, Mode::standon, std::nullopt},
        // os_cn 247.4: StandOnOT's sector, but the contact does not pass our beam.
        ModeCase{"OsCnOutside", 247.4, 45, 80, 2, 2, Mode::cpa, std::nullopt},
        ModeCase{"CnOsInside", 315, 112.4, 80, 2, 2, Mode::standon, std::nullopt},
        // cn_os 112.6: Overtaking's sector, but we do not pass the contact's beam.
        ModeCase{"CnOsOutside", 315, 112.6, 80, 2, 2, Mode::cpa, std::nullopt},
        // Range 70 <= max_util 75 and our CPA (a collision course: 0) <= min_util 10.
        ModeCase{"InExtremis", 315, 45, 70, 2, 2, Mode::standon, Submode::inextremis}),
    [](const auto& tp) { return std::string(tp.param.name); });

// Overtaking: same heading, we make 3 m/s, the contact 1 m/s; cn_os = os_cn + 180.
INSTANTIATE_TEST_SUITE_P(
    Overtaking, ColregsModeEntry,
    ::testing::Values(
        // Bearing 0 is starboard only, so the contact is "to starboard": pass its port side.
        // From dead astern the pass is on the contact's starboard side (Forehand's choice).
        ModeCase{"DeadAstern", 0, 180, 80, 3, 1, Mode::overtaking, Submode::starboard},
        ModeCase{"ContactOnOurStarboardBow", 15, 195, 80, 3, 1, Mode::overtaking, Submode::port},
        ModeCase{"SectorInside", 292.6, 112.6, 80, 3, 1, Mode::overtaking, Submode::starboard},
        // 112.4: StandOn's bearings hold, but on parallel tracks the contact never crosses our line.
        ModeCase{"SectorOutside", 292.4, 112.4, 80, 3, 1, Mode::cpa, std::nullopt},
        ModeCase{"OtherSectorInside", 67.4, 247.4, 80, 3, 1, Mode::overtaking, Submode::port},
        // 247.6 is forward of the contact's beam: a crossing, and we are the give-way vessel.
        ModeCase{"OtherSectorOutside", 67.6, 247.6, 80, 3, 1, Mode::giveway, std::nullopt},
        ModeCase{"NotFaster", 0, 180, 80, 1, 1, Mode::cpa, std::nullopt},
        ModeCase{"RangeAtOuter", 0, 180, 100, 3, 1, Mode::cpa, std::nullopt}),
    [](const auto& tp) { return std::string(tp.param.name); });

// Being overtaken: same heading, we make 1 m/s, the contact 3 m/s from astern.
INSTANTIATE_TEST_SUITE_P(
    BeingOvertaken, ColregsModeEntry,
    ::testing::Values(
        // 180 is port too; at 95 m, beyond standon_act_range (87.5 m), not yet in extremis.
        ModeCase{"DeadAstern", 180, 0, 95, 1, 3, Mode::standon_ot, Submode::port},
        // Abeam distance 60 sin 112.6 = 55.4 m: our CPA <= max_util 75.
        ModeCase{"SectorInside", 112.6, 292.6, 60, 1, 3, Mode::standon_ot, Submode::starboard},
        // 112.4 is forward of our beam, and we lie on its port side: a crossing, we give way.
        ModeCase{"SectorOutside", 112.4, 292.4, 60, 1, 3, Mode::giveway, std::nullopt},
        ModeCase{"OtherSectorInside", 247.4, 67.4, 60, 1, 3, Mode::standon_ot, Submode::port},
        ModeCase{"OtherSectorOutside", 247.6, 67.6, 60, 1, 3, Mode::cpa, std::nullopt},
        // Range 50 <= 75 and CPA 0 <= 10.
        ModeCase{"InExtremis", 180, 0, 50, 1, 3, Mode::standon_ot, Submode::inextremis},
        ModeCase{"NotFaster", 180, 0, 80, 1, 1, Mode::cpa, std::nullopt}),
    [](const auto& tp) { return std::string(tp.param.name); });

TEST(ColregsModeEntry, CrossingNeedsRangeBelowOuter) {
  // 3-4-5 triangles put the contact exactly pwt_outer_dist = 100 m away. Give-way and stand-on need
  // range < outer; the catch-all takes range <= outer.
  struct Exact {
    Track cn;
    Mode inside;
  };
  for (const auto& [cn, inside] : {Exact{Track{{60, 80}, 270, 2}, Mode::giveway},    // os_cn 36.9, cn_os 306.9
                                   Exact{Track{{-60, 80}, 90, 2}, Mode::standon}}) {  // os_cn 323.1, cn_os 53.1
    ModeClassifier at(kDefaults);
    at.update(contact_state(Track{{0, 0}, 0, 2}, cn));
    EXPECT_EQ(at.mode(), Mode::cpa);
    ModeClassifier in(kDefaults);
    in.update(contact_state(Track{{0, 0}, 0, 2}, Track{cn.pos * 0.999, cn.heading, cn.speed}));
    EXPECT_EQ(to_string(in.mode()), to_string(inside));
  }
}

TEST(ColregsModeEntry, BeingOvertakenNeedsCpaWithinMaxUtil) {
  // The contact 40 m astern making 3 vs our 1, x m to starboard: it passes our beam x m off
  // (t = 40/2 = 20 s, within 120), so our CPA is x. max_util_cpa_dist = 75.
  for (const auto& [x, expected] : std::vector<std::pair<double, Mode>>{{74.9, Mode::standon_ot}, {75.1, Mode::cpa}}) {
    ModeClassifier m(kDefaults);
    const ContactState s = contact_state(Track{{0, 0}, 0, 1}, Track{{x, -40}, 0, 3});
    ASSERT_NEAR(s.os_cpa_dist, x, 1e-9);
    m.update(s);
    EXPECT_EQ(to_string(m.mode()), to_string(expected)) << "x = " << x;
  }
}

TEST(ColregsModeSticky, HeadOnHeldBeyondEntryBearings) {
  ModeClassifier m(kDefaults);
  m.update(place(0, 0, 150, 2, 2));
  ASSERT_EQ(m.mode(), Mode::headon);
  // 15 deg off our bow would not enter head-on, but none of the release tests fires: we are on the
  // contact's port bow (cn_os 345), still closing, and not aft of it.
  m.update(place(15, 345, 140, 2, 2));
  EXPECT_EQ(m.mode(), Mode::headon);
  ModeClassifier fresh(kDefaults);
  fresh.update(place(15, 345, 140, 2, 2));
  EXPECT_EQ(fresh.mode(), Mode::none);
}

struct ReleaseCase {
  const char* name;
  double os_cn, cn_os;
  bool released;
};

class ColregsHeadOnStarboardRelease : public ::testing::TestWithParam<ReleaseCase> {};

TEST_P(ColregsHeadOnStarboardRelease, Thresholds) {
  const auto& c = GetParam();
  ModeClassifier m(kDefaults);
  m.update(place(0, 0, 150, 2, 2));
  ASSERT_EQ(m.mode(), Mode::headon);
  m.update(place(c.os_cn, c.cn_os, 140, 2, 2));
  EXPECT_EQ(m.mode(), c.released ? Mode::none : Mode::headon);
}

// Each vessel to the other's starboard: extras e_os = os_cn - 12, e_cn = cn_os - 12; release when
// either exceeds 5 or their sum exceeds 7.5.
INSTANTIATE_TEST_SUITE_P(
    Golden, ColregsHeadOnStarboardRelease,
    ::testing::Values(ReleaseCase{"OsExtraInside", 16.9, 2, false},   // 4.9, -10
                      ReleaseCase{"OsExtraOutside", 17.1, 2, true},   // 5.1
                      ReleaseCase{"CnExtraInside", 2, 16.9, false},
                      ReleaseCase{"CnExtraOutside", 2, 17.1, true},
                      ReleaseCase{"SumInside", 16, 15.4, false},      // 4 + 3.4 = 7.4
                      ReleaseCase{"SumOutside", 16, 15.6, true}),     // 4 + 3.6 = 7.6
    [](const auto& tp) { return std::string(tp.param.name); });

TEST(ColregsModeSticky, HeadOnReleasedWhenOwnshipAftOfContact) {
  ModeClassifier m(kDefaults);
  m.update(place(0, 0, 150, 2, 2));
  ASSERT_EQ(m.mode(), Mode::headon);
  m.update(place(0, 180, 150, 2, 2));  // now following it: cn_os 180 is aft
  EXPECT_EQ(m.mode(), Mode::none);     // and beyond outer, so no catch-all
}

TEST(ColregsModeSticky, HeadOnReleasedWhenOpening) {
  ModeClassifier m(kDefaults);
  m.update(place(0, 0, 50, 2, 2));
  ASSERT_EQ(m.mode(), Mode::headon);
  // We turned round (os heading 180, 3 m/s) and outrun it (1 m/s, still heading at us): the range
  // opens at 2 m/s while we are still fore of it (cn_os 0).
  m.update(contact_state(Track{{0, 0}, 180, 3}, Track{{0, 50}, 180, 1}));
  EXPECT_EQ(m.mode(), Mode::cpa);  // released; within outer the catch-all applies
}

TEST(ColregsModeSticky, GiveWayHeldThenReleasedToCpa) {
  ModeClassifier m(kDefaults);
  m.update(place(45, 315, 80, 2, 2));
  ASSERT_EQ(m.mode(), Mode::giveway);
  // We turned to starboard: the contact is now at 100 off our bow (fails nothing: entry is not
  // re-tested), still closing, and we are still on its port side.
  m.update(place(100, 315, 70, 2, 2));
  EXPECT_EQ(m.mode(), Mode::giveway);
  // Now we are on its starboard side (cn_os 30): released to cpa.
  m.update(place(100, 30, 60, 2, 2));
  EXPECT_EQ(m.mode(), Mode::cpa);
}

TEST(ColregsModeSticky, GiveWayReleasedWhenOpening) {
  ModeClassifier m(kDefaults);
  m.update(place(45, 315, 80, 2, 2));
  ASSERT_EQ(m.mode(), Mode::giveway);
  // Same bearings but we now head away from it (heading 225 turns the contact astern: os_cn 180).
  m.update(contact_state(Track{{0, 0}, 225, 2}, Track{80 * geom::heading_vector(45), 270, 2}));
  EXPECT_LT(contact_state(Track{{0, 0}, 225, 2}, Track{80 * geom::heading_vector(45), 270, 2}).rate_of_closure, 0);
  EXPECT_EQ(m.mode(), Mode::cpa);
}

TEST(ColregsModeSticky, StandOnKeptWhenEntryFailsAndRecordsCourse) {
  ModeClassifier m(kDefaults);
  m.update(place(315, 45, 95, 2.4, 2, 37));  // beyond standon_act_range (87.5 m): standing on
  ASSERT_EQ(m.mode(), Mode::standon);
  EXPECT_DOUBLE_EQ(m.standon_heading(), 37);
  EXPECT_DOUBLE_EQ(m.standon_speed(), 2.4);
  // The contact's aspect changes so the entry test fails (cn_os 120 > 112.5), but it has not crossed
  // our bow and we are still closing: stand-on is kept and the recorded course is not overwritten.
  m.update(place(300, 120, 92, 2.0, 2, 40));
  EXPECT_EQ(m.mode(), Mode::standon);
  EXPECT_DOUBLE_EQ(m.standon_heading(), 37);
  EXPECT_DOUBLE_EQ(m.standon_speed(), 2.4);
}

TEST(ColregsModeSticky, StandOnKeepsTheSteeredCourseWhenGiven) {
  // Entering stand-on while ownship swings from 37 to the course it was ordered (20 deg, 2.0 m/s):
  // it keeps the ordered course, not the heading it was passing through.
  ModeClassifier m(kDefaults);
  m.update(place(315, 45, 95, 1.8, 2, 37), std::nullopt, Steering{20, 2.0});
  ASSERT_EQ(m.mode(), Mode::standon);
  EXPECT_DOUBLE_EQ(m.standon_heading(), 20);
  EXPECT_DOUBLE_EQ(m.standon_speed(), 2.0);
  // Once recorded, later steering does not move it.
  m.update(place(315, 45, 92, 2.0, 2, 25), std::nullopt, Steering{350, 1.0});
  EXPECT_DOUBLE_EQ(m.standon_heading(), 20);
  EXPECT_DOUBLE_EQ(m.standon_speed(), 2.0);
}

TEST(ColregsModeSticky, StandOnReleasedWhenContactCrossesOurBow) {
  ModeClassifier m(kDefaults);
  m.update(place(315, 45, 80, 2, 2));
  ASSERT_EQ(m.mode(), Mode::standon);
  EXPECT_FALSE(m.cn_crossed_os_port_star());
  // It crossed ahead to our starboard side (os_cn 60) and is heading away east: opening.
  m.update(place(60, 200, 60, 2, 2));
  EXPECT_TRUE(m.cn_crossed_os_port_star());
  EXPECT_NE(m.mode(), Mode::standon);
}

TEST(ColregsModeSticky, StandOnInExtremisIsKept) {
  ModeClassifier m(kDefaults);
  m.update(place(315, 45, 70, 2, 2));
  ASSERT_EQ(m.submode(), Submode::inextremis);
  // We slowed to 1 m/s: the predicted CPA is now about 20 m > min_util; V19 would drop back to
  // standing on (and so head back into danger).
  const ContactState s = place(315, 45, 65, 1, 2);
  ASSERT_GT(s.os_cpa_dist, kDefaults.min_util_cpa_dist);
  m.update(s);
  EXPECT_EQ(m.mode(), Mode::standon);
  EXPECT_EQ(m.submode(), Submode::inextremis);
}

TEST(ColregsModeSticky, StandOnInExtremisReleasedWhenTheCpaIsClear) {
  ModeClassifier m(kDefaults);
  m.update(place(315, 45, 70, 2, 2));
  ASSERT_EQ(m.submode(), Submode::inextremis);
  // Turned away east: the contact, still closing slowly on our port quarter, now has a CPA beyond
  // max_util (75 m): the danger is past, and ownship only keeps clear (cpa), never resumes
  // standing on into it.
  const ContactState s = contact_state(Track{{0, 0}, 90, 2}, Track{{-80, 20}, 80, 2.2});
  ASSERT_GE(s.os_cpa_dist, kDefaults.max_util_cpa_dist);
  ASSERT_GT(s.rate_of_closure, 0);
  m.update(s);
  EXPECT_EQ(m.mode(), Mode::cpa);
}

TEST(ColregsModeSticky, StandOnMayActFromHalfwayBetweenMaxUtilAndOuter) {
  // Defaults: max_util 75, outer 100: the stand-on vessel may act from 87.5 m (V19: 75 m).
  EXPECT_DOUBLE_EQ(kDefaults.standon_act_range(), 87.5);
  ModeClassifier m(kDefaults);
  m.update(place(315, 45, 90, 2, 2));
  ASSERT_EQ(m.mode(), Mode::standon);
  EXPECT_NE(m.submode(), Submode::inextremis);
  m.update(place(315, 45, 86, 2, 2));
  EXPECT_EQ(m.submode(), Submode::inextremis);
}

TEST(ColregsModeSticky, ReferenceCourseIsOwnshipsAtEngagement) {
  ModeClassifier m(kDefaults);
  EXPECT_FALSE(m.has_ref());
  m.update(place(60, 300, 150, 2, 2, 30));  // out of range: none
  EXPECT_FALSE(m.has_ref());
  m.update(place(60, 300, 90, 2.5, 2, 30));
  ASSERT_EQ(m.mode(), Mode::giveway);
  EXPECT_DOUBLE_EQ(m.ref_heading(), 30);
  EXPECT_DOUBLE_EQ(m.ref_speed(), 2.5);
  m.update(place(20, 300, 80, 2, 2, 70));  // ownship has turned to 70: the reference stays 30
  EXPECT_DOUBLE_EQ(m.ref_heading(), 30);
}

TEST(ColregsModeSticky, TurnedIsUnwrappedFromTheReference) {
  ModeClassifier m(kDefaults);
  m.update(place(60, 300, 150, 2, 2, 30));  // out of range: no reference, nothing counted
  EXPECT_DOUBLE_EQ(m.turned(), 0);
  m.update(place(60, 300, 90, 2, 2, 30));  // engaged at 30
  ASSERT_TRUE(m.has_ref());
  EXPECT_DOUBLE_EQ(m.turned(), 0);
  // Round to starboard in 80 deg steps: 110, 190, 270, 350, 70 (a full circle and 40 deg more).
  for (const double h : {110.0, 190.0, 270.0, 350.0, 70.0}) m.update(place(60, 300, 90, 2, 2, h));
  EXPECT_NEAR(m.turned(), 400, 1e-9);
  m.update(place(60, 300, 90, 2, 2, 340));  // back 90 to port
  EXPECT_NEAR(m.turned(), 310, 1e-9);
}

TEST(ColregsModeSticky, OvertakingKeptWhenOwnshipFallsBackAbaft) {
  ModeClassifier m(kDefaults);
  m.update(place(0, 180, 80, 3, 1));
  ASSERT_EQ(m.mode(), Mode::overtaking);
  // Ownship slowed below the contact's speed: the range opens, but ownship is still astern of
  // the contact's beam and still the overtaking vessel (Rule 13(d)).
  const ContactState s = place(0, 180, 82, 0.5, 1);
  ASSERT_LT(s.rate_of_closure, 0);
  m.update(s);
  EXPECT_EQ(m.mode(), Mode::overtaking);
}

TEST(ColregsModeSticky, OvertakingReleasedToCpaWhenDrawnAhead) {
  ModeClassifier m(kDefaults);
  m.update(place(0, 180, 80, 3, 1));
  ASSERT_EQ(m.mode(), Mode::overtaking);
  // Now 20 deg off the contact's bow (cn_os 20 < 22.5), still closing? No: we are ahead and
  // faster, so the range opens and the ROC test resets first; either way not overtaking.
  m.update(place(200, 20, 60, 3, 1));
  EXPECT_EQ(m.mode(), Mode::cpa);
}

TEST(ColregsModeSticky, OvertakingDrawnAheadWhileClosingIsCpa) {
  ModeClassifier m(kDefaults);
  m.update(place(0, 180, 80, 3, 1));
  ASSERT_EQ(m.mode(), Mode::overtaking);
  // We slowed to 1.2 m/s and lie 20 deg off its bow (cn_os 20 < 22.5), still closing: the
  // release to cpa itself fires.
  const ContactState s = place(110, 20, 60, 1.2, 1);
  ASSERT_GT(s.rate_of_closure, 0);
  m.update(s);
  EXPECT_EQ(m.mode(), Mode::cpa);
}

TEST(ColregsModeSticky, OvertakingSideHasAThrashBuffer) {
  ModeClassifier m(kDefaults);
  m.update(place(15, 195, 80, 3, 1));
  ASSERT_EQ(m.submode(), Submode::port);  // contact to starboard: pass its port side
  m.update(place(357, 177, 75, 3, 1));    // just to port, inside the 5 deg buffer
  EXPECT_EQ(m.submode(), Submode::port);
  m.update(place(350, 170, 70, 3, 1));    // clearly to port
  EXPECT_EQ(m.submode(), Submode::starboard);
  m.update(place(10, 190, 65, 3, 1));     // starboard only flips back within 5 deg of the bow
  EXPECT_EQ(m.submode(), Submode::starboard);
  m.update(place(3, 183, 60, 3, 1));
  EXPECT_EQ(m.submode(), Submode::port);
  EXPECT_EQ(m.mode(), Mode::overtaking);
}

TEST(ColregsModeSticky, BeingOvertakenReleasedWhenOpening) {
  ModeClassifier m(kDefaults);
  m.update(place(180, 0, 80, 1, 3));
  ASSERT_EQ(m.mode(), Mode::standon_ot);
  m.update(place(180, 0, 80, 3, 1));  // now we outrun it
  EXPECT_EQ(m.mode(), Mode::cpa);
}

TEST(ColregsModeSticky, OutOfRangeResetsEveryMode) {
  ModeClassifier m(kDefaults);
  m.update(place(45, 315, 80, 2, 2));
  ASSERT_EQ(m.mode(), Mode::giveway);
  m.update(place(45, 315, 120, 2, 2));
  EXPECT_EQ(m.mode(), Mode::none);
}

TEST(ColregsModeSticky, SetForcesMode) {
  ModeClassifier m(kDefaults);
  m.set(Mode::giveway, Submode::bow);
  EXPECT_EQ(m.mode(), Mode::giveway);
  EXPECT_EQ(m.submode(), Submode::bow);
}

TEST(ColregsModeParams, ConstructorValidates) {
  ColregsParams p;
  p.pwt_inner_dist = 200;  // > outer
  EXPECT_THROW(ModeClassifier{p}, std::invalid_argument);
}

TEST(ColregsModeNames, ToString) {
  EXPECT_EQ(to_string(Mode::standon_ot), "standon_ot");
  EXPECT_EQ(to_string(Mode::headon), "headon");
  EXPECT_EQ(to_string(Submode::unsure_bow), "unsure_bow");
  EXPECT_EQ(to_string(Submode::inextremis), "inextremis");
}

struct SideCase {
  double rel;
  bool star, port, fore, aft;
};

class ColregsSides : public ::testing::TestWithParam<SideCase> {};

TEST_P(ColregsSides, SpecConventions) {
  const auto& c = GetParam();
  EXPECT_EQ(is_starboard(c.rel), c.star);
  EXPECT_EQ(is_port(c.rel), c.port);
  EXPECT_EQ(is_fore(c.rel), c.fore);
  EXPECT_EQ(is_aft(c.rel), c.aft);
}

// 180 is both port and starboard, 90 and 270 both fore and aft, 0 starboard only.
INSTANTIATE_TEST_SUITE_P(Golden, ColregsSides,
                         ::testing::Values(SideCase{0, true, false, true, false}, SideCase{45, true, false, true, false},
                                           SideCase{90, true, false, true, true}, SideCase{135, true, false, false, true},
                                           SideCase{180, true, true, false, true}, SideCase{225, false, true, false, true},
                                           SideCase{270, false, true, true, true}, SideCase{315, false, true, true, false},
                                           SideCase{359.9, false, true, true, false}));

TEST(ColregsContactState, DerivedQuantities) {
  // The crossing collision course: contact 100 m east and north of us heading west, both at 2.
  const ContactState s = contact_state(Track{{0, 0}, 0, 2}, Track{{100, 100}, 270, 2});
  EXPECT_NEAR(s.range, std::sqrt(20000.0), 1e-9);
  EXPECT_NEAR(s.os_cn_rel_bng, 45, 1e-9);
  EXPECT_NEAR(s.cn_os_rel_bng, 315, 1e-9);  // bearing cn->os 225, minus its heading 270
  EXPECT_TRUE(s.cn_star_of_os);
  EXPECT_TRUE(s.cn_fore_of_os);
  EXPECT_TRUE(s.os_port_of_cn);
  EXPECT_TRUE(s.os_fore_of_cn);
  EXPECT_NEAR(s.rate_of_closure, 2 * std::sqrt(2.0), 1e-9);
  EXPECT_TRUE(s.closing());
  EXPECT_NEAR(s.os_cpa_dist, 0, 1e-6);
  EXPECT_TRUE(s.os_crosses_cn.crosses);
  EXPECT_TRUE(s.cn_crosses_os.crosses);
  // Relative to it we move (2, 2): we reach its beam at t = 50 with lateral offset 0 (collision).
  EXPECT_TRUE(s.os_passes_cn.passes);
  EXPECT_NEAR(s.os_passes_cn.lateral, 0, 1e-9);
  EXPECT_NEAR(s.bearing_rate, 0, 1e-12);  // constant bearing: the collision signature
}

TEST(ColregsTurnGap, DistanceFromTurnCircleToTrackLine) {
  // Contact track: the line y = 100 (heading 270). Ownship at the origin heading north.
  const Track cn{{120, 100}, 270, 2};
  EXPECT_NEAR(turn_gap(Track{{0, 0}, 0, 2}, cn, 0), 100, 1e-9);
  EXPECT_NEAR(turn_gap(Track{{0, 0}, 0, 2}, cn, 30), 70, 1e-9);  // centre (30, 0): 100 - 30
  EXPECT_NEAR(turn_gap(Track{{0, 0}, 0, 2}, cn, 120), 0, 1e-9);  // circle reaches the line
  // Heading east the circle centre is (0, -30): 130 from the line, gap 100.
  EXPECT_NEAR(turn_gap(Track{{0, 0}, 90, 2}, cn, 30), 100, 1e-9);
}

TEST(ColregsHeadingHistory, TurnRateNeedsFourSeconds) {
  HeadingHistory h;
  h.add(0, 350);
  EXPECT_FALSE(h.turn_rate().has_value());
  h.add(3, 356);
  EXPECT_FALSE(h.turn_rate().has_value());
  h.add(4, 2);  // through north: +12 deg in 4 s
  ASSERT_TRUE(h.turn_rate().has_value());
  EXPECT_NEAR(*h.turn_rate(), 3, 1e-12);
  h.add(9, 10);  // the 0 s and 3 s samples fall out of the 5 s window: (10 - 2) / 5
  EXPECT_NEAR(*h.turn_rate(), 1.6, 1e-12);
  h.add(1, 0);  // time went backwards: start again
  EXPECT_FALSE(h.turn_rate().has_value());
}

}  // namespace
}  // namespace forehand::colregs
