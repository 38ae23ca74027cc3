#include "tools/batch/slurm.hpp"

#include <gtest/gtest.h>

namespace forehand::tools {
namespace {

TEST(SlurmShares, TasksCoverEveryRunOnceInPlanOrder) {
  for (size_t runs : {1u, 5u, 12u, 13u}) {
    for (int chunk : {1, 2, 5, 12, 20}) {
      size_t next = 0;
      for (size_t t = 0; t < task_count(runs, chunk); ++t) {
        const auto [first, last] = task_share(runs, chunk, static_cast<int>(t));
        EXPECT_EQ(first, next) << runs << " runs, chunk " << chunk << ", task " << t;
        EXPECT_GT(last, first);
        EXPECT_LE(last - first, static_cast<size_t>(chunk));
        next = last;
      }
      EXPECT_EQ(next, runs) << runs << " runs, chunk " << chunk;
    }
  }
  EXPECT_EQ(task_count(12, 5), 3u);
  EXPECT_EQ(task_share(12, 5, 2), std::make_pair(size_t{10}, size_t{12}));
}

TEST(SlurmShares, ATaskOutsideTheBatchNamesTheValidRange) {
  try {
    task_share(12, 5, 3);
    FAIL() << "task 3 of 3 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("valid tasks are 0-2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(task_share(12, 5, -1), std::invalid_argument);
}

TEST(SlurmShares, OnlyTasksWithMissingRowsAreResubmitted) {
  std::vector<nlohmann::json> rows(12, nlohmann::json::object());
  EXPECT_TRUE(tasks_with_missing_rows(rows, 3).empty());
  rows[0] = nullptr;
  rows[2] = nullptr;  // the same task as run 0
  rows[7] = nullptr;
  rows[11] = nullptr;
  EXPECT_EQ(tasks_with_missing_rows(rows, 3), (std::vector<int>{0, 2, 3}));
  EXPECT_EQ(tasks_with_missing_rows(rows, 1), (std::vector<int>{0, 2, 7, 11}));
}

TEST(SlurmShares, ArrayListFoldsRanges) {
  EXPECT_EQ(array_list({0}), "0");
  EXPECT_EQ(array_list({0, 1, 2, 5, 7, 8}), "0-2,5,7-8");
  EXPECT_EQ(array_list({3, 5, 9}), "3,5,9");
  EXPECT_EQ(array_list({}), "");
}

TEST(SlurmJobScript, RunsTheTaskWithTheBatchsOptionsAndAbsolutePaths) {
  BatchOptions o;
  o.jobs = 2;
  o.runs = 4;
  o.drop_logs = true;
  SlurmOptions s;
  s.chunk = 10;
  s.partition = "short";
  const std::string j = job_script("/opt/forehand/bin/forehand", "/shared/it's/batch6.yaml", "/shared/out", o, s, "batch6");
  EXPECT_EQ(j.rfind("#!/bin/bash\n", 0), 0u) << j;
  for (const char* want : {"#SBATCH --job-name=forehand-batch6\n", "#SBATCH --output=/shared/out/slurm/%A_%a.out\n",
                           "#SBATCH --cpus-per-task=2\n", "#SBATCH --partition=short\n",
                           "exec '/opt/forehand/bin/forehand' batch '/shared/it'\\''s/batch6.yaml' --out '/shared/out' "
                           "--task \"$SLURM_ARRAY_TASK_ID\" --chunk 10 --jobs 2 -q --runs 4 --drop-logs\n"}) {
    EXPECT_NE(j.find(want), std::string::npos) << "missing " << want << " in\n" << j;
  }
  s.partition.clear();
  EXPECT_EQ(job_script("/f", "/e.yaml", "/o", BatchOptions{}, s, "x").find("--partition"), std::string::npos);
}

}  // namespace
}  // namespace forehand::tools
