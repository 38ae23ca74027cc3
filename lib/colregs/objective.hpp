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

/// headon mode (AOF_R14, Rule 14): cpa_utility plus a bearing-rate reward for making the contact
/// draw left: with r the candidate's bearing rate and r0 = -2 v_cn / R (deg/s, both vessels turning
/// square to the line of sight to their starboard at the contact's speed), 100 min(1, r / r0) when
/// r0 < 0 and r < 0, else 0, added only where the CPA utility is > 0. Values in [0, 200]. The
/// rule itself (which passes are allowed) is headon_rule().
ivp::Grid headon_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                           double min_u, double max_u, double horizon);

/// overtaking mode (AOF_R13): overtaking_utility of the CPA within `horizon`.
ivp::Grid overtaking_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                               double min_u, double max_u, double horizon);

// The rules as masks (true = allowed). `ref` is the encounter's reference course (deg) and `tol`
// the port_turn_tolerance: a course more than tol to port of ref is an alteration to port.
// Crossings and passings count within `horizon` s only.

/// Courses that are not an alteration to port of `ref` (every speed).
ivp::Mask no_port_alteration(const ivp::Domain& d, double ref, double tol);
/// Courses that are not an alteration to starboard of `ref` (every speed).
ivp::Mask no_starboard_alteration(const ivp::Domain& d, double ref, double tol);

/// Courses that keep ownship's total turn within `max` deg either way (every speed): ownship at
/// `heading` has turned `turned` deg (unwrapped, + starboard) since the reference, and a course
/// adds its shortest turn from `heading`. Every course when max >= 360.
ivp::Mask within_total_turn(const ivp::Domain& d, double heading, double turned, double max);

/// Rule 14: no alteration to port, no starboard-to-starboard pass of the contact's beam, and
/// (ownship on the contact's port side) no crossing of the contact's bow.
ivp::Mask headon_rule(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s, double ref,
                      double tol, double horizon);

/// Rules 15/16, the vessel on ownship's starboard side: never an alteration to port; submode stern
/// also forbids crossing the contact's bow (pass astern). Other submodes: no alteration to port only.
ivp::Mask giveway_rule(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                       Submode submode, double ref, double tol, double horizon);

/// Rule 13, keep clear and complete the pass: a moving candidate must pass the contact's beam
/// within `horizon` on the submode's side (port or starboard; other submodes: either side), so
/// neither following astern nor the wrong side is allowed. Stopping (speed 0) is allowed.
ivp::Mask overtaking_rule(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                          Submode submode, double horizon);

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
  /// Hard limits for the helm's solver (ivp::Constraint), with `values` for ok and relaxed_to_cpa:
  /// * safety: CPA >= the collision distance (every mode but stand-on, which holds course and speed);
  /// * rule: the mode's rule mask (headon, giveway, overtaking; in extremis: no turn towards the
  ///   contact's side, Rule 17(c));
  /// * ample: CPA >= max_util_cpa_dist, for the give-way roles (headon, giveway, overtaking): the
  ///   give-way vessel acts early and substantially (Rules 8, 16) when it can; and, after it (so
  ///   dropped later), in every mode but stand-on once the reference is set: the total turn within
  ///   max_alteration (within_total_turn), so that ownship unwinds rather than going round (a
  ///   round turn is poor seamanship where a speed reduction or a smaller turn will do); handed
  ///   over only when it rules a course out (|turned| + 180 > max_alteration).
  std::vector<ivp::Constraint> constraints;
  std::string reason;
};

/// The objective for the classifier's current mode and submode (spec 5.5), normalised to [0, 100],
/// and its constraints. Horizons: kCpaHorizon for cpa, giveway and inextremis; time_on_leg for
/// headon and overtaking. Status relaxed_to_cpa: this contact's rule and safety constraints
/// together allow no point (the helm's solver will drop the rule; Rules 2(b), 17(b)).
ModeObjective mode_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ColregsParams& p,
                             const ModeClassifier& modes, const ContactState& s);

}  // namespace forehand::colregs
