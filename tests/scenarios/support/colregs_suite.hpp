#pragma once
// The standard COLREGS encounter suite (missions/colregs/README.md): ownship northbound at 2 m/s
// from (0, -200) to a goal at (0, 300), against 1-3 targets placed so that, unaltered, each meets
// ownship's track at a given point and time. Each geometry runs with non-cooperative targets
// (they hold course and speed) and with every vessel avoiding.
//
// The geometries follow the multi-ship test sets of the collision-avoidance literature
// (Woerner et al. 2019, the NTNU colav-simulator's standard scenarios, and the head-on /
// crossing / overtaking sets used to test MOOS-IvP's BHV_AvdColregs): single targets from every
// COLREGS sector, and pairs and triples that put two obligations on ownship at once.

#include <string>
#include <string_view>
#include <vector>

#include "scenarios/support/encounter_run.hpp"

namespace forehand::scenario {

/// One target: its course (deg) and speed (m/s), and where and when it would meet ownship's
/// unaltered track (ownship is at (0, 2 t - 200) at time t).
struct SuiteTarget {
  double course = 0;
  double speed = 2;
  double meet_y = 0;   // the target passes (meet_x, meet_y) at meet_t
  double meet_x = 0;
  double meet_t = 100;
  bool overtaken_by_ownship = false;  // a slower target on ownship's track: the pass must complete
};

struct SuiteCase {
  std::string name;
  std::string situation;  // e.g. "head-on + crossing from starboard"
  std::vector<SuiteTarget> targets;
};

/// Every geometry of the suite.
const std::vector<SuiteCase>& suite_cases();

/// The vessels of a case: ownship first ("own"), then the targets; `targets_avoid` gives the
/// targets the avd_colregs template too.
std::vector<EncounterVessel> suite_vessels(const SuiteCase& c, bool targets_avoid);

/// The case's mission file, as kept in missions/colregs/: `suite_file_stem(c, targets_avoid)`.yaml.
std::string suite_mission(const SuiteCase& c, bool targets_avoid);
/// "headon_hold", "headon_stbd_avoid", ...: the case name with every non-alphanumeric as '_',
/// then "_hold" (non-cooperative targets) or "_avoid" (every vessel avoids).
std::string suite_file_stem(const SuiteCase& c, bool targets_avoid);

/// How long a suite mission runs, s (the unaltered transit takes 250 s).
inline constexpr double kSuiteDuration = 420;

/// Ownship's start and goal.
inline constexpr double kSuiteStartY = -200;
inline constexpr double kSuiteGoalY = 300;
inline constexpr double kSuiteSpeed = 2;

}  // namespace forehand::scenario
