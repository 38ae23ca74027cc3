#pragma once
// The AvdColregs objective over the helm's course x speed grid (spec 5.5), its priority weight
// policy (5.6) and completion (5.7). Grids follow ivp::Grid: rows = course index, cols = speed index.
//
// Every per-mode builder evaluates the closed-form CPA at every grid point (MOOS fits a piecewise
// linear function to 3x3-point pieces and evaluates that; ours is the exact grid the fit
// approximates).

#include <string>

#include "colregs/contact_state.hpp"
#include "colregs/mode.hpp"
#include "colregs/params.hpp"
#include "cpa/cpa.hpp"
#include "ivp/domain.hpp"
#include "ivp/objective.hpp"

namespace forehand::colregs {

/// AOF_CPA's utility of a CPA distance (m): 0 below min_u, 100 above max_u, else
/// 25 + 75 (cpa - min_u) / (max_u - min_u). Precondition min_u < max_u.
double cpa_utility(double cpa, double min_u, double max_u);
/// AOF_R13's variant: 0 below min_u, 100 above max_u, else 15 + 85 (cpa - min_u) / (max_u - min_u).
double overtaking_utility(double cpa, double min_u, double max_u);

/// The collision distance the objectives use (m): min_util_cpa_dist, or range / 2 when the contact
/// is already that close (otherwise every option would score 0 and the function say nothing).
double effective_min_util(double range, const ColregsParams& p);

/// Relevance in [0, 1] at range R (m) (spec 5.6): 0 at R >= pwt_outer_dist, 1 at R <= pwt_inner_dist,
/// else p = (outer - R) / (outer - inner) graded as p (linear), p^2 (quadratic) or p^1.5 (quasi).
double relevance(double range, const ColregsParams& p);

/// True when the behavior is done with this contact: range (m) >= 1.1 x completed_dist (spec 5.7).
bool is_complete(double range, const ColregsParams& p);

// Per-mode shapes, not normalised. `courses` must be built from d.course (std::invalid_argument if
// its size differs). min_u / max_u are the CPA utility bounds in m (min_u < max_u), horizons in s.

/// cpa mode: cpa_utility of the CPA within `horizon` at every grid point.
ivp::Grid cpa_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                        double min_u, double max_u, double horizon);

/// headon mode (AOF_R14, Rule 14). 0 where the candidate passes the contact's beam on its starboard
/// side (a starboard-to-starboard pass), and 0 where ownship is on the contact's port side and the
/// candidate crosses the contact's bow (crossing ahead to starboard). Elsewhere cpa_utility plus a
/// bearing-rate reward for making the contact draw left: with r the candidate's bearing rate and
/// r0 = -2 v_cn / R (deg/s, both vessels turning square to the line of sight to their starboard at
/// the contact's speed), 100 min(1, r / r0) when r0 < 0 and r < 0, else 0. Values lie in [0, 200].
/// Unlike a literal reading of spec 5.5 the reward is added only where the CPA utility is > 0, so
/// a candidate inside the collision distance never scores on bearing rate alone.
ivp::Grid headon_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                           double min_u, double max_u, double horizon);

/// giveway mode (AOF_R16, Rules 15/16). A candidate is a starboard turn when its course lies in
/// (0, 180] degrees clockwise of ownship's heading (holding the heading is not a starboard turn).
/// Submode stern: 0 if it crosses the contact's bow; a non-starboard candidate must also cross the
/// contact's stern line. Submode bow: a starboard turn must cross the bow. Survivors get cpa_utility.
ivp::Grid giveway_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                            Submode submode, double min_u, double max_u, double horizon);

/// overtaking mode (AOF_R13, Rule 13): overtaking_utility, then 0 where a moving candidate passes the
/// contact's beam on the side other than `submode` (port or starboard; other submodes: no side rule).
ivp::Grid overtaking_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                               Submode submode, double min_u, double max_u, double horizon);

/// standon / standon_ot (Rule 17, keep course and speed): course part 100 at `heading` (deg), 25 at
/// +/-20 deg, 0 at 180 deg (linear between, circular); speed part 100 at `speed` (m/s), 50 at 0.1 and at
/// speed + 0.4, 0 at the domain's speed ends (linear between; knots outside the axis or out of order
/// are left out); coupled 50/50 with ivp::couple. Values in [0, 100].
ivp::Grid standon_objective(const ivp::Domain& d, double heading, double speed);

/// Outcome of building the objective.
enum class ObjectiveStatus {
  ok,              // the mode's function has a safe option; `values` is it, normalised to [0, 100]
  relaxed_to_cpa,  // the COLREGS-shaped function (headon / giveway / overtaking) left no option
                   // with utility > 0 but the plain CPA function has one: departing from the rule
                   // to avoid immediate danger (Rules 2(b), 17(b)); `values` is the CPA function
  no_safe_option,  // no (course, speed) reaches a CPA of at least the collision distance;
                   // `values` is empty and `reason` says why. The helm must stop the vessel.
  no_mode,         // mode none: the behavior has nothing to say; `values` is empty
};

std::string_view to_string(ObjectiveStatus s);

struct ModeObjective {
  ObjectiveStatus status = ObjectiveStatus::no_mode;
  ivp::Grid values;  // [0, 100] for ok and relaxed_to_cpa, else empty
  std::string reason;
};

/// The objective for the classifier's current mode and submode (spec 5.5), normalised to [0, 100].
/// Horizons: kCpaHorizon for cpa, giveway and inextremis; time_on_leg for headon and overtaking.
ModeObjective mode_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ColregsParams& p,
                             const ModeClassifier& modes, const ContactState& s);

}  // namespace forehand::colregs
