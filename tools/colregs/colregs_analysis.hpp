#pragma once
// `forehand colregs` without the command line: the evaluation parameters of each ownship of a run
// (from its mission's avd_colregs template), the evaluation of every run, and its exit code.

#include <optional>
#include <string>
#include <vector>

#include "colregs/evaluation.hpp"
#include "mission/mission.hpp"
#include "tools/colregs/colregs_tracks.hpp"

namespace forehand::tools::colregs {

namespace eval = forehand::colregs;

/// Thresholds given on the command line: each one set overrides the mission's value and the
/// default for every ownship (EvalParams, lib/colregs/evaluation.hpp, for meanings and limits).
struct Thresholds {
  std::optional<double> alert_range;          // m
  std::optional<double> safe_cpa;             // m
  std::optional<double> collision_range;      // m
  std::optional<double> in_extremis_range;    // m
  std::optional<double> headon_bearing;       // deg
  std::optional<double> course_change;        // deg: a manoeuvre starts beyond this
  std::optional<double> speed_change_frac;    // fraction: ... or beyond this speed change
  std::optional<double> apparent_course;      // deg: "readily apparent" from this course change
  std::optional<double> apparent_speed_frac;  // fraction: ... or from this speed change
  std::optional<double> round_turn;           // deg

  /// Sets every given threshold in p and appends ", --<option>" for each to `from`.
  void apply(eval::EvalParams& p, std::string& from) const;
};

struct Options {
  std::string ownship;  // empty: every vessel is an ownship
  Thresholds set;       // command-line thresholds
};

/// Where an ownship's parameters came from, for the report's header.
struct OwnshipParams {
  std::string vessel;
  eval::EvalParams params;
  std::string from;  // e.g. "avd_colregs template avdcol_" or "defaults"
};

/// One run directory read and evaluated.
struct RunResult {
  std::string run;                                // the directory as given
  std::map<std::string, std::string> source;      // per vessel: "NAV" or "NODE_REPORT"
  std::vector<OwnshipParams> ownships;            // the vessels evaluated as ownship, in name order
  std::vector<std::pair<std::string, std::string>> ignored_pairs;  // by the shoreside's ignore_groups
  std::vector<eval::Encounter> encounters;        // sorted by (t_alert, ownship, contact)
};

/// Everything found in the inputs, in the order given.
struct Analysis {
  std::vector<RunResult> runs;        // the readable inputs
  eval::EvalTotals totals;            // over every run's encounters
  std::vector<std::string> warnings;  // damaged logs, unknown --ownship, mission values not used, ...
  std::vector<std::string> errors;    // inputs that could not be read at all (exit 1)
};

/// The parameters of `vessel` as ownship: the defaults, then from the mission (when given) the
/// shoreside collisions block's collision_range and the vessel's first avd_colregs template:
/// alert_range (its alert_range, or pwt_outer_dist when that is -1), safe_cpa and in_extremis_range
/// (max_util_cpa_dist; in_extremis_range: its standon_act_range()), then the thresholds `set`. A
/// mission whose values do not make valid parameters adds a warning and keeps the defaults for
/// them. (Thresholds that together are invalid, e.g. --collision-range above --safe-cpa, fail in
/// evaluate(), an error of analyse().)
OwnshipParams ownship_params(const mission::Mission* m, const std::string& vessel, const Thresholds& set,
                             std::vector<std::string>& warnings);

/// The pairs of the mission's vessels that its shoreside collisions block's ignore_groups leaves
/// out (both vessels' groups listed), so that the evaluation counts what `forehand encounters` does.
std::vector<std::pair<std::string, std::string>> ignored_pairs(const mission::Mission& m);

/// Reads and evaluates every input (a run directory). Never throws for bad input: it lands in
/// errors / warnings.
Analysis analyse(const std::vector<std::string>& inputs, const Options& o);

/// As analyse() of one run, from tracks already at hand (what read_run_tracks would return for
/// the run directory `run`): a batch run's NAV tallied live as its logs were written.
Analysis analyse_tracks(const std::string& run, RunTracks tracks, const Options& o);

/// `forehand encounters`'s codes (alogcd's): 1 an input could not be read, 2 collisions, 3 no
/// encounters, else 0.
int exit_code(const Analysis& a);

}  // namespace forehand::tools::colregs
