#pragma once

#include "marine/sim_model.hpp"
#include "mission/fields.hpp"

namespace forehand::vehicles {

/// The sim: block of a vessel.
struct SimConfig {
  marine::SimParams model;
  std::vector<geom::Vec2> thrust_map;  // (thrust, speed) pairs; empty = thrust / thrust_factor
  double rate = 10;          // Hz
  double report_rate = 2;    // Hz of NODE_REPORT_LOCAL (pNodeReporter lives in the sim)
};

template <class V>
void visit(V& v, SimConfig& c) {
  using mission::Limits;
  auto& m = c.model;
  v("rate", c.rate, "iterations per mission second", Limits{0, 1000, true, false});
  v("report_rate", c.report_rate, "node reports per mission second", Limits{0, 100, true, false});
  v("turn_rate", m.turn_rate, "turn rate scale: deg/s at full rudder and thrust 50", Limits::between(0, 100));
  v("thrust_factor", m.thrust_factor, "speed = thrust / thrust_factor", Limits::at_least(0));
  v("thrust_map", c.thrust_map, "optional [thrust, speed] pairs replacing thrust_factor");
  v("thrust_reflect", m.thrust_reflect, "mirror the thrust map for negative thrust");
  v("max_acceleration", m.max_acceleration, "m/s^2, 0 = unlimited", Limits::at_least(0));
  v("max_deceleration", m.max_deceleration, "m/s^2, 0 = unlimited", Limits::at_least(0));
  v("turn_speed_loss", m.turn_speed_loss, "fraction of speed lost at full rudder", Limits::between(0, 1));
  v("turn_rate_speed_scaled", m.turn_rate_speed_scaled, "uSimMarineV22: turn rate grows with speed up to full_turn_speed");
  v("full_turn_speed", m.full_turn_speed, "m/s at which the V22 turn rate is full", Limits::above(0));
  v("rotate_speed", m.rotate_speed, "heading drift, deg/s");
  v("drift_x", m.drift_x, "water current east, m/s");
  v("drift_y", m.drift_y, "water current north, m/s");
}

}  // namespace forehand::vehicles
