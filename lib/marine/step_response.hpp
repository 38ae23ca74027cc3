#pragma once
// Figures of a step response read off a sampled signal (a heading or speed trace): when it first
// crosses a level, how far it overshoots, how fast it changes between two levels; and the length of
// a sampled path. The textbook MOOS cases (missions/moos/) and the sim/PID timing measurement use
// them. Pure functions, no I/O.

#include <optional>
#include <utility>
#include <vector>

namespace forehand::marine {

/// One sample: time in seconds, value in the signal's unit.
struct Sample {
  double t = 0, v = 0;
};

/// The first time at or after `from` that the signal reaches `level` (rising: v >= level; falling:
/// v <= level), linearly interpolated between the two samples around the crossing; nullopt when
/// it never does. Samples must be in time order.
std::optional<double> first_crossing(const std::vector<Sample>& s, double from, double level, bool rising);

/// How far the signal goes beyond `target` at or after `from` (rising: max(v) - target; falling:
/// target - min(v)), 0 when it never passes it.
double overshoot(const std::vector<Sample>& s, double from, double target, bool rising);

/// The mean rate of change between the first crossings of `a` and then `b` after `from`, units per
/// second (positive when b > a); nullopt when either level is not reached or both at once.
std::optional<double> mean_rate(const std::vector<Sample>& s, double from, double a, double b);

/// Length in metres of the polyline through the points (x, y in metres).
double path_length(const std::vector<std::pair<double, double>>& xy);

}  // namespace forehand::marine
