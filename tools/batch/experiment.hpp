#pragma once
// An experiment file: a base mission, groups of runs that change it (set:, unset:), and values
// drawn at random per run (draws:), written into the mission YAML before the mission is loaded
// and validated like any other. See missions/experiments/README.md for the format.
//
// Randomness: run i's draws come only from (experiment seed, draw name, i) and its mission seed
// only from (experiment seed, i), never from the group, --jobs or the order runs happen to
// execute in. So run i of every group sees the same drawn world (common random numbers): the
// groups differ only in what the group changes, which makes a paired comparison possible and
// removes the draws' noise from the difference of the means.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "mission/mission.hpp"

namespace forehand::tools {

/// One randomised value, written at one or more paths of the mission.
struct Draw {
  std::string name;
  std::string kind;            // uniform | integer | choice
  double lo = 0, hi = 0;       // uniform: [lo, hi); integer: lo..hi inclusive
  double round = 0;            // uniform: rounded to a multiple of this (0 = not rounded)
  std::vector<YAML::Node> choices;
  std::vector<std::string> at;  // mission paths, e.g. vessels.nelson.helm.behaviors.waypt_shuttle.speed
};

struct Group {
  std::string name;
  int runs = 0;
  std::string mission;  // the group's own base mission, or "" for the experiment's
  std::vector<std::pair<std::string, YAML::Node>> set;  // path -> value, in file order
  std::vector<std::string> unset;                       // paths removed after set and draws
};

struct Experiment {
  std::string file;
  std::string name;        // the file's stem
  std::string mission;     // base mission path (resolved against the experiment's folder)
  int seed = 1;
  std::optional<double> duration;  // overrides the mission's
  std::string ownship;     // "" = the vessel of group "own"
  std::string control;     // the control group (default: the first)
  std::vector<geom::Vec2> lane;  // the traffic lane of the exposure metrics (empty: see lane_of)
  std::vector<Draw> draws;
  std::vector<Group> groups;
};

/// Reads and checks an experiment file. Throws mission::ConfigError naming file, line and key.
Experiment load_experiment(const std::string& path);

/// A drawn value as written into the mission and into the results.
struct DrawnValue {
  std::string name;
  YAML::Node value;  // a scalar
  std::string text;  // its text, e.g. "2.3"
};

/// One run of the experiment, ready to execute.
struct PlannedRun {
  std::string group;
  int index = 0;
  int seed = 0;
  std::vector<DrawnValue> draws;
  mission::Mission mission;  // loaded and fully validated
  std::string id() const { return group + "-" + std::to_string(index); }
};

/// The values of run `index`'s draws: a function of (seed, draw name, index) alone.
std::vector<DrawnValue> draw_values(const Experiment& e, int index);

/// The mission seed of run `index`: a function of (seed, index) alone.
int run_seed(const Experiment& e, int index);

/// Builds every run (at most `max_runs` per group when given), applying set, draws and unset to
/// the base mission and validating the result. Throws mission::ConfigError on any problem,
/// naming the experiment file, the group and the path.
std::vector<PlannedRun> plan_runs(const Experiment& e, std::optional<int> max_runs);

/// Applies `value` at `path` of `root` (a dotted path: map keys, list indices, or the `name` of
/// a list entry). Every step but the last must exist; the last may add a key to a mapping.
/// Throws std::invalid_argument saying which step failed.
void set_at_path(YAML::Node root, const std::string& path, const YAML::Node& value);

/// Removes the key or list entry at `path`, which must exist.
void unset_at_path(YAML::Node root, const std::string& path);

/// The ownship of the experiment: its `ownship` key or the vessel of group "own".
std::string ownship_of(const Experiment& e, const mission::Mission& m);

/// The lane the exposure metrics use: the experiment's `lane` key, else the `polygon` of the
/// ownship's density_count behavior in the base mission (before any group removes it); empty
/// when neither exists (exposure metrics are then null). Throws mission::ConfigError for a
/// polygon that is not convex, naming the file and key.
std::vector<geom::Vec2> lane_of(const Experiment& e, const std::string& ownship);

}  // namespace forehand::tools
