#pragma once
// Kinematic vessel model of uSimMarine (spec section 1.4): thrust and rudder in, pose out.
// Pure functions so the physics can be tested without any app or bus around it.

#include <utility>
#include <vector>

namespace forehand::marine {

/// Simulator parameters. Defaults are the classic uSimMarine values that MISSION.md fixes.
struct SimParams {
  /// Turn-rate scale in [0, 100]: heading rate = rudder * turn_rate/100 * thrust/50, deg/s.
  double turn_rate = 70;
  /// Speed (m/s) = thrust / thrust_factor while the map has no positive pair; >= 0, 0 gives 0 m/s.
  double thrust_factor = 20;
  /// Optional (thrust, speed m/s) pairs, any order; thrust in [-100, 100]. Empty = use the factor.
  std::vector<std::pair<double, double>> thrust_map;
  /// Negative thrust without negative pairs mirrors the positive side instead of giving 0 m/s.
  bool thrust_reflect = false;
  /// Speed-up limit in m/s^2, >= 0; 0 = unlimited.
  double max_acceleration = 0;
  /// Slow-down limit in m/s^2, >= 0; 0 = unlimited.
  double max_deceleration = 0.5;
  /// L in [0, 1]: commanded speed is scaled by (1 - L*|rudder|/100) in a turn.
  double turn_speed_loss = 0.85;
  /// V22 behaviour: effective turn_rate is scaled by clip(speed / full_turn_speed, 0, 1).
  bool turn_rate_speed_scaled = false;
  /// Speed in m/s at and above which the full turn_rate applies; > 0. Used only when scaled.
  double full_turn_speed = 5;
  /// Heading drift in deg/s, added even when the vessel is stopped.
  double rotate_speed = 0;
  /// Water current in m/s along +x (east) and +y (north).
  double drift_x = 0, drift_y = 0;
};

/// Checks every field. Throws std::invalid_argument whose message names the bad field and the
/// allowed range. The other functions here assume parameters that passed this check.
void validate(const SimParams& params);

/// Vessel pose: x, y in metres (east, north), compass heading in degrees [0, 360), speed in m/s.
struct SimState {
  double x = 0, y = 0, heading = 0, speed = 0;
};

/// Actuator commands: rudder in [-100, 100] (positive = starboard), thrust in percent.
/// Rudder beyond +-100 is clipped; thrust is used as given, as uSimMarine does.
struct Actuation {
  double rudder = 0, thrust = 0;
};

/// Speed in m/s that `thrust` maps to (spec 1.4 step 1.2), before the turn penalty.
double thrust_to_speed(const SimParams& params, double thrust);

/// Commanded speed in m/s: thrust_to_speed times the turn penalty (1 - L*|rudder|/100).
double commanded_speed(const SimParams& params, const Actuation& act);

/// Rudder-induced heading rate in deg/s (positive = clockwise) at new speed `speed` m/s.
/// Returns 0 when speed == 0. Excludes rotate_speed, which propagate() adds on top.
double turn_rate_dps(const SimParams& params, const Actuation& act, double speed);

/// Step 1 alone: the new speed in m/s after dt seconds, rate-limited from `prev_speed`, before
/// propagate() averages it with the old speed. Returns prev_speed when dt <= 0.
double next_speed(const SimParams& params, double prev_speed, const Actuation& act, double dt);

/// One uSimMarine iterate of dt seconds: speed, then heading, then position (spec 1.4).
/// Position moves at the mean of the old and new speeds along the circular mean of the old and
/// new headings, plus drift; the returned speed is that mean speed. dt <= 0 returns `state`.
SimState propagate(const SimParams& params, const SimState& state, const Actuation& act, double dt);

}  // namespace forehand::marine
