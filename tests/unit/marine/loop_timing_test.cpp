// Issue 15 item 5, measured: on both hosts an app iterating at t sees the messages of the step
// before (every message of a step is delivered before the next step), so the PID steers by the
// NAV of one sim period earlier, where MOOS's publish-subscribe would usually hand it the NAV of
// the same cycle. This couples the sim and PID math directly (lib/marine/closed_loop.hpp, no host)
// and runs the textbook heading step 90 -> 180 at 2 m/s both ways. The README's decision (keep the
// hosts' delivery) rests on the difference staying small against the quarter second the MOOS-trace
// comparison allows; scripts/moos_cases.sh prints these lines.

#include "marine/closed_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "marine/step_response.hpp"

namespace forehand::marine {
namespace {

struct StepFigures {
  double rise_s = 0;         // step to heading 170, seconds
  double overshoot_deg = 0;  // past 180
};

StepFigures heading_step(bool same_step_nav) {
  StepInput in = step_input(90, 2, 180, 2, 10, 40);  // the classic sim and PID values, as missions/moos/ uses
  in.same_step_nav = same_step_nav;
  const std::vector<Sample> heading = headings(run_step(in));
  const auto rise = first_crossing(heading, in.t_step, 170, true);
  EXPECT_TRUE(rise) << "never reached 170";
  return {rise ? *rise - in.t_step : 0, overshoot(heading, in.t_step, 180, true)};
}

TEST(LoopTiming, OneStepOldNavAgainstSameStepNavInTheHeadingStep) {
  const StepFigures host = heading_step(false), moos = heading_step(true);
  std::printf("LOOP-TIMING | NAV of the step before (both hosts) | %.2f s | %.2f deg |\n", host.rise_s, host.overshoot_deg);
  std::printf("LOOP-TIMING | NAV of the same step (MOOS-like) | %.2f s | %.2f deg |\n", moos.rise_s, moos.overshoot_deg);
  std::printf("LOOP-TIMING | difference | %+.2f s | %+.2f deg |\n", host.rise_s - moos.rise_s, host.overshoot_deg - moos.overshoot_deg);
  // A real step either way: the turn takes seconds, not one period, and settles near 180.
  EXPECT_GT(moos.rise_s, 2.0);
  EXPECT_LT(moos.rise_s, 15.0);
  EXPECT_LT(moos.overshoot_deg, 15.0);
  // The decision to keep the hosts' delivery: the lag costs less than the MOOS-trace tolerance.
  EXPECT_LT(std::fabs(host.rise_s - moos.rise_s), 0.25) << "the one-step lag now matters: revisit README 'Sim/PID timing'";
  EXPECT_LT(std::fabs(host.overshoot_deg - moos.overshoot_deg), 2.0);
}

TEST(LoopTiming, BadPeriodIsRefused) {
  StepInput in;
  in.dt = 0;
  EXPECT_THROW(run_step(in), std::invalid_argument);
}

}  // namespace
}  // namespace forehand::marine
