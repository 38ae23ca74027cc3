#include "colregs/params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace forehand::colregs {
namespace {

TEST(ColregsParams, DefaultsAreMoos) {
  const ColregsParams p;
  EXPECT_EQ(p.pwt, 100);
  EXPECT_EQ(p.pwt_outer_dist, 100);
  EXPECT_EQ(p.pwt_inner_dist, 90);
  EXPECT_EQ(p.min_util_cpa_dist, 10);
  EXPECT_EQ(p.max_util_cpa_dist, 75);
  EXPECT_EQ(p.completed_dist, 100);
  EXPECT_EQ(p.pwt_grade, PwtGrade::linear);
  EXPECT_EQ(p.giveway_bow_dist, -1);
  EXPECT_EQ(p.turn_radius, 0);
  EXPECT_EQ(p.time_on_leg, 120);
  EXPECT_EQ(p.headon_abs_relbng_thresh, 12);
  EXPECT_EQ(p.overtaking_bng_range, 67.5);
  // Forehand's own: the port-turn tolerance, and the stand-on vessel may act from halfway between
  // max_util_cpa_dist and pwt_outer_dist.
  EXPECT_EQ(p.port_turn_tolerance, 5);
  EXPECT_EQ(p.max_alteration, 360);  // off unless a mission bounds it
  EXPECT_EQ(p.inextremis_range, -1);
  EXPECT_DOUBLE_EQ(p.standon_act_range(), 87.5);
  EXPECT_NO_THROW(p.validate());
}

TEST(ColregsParams, InextremisRangeGivenIsUsed) {
  ColregsParams p;
  p.inextremis_range = 40;
  EXPECT_NO_THROW(p.validate());
  EXPECT_DOUBLE_EQ(p.standon_act_range(), 40);
}

TEST(ColregsParams, ThesisBatchesAreValid) {
  // MISSION.md batch 4 and batches 5-6: pwt / completed / max_util / min_util / inner / outer.
  for (const auto& [pwt, completed, max_u, min_u, inner, outer] :
       {std::tuple{300.0, 45.0, 20.0, 10.0, 10.0, 35.0}, std::tuple{300.0, 70.0, 30.0, 10.0, 20.0, 60.0}}) {
    ColregsParams p;
    p.pwt = pwt;
    p.completed_dist = completed;
    p.max_util_cpa_dist = max_u;
    p.min_util_cpa_dist = min_u;
    p.pwt_inner_dist = inner;
    p.pwt_outer_dist = outer;
    EXPECT_NO_THROW(p.validate());
  }
}

struct BadCase {
  const char* name;
  std::function<void(ColregsParams&)> mutate;
  const char* field;
  const char* rule;  // a fragment of the allowed range in the message
};

class ColregsParamsRejects : public ::testing::TestWithParam<BadCase> {};

TEST_P(ColregsParamsRejects, NamesFieldAndRange) {
  const auto& c = GetParam();
  ColregsParams p;
  c.mutate(p);
  try {
    p.validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(std::string("ColregsParams.") + c.field), std::string::npos) << what;
    EXPECT_NE(what.find(c.rule), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Bad, ColregsParamsRejects,
    ::testing::Values(
        BadCase{"NegativePwt", [](ColregsParams& p) { p.pwt = -1; }, "pwt", ">= 0"},
        BadCase{"PortTurnToleranceNegative", [](ColregsParams& p) { p.port_turn_tolerance = -1; }, "port_turn_tolerance",
                "[0, 45]"},
        BadCase{"PortTurnToleranceHuge", [](ColregsParams& p) { p.port_turn_tolerance = 50; }, "port_turn_tolerance",
                "[0, 45]"},
        BadCase{"PortTurnToleranceNan", [](ColregsParams& p) { p.port_turn_tolerance = std::nan(""); },
                "port_turn_tolerance", "finite"},
        BadCase{"MaxAlterationBelow90", [](ColregsParams& p) { p.max_alteration = 60; }, "max_alteration", "[90, 360]"},
        BadCase{"MaxAlterationAbove360", [](ColregsParams& p) { p.max_alteration = 400; }, "max_alteration",
                "[90, 360]"},
        BadCase{"MaxAlterationNan", [](ColregsParams& p) { p.max_alteration = std::nan(""); }, "max_alteration",
                "finite"},
        BadCase{"InextremisRangeInsideMinUtil", [](ColregsParams& p) { p.inextremis_range = 5; }, "inextremis_range",
                ">= min_util_cpa_dist"},
        BadCase{"NanPwt", [](ColregsParams& p) { p.pwt = std::nan(""); }, "pwt", "finite"},
        BadCase{"InnerBeyondOuter", [](ColregsParams& p) { p.pwt_inner_dist = 101; }, "pwt_outer_dist",
                ">= pwt_inner_dist"},
        BadCase{"NegativeInner", [](ColregsParams& p) { p.pwt_inner_dist = -1; }, "pwt_inner_dist", ">= 0"},
        // MOOS can end up here when pwt_outer_dist is set alone; we refuse it.
        BadCase{"CompletedInsideOuter", [](ColregsParams& p) { p.pwt_outer_dist = 150; }, "completed_dist",
                ">= pwt_outer_dist"},
        BadCase{"NegativeMinUtil", [](ColregsParams& p) { p.min_util_cpa_dist = -1; }, "min_util_cpa_dist", ">= 0"},
        BadCase{"MaxNotAboveMin", [](ColregsParams& p) { p.max_util_cpa_dist = 10; }, "max_util_cpa_dist",
                "> min_util_cpa_dist"},
        BadCase{"BowDistBelowMinUtil", [](ColregsParams& p) { p.giveway_bow_dist = 5; }, "giveway_bow_dist",
                "[min_util_cpa_dist, max_util_cpa_dist]"},
        BadCase{"BowDistAboveMaxUtil", [](ColregsParams& p) { p.giveway_bow_dist = 80; }, "giveway_bow_dist",
                "-1 (off)"},
        BadCase{"NegativeTurnRadius", [](ColregsParams& p) { p.turn_radius = -2; }, "turn_radius", ">= 0"},
        BadCase{"ZeroTimeOnLeg", [](ColregsParams& p) { p.time_on_leg = 0; }, "time_on_leg", "> 0"},
        BadCase{"HeadOnThreshTooWide", [](ColregsParams& p) { p.headon_abs_relbng_thresh = 100; },
                "headon_abs_relbng_thresh", "[0, 90]"},
        BadCase{"OvertakingRangeNegative", [](ColregsParams& p) { p.overtaking_bng_range = -1; },
                "overtaking_bng_range", "[0, 90]"},
        BadCase{"InfiniteCompleted", [](ColregsParams& p) { p.completed_dist = INFINITY; }, "completed_dist",
                "finite"}),
    [](const auto& tp) { return std::string(tp.param.name); });

TEST(ColregsParams, BowDistInRangeIsAccepted) {
  ColregsParams p;
  p.giveway_bow_dist = 40;
  EXPECT_NO_THROW(p.validate());
}

TEST(ColregsPwtGrade, ParsesAndPrints) {
  EXPECT_EQ(parse_pwt_grade("linear"), PwtGrade::linear);
  EXPECT_EQ(parse_pwt_grade("quadratic"), PwtGrade::quadratic);
  EXPECT_EQ(parse_pwt_grade("quasi"), PwtGrade::quasi);
  EXPECT_EQ(to_string(PwtGrade::quasi), "quasi");
  try {
    (void)parse_pwt_grade("cubic");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("pwt_grade"), std::string::npos);
    EXPECT_NE(what.find("linear, quadratic, quasi"), std::string::npos);
    EXPECT_NE(what.find("cubic"), std::string::npos);
  }
}

}  // namespace
}  // namespace forehand::colregs
