#pragma once
// Closest point of approach (CPA) between ownship on a candidate (course, speed) and a contact
// that holds its course and speed: the engine behind MOOS-IvP's CPAEngine / CPXEngineOG
// (spec section 6). Positions are local metres (x east, y north), headings compass degrees,
// speeds m/s, times seconds from now.
//
// Where we follow MOOS and where we deliberately do not:
// * Same closed form: the squared range d^2(t) = k2 t^2 + k1 t + k0 is minimised over
//   t in (0, horizon]; when the minimum is at t <= 0 (the range is already opening or constant)
//   the answer is the current range at time 0, and a minimum past the horizon is cut to the
//   horizon. Negative speeds count as 0.
// * Exact trigonometry. MOOS looks sin/cos up in 360-entry tables indexed by the integer part of
//   the heading, so a fractional heading (NAV_HEADING 37.8) is evaluated as 37. We use the heading
//   itself. On a 1-degree course domain the two agree; elsewhere ours is the correct answer, and
//   the only parity cost is a sub-degree difference on ownship's own current-heading queries.
// * No early-outs. MOOS returns the current range early when the candidate opens the range
//   (closing contact: v >= s / cos(...); opening contact: v <= -s / cos(...), with a 1e-4 guard on
//   the cosine). Algebraically those tests are "rate of closure <= 0", for which the closed form
//   gives t* <= 0 and the same current range, so dropping them changes nothing except within the
//   1e-4 cosine guard band, where MOOS reports the current range for a candidate that in fact
//   closes at under 1e-4 of its speed. We give the true CPA there.
// * k2 is |v_own - v_contact|^2, computed from the relative velocity, so it is never negative;
//   MOOS's "k2 < 0 -> current range" guard (a rounding artefact of its expanded form) is moot.
// * Constructors take positions as Vec2 (x, y), not MOOS's y-before-x argument lists.
// * Rate of closure is exact at right angles by construction (a dot product), so MOOS's "set the
//   cosine to 0 at exactly 90/270 degrees" is not needed; magnitudes below 1e-9 m/s are reported as 0
//   so that sign tests (opening = ROC < 0) do not flip on rounding noise.
// * Bow/stern crossing and beam passing are solved exactly in the contact's frame, with offsets under
//   1e-9 m counted as "on the line" and closing speeds under 1e-9 m/s as "parallel". MOOS's quirk
//   that crossesBow() is true for ownship sitting on the contact's stern line is not kept: on the
//   line, ahead of the contact counts as the bow and astern as the stern.

#include <Eigen/Core>

#include "geom/angles.hpp"
#include "ivp/domain.hpp"
#include "ivp/objective.hpp"

namespace forehand::cpa {

/// A vessel's kinematic state. pos in local metres, heading compass degrees, speed m/s
/// (a negative speed is treated as 0).
struct Track {
  geom::Vec2 pos{0, 0};
  double heading = 0;
  double speed = 0;
};

/// Closest approach of one candidate.
struct Approach {
  double distance = 0;  // m
  double time = 0;      // s from now, in [0, horizon]; 0 when the range never decreases
};

/// Where the candidate track meets the contact's bow-stern line (its track line extended both ways).
struct LineCrossing {
  bool crosses = false;  // true when ownship reaches the line in the future (or is on it now)
  double time = -1;      // s until the crossing; -1 when it does not cross
  double along = 0;      // m along the contact's heading from the contact at the crossing: > 0 ahead
  /// Crosses ahead of the contact (at the contact itself counts as the bow: it is a collision).
  bool bow() const { return crosses && along >= 0; }
  bool stern() const { return crosses && along < 0; }
  /// MOOS's bow distance: `along` for a bow crossing, else -1.
  double bow_dist() const { return bow() ? along : -1.0; }
};

/// Where the candidate passes the contact's beam (the line through the contact at right angles
/// to its heading), i.e. overtakes it or is overtaken / met.
struct BeamPassing {
  bool passes = false;  // true when ownship reaches the beam in the future (or is on it now, moving)
  double time = -1;     // s until the passing; -1 when it does not pass
  double lateral = 0;   // m from the contact at the passing, + = contact's starboard side
  bool port() const { return passes && lateral < 0; }
  bool starboard() const { return passes && lateral > 0; }
};

/// Unit heading vectors (sin c, cos c) for every course of a domain axis, computed once and shared
/// by every grid evaluation over that axis.
class CourseTable {
 public:
  explicit CourseTable(const ivp::Axis& course);

  int size() const { return static_cast<int>(ux_.size()); }
  const ivp::Line& ux() const { return ux_; }  // east components
  const ivp::Line& uy() const { return uy_; }  // north components
  geom::Vec2 unit(int i) const { return {ux_(i), uy_(i)}; }

 private:
  ivp::Line ux_;
  ivp::Line uy_;
};

/// CPA engine for one ownship position against one contact. Immutable and cheap to build; build a
/// new one each iteration. Candidate courses are compass degrees (any value; wrapped), speeds m/s.
/// Methods taking `horizon` throw std::invalid_argument when it is NaN or negative (+inf is fine:
/// no cut-off).
class CpaEngine {
 public:
  CpaEngine(const geom::Vec2& own_pos, const Track& contact);

  /// Current range, m.
  double range() const { return range_; }
  const Track& contact() const { return contact_; }
  const geom::Vec2& own_pos() const { return own_pos_; }

  /// Closest approach within [0, horizon] s for ownship on (course, speed).
  Approach approach(double course, double speed, double horizon) const;
  /// The same for a unit heading vector (as from a CourseTable).
  Approach approach(const geom::Vec2& unit, double speed, double horizon) const;
  double cpa_distance(double course, double speed, double horizon) const {
    return approach(course, speed, horizon).distance;
  }
  double cpa_time(double course, double speed, double horizon) const {
    return approach(course, speed, horizon).time;
  }

  /// Range after t >= 0 seconds on (course, speed), m (MOOS getARange).
  double range_at(double course, double speed, double t) const;

  /// Rate of closure, m/s: -d(range)/dt at t = 0. Positive when closing, negative when opening.
  /// At zero range the range can only open, so it is -|relative velocity|.
  double rate_of_closure(double course, double speed) const;
  double rate_of_closure(const geom::Vec2& unit, double speed) const;

  /// Rate of change of the compass bearing from ownship to the contact, deg/s (positive:
  /// the bearing moves clockwise). 0 at zero range.
  double bearing_rate(double course, double speed) const;
  double bearing_rate(const geom::Vec2& unit, double speed) const;

  /// Where (course, speed) meets the contact's bow-stern line.
  LineCrossing line_crossing(double course, double speed) const;
  LineCrossing line_crossing(const geom::Vec2& unit, double speed) const;

  /// Where (course, speed) passes the contact's beam.
  BeamPassing beam_passing(double course, double speed) const;
  BeamPassing beam_passing(const geom::Vec2& unit, double speed) const;

  /// CPA distance (m) for every grid point: rows = course index of `courses`, columns = speed
  /// index of `speed`. Vectorised; equals approach(course_i, speed_j, horizon).distance.
  ivp::Grid cpa_grid(const CourseTable& courses, const ivp::Axis& speed, double horizon) const;
  /// Convenience: builds the CourseTable for d.course.
  ivp::Grid cpa_grid(const ivp::Domain& d, double horizon) const;

 private:
  geom::Vec2 own_pos_;
  Track contact_;
  geom::Vec2 rel_;      // ownship minus contact, m
  geom::Vec2 cn_vel_;   // contact velocity, m/s
  geom::Vec2 cn_fwd_;   // unit vector of the contact's heading
  geom::Vec2 cn_stbd_;  // unit vector to the contact's starboard
  double range_;
  double along_;     // rel_ along the contact's heading, m
  double lateral_;   // rel_ to the contact's starboard, m
  double cn_speed_;  // contact speed, >= 0
};

/// Closest approach of ownship on its current heading and speed, within horizon s.
Approach current_approach(const Track& own, const Track& contact, double horizon);

/// Speed component (m/s) of a vessel at (heading, speed) along `along_heading` (MOOS speedInHeading).
double speed_in_heading(double heading, double speed, double along_heading);

}  // namespace forehand::cpa
