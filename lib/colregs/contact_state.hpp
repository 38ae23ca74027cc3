#pragma once
// The ownship/contact geometry AvdColregs derives each iteration (spec 5.2,
// IvPContactBehavior::updatePlatformInfo), from the two vessels' current states.

#include <deque>
#include <optional>
#include <utility>

#include "cpa/cpa.hpp"

namespace forehand::colregs {

// Sides of a point relative to a vessel, from the point's relative bearing rel (deg, [0, 360)) off
// the vessel's bow (spec conventions, MOOS AngleUtils). The boundaries overlap on purpose: 180 is
// both port and starboard, 90 and 270 are both fore and aft, and 0 is starboard only.
inline bool is_starboard(double rel) { return rel >= 0 && rel <= 180; }
inline bool is_port(double rel) { return rel >= 180 && rel < 360; }
inline bool is_fore(double rel) { return rel <= 90 || rel >= 270; }
inline bool is_aft(double rel) { return rel >= 90 && rel <= 270; }

/// CPA horizon (s) of os_cpa_dist and of the cpa and give-way objectives (a literal 120 in V19).
inline constexpr double kCpaHorizon = 120;

/// Everything the mode classifier reads, for ownship `os` and contact `cn` at one instant.
/// Names follow MOOS: "os_cn_rel_bng" is the bearing of cn off os's bow; "os_port_of_cn" means os
/// lies on cn's port side. Predictions assume both vessels hold their current course and speed.
struct ContactState {
  cpa::Track os;
  cpa::Track cn;
  double range = 0;          // m
  double os_cn_rel_bng = 0;  // deg [0, 360): contact off ownship's bow
  double cn_os_rel_bng = 0;  // deg [0, 360): ownship off the contact's bow
  bool os_fore_of_cn = false, os_aft_of_cn = false, os_port_of_cn = false, os_star_of_cn = false;
  bool cn_fore_of_os = false, cn_aft_of_os = false, cn_port_of_os = false, cn_star_of_os = false;
  double rate_of_closure = 0;  // m/s, > 0 closing
  double bearing_rate = 0;     // deg/s of the bearing os -> cn
  // Passings and crossings count only within kCpaHorizon (a later one is reported as none).
  cpa::BeamPassing os_passes_cn;   // ownship passes the contact's beam
  cpa::BeamPassing cn_passes_os;   // the contact passes ownship's beam
  cpa::LineCrossing os_crosses_cn;  // ownship crosses the contact's bow-stern line
  cpa::LineCrossing cn_crosses_os;  // the contact crosses ownship's bow-stern line
  double os_cpa_dist = 0;      // m, CPA on the current course and speed within kCpaHorizon

  bool closing() const { return rate_of_closure > 0; }
  bool opening() const { return rate_of_closure < 0; }
};

/// Derives the state of `cn` relative to `os` (spec 5.2). Coincident vessels have range 0 and both
/// relative bearings equal to 360 - heading wrapped (MOOS relAng returns 0 for a == b).
ContactState contact_state(const cpa::Track& os, const cpa::Track& cn);

/// Gap (m) between ownship's hard-starboard turn circle (radius turn_radius, m, >= 0, tangent to
/// ownship's heading at its position) and the contact's track line (infinite, through the contact
/// along its heading): max(0, distance(circle centre, line) - radius). With radius 0 it is
/// ownship's distance to the line.
double turn_gap(const cpa::Track& os, const cpa::Track& cn, double turn_radius);

/// The contact's recent headings, for the turn-rate estimate of the stand-on submode (spec 5.4).
/// Keeps samples of the last 5 s.
class HeadingHistory {
 public:
  /// Adds a heading (deg) at time t (s). Samples older than 5 s before t are dropped; a sample
  /// earlier than the newest one clears the history first (time went backwards).
  void add(double t, double heading);
  /// Turn rate (deg/s, positive = turning to starboard) between the oldest and newest samples,
  /// the heading change wrapped to (-180, 180]; none until the samples span at least 4 s.
  std::optional<double> turn_rate() const;
  void clear() { samples_.clear(); }

 private:
  std::deque<std::pair<double, double>> samples_;  // (t, heading)
};

}  // namespace forehand::colregs
