#pragma once
// Runs a small COLREGS encounter on the in-process host through the whole fleet path (vessel
// bridges, the in-memory fleet link, the shoreside bridge and comms) and records every vessel's
// track, for the head-on / crossing / overtaking scenarios and the randomised stress test.

#include <string>
#include <vector>

#include "geom/angles.hpp"

namespace forehand::scenario {

struct EncounterVessel {
  std::string name;
  geom::Vec2 start{0, 0};
  double heading = 0;      // start heading, compass degrees
  geom::Vec2 goal{0, 0};   // one waypoint, reached and held on the way
  double speed = 2;        // waypoint speed, m/s
  bool avoids = true;      // carries the avd_colregs template
  double start_speed = 0;  // m/s at t = 0
};

/// The avd_colregs template parameters (defaults: the thesis's batch 5/6 values).
struct AvoidParams {
  double pwt = 300, completed_dist = 70, max_util_cpa_dist = 30, min_util_cpa_dist = 10;
  double pwt_inner_dist = 20, pwt_outer_dist = 60;
  double max_alteration = -1;  // deg; written only when >= 0 (else the behavior's default)
};

struct Sample {
  double t = 0;
  geom::Vec2 pos{0, 0};
  double heading = 0, speed = 0;
  double desired_heading = 0;  // the helm's latest decision, deg
};

struct EncounterResult {
  std::vector<std::vector<Sample>> tracks;  // per vessel, in the order given, every 0.25 s
  double cpa = 0;                           // closest range between vessels 0 and 1, m
  double cpa_time = 0;                      // s
  std::vector<std::string> spawned;         // avd_colregs instances seen in any helm's active list
  std::vector<std::string> allstops;        // distinct all-stop reasons other than "clear" after start-up
};

/// The mission text used (for failure messages, and the files of missions/colregs/): mission
/// `name`, and a `duration` line when duration > 0.
std::string encounter_mission(const std::vector<EncounterVessel>& vessels, const AvoidParams& p,
                              const std::string& name = "encounter", double duration = 0);

/// Runs up to `duration` s. With stop_when_clear, stops early once vessels 0 and 1 have passed
/// their closest point and are opening beyond 1.1 x completed_dist (every avoidance completed).
EncounterResult run_encounter(const std::vector<EncounterVessel>& vessels, double duration,
                              const AvoidParams& p = {}, bool stop_when_clear = false);

/// The same for any mission text: the tracks of `vessels` (by name, in that order; vessels 0 and 1
/// for cpa), up to `duration` s; with stop_when_clear_beyond >= 0, stops once vessels 0 and 1 are
/// past their closest point and 1.1 x that + 10 m apart.
EncounterResult run_mission_text(const std::string& yaml, const std::vector<std::string>& vessels, double duration,
                                 double stop_when_clear_beyond = -1);

}  // namespace forehand::scenario
