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

#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <string>

#include "host/inprocess_host.hpp"
#include "tools/batch/experiment.hpp"
#include "tools/batch/run_row.hpp"

namespace forehand::tools {

struct BatchOptions {
  std::optional<int> runs;  // at most this many runs per group
  int jobs = 1;
  std::string out;          // "" = batches/<experiment name>
  bool progress = true;
  bool drop_logs = false;   // delete each run's LCM logs once its row is written (thesis batch 6: ~1.1 GB per run)
  host::BusKind bus = host::BusKind::local;  // the in-process bus (memq: to measure against, scripts/bench_batch.sh)
  // A share of the batch (a Slurm task, `--task I`): only the runs at plan positions
  // [first, last) are run, and runs.csv and the summary are left to `--collect`.
  std::optional<std::pair<size_t, size_t>> share;
};

/// The output folder of a batch: --out, or batches/<experiment name>.
std::filesystem::path batch_out_dir(const Experiment& e, const BatchOptions& opt);

/// Creates the output folder and its runs/, and keeps the experiment file there; throws
/// std::runtime_error when it holds a different experiment's results or cannot be made.
void check_out_dir(const std::filesystem::path& out, const Experiment& e);

/// The finished row of each planned run (in plan order), null where the run has no row yet.
std::vector<nlohmann::json> finished_rows(const std::filesystem::path& out, const std::vector<PlannedRun>& plan);

/// --collect: when every run has its row, writes runs.csv, runs.json, the summary and the plots
/// and prints the summary table (returns 0); otherwise writes nothing, names the missing runs on
/// stderr and returns 1.
int collect_batch(const Experiment& e, const BatchOptions& opt);

/// Runs the experiment and writes its outputs; prints the summary table and the throughput.
/// Returns 0 when every run finished, 1 when some failed (the rest are kept; rerun to retry).
/// Throws mission::ConfigError for a bad experiment, std::runtime_error for an unusable --out.
int run_batch(const Experiment& e, const BatchOptions& opt);

}  // namespace forehand::tools
