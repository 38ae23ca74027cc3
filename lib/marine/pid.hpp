#pragma once
// Heading and speed control of pMarinePID (spec section 2): a scalar PID and the marine control
// law built from two of them. No I/O; the app feeds inputs with their receive times.

#include <deque>

namespace forehand::marine {

/// The ScalarPID of spec 2.3. The derivative is the mean of at most the last 9 finite differences.
/// The integral accumulates only while ki > 0 (otherwise it is reset to 0) and is clamped to
/// |integral_limit|; the output is clamped to |output_limit|.
class ScalarPid {
 public:
  /// Gains in output units per error unit (kp), per error unit per second (kd) and per error
  /// unit-second (ki). integral_limit and output_limit are in output units; signs are ignored.
  struct Gains {
    double kp = 0, kd = 0, ki = 0, integral_limit = 0, output_limit = 100;
  };

  explicit ScalarPid(Gains gains);

  /// Returns the control output for `error` measured at time t_seconds. The first call (after
  /// construction or reset) has no derivative. A t equal to or earlier than the previous call's
  /// returns the previous output and changes nothing.
  double run(double error, double t_seconds);

  /// Forgets all history: the next run() is a first call.
  void reset();

  /// Replaces the gains and keeps the history; ki <= 0 clears the integral on the next run().
  void set_gains(Gains gains) { gains_ = gains; }
  const Gains& gains() const { return gains_; }

  /// Last output, in output units.
  double output() const { return output_; }
  /// Last averaged derivative, error units per second.
  double derivative() const { return derivative_; }
  /// Current integral term (already multiplied by ki), output units.
  double integral() const { return integral_; }

 private:
  Gains gains_;
  bool started_ = false;
  double prev_error_ = 0, prev_t_ = 0;
  double output_ = 0, derivative_ = 0, integral_ = 0;
  std::deque<double> differences_;  // most recent last, at most 9 entries
};

/// pMarinePID parameters. Defaults are the MISSION.md values.
struct MarinePidParams {
  /// Heading loop: rudder units per degree (kp), per deg/s (kd), per degree-second (ki);
  /// integral limit in rudder units.
  double yaw_kp = 0.4, yaw_kd = 0.1, yaw_ki = 0, yaw_integral_limit = 0.07;
  /// Speed loop (used only when speed_factor == 0): thrust units per m/s error etc.
  double speed_kp = 1.0, speed_kd = 0, speed_ki = 0, speed_integral_limit = 0.07;
  /// Output limits: rudder in (0, 100], thrust in (0, 100].
  double max_rudder = 100, max_thrust = 100;
  /// Thrust per m/s of desired speed, >= 0. Nonzero selects open-loop thrust = speed * factor.
  double speed_factor = 20;
  /// Seconds (> 0) after which desired values count as stale.
  double tardy_helm_threshold = 2.0;
  /// Seconds (> 0) after which navigation values count as stale.
  double tardy_nav_threshold = 2.0;
};

/// Throws std::invalid_argument whose message names the bad field and the allowed range.
void validate(const MarinePidParams& params);

/// The pMarinePID control law (spec 2.4 to 2.6), with the V22 behaviour of a full all-stop
/// (rudder and thrust 0) while any input is stale.
class MarinePid {
 public:
  /// Validates `params` (see validate()) and throws std::invalid_argument when they are bad.
  explicit MarinePid(MarinePidParams params);

  /// One control decision. Zeros unless ready and not stale.
  struct Output {
    double rudder = 0;   ///< [-max_rudder, max_rudder], positive = starboard
    double thrust = 0;   ///< [0, max_thrust]; never negative
    bool stale = false;  ///< an input was older than its threshold, so this is an all-stop
    bool ready = false;  ///< desired and nav values have each arrived at least once
  };

  /// Stores the helm's desired heading (compass degrees) and speed (m/s), received at mission
  /// time t seconds. Throws std::invalid_argument on non-finite values.
  void set_desired(double heading_deg, double speed_mps, double t);

  /// Stores the vessel's heading (compass degrees) and speed (m/s), received at mission time t
  /// seconds. Throws std::invalid_argument on non-finite values.
  void set_nav(double heading_deg, double speed_mps, double t);

  /// Rudder and thrust at mission time t seconds. Not ready (zeros) until both desired and nav
  /// values have arrived once. Stale (zeros, stale = true) while either is older than its
  /// threshold. Heading error is angle180(current - desired) and rudder = -PID(error), so a
  /// desired heading clockwise of the current one gives positive rudder. Thrust below 0.01 or a
  /// |desired speed| <= 0.001 m/s gives thrust 0, and thrust 0 gives rudder 0.
  Output update(double t);

 private:
  double compute_thrust(double t);

  MarinePidParams params_;
  ScalarPid yaw_pid_;
  ScalarPid speed_pid_;
  bool has_desired_ = false, has_nav_ = false;
  double desired_heading_ = 0, desired_speed_ = 0, desired_t_ = 0;
  double nav_heading_ = 0, nav_speed_ = 0, nav_t_ = 0;
  double thrust_ = 0;  // last thrust produced; the closed speed loop is incremental on it
};

}  // namespace forehand::marine
