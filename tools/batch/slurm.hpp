#pragma once
// forehand batch --slurm: the same batch as a Slurm job array. Each array task runs its share of
// the plan (`forehand batch EXPERIMENT --task I --chunk M`) into the shared output folder, where
// every run writes its row atomically as on the local runner; `--collect` (or the --slurm command
// again) writes runs.csv and the summary once every row is there. A resubmission submits only the
// array tasks that still have runs without a row, so every run is done once.
//
// Files in <out>/slurm/:
//   job.sh          the batch script (its #SBATCH header, then the task command line)
//   tasks.tsv       array task -> the run ids of its share
//   jobs.log        one line per submission: job id, the --array list
//   <job>_<task>.out  each task's stdout and stderr

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "tools/batch/batch_runner.hpp"

namespace forehand::tools {

struct SlurmOptions {
  std::string partition;  // "" = the cluster's default partition
  int array_limit = 0;    // at most this many tasks at once (sbatch --array=...%K); 0 = no limit
  int chunk = 1;          // runs per array task
  bool wait = false;      // wait for the job to leave the queue (squeue, each second), then collect
  std::string sbatch = "sbatch";  // the client programs (squeue next to it)
};

/// How many array tasks `runs` runs make with `chunk` runs per task (chunk >= 1).
size_t task_count(size_t runs, int chunk);

/// The plan positions [first, last) of array task `task`; throws std::invalid_argument naming the
/// valid range when there is no such task.
std::pair<size_t, size_t> task_share(size_t runs, int chunk, int task);

/// The array tasks (ascending) with at least one run whose row is null.
std::vector<int> tasks_with_missing_rows(const std::vector<nlohmann::json>& rows, int chunk);

/// sbatch's --array list of ascending task ids, ranges folded: {0,1,2,5,7,8} -> "0-2,5,7-8".
std::string array_list(const std::vector<int>& tasks);

/// The batch script: an #SBATCH header (job name, output files, CPUs per task = jobs, the
/// partition when given) and the task command, with absolute paths throughout.
std::string job_script(const std::string& forehand, const std::string& experiment, const std::string& out, const BatchOptions& opt,
                       const SlurmOptions& s, const std::string& experiment_name);

/// Submits the missing part of the batch, or collects it when nothing is missing. Returns the
/// exit code of `forehand batch --slurm`: 0 submitted (or collected), 1 a --wait job left runs
/// without rows, 2 when the experiment's job is still queued or running.
int submit_slurm(const Experiment& e, const BatchOptions& opt, const SlurmOptions& s);

}  // namespace forehand::tools
