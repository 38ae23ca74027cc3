#pragma once
// forehand batch: every run of an experiment on the in-process host, J at a time, each in its
// own forked process (a crash or a leak stays in its run; wait4 gives its CPU time and peak RSS).
//
// Layout of the output folder:
//   experiment.yaml           the experiment file as first run here (a different one is refused)
//   runs/<group>-<i>/         the run directory (logs/ unless --drop-logs, mission.yaml, summary.json, run.log),
//                             row.json (the result row, written atomically, last) and perf.json
//   runs.csv, runs.json       every row, in experiment order
//   summary.md, summary.json  statistics per metric and group
//   encounters.svg, encounter_cpa.svg, encounters_per_transit.svg, encounters_moos.svg
// Resuming: a run with a readable row.json is finished and never redone; any other run directory
// is half-written (killed mid-run) and is removed and run again.

#include <optional>
#include <string>

#include "host/inprocess_host.hpp"
#include "tools/batch/experiment.hpp"

namespace forehand::tools {

struct BatchOptions {
  std::optional<int> runs;  // at most this many runs per group
  int jobs = 1;
  std::string out;          // "" = batches/<experiment name>
  bool progress = true;
  bool drop_logs = false;   // delete each run's LCM logs once its row is written (thesis batch 6: ~1.1 GB per run)
  host::BusKind bus = host::BusKind::local;  // the in-process bus (memq: to measure against, scripts/bench_batch.sh)
};

/// Runs the experiment and writes its outputs; prints the summary table and the throughput.
/// Returns 0 when every run finished, 1 when some failed (the rest are kept; rerun to retry).
/// Throws mission::ConfigError for a bad experiment, std::runtime_error for an unusable --out.
int run_batch(const Experiment& e, const BatchOptions& opt);

}  // namespace forehand::tools
