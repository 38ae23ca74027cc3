#pragma once
// One AvdColregs behavior instance for one contact (spec 5.3 onRunState): completion, mode update,
// relevance, objective. Pure: the helm supplies ownship and the contact each iteration and turns
// the result into an objective, a completion or an error.

#include <optional>
#include <string>
#include <vector>

#include "colregs/contact_state.hpp"
#include "colregs/mode.hpp"
#include "colregs/objective.hpp"
#include "colregs/params.hpp"
#include "cpa/cpa.hpp"
#include "ivp/domain.hpp"

namespace forehand::colregs {

enum class StepOutcome {
  objective,       // `values` and `pwt` are the behavior's contribution this iteration
  no_objective,    // nothing to contribute (relevance 0, mode none, or pwt 0): not an error
  no_safe_option,  // an error: no option keeps the collision distance; the helm must stop
  completed,       // range >= 1.1 x completed_dist (now or earlier); the behavior is done
};

std::string_view to_string(StepOutcome o);

struct StepResult {
  StepOutcome outcome = StepOutcome::no_objective;
  Mode mode = Mode::none;
  Submode submode = Submode::none;
  double range = 0;      // m
  double relevance = 0;  // [0, 1]
  double pwt = 0;        // relevance x params.pwt, when outcome == objective
  ObjectiveStatus objective_status = ObjectiveStatus::no_mode;
  ivp::Grid values;      // [0, 100] when outcome == objective, else empty
  std::vector<ivp::Constraint> constraints;  // with values: hard limits for the helm's solver
  std::string message;   // the reason, for no_safe_option and completed
};

/// deg/s: ownship is "turning" (for step()'s steering rule) at this rate or more. Above the
/// PID's wander on a steady course, well below a deliberate turn (the suite's and the thesis's
/// vessels turn at about 8-20 deg/s).
inline constexpr double kTurningRate = 2;

class AvdColregs {
 public:
  /// Throws std::invalid_argument (ColregsParams::validate) for bad parameters.
  explicit AvdColregs(ColregsParams p);

  /// One iteration at time t (s, non-decreasing; used for the contact's turn-rate history) with
  /// ownship and contact states. `steering`: the course and speed ownship is steering (the helm's
  /// last decision), when known. While ownship is turning towards it (its heading over the last
  /// 4-5 s changing at kTurningRate or more, towards the steered course) the classifier gets it,
  /// so a stand-on duty that begins in the middle of a turn keeps the course being turned to;
  /// otherwise ownship's heading and speed (ModeClassifier::update). Once completed, every later
  /// call returns completed.
  StepResult step(const ivp::Domain& d, const cpa::Track& os, const cpa::Track& cn, double t,
                  std::optional<Steering> steering = std::nullopt);

  bool completed() const { return completed_; }
  const ModeClassifier& classifier() const { return modes_; }
  const ColregsParams& params() const { return p_; }

 private:
  const cpa::CourseTable& courses_for(const ivp::Axis& course);

  ColregsParams p_;
  ModeClassifier modes_;
  HeadingHistory cn_headings_;
  HeadingHistory os_headings_;  // ownship's, for the steering rule of step()
  bool completed_ = false;
  std::optional<cpa::CourseTable> courses_;  // cached for courses_axis_
  ivp::Axis courses_axis_;
};

}  // namespace forehand::colregs
