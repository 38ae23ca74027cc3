#pragma once
// Mission time. Apps never read a clock: hosts pass mission time to them.

#include <cstdint>

namespace forehand::clock {

/// Process host: t = t0 + warp * (wall - wall0), with t0, wall0 and warp shared by every process
/// of a run (the launcher passes them), so all processes agree on mission time.
struct WarpClock {
  double t0 = 0;     // mission seconds at wall0
  double wall0 = 0;  // wall-clock epoch seconds
  double warp = 1;

  double at_wall(double wall_seconds) const { return t0 + warp * (wall_seconds - wall0); }
  double wall_at(double mission_seconds) const { return wall0 + (mission_seconds - t0) / warp; }
  double now() const { return at_wall(wall_now()); }

  /// Wall-clock epoch seconds (system_clock, so separate processes agree).
  static double wall_now();
};

/// In-process host: time advances in whole steps of `step_us` microseconds.
struct SteppedClock {
  int64_t utime = 0;
  int64_t step_us = 50000;

  double now() const { return static_cast<double>(utime) * 1e-6; }
  void advance() { utime += step_us; }
};

inline int64_t to_utime(double seconds) { return static_cast<int64_t>(seconds * 1e6 + (seconds >= 0 ? 0.5 : -0.5)); }

}  // namespace forehand::clock
