#pragma once

#include "marine/pid.hpp"
#include "mission/fields.hpp"

namespace forehand::vehicles {

/// The pid: block of a vessel (pMarinePID names, lower case).
struct PidConfig {
  marine::MarinePidParams params;
  double rate = 10;  // Hz
};

template <class V>
void visit(V& v, PidConfig& c) {
  using mission::Limits;
  auto& p = c.params;
  v("rate", c.rate, "iterations per mission second", Limits{0, 1000, true, false});
  v("yaw_pid_kp", p.yaw_kp, "heading proportional gain", Limits::at_least(0));
  v("yaw_pid_kd", p.yaw_kd, "heading derivative gain", Limits::at_least(0));
  v("yaw_pid_ki", p.yaw_ki, "heading integral gain", Limits::at_least(0));
  v("yaw_pid_integral_limit", p.yaw_integral_limit, "heading integral clamp", Limits::at_least(0));
  v("speed_pid_kp", p.speed_kp, "speed proportional gain (used when speed_factor = 0)", Limits::at_least(0));
  v("speed_pid_kd", p.speed_kd, "speed derivative gain", Limits::at_least(0));
  v("speed_pid_ki", p.speed_ki, "speed integral gain", Limits::at_least(0));
  v("speed_pid_integral_limit", p.speed_integral_limit, "speed integral clamp", Limits::at_least(0));
  v("maxrudder", p.max_rudder, "rudder limit, percent", Limits{0, 100, true, false});
  v("maxthrust", p.max_thrust, "thrust limit, percent", Limits{0, 100, true, false});
  v("speed_factor", p.speed_factor, "thrust = desired speed x factor (0 = speed PID)", Limits::between(0, 100));
  v("tardy_helm_threshold", p.tardy_helm_threshold, "seconds without DESIRED before all-stop", Limits::above(0));
  v("tardy_nav_threshold", p.tardy_nav_threshold, "seconds without NAV before all-stop", Limits::above(0));
}

}  // namespace forehand::vehicles
