#pragma once
// The sim and the PID coupled directly, without helm, host or bus: a step of the desired heading
// and speed answered by the vessel, sampled every sim period. It predicts what the full stack does
// in missions/moos/ and measures how much the hosts' one-step message delivery matters (issue 15).

#include <vector>

#include "marine/pid.hpp"
#include "marine/sim_model.hpp"
#include "marine/step_response.hpp"

namespace forehand::marine {

struct StepInput {
  SimParams sim;
  MarinePidParams pid;
  SimState start;
  double heading_before = 0, speed_before = 0;  // desired until t_step: degrees, m/s
  double heading_after = 0, speed_after = 0;    // desired from t_step on
  double t_step = 0, duration = 0;              // seconds
  double dt = 0.1;                              // sim and PID period, seconds (> 0)
  /// false: the PID at t steers by the NAV of t - dt, as both hosts deliver (every message of a step
  /// before the next step); true: by the NAV of t, the sim having iterated just before (MOOS-like).
  bool same_step_nav = false;
};

struct StepSample {
  double t = 0;
  SimState state;
};

/// A step of the classic parameters (MISSION.md's sim and PID): the vessel at the origin already
/// on (heading_before, speed_before), the desired values stepping to the `after` ones at t_step.
StepInput step_input(double heading_before, double speed_before, double heading_after, double speed_after, double t_step,
                     double duration);

/// Runs from t = 0 to `duration`: each period the sim iterates first with the actuation the PID
/// produced the period before, then the PID. Throws std::invalid_argument for dt <= 0.
std::vector<StepSample> run_step(const StepInput& in);

/// The headings (degrees) and speeds (m/s) of run_step's samples.
std::vector<Sample> headings(const std::vector<StepSample>& run);
std::vector<Sample> speeds(const std::vector<StepSample>& run);

}  // namespace forehand::marine
