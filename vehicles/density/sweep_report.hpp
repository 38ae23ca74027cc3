#pragma once
// The density app's appcast section on its course x speed sweep: a few lines of text, so that
// an operator sees at a glance which courses and speeds stay out of the crowd.

#include <cstdint>
#include <string>
#include <vector>

#include "density/sweep.hpp"
#include "ivp/domain.hpp"

namespace forehand::vehicles {

struct SweepReportInput {
  const ivp::Domain& domain;
  const density::Sweep* sweep;  // nullptr before the first sweep
  double period = 0;            // s
  double distance = 0;          // m
  double max_time = 0;          // s
  double sweep_time = -1;       // mission time of the sweep, s
  double now = 0;               // mission time of the report, s
  double heading = 0;           // ownship's current heading, degrees
  double speed = 0;             // ownship's current speed, m/s
  int64_t published = 0;
};

/// The least crowded cell: lowest peak, then course nearest `heading`, then speed nearest `speed`.
struct SweepCell {
  int course_index = 0;
  int speed_index = 0;
};
SweepCell least_crowded_near(const ivp::Domain& d, const density::Sweep& s, double heading, double speed);

/// Up to `count` speed indices spread evenly over the axis, first and last included.
std::vector<int> spread_indices(const ivp::Axis& a, int count);

/// Appends the sweep lines: settings and age, the least crowded cell near the current heading,
/// the peak at the current heading for a few speeds, and a picture (rows courses every 30
/// degrees, columns those speeds, one digit per peak, '+' above 9).
void append_sweep_report(const SweepReportInput& in, std::vector<std::string>& lines);

}  // namespace forehand::vehicles
