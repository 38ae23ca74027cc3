#include "marine/pid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "geom/angles.hpp"
#include "marine/sim_model.hpp"

namespace forehand::marine {
namespace {

// Names each instantiated case after its `name` field, so failures read "Golden/Foo.Bar/tight".
struct CaseName {
  template <class Case>
  std::string operator()(const ::testing::TestParamInfo<Case>& info) const {
    return info.param.name;
  }
};

// ---------------------------------------------------------------- ScalarPid (spec 2.3)

TEST(ScalarPidDerivative, MeanOfAtMostNineDifferences) {
  // kd = 1 only. Errors k^2 at t = 0.5k give differences (k^2 - (k-1)^2)/0.5 = 2(2k - 1).
  // Mean of the first k of them: 2 * k^2 / k = 2k for k <= 9. Then the window drops the oldest:
  //   k = 10: differences k = 2..10 sum to 2(100 - 1) = 198, /9 = 22
  //   k = 11: 2(121 - 4)/9 = 26;  k = 12: 2(144 - 9)/9 = 30
  ScalarPid pid({0, 1, 0, 0, 100});
  const std::vector<double> expected{0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 22, 26, 30};
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const double kd = static_cast<double>(k);
    EXPECT_NEAR(pid.run(kd * kd, 0.5 * kd), expected[k], 1e-9) << "k = " << k;
    EXPECT_NEAR(pid.derivative(), expected[k], 1e-9) << "k = " << k;
  }
}

TEST(ScalarPidIntegral, ClampedToLimit) {
  // ki 0.5, limit 1, dt 1: sum += 0.5 * e, clamped to [-1, 1].
  for (double limit : {1.0, -1.0}) {  // the sign of the limit is ignored
    ScalarPid pid({0, 0, 0.5, limit, 100});
    EXPECT_NEAR(pid.run(1, 0), 0, 1e-12);     // first call: dt = 0
    EXPECT_NEAR(pid.run(1, 1), 0.5, 1e-12);   // 0 + 0.5
    EXPECT_NEAR(pid.run(1, 2), 1.0, 1e-12);   // 0.5 + 0.5
    EXPECT_NEAR(pid.run(1, 3), 1.0, 1e-12);   // 1.5 clamped to 1
    EXPECT_NEAR(pid.run(-4, 4), -1.0, 1e-12); // 1 - 2 = -1
    EXPECT_NEAR(pid.run(-4, 5), -1.0, 1e-12); // -3 clamped to -1
    EXPECT_NEAR(pid.run(1, 6), -0.5, 1e-12);  // -1 + 0.5
  }
}

TEST(ScalarPidIntegral, ZeroKiResetsTheSum) {
  ScalarPid pid({1, 0, 0.5, 10, 100});
  pid.run(2, 0);
  pid.run(2, 1);                          // sum = 0.5*2*1 = 1; output 2 + 1 = 3
  EXPECT_NEAR(pid.integral(), 1.0, 1e-12);
  pid.set_gains({1, 0, 0, 10, 100});
  EXPECT_NEAR(pid.run(2, 2), 2.0, 1e-12);  // ki = 0: sum reset, output = kp*e = 2
  EXPECT_EQ(pid.integral(), 0.0);
}

struct ClampCase {
  double output_limit, error, expected;
};

class ScalarPidClamp : public ::testing::TestWithParam<ClampCase> {};

TEST_P(ScalarPidClamp, OutputWithinLimit) {
  const auto& c = GetParam();
  ScalarPid pid({10, 0, 0, 0, c.output_limit});
  EXPECT_NEAR(pid.run(c.error, 0), c.expected, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Golden, ScalarPidClamp,
                         ::testing::Values(ClampCase{100, 50, 100},    // 500 -> 100
                                           ClampCase{100, -50, -100},  // -500 -> -100
                                           ClampCase{100, 5, 50},      // 50, inside
                                           ClampCase{-30, 5, 30},      // |limit| = 30
                                           ClampCase{-30, -5, -30}));  // -50 -> -30

TEST(ScalarPidTime, ZeroOrNegativeDtReturnsPreviousOutput) {
  // kp 2, kd 1.
  ScalarPid pid({2, 1, 0, 0, 100});
  EXPECT_NEAR(pid.run(1, 0), 2, 1e-12);    // 2*1, no derivative on the first call
  EXPECT_NEAR(pid.run(7, 0), 2, 1e-12);    // dt == 0: previous output
  EXPECT_NEAR(pid.run(7, -1), 2, 1e-12);   // dt < 0: previous output, no throw
  // The ignored calls left no trace: derivative uses e = 1 at t = 0: 2*3 + (3 - 1)/1 = 8.
  EXPECT_NEAR(pid.run(3, 1), 8, 1e-12);
}

TEST(ScalarPidTime, ResetForgetsHistory) {
  ScalarPid pid({2, 1, 0, 0, 100});
  pid.run(1, 0);
  pid.run(3, 1);
  pid.reset();
  EXPECT_NEAR(pid.run(5, 2), 10, 1e-12);  // first call again: 2*5, derivative 0
  EXPECT_EQ(pid.derivative(), 0.0);
}

// ---------------------------------------------------------------- MarinePid heading loop (2.4)

struct RudderCase {
  const char* name;
  double current, desired, expected_rudder;
};

class MarinePidRudder : public ::testing::TestWithParam<RudderCase> {};

TEST_P(MarinePidRudder, SignAndWrap) {
  const auto& c = GetParam();
  MarinePid pid{MarinePidParams{}};
  pid.set_desired(c.desired, 2, 0);
  pid.set_nav(c.current, 2, 0);
  const auto out = pid.update(0);
  ASSERT_TRUE(out.ready);
  EXPECT_NEAR(out.rudder, c.expected_rudder, 1e-12) << c.name;
  EXPECT_NEAR(out.thrust, 40, 1e-12) << c.name;
}

// First update: no derivative, so rudder = -0.4 * angle180(current - angle180(desired)).
INSTANTIATE_TEST_SUITE_P(
    Golden, MarinePidRudder,
    ::testing::Values(RudderCase{"east_of_north", 0, 90, 36},    // e = -90 -> 36
                      RudderCase{"north_of_east", 90, 0, -36},   // e = 90 -> -36
                      RudderCase{"across_north_cw", 350, 10, 8},  // e = angle180(340) = -20 -> 8
                      RudderCase{"across_north_ccw", 10, 350, -8},  // e = angle180(20) = 20 -> -8
                      RudderCase{"one_degree", 180, 181, 0.4},      // e = -1 -> 0.4
                      RudderCase{"reverse_course", 0, 180, -72}),   // e = angle180(-180) = 180 -> -72
    CaseName());

TEST(MarinePidHeading, DerivativeAndRudderLimit) {
  MarinePid pid{MarinePidParams{}};
  pid.set_desired(90, 2, 0);
  pid.set_nav(0, 2, 0);
  EXPECT_NEAR(pid.update(0).rudder, 36, 1e-12);
  pid.set_nav(5, 2, 0.1);
  // e = -85, derivative (-85 + 90)/0.1 = 50: u = 0.4*(-85) + 0.1*50 = -29 -> rudder 29
  EXPECT_NEAR(pid.update(0.1).rudder, 29, 1e-9);

  MarinePidParams p;
  p.max_rudder = 20;
  MarinePid limited{p};
  limited.set_desired(90, 2, 0);
  limited.set_nav(0, 2, 0);
  EXPECT_NEAR(limited.update(0).rudder, 20, 1e-12);  // 36 clamped to 20
}

// ---------------------------------------------------------------- MarinePid speed loop (2.5)

struct ThrustCase {
  const char* name;
  double speed_factor, max_thrust, desired_speed, expected_thrust, expected_rudder;
};

class MarinePidOpenLoopThrust : public ::testing::TestWithParam<ThrustCase> {};

TEST_P(MarinePidOpenLoopThrust, FactorTimesDesiredSpeed) {
  const auto& c = GetParam();
  MarinePidParams p;
  p.speed_factor = c.speed_factor;
  p.max_thrust = c.max_thrust;
  MarinePid pid{p};
  pid.set_desired(90, c.desired_speed, 0);  // heading error -90 -> rudder 36 while thrusting
  pid.set_nav(0, 0, 0);
  const auto out = pid.update(0);
  EXPECT_NEAR(out.thrust, c.expected_thrust, 1e-12) << c.name;
  EXPECT_NEAR(out.rudder, c.expected_rudder, 1e-12) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Golden, MarinePidOpenLoopThrust,
    ::testing::Values(ThrustCase{"mission", 20, 100, 2, 40, 36},        // 2 * 20
                      ThrustCase{"factor10", 10, 100, 3, 30, 36},       // 3 * 10
                      ThrustCase{"max_thrust", 20, 100, 10, 100, 36},   // 200 -> 100
                      ThrustCase{"low_cap", 20, 50, 3, 50, 36},         // 60 -> 50
                      ThrustCase{"tiny_speed", 20, 100, 0.002, 0.04, 36},  // 0.04 >= 0.01
                      ThrustCase{"stop_speed", 20, 100, 0.001, 0, 0},   // |v| <= 0.001 -> 0, rudder 0
                      ThrustCase{"below_min", 20, 100, 0.0004, 0, 0},   // 0.008 < 0.01 -> 0
                      ThrustCase{"zero", 20, 100, 0, 0, 0},             // thrust 0 forces rudder 0
                      ThrustCase{"reverse", 20, 100, -1, 0, 0}),        // no reverse thrust
    CaseName());

TEST(MarinePidClosedSpeedLoop, IncrementalOnPreviousThrust) {
  MarinePidParams p;
  p.speed_factor = 0;  // speed PID: kp 1, kd 0, ki 0
  MarinePid pid{p};
  const std::vector<std::pair<double, double>> nav_speed_and_thrust{
      {0, 2},     // 0 + (2 - 0) = 2
      {0.5, 3.5}, // 2 + (2 - 0.5) = 3.5
      {3, 2.5},   // 3.5 + (2 - 3) = 2.5
      {10, 0},    // 2.5 + (2 - 10) = -5.5 -> 0 (no reverse)
      {1, 1},     // 0 + (2 - 1) = 1
  };
  double t = 0;
  for (const auto& [nav_speed, thrust] : nav_speed_and_thrust) {
    pid.set_desired(0, 2, t);
    pid.set_nav(0, nav_speed, t);
    EXPECT_NEAR(pid.update(t).thrust, thrust, 1e-12) << "t = " << t;
    t += 0.1;
  }
}

// ---------------------------------------------------------------- readiness and staleness (2.6)

TEST(MarinePidReady, ZerosUntilBothInputsArrive) {
  MarinePid pid{MarinePidParams{}};
  auto out = pid.update(0);
  EXPECT_FALSE(out.ready);
  EXPECT_EQ(out.rudder, 0.0);
  EXPECT_EQ(out.thrust, 0.0);
  pid.set_desired(90, 2, 0);
  out = pid.update(0.1);
  EXPECT_FALSE(out.ready);
  EXPECT_EQ(out.thrust, 0.0);

  MarinePid nav_only{MarinePidParams{}};
  nav_only.set_nav(0, 2, 0);
  EXPECT_FALSE(nav_only.update(0).ready);
  nav_only.set_desired(90, 2, 0.1);
  out = nav_only.update(0.1);
  EXPECT_TRUE(out.ready);
  EXPECT_FALSE(out.stale);
  EXPECT_NEAR(out.thrust, 40, 1e-12);
}

TEST(MarinePidStale, AllStopAfterThreshold) {
  MarinePid pid{MarinePidParams{}};
  pid.set_desired(90, 2, 0);
  pid.set_nav(0, 2, 0);
  auto out = pid.update(2.0);  // age 2.0 is not older than 2.0
  EXPECT_FALSE(out.stale);
  EXPECT_NEAR(out.thrust, 40, 1e-12);

  out = pid.update(2.05);  // both 2.05 s old
  EXPECT_TRUE(out.stale);
  EXPECT_TRUE(out.ready);
  EXPECT_EQ(out.rudder, 0.0);
  EXPECT_EQ(out.thrust, 0.0);

  pid.set_nav(0, 2, 2.1);  // fresh nav, desired still 2.1 s old
  out = pid.update(2.1);
  EXPECT_TRUE(out.stale);
  EXPECT_EQ(out.rudder, 0.0);
  EXPECT_EQ(out.thrust, 0.0);

  pid.set_desired(90, 2, 2.2);  // both fresh again; the yaw PID restarts with no derivative
  out = pid.update(2.2);
  EXPECT_FALSE(out.stale);
  EXPECT_NEAR(out.rudder, 36, 1e-12);
  EXPECT_NEAR(out.thrust, 40, 1e-12);
}

TEST(MarinePidStale, NavThresholdIsSeparate) {
  MarinePidParams p;
  p.tardy_nav_threshold = 0.5;
  MarinePid pid{p};
  pid.set_nav(0, 2, 0);
  pid.set_desired(90, 2, 0.6);
  const auto out = pid.update(0.6);  // nav is 0.6 s old > 0.5
  EXPECT_TRUE(out.stale);
  EXPECT_EQ(out.thrust, 0.0);
}

TEST(MarinePidInputs, NonFiniteRejected) {
  MarinePid pid{MarinePidParams{}};
  EXPECT_THROW(pid.set_nav(std::nan(""), 2, 0), std::invalid_argument);
  EXPECT_THROW(pid.set_desired(90, INFINITY, 0), std::invalid_argument);
}

// ---------------------------------------------------------------- validate()

struct PidInvalidCase {
  const char* name;
  void (*mutate)(MarinePidParams&);
  const char* field;
  const char* allowed;
};

class MarinePidValidate : public ::testing::TestWithParam<PidInvalidCase> {};

TEST_P(MarinePidValidate, RejectsWithFieldAndRange) {
  const auto& c = GetParam();
  MarinePidParams p;
  c.mutate(p);
  try {
    MarinePid pid{p};  // the constructor validates
    FAIL() << c.name << " was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(c.field), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.allowed), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MarinePidValidate,
    ::testing::Values(
        PidInvalidCase{"neg_kp", [](MarinePidParams& p) { p.yaw_kp = -0.1; }, "yaw_kp", ">= 0"},
        PidInvalidCase{"nan_kd", [](MarinePidParams& p) { p.yaw_kd = std::nan(""); }, "yaw_kd", ">= 0"},
        PidInvalidCase{"neg_limit", [](MarinePidParams& p) { p.speed_integral_limit = -1; },
                       "speed_integral_limit", ">= 0"},
        PidInvalidCase{"rudder_zero", [](MarinePidParams& p) { p.max_rudder = 0; }, "max_rudder", "(0, 100]"},
        PidInvalidCase{"rudder_high", [](MarinePidParams& p) { p.max_rudder = 150; }, "max_rudder", "(0, 100]"},
        PidInvalidCase{"thrust_zero", [](MarinePidParams& p) { p.max_thrust = 0; }, "max_thrust", "(0, 100]"},
        PidInvalidCase{"neg_factor", [](MarinePidParams& p) { p.speed_factor = -20; }, "speed_factor", ">= 0"},
        PidInvalidCase{"helm_zero", [](MarinePidParams& p) { p.tardy_helm_threshold = 0; },
                       "tardy_helm_threshold", "> 0"},
        PidInvalidCase{"nav_neg", [](MarinePidParams& p) { p.tardy_nav_threshold = -2; }, "tardy_nav_threshold",
                       "> 0"}),
    CaseName());

TEST(MarinePidValidateAccepts, Defaults) { EXPECT_NO_THROW(validate(MarinePidParams{})); }

// ---------------------------------------------------------------- closed loop with the sim

// PID and sim at 10 Hz from heading 0 at 2 m/s to desired heading 90 at 2 m/s.
//
// Prediction. Thrust is 2 * 20 = 40 throughout, so the heading rate is g * rudder with
// g = turn_rate/100 * thrust/50 = 0.7 * 0.8 = 0.56 deg/s per rudder unit, whatever the speed.
// The rudder never saturates: its largest value is kp * 90 = 36 < 100. So the whole turn is the
// linear phase. With e = heading - 90 and the derivative taken as de/dt:
//   rudder = -(kp e + kd de/dt),  de/dt = g rudder  =>  de/dt = -k e,  k = g kp / (1 + g kd)
//   k = 0.224 / 1.056 = 0.21212 /s,  e(t) = -90 exp(-k t),  t(89) = ln(90 / 1) / k = 21.21 s.
// The sim's 0.1 s steps and the 9-sample derivative average could shift this by a few tenths of a
// second. The speed dips to 1.6 m/s in the turn (turn penalty, 0.5 m/s^2 decel limit), which does
// not change the classic model's turn rate.
TEST(MarineClosedLoop, NinetyDegreeTurnMatchesLinearPrediction) {
  const SimParams sim_params;
  const MarinePidParams pid_params;
  MarinePid pid{pid_params};
  SimState s{0, 0, 0, 2};
  const double dt = 0.1;

  const double g = turn_rate_dps(sim_params, {1, 2 * pid_params.speed_factor}, 2);
  ASSERT_NEAR(g, 0.56, 1e-12);
  const double k = g * pid_params.yaw_kp / (1 + g * pid_params.yaw_kd);
  const double predicted_t89 = std::log(90.0) / k;
  ASSERT_NEAR(predicted_t89, 21.21, 0.01);

  double t89 = -1, max_heading = 0, max_rudder = 0;
  for (int i = 0; i < 600; ++i) {  // 60 s
    const double t = i * dt;
    pid.set_desired(90, 2, t);
    pid.set_nav(s.heading, s.speed, t);
    const auto out = pid.update(t);
    ASSERT_TRUE(out.ready && !out.stale);
    max_rudder = std::max(max_rudder, std::fabs(out.rudder));
    s = propagate(sim_params, s, {out.rudder, out.thrust}, dt);
    const double now = t + dt;
    if (t89 < 0 && s.heading >= 89 && s.heading < 180) t89 = now;
    if (t89 >= 0) {
      // settled: within 1 degree of 90 from the first time it reaches 89 on
      EXPECT_LE(geom::heading_diff(s.heading, 90), 1.0) << "t = " << now;
      max_heading = std::max(max_heading, s.heading);
    }
  }
  EXPECT_NEAR(max_rudder, 36, 1e-9);  // the linear-phase assumption: never saturated
  ASSERT_GT(t89, 0) << "never reached 89 degrees";
  EXPECT_NEAR(t89, predicted_t89, 1.0);
  // Measured: t89 = 21.2 s and no overshoot (the peak is the final 89.9997: a first-order
  // response whose derivative-average lag is too short to matter); allow 0.1 degree as margin.
  EXPECT_LE(max_heading, 90.1);
  EXPECT_NEAR(s.heading, 90, 0.01);  // 60 s is 13 time constants: exp(-12.7) * 90 = 3e-4
}

}  // namespace
}  // namespace forehand::marine
