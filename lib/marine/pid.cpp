#include "marine/pid.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

#include "geom/angles.hpp"

namespace forehand::marine {
namespace {

// ScalarPID keeps this many finite differences; their mean smooths the derivative of a noisy error.
constexpr std::size_t kDerivativeWindow = 9;

// V22 treats smaller thrust as zero so that a near-zero command also stops the rudder.
constexpr double kMinThrust = 0.01;
// Classic pMarinePID: a desired speed this small means stop.
constexpr double kStopSpeed = 0.001;

void require(bool ok, const char* field, double value, const char* allowed) {
  if (ok) return;
  std::ostringstream msg;
  msg << "MarinePidParams." << field << " = " << value << " is invalid: allowed " << allowed;
  throw std::invalid_argument(msg.str());
}

void require_non_negative(const char* field, double value) {
  require(value >= 0 && std::isfinite(value), field, value, ">= 0 (finite)");
}

void require_positive(const char* field, double value) {
  require(value > 0 && std::isfinite(value), field, value, "> 0 (finite)");
}

void require_finite_input(const char* what, double heading, double speed) {
  if (std::isfinite(heading) && std::isfinite(speed)) return;
  std::ostringstream msg;
  msg << "MarinePid::" << what << ": heading " << heading << " and speed " << speed
      << " must both be finite";
  throw std::invalid_argument(msg.str());
}

}  // namespace

ScalarPid::ScalarPid(Gains gains) : gains_(gains) {}

void ScalarPid::reset() {
  started_ = false;
  prev_error_ = prev_t_ = 0;
  output_ = derivative_ = integral_ = 0;
  differences_.clear();
}

double ScalarPid::run(double error, double t_seconds) {
  double dt = 0;
  if (started_) {
    dt = t_seconds - prev_t_;
    // dt == 0 is a repeated call; dt < 0 is a clock step back. Neither says anything new.
    if (!(dt > 0)) return output_;
    differences_.push_back((error - prev_error_) / dt);
    if (differences_.size() > kDerivativeWindow) differences_.pop_front();
    derivative_ = std::accumulate(differences_.begin(), differences_.end(), 0.0) /
                  static_cast<double>(differences_.size());
  }
  started_ = true;
  prev_error_ = error;
  prev_t_ = t_seconds;

  if (gains_.ki > 0) {
    const double limit = std::fabs(gains_.integral_limit);
    integral_ = std::clamp(integral_ + gains_.ki * error * dt, -limit, limit);
  } else {
    integral_ = 0;
  }
  const double limit = std::fabs(gains_.output_limit);
  output_ = std::clamp(gains_.kp * error + gains_.kd * derivative_ + integral_, -limit, limit);
  return output_;
}

void validate(const MarinePidParams& p) {
  require_non_negative("yaw_kp", p.yaw_kp);
  require_non_negative("yaw_kd", p.yaw_kd);
  require_non_negative("yaw_ki", p.yaw_ki);
  require_non_negative("yaw_integral_limit", p.yaw_integral_limit);
  require_non_negative("speed_kp", p.speed_kp);
  require_non_negative("speed_kd", p.speed_kd);
  require_non_negative("speed_ki", p.speed_ki);
  require_non_negative("speed_integral_limit", p.speed_integral_limit);
  require(p.max_rudder > 0 && p.max_rudder <= 100, "max_rudder", p.max_rudder, "(0, 100]");
  require(p.max_thrust > 0 && p.max_thrust <= 100, "max_thrust", p.max_thrust, "(0, 100]");
  require_non_negative("speed_factor", p.speed_factor);
  require_positive("tardy_helm_threshold", p.tardy_helm_threshold);
  require_positive("tardy_nav_threshold", p.tardy_nav_threshold);
}

namespace {
MarinePidParams validated(MarinePidParams p) {
  validate(p);
  return p;
}
}  // namespace

MarinePid::MarinePid(MarinePidParams params)
    : params_(validated(params)),
      yaw_pid_({params_.yaw_kp, params_.yaw_kd, params_.yaw_ki, params_.yaw_integral_limit,
                params_.max_rudder}),
      speed_pid_({params_.speed_kp, params_.speed_kd, params_.speed_ki, params_.speed_integral_limit,
                  params_.max_thrust}) {}

void MarinePid::set_desired(double heading_deg, double speed_mps, double t) {
  require_finite_input("set_desired", heading_deg, speed_mps);
  desired_heading_ = heading_deg;
  desired_speed_ = speed_mps;
  desired_t_ = t;
  has_desired_ = true;
}

void MarinePid::set_nav(double heading_deg, double speed_mps, double t) {
  require_finite_input("set_nav", heading_deg, speed_mps);
  nav_heading_ = heading_deg;
  nav_speed_ = speed_mps;
  nav_t_ = t;
  has_nav_ = true;
}

double MarinePid::compute_thrust(double t) {
  double thrust = 0;
  if (params_.speed_factor != 0) {
    thrust = desired_speed_ * params_.speed_factor;
  } else {
    thrust = thrust_ + speed_pid_.run(desired_speed_ - nav_speed_, t);
  }
  if (thrust < kMinThrust) thrust = 0;  // no reverse thrust in either pMarinePID version
  thrust = std::min(thrust, params_.max_thrust);
  if (std::fabs(desired_speed_) <= kStopSpeed) thrust = 0;
  return thrust;
}

MarinePid::Output MarinePid::update(double t) {
  Output out;
  if (!has_desired_ || !has_nav_) return out;
  out.ready = true;

  if (t - desired_t_ > params_.tardy_helm_threshold || t - nav_t_ > params_.tardy_nav_threshold) {
    // All-stop. The actuators are now at zero, so the incremental speed loop restarts from zero
    // and neither loop differentiates across the gap when fresh inputs return.
    out.stale = true;
    thrust_ = 0;
    yaw_pid_.reset();
    speed_pid_.reset();
    return out;
  }

  thrust_ = compute_thrust(t);
  out.thrust = thrust_;
  if (thrust_ > 0) {  // V22 steers only while thrusting: the sim cannot turn without thrust
    const double error = geom::angle180(nav_heading_ - geom::angle180(desired_heading_));
    out.rudder = std::clamp(-yaw_pid_.run(error, t), -params_.max_rudder, params_.max_rudder);
  }
  return out;
}

}  // namespace forehand::marine
