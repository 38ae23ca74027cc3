#pragma once
// One result row per run: group, index, seed, every drawn value and every metric of MISSION.md,
// taken from the run's summary.json. Undefined metrics (the mean CPA of no collisions) are null.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "tools/batch/experiment.hpp"

namespace forehand::tools {

struct Metric {
  const char* key;    // column name in runs.csv / runs.json
  const char* label;  // in the summary table
};

/// The per-run metrics of MISSION.md, in report order.
const std::vector<Metric>& batch_metrics();

/// The row of `run` from its summary. Encounters count only pairs with the ownship in them.
/// Also holds "encounter_cpas_m" (every encounter's CPA, for the plots; not a CSV column).
nlohmann::json make_row(const PlannedRun& run, const nlohmann::json& summary, const std::string& ownship);

/// runs.csv: a header and one line per row, columns group, index, seed, the draws, the metrics.
std::string rows_csv(const std::vector<nlohmann::json>& rows, const Experiment& e);

}  // namespace forehand::tools
