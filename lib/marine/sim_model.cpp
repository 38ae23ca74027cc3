#include "marine/sim_model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "geom/angles.hpp"

namespace forehand::marine {
namespace {

using ThrustMap = std::vector<std::pair<double, double>>;

[[noreturn]] void reject(const std::string& field, double value, const std::string& allowed) {
  std::ostringstream msg;
  msg << "SimParams." << field << " = " << value << " is invalid: allowed " << allowed;
  throw std::invalid_argument(msg.str());
}

void require_range(const char* field, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream allowed;
    allowed << "[" << lo << ", " << hi << "]";
    reject(field, value, allowed.str());
  }
}

void require_non_negative(const char* field, double value) {
  if (!(value >= 0 && std::isfinite(value))) reject(field, value, ">= 0 (finite)");
}

void require_finite(const char* field, double value) {
  if (!std::isfinite(value)) reject(field, value, "any finite number");
}

[[noreturn]] void reject_pair(const std::pair<double, double>& pair, const std::string& why) {
  std::ostringstream msg;
  msg << "SimParams.thrust_map pair " << pair.first << ":" << pair.second << " is invalid: " << why;
  throw std::invalid_argument(msg.str());
}

// The ThrustMap::addPair rules. Checked pairwise so the pairs may come in any order.
void validate_thrust_map(const ThrustMap& map) {
  for (const auto& p : map) {
    if (!std::isfinite(p.first) || !std::isfinite(p.second)) reject_pair(p, "values must be finite");
    if (p.first < -100 || p.first > 100) reject_pair(p, "thrust must be in [-100, 100]");
    if (p.first == 0 && p.second != 0) reject_pair(p, "thrust 0 must map to speed 0");
    // The implicit (0, 0) point makes these two the non-decreasing rule against thrust 0.
    if (p.first > 0 && p.second < 0) reject_pair(p, "positive thrust may not map to a negative speed");
    if (p.first < 0 && p.second > 0) reject_pair(p, "negative thrust may not map to a positive speed");
  }
  for (std::size_t i = 0; i < map.size(); ++i) {
    for (std::size_t j = i + 1; j < map.size(); ++j) {
      const auto& a = map[i];
      const auto& b = map[j];
      if (a.first == b.first) reject_pair(b, "thrust appears twice in the map");
      const bool decreasing = (a.first < b.first) ? (a.second > b.second) : (b.second > a.second);
      if (decreasing) reject_pair(b, "speed must be non-decreasing in thrust");
    }
  }
}

// side = +1 for the positive-thrust pairs, -1 for the negative ones.
bool has_side(const ThrustMap& map, double side) {
  return std::any_of(map.begin(), map.end(), [side](const auto& p) { return side * p.first > 0; });
}

// Piecewise-linear through (0, 0) and the pairs of one side, evaluated at |thrust| = magnitude;
// flat at the outermost pair's speed beyond it. Linear scans, because maps hold a handful of pairs
// and the vector need not be sorted.
double interpolate_side(const ThrustMap& map, double side, double magnitude) {
  double lo_t = 0, lo_v = 0;        // nearest pair at or below magnitude
  double hi_t = -1, hi_v = 0;       // nearest pair above magnitude; hi_t < 0 = none
  double outer_t = 0, outer_v = 0;  // outermost pair of the side
  for (const auto& p : map) {
    const double t = side * p.first;
    if (t <= 0) continue;
    if (t > outer_t) {
      outer_t = t;
      outer_v = p.second;
    }
    if (t <= magnitude && t > lo_t) {
      lo_t = t;
      lo_v = p.second;
    }
    if (t > magnitude && (hi_t < 0 || t < hi_t)) {
      hi_t = t;
      hi_v = p.second;
    }
  }
  if (hi_t < 0) return outer_v;
  return lo_v + (hi_v - lo_v) * (magnitude - lo_t) / (hi_t - lo_t);
}

double clip_rudder(double rudder) { return std::clamp(rudder, -100.0, 100.0); }

}  // namespace

void validate(const SimParams& p) {
  require_range("turn_rate", p.turn_rate, 0, 100);
  require_non_negative("thrust_factor", p.thrust_factor);
  require_non_negative("max_acceleration", p.max_acceleration);
  require_non_negative("max_deceleration", p.max_deceleration);
  require_range("turn_speed_loss", p.turn_speed_loss, 0, 1);
  if (!(p.full_turn_speed > 0 && std::isfinite(p.full_turn_speed))) {
    reject("full_turn_speed", p.full_turn_speed, "> 0 m/s (finite)");
  }
  require_finite("rotate_speed", p.rotate_speed);
  require_finite("drift_x", p.drift_x);
  require_finite("drift_y", p.drift_y);
  validate_thrust_map(p.thrust_map);
}

double thrust_to_speed(const SimParams& p, double thrust) {
  if (thrust > 0) {
    if (has_side(p.thrust_map, 1)) return interpolate_side(p.thrust_map, 1, thrust);
    return p.thrust_factor == 0 ? 0.0 : thrust / p.thrust_factor;
  }
  if (thrust < 0) {
    if (has_side(p.thrust_map, -1)) return interpolate_side(p.thrust_map, -1, -thrust);
    return p.thrust_reflect ? -thrust_to_speed(p, -thrust) : 0.0;
  }
  return 0.0;
}

double commanded_speed(const SimParams& p, const Actuation& act) {
  const double penalty = p.turn_speed_loss * std::fabs(clip_rudder(act.rudder)) / 100.0;
  return thrust_to_speed(p, act.thrust) * (1.0 - penalty);
}

double turn_rate_dps(const SimParams& p, const Actuation& act, double speed) {
  if (speed == 0) return 0.0;  // the sim zeroes the rudder of a stopped vessel
  double rate = p.turn_rate;
  if (p.turn_rate_speed_scaled) rate *= std::clamp(speed / p.full_turn_speed, 0.0, 1.0);
  // thrust/50 is the spec's (1 + (thrust - 50)/50): no turning without thrust, double at 100.
  return clip_rudder(act.rudder) * (rate / 100.0) * (act.thrust / 50.0);
}

double next_speed(const SimParams& p, double prev_speed, const Actuation& act, double dt) {
  if (dt <= 0) return prev_speed;
  const double cmd = commanded_speed(p, act);
  if (cmd > prev_speed && p.max_acceleration > 0 && (cmd - prev_speed) / dt > p.max_acceleration) {
    return prev_speed + p.max_acceleration * dt;
  }
  if (cmd < prev_speed && p.max_deceleration > 0 && (prev_speed - cmd) / dt > p.max_deceleration) {
    return prev_speed - p.max_deceleration * dt;
  }
  return cmd;  // no lag: the speed jumps to the command whenever the limits allow
}

SimState propagate(const SimParams& p, const SimState& s, const Actuation& act, double dt) {
  // The spec skips the speed step for dt <= 0; running heading and position backwards in time
  // would be worse than holding the pose.
  if (dt <= 0) return s;
  const double v = next_speed(p, s.speed, act, dt);
  const double heading = geom::angle360(s.heading + (turn_rate_dps(p, act, v) + p.rotate_speed) * dt);

  // Circular mean, so 350 and 10 average to 0 rather than 180.
  const double h0 = geom::deg_to_rad(s.heading);
  const double h1 = geom::deg_to_rad(heading);
  const double h_mean = std::atan2(std::sin(h0) + std::sin(h1), std::cos(h0) + std::cos(h1));
  const double v_mean = 0.5 * (v + s.speed);

  SimState out;
  out.x = s.x + (v_mean * std::sin(h_mean) + p.drift_x) * dt;
  out.y = s.y + (v_mean * std::cos(h_mean) + p.drift_y) * dt;
  out.heading = heading;
  out.speed = v_mean;  // uSimMarine stores the mean speed, and the next step starts from it
  return out;
}

}  // namespace forehand::marine
