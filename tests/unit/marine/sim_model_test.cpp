#include "marine/sim_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "geom/angles.hpp"

namespace forehand::marine {
namespace {

// Names each instantiated case after its `name` field, so failures read "Golden/Foo.Bar/tight".
struct CaseName {
  template <class Case>
  std::string operator()(const ::testing::TestParamInfo<Case>& info) const {
    return info.param.name;
  }
};

// ---------------------------------------------------------------- turn rate (spec 1.4 step 2)

struct TurnRateCase {
  const char* name;
  double rudder, thrust, speed;
  bool speed_scaled;
  double expected_dps;
};

class SimTurnRate : public ::testing::TestWithParam<TurnRateCase> {};

TEST_P(SimTurnRate, MatchesSpecFormula) {
  const auto& c = GetParam();
  SimParams p;  // turn_rate 70
  p.turn_rate_speed_scaled = c.speed_scaled;
  EXPECT_NEAR(turn_rate_dps(p, {c.rudder, c.thrust}, c.speed), c.expected_dps, 1e-12) << c.name;
}

// rate = clip(rudder) * turn_rate/100 * thrust/50 [* clip(v/5, 0, 1) when scaled]
INSTANTIATE_TEST_SUITE_P(
    Golden, SimTurnRate,
    ::testing::Values(
        TurnRateCase{"r100_t40", 100, 40, 2, false, 56},       // 100 * 0.7 * 0.8 = 56
        TurnRateCase{"r50_t100", 50, 100, 2, false, 70},       // 50 * 0.7 * 2 = 70
        TurnRateCase{"rm100_t20", -100, 20, 2, false, -28},    // -100 * 0.7 * 0.4 = -28
        TurnRateCase{"r150_clipped", 150, 40, 2, false, 56},   // rudder clipped to 100 -> 56
        TurnRateCase{"thrust0", 100, 0, 2, false, 0},          // 100 * 0.7 * 0 = 0
        TurnRateCase{"speed0", 100, 40, 0, false, 0},          // v == 0 zeroes the rudder
        TurnRateCase{"v22_2mps", 100, 40, 2, true, 22.4},      // 56 * clip(2/5) = 56 * 0.4
        TurnRateCase{"v22_5mps", 100, 40, 5, true, 56},        // 56 * clip(5/5) = 56
        TurnRateCase{"v22_8mps", 100, 40, 8, true, 56},        // 56 * clip(8/5 -> 1) = 56
        TurnRateCase{"v22_negative", 100, 40, -1, true, 0}),   // 56 * clip(-0.2 -> 0) = 0
    CaseName());

TEST(SimTurnRateSetting, ZeroTurnRate) {
  SimParams p;
  p.turn_rate = 0;
  EXPECT_EQ(turn_rate_dps(p, {100, 100}, 3), 0.0);  // 100 * 0 * 2
}

// ---------------------------------------------------------------- speed (spec 1.4 steps 4-7)

struct SpeedCase {
  const char* name;
  double max_accel, max_decel, prev_speed, rudder, thrust, dt;
  double expected_step_speed;    // next_speed(), before averaging
  double expected_stored_speed;  // propagate().speed = (step + prev) / 2
};

class SimSpeedLimit : public ::testing::TestWithParam<SpeedCase> {};

TEST_P(SimSpeedLimit, StepAndStoredSpeed) {
  const auto& c = GetParam();
  SimParams p;
  p.max_acceleration = c.max_accel;
  p.max_deceleration = c.max_decel;
  const Actuation act{c.rudder, c.thrust};
  EXPECT_NEAR(next_speed(p, c.prev_speed, act, c.dt), c.expected_step_speed, 1e-12) << c.name;
  const SimState s = propagate(p, {0, 0, 0, c.prev_speed}, act, c.dt);
  EXPECT_NEAR(s.speed, c.expected_stored_speed, 1e-12) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Golden, SimSpeedLimit,
    ::testing::Values(
        // cmd 0; (4 - 0)/0.1 = 40 > 0.5 -> 4 - 0.5*0.1 = 3.95; stored (3.95 + 4)/2 = 3.975
        SpeedCase{"decel_limited", 0, 0.5, 4, 0, 0, 0.1, 3.95, 3.975},
        // cmd 79.6/20 = 3.98; (4 - 3.98)/0.1 = 0.2 <= 0.5 -> 3.98; stored 3.99
        SpeedCase{"decel_within_limit", 0, 0.5, 4, 0, 79.6, 0.1, 3.98, 3.99},
        // max_decel 0 = unlimited: 4 -> 0 at once; stored 2
        SpeedCase{"decel_unlimited", 0, 0, 4, 0, 0, 0.1, 0, 2},
        // accel unlimited: cmd 60/20 = 3 reached at once from 0; stored 1.5
        SpeedCase{"accel_unlimited", 0, 0.5, 0, 0, 60, 0.1, 3, 1.5},
        // max_accel 1: (3 - 0)/0.1 = 30 > 1 -> 0 + 1*0.1 = 0.1; stored 0.05
        SpeedCase{"accel_limited", 1, 0.5, 0, 0, 60, 0.1, 0.1, 0.05},
        // max_accel 1, dt 2: (3 - 1)/2 = 1, not > 1 -> 3; stored 2
        SpeedCase{"accel_at_limit", 1, 0.5, 1, 0, 60, 2, 3, 2}),
    CaseName());

struct LossCase {
  const char* name;
  double loss, rudder, expected;
};

class SimTurnSpeedLoss : public ::testing::TestWithParam<LossCase> {};

TEST_P(SimTurnSpeedLoss, ScalesCommand) {
  const auto& c = GetParam();
  SimParams p;
  p.turn_speed_loss = c.loss;
  // thrust 60 -> 60/20 = 3 m/s before the penalty
  EXPECT_NEAR(commanded_speed(p, {c.rudder, 60}), c.expected, 1e-12) << c.name;
}

// v = 3 * (1 - L*|clip(rudder)|/100)
INSTANTIATE_TEST_SUITE_P(
    Golden, SimTurnSpeedLoss,
    ::testing::Values(LossCase{"straight", 0.85, 0, 3},         // 3 * 1
                      LossCase{"half_rudder", 0.85, 50, 1.725},  // 3 * (1 - 0.425)
                      LossCase{"full_port", 0.85, -100, 0.45},   // 3 * (1 - 0.85)
                      LossCase{"clipped", 0.85, 200, 0.45},      // rudder clipped to 100
                      LossCase{"no_loss", 0, 100, 3},            // 3 * (1 - 0)
                      LossCase{"full_loss", 1, 100, 0}),         // 3 * (1 - 1)
    CaseName());

// ---------------------------------------------------------------- heading (spec 1.4 step 2)

struct WrapCase {
  const char* name;
  double heading, rudder, rotate_speed, speed, thrust_factor, expected;
};

class SimHeadingWrap : public ::testing::TestWithParam<WrapCase> {};

TEST_P(SimHeadingWrap, StaysIn0To360) {
  const auto& c = GetParam();
  SimParams p;
  p.rotate_speed = c.rotate_speed;
  p.thrust_factor = c.thrust_factor;
  const SimState s = propagate(p, {0, 0, c.heading, c.speed}, {c.rudder, 40}, 0.1);
  EXPECT_NEAR(s.heading, c.expected, 1e-9) << c.name;
  EXPECT_GE(s.heading, 0.0);
  EXPECT_LT(s.heading, 360.0);
}

// thrust 40, turn_rate 70: rate = rudder * 0.56 deg/s, 5.6 deg in dt 0.1 at full rudder.
// Speed 2 decelerates to 1.95 > 0, so the rudder acts.
INSTANTIATE_TEST_SUITE_P(
    Golden, SimHeadingWrap,
    ::testing::Values(
        WrapCase{"clockwise", 359, 100, 0, 2, 20, 4.6},          // 359 + 5.6 = 364.6 -> 4.6
        WrapCase{"counterclockwise", 1, -100, 0, 2, 20, 355.4},  // 1 - 5.6 = -4.6 -> 355.4
        WrapCase{"rotate_drift", 2, 0, -30, 2, 20, 359},         // 2 - 30*0.1 = -1 -> 359
        // factor 0 keeps v = 0 despite thrust 40, so the rudder is ignored: 0 + 10*0.1 = 1
        WrapCase{"rotate_when_stopped", 0, 100, 10, 0, 0, 1}),
    CaseName());

// ---------------------------------------------------------------- position (spec 1.4 step 4)

struct PositionCase {
  const char* name;
  double heading0, drift_x, expected_heading, expected_x, expected_y;
};

class SimPosition : public ::testing::TestWithParam<PositionCase> {};

TEST_P(SimPosition, MeanSpeedAlongCircularMeanHeading) {
  const auto& c = GetParam();
  SimParams p;
  p.drift_x = c.drift_x;
  const SimState s = propagate(p, {0, 0, c.heading0, 2}, {100, 40}, 0.5);
  EXPECT_NEAR(s.heading, c.expected_heading, 1e-9) << c.name;
  EXPECT_NEAR(s.x, c.expected_x, 1e-9) << c.name;
  EXPECT_NEAR(s.y, c.expected_y, 1e-9) << c.name;
  EXPECT_NEAR(s.speed, 1.875, 1e-12) << c.name;
}

// Speed: cmd = 40/20 * (1 - 0.85) = 0.3; (2 - 0.3)/0.5 = 3.4 > 0.5 -> v = 2 - 0.25 = 1.75.
// Heading: 100 * 0.7 * 0.8 * 0.5 = 28 deg. Mean speed (1.75 + 2)/2 = 1.875, times dt = 0.9375 m.
INSTANTIATE_TEST_SUITE_P(
    Golden, SimPosition,
    ::testing::Values(
        // 0 -> 28, mean 14: x = 0.9375 sin 14 = 0.226801777, y = 0.9375 cos 14 = 0.909652243
        PositionCase{"north", 0, 0, 28, 0.2268017771246885, 0.9096522433837467},
        // 350 -> 18, circular mean 4 (the arithmetic mean 184 would go south):
        // x = 0.9375 sin 4 = 0.065396694, y = 0.9375 cos 4 = 0.935216297
        PositionCase{"across_north", 350, 0, 18, 0.06539669413511748, 0.9352162971185852},
        // same as "north" plus drift 0.2 m/s * 0.5 s = 0.1 m east
        PositionCase{"with_drift", 0, 0.2, 28, 0.3268017771246885, 0.9096522433837467}),
    CaseName());

TEST(SimPropagate, NonPositiveDtHoldsThePose) {
  const SimParams p;
  const SimState s0{1, 2, 30, 2};
  for (double dt : {0.0, -0.1}) {
    const SimState s = propagate(p, s0, {100, 100}, dt);
    EXPECT_EQ(s.x, s0.x);
    EXPECT_EQ(s.y, s0.y);
    EXPECT_EQ(s.heading, s0.heading);
    EXPECT_EQ(s.speed, s0.speed);
  }
}

// ---------------------------------------------------------------- thrust map (spec 1.4 step 1.2)

struct MapCase {
  const char* name;
  std::vector<std::pair<double, double>> map;
  bool reflect;
  double thrust, expected;
};

class SimThrustMap : public ::testing::TestWithParam<MapCase> {};

TEST_P(SimThrustMap, Interpolates) {
  const auto& c = GetParam();
  SimParams p;
  p.thrust_map = c.map;
  p.thrust_reflect = c.reflect;
  ASSERT_NO_THROW(validate(p)) << c.name;
  EXPECT_NEAR(thrust_to_speed(p, c.thrust), c.expected, 1e-12) << c.name;
}

// The uSimMarine.moos example map.
const std::vector<std::pair<double, double>> kExample{{0, 0}, {20, 1}, {40, 2}, {60, 3}, {80, 5}, {100, 5}};
// Same points out of order, without the explicit (0, 0).
const std::vector<std::pair<double, double>> kShuffled{{80, 5}, {20, 1}, {100, 5}, {60, 3}, {40, 2}};

INSTANTIATE_TEST_SUITE_P(
    Golden, SimThrustMap,
    ::testing::Values(
        MapCase{"below_first_pair", kExample, false, 10, 0.5},  // (0,0)-(20,1): 10/20 = 0.5
        MapCase{"between", kExample, false, 50, 2.5},           // (40,2)-(60,3): 2 + 10/20
        MapCase{"steep", kExample, false, 70, 4},               // (60,3)-(80,5): 3 + 2*10/20
        MapCase{"on_pair", kExample, false, 60, 3},             // exact pair
        MapCase{"flat_segment", kExample, false, 90, 5},        // (80,5)-(100,5)
        MapCase{"above_100", kExample, false, 150, 5},          // flat beyond the last pair
        MapCase{"shuffled", kShuffled, false, 70, 4},           // order does not matter
        MapCase{"short_map_flat", {{60, 3}}, false, 90, 3},     // flat above thrust 60
        MapCase{"short_map_interp", {{60, 3}}, false, 30, 1.5},  // (0,0)-(60,3): 30/60*3
        MapCase{"negative_no_map", kExample, false, -20, 0},    // no negative side, no reflect
        MapCase{"negative_reflect", kExample, true, -50, -2.5},  // mirror of +50
        MapCase{"negative_pairs", {{-50, -2}, {50, 2}}, false, -25, -1},  // (0,0)-(-50,-2)
        MapCase{"negative_flat", {{-50, -2}, {50, 2}}, false, -100, -2},  // flat beyond -50
        MapCase{"factor", {}, false, 150, 7.5},                 // 150/20, thrust is not clipped
        MapCase{"factor_negative", {}, false, -40, 0},          // no negative mapping -> 0
        MapCase{"factor_reflect", {}, true, -40, -2},           // reflect mirrors 40/20
        MapCase{"zero_thrust", kExample, true, 0, 0}),
    CaseName());

TEST(SimThrustFactor, ZeroFactorGivesZeroSpeed) {
  SimParams p;
  p.thrust_factor = 0;
  EXPECT_EQ(thrust_to_speed(p, 50), 0.0);
}

// ---------------------------------------------------------------- validate()

struct InvalidCase {
  const char* name;
  void (*mutate)(SimParams&);
  const char* field;    // must appear in the message
  const char* allowed;  // ... together with the allowed range or rule
};

class SimValidate : public ::testing::TestWithParam<InvalidCase> {};

TEST_P(SimValidate, RejectsWithFieldAndRange) {
  const auto& c = GetParam();
  SimParams p;
  c.mutate(p);
  try {
    validate(p);
    FAIL() << c.name << " was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(c.field), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.allowed), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SimValidate,
    ::testing::Values(
        InvalidCase{"neg_factor", [](SimParams& p) { p.thrust_factor = -1; }, "thrust_factor", ">= 0"},
        InvalidCase{"turn_rate_high", [](SimParams& p) { p.turn_rate = 101; }, "turn_rate", "[0, 100]"},
        InvalidCase{"turn_rate_low", [](SimParams& p) { p.turn_rate = -1; }, "turn_rate", "[0, 100]"},
        InvalidCase{"neg_decel", [](SimParams& p) { p.max_deceleration = -0.1; }, "max_deceleration", ">= 0"},
        InvalidCase{"neg_accel", [](SimParams& p) { p.max_acceleration = -1; }, "max_acceleration", ">= 0"},
        InvalidCase{"loss_high", [](SimParams& p) { p.turn_speed_loss = 1.5; }, "turn_speed_loss", "[0, 1]"},
        InvalidCase{"full_speed_zero", [](SimParams& p) { p.full_turn_speed = 0; }, "full_turn_speed", "> 0"},
        InvalidCase{"nan_drift", [](SimParams& p) { p.drift_y = std::nan(""); }, "drift_y", "finite"},
        InvalidCase{"map_thrust_range", [](SimParams& p) { p.thrust_map = {{120, 5}}; }, "thrust_map",
                    "[-100, 100]"},
        InvalidCase{"map_pos_to_neg", [](SimParams& p) { p.thrust_map = {{50, -1}}; }, "thrust_map",
                    "negative speed"},
        InvalidCase{"map_neg_to_pos", [](SimParams& p) { p.thrust_map = {{-50, 1}}; }, "thrust_map",
                    "positive speed"},
        InvalidCase{"map_decreasing", [](SimParams& p) { p.thrust_map = {{20, 2}, {40, 1}}; }, "thrust_map",
                    "non-decreasing"},
        InvalidCase{"map_decreasing_unsorted", [](SimParams& p) { p.thrust_map = {{40, 1}, {20, 2}}; },
                    "thrust_map", "non-decreasing"},
        InvalidCase{"map_zero_thrust", [](SimParams& p) { p.thrust_map = {{0, 1}}; }, "thrust_map",
                    "thrust 0"},
        InvalidCase{"map_duplicate", [](SimParams& p) { p.thrust_map = {{20, 1}, {20, 1.5}}; }, "thrust_map",
                    "twice"}),
    CaseName());

TEST(SimValidateAccepts, DefaultsAndExampleMap) {
  SimParams p;
  EXPECT_NO_THROW(validate(p));
  p.thrust_map = kExample;
  EXPECT_NO_THROW(validate(p));
  p.turn_rate = 100;
  p.turn_speed_loss = 1;
  p.max_deceleration = 0;
  EXPECT_NO_THROW(validate(p));
}

// ---------------------------------------------------------------- a 90 degree turn, open loop

struct TurnCase {
  const char* name;
  double rudder, heading0;
};

class SimNinetyDegreeTurn : public ::testing::TestWithParam<TurnCase> {};

// At constant rudder r and thrust T = 20*2/(1 - 0.85|r|/100) the commanded speed is exactly the
// 2 m/s start speed, so speed stays 2 and the turn rate w = turn_rate_dps is constant. Closed form:
// heading h(t) = h0 + w t, and with W = w in rad/s the hull runs on a circle of radius R = v/|W|:
//   x(t) = x0 + (v/W)(cos h0 - cos h(t)),  y(t) = y0 + (v/W)(sin h(t) - sin h0).
TEST_P(SimNinetyDegreeTurn, FollowsClosedForm) {
  const auto& c = GetParam();
  const SimParams p;
  const double v = 2;
  const Actuation act{c.rudder, 20 * v / (1 - 0.85 * std::fabs(c.rudder) / 100)};
  ASSERT_NEAR(commanded_speed(p, act), v, 1e-12);

  const double w = turn_rate_dps(p, act, v);
  ASSERT_NEAR(w, c.rudder * 0.7 * act.thrust / 50, 1e-12);  // spec formula, by hand
  const double big_w = geom::deg_to_rad(w);
  const double radius = v / std::fabs(big_w);
  const double dt = 0.1;
  // The sim moves v*dt along the circular mean of the step's end headings, which is exactly the
  // direction of the arc's chord; the chord itself is 2R sin(|W|dt/2) >= v dt - R(|W|dt)^3/24 long.
  // So each step is off by at most R(|W|dt)^3/24 and k steps by at most k times that.
  const double per_step_bound = radius * std::pow(std::fabs(big_w) * dt, 3) / 24;

  SimState s{0, 0, c.heading0, v};
  const double h0 = geom::deg_to_rad(c.heading0);
  int k = 0;
  for (double turned = 0; turned < 90; turned = std::fabs(w) * k * dt) {
    s = propagate(p, s, act, dt);
    ++k;
    const double t = k * dt;
    const double h = c.heading0 + w * t;
    EXPECT_LE(geom::heading_diff(s.heading, h), 1.0) << c.name << " step " << k;
    EXPECT_NEAR(s.speed, v, 1e-12);
    const double x = (v / big_w) * (std::cos(h0) - std::cos(geom::deg_to_rad(h)));
    const double y = (v / big_w) * (std::sin(geom::deg_to_rad(h)) - std::sin(h0));
    const double err = std::hypot(s.x - x, s.y - y);
    EXPECT_LE(err, k * per_step_bound * 1.01 + 1e-9) << c.name << " step " << k;
  }
  EXPECT_GE(geom::heading_diff(s.heading, c.heading0), 90 - std::fabs(w) * dt) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Golden, SimNinetyDegreeTurn,
    // r 20: T = 40/0.83 = 48.19, w = 20*0.7*48.19/50 = 13.49 deg/s, R = 8.49 m
    // r 50: T = 40/0.575 = 69.57, w = 48.70 deg/s, R = 2.35 m
    // r -35: T = 40/0.7025 = 56.94, w = -27.90 deg/s; from heading 30 it wraps through 0 to 300
    ::testing::Values(TurnCase{"gentle", 20, 0}, TurnCase{"tight", 50, 0}, TurnCase{"port_wrap", -35, 30}),
    CaseName());

}  // namespace
}  // namespace forehand::marine
