#pragma once
// `forehand encounters` without the command line: which log a RUN_DIR or LOG names, which
// detector parameters a recomputation uses, and the events and warnings of every input.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tools/encounters/encounter_events.hpp"

namespace forehand::tools::encounters {

/// New thresholds for a recomputation, metres; 0 <= collision <= near_miss <= encounter.
struct Ranges {
  double encounter = 0, near_miss = 0, collision = 0;
};

/// How passes are counted: `cpa` is Forehand's EncounterDetector (true CPA between reports, the
/// shoreside's own events), `moos` is uFldCollisionDetect's (sampled ranges at report times,
/// encounter::MoosCollisionDetect), always recomputed from the logged node reports.
enum class Semantics { cpa, moos };

struct Options {
  std::string ownship;                         // empty: every pair
  std::optional<Ranges> ranges;                // set: recompute from the logged node reports
  Semantics semantics = Semantics::cpa;
  std::optional<std::filesystem::path> mission;  // plain LOG inputs: the mission whose shoreside
                                               // collisions block (groups, hysteresis) to use
};

/// Everything found in the inputs, in the order given.
struct Analysis {
  std::vector<std::string> logs;      // the log read for each readable input
  std::vector<EventRow> events;       // per input sorted by (t, a, b), inputs in order
  std::vector<std::string> event_logs;  // the log of each event (parallel to events)
  std::vector<std::string> notes;     // what was done, e.g. the recomputation's parameters
  std::vector<std::string> warnings;  // damaged logs, garbled messages, unknown --ownship, ...
  std::vector<std::string> errors;    // inputs that could not be read at all (exit 1)
  int64_t log_events = 0;             // intact log events read, all inputs
};

/// The shoreside log of an input: RUN_DIR/logs/shoreside.lcmlog for a directory, else the file.
std::filesystem::path shoreside_log_of(const std::filesystem::path& input);

/// The detector parameters of a recomputation: the mission's shoreside collisions block (or the
/// defaults without a mission) with the ranges replaced. Throws mission::ConfigError for a bad
/// mission file and std::invalid_argument for ranges out of order.
encounter::EncounterParams recompute_params(const std::optional<std::filesystem::path>& mission, const Ranges& r);

/// The detector parameters and round period (1 / the collisions app's rate, s) of a MOOS
/// recomputation: the mission's shoreside collisions block (or the defaults without a mission),
/// with the ranges replaced when given. Throws as recompute_params.
std::pair<encounter::EncounterParams, double> moos_params(const std::optional<std::filesystem::path>& mission,
                                                          const std::optional<Ranges>& r);

/// Reads every input (RUN_DIR or LOG). Never throws for bad input: it lands in errors/warnings.
Analysis analyse(const std::vector<std::string>& inputs, const Options& o);

/// alogcd's exit codes: 1 an input could not be read, 2 collisions, 3 no encounters, else 0.
int exit_code(const Analysis& a);

}  // namespace forehand::tools::encounters
