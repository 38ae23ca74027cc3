#pragma once
// forehand batch --plan: how many runs per group a comparison needs, from a pilot batch's rows or
// from a stated effect and sd, for the Welch comparison the summary reports (stats/power.hpp).

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "tools/batch/experiment.hpp"

namespace forehand::tools {

struct PlanTarget {
  double power = 0.8;
  double alpha = 0.05;
};

/// For every metric and every group but the control: the pilot's difference of means and sds, its
/// achieved power, the runs per group needed for `target` power, and the power with the runs
/// the experiment plans. As JSON {"metrics": [{"metric", "label", "group", "diff", "sd_control",
/// "sd_group", "n_control", "n_group", "pilot_power", "runs_needed", "planned_runs",
/// "planned_power"}]}; undefined figures are null.
nlohmann::json plan_from_pilot(const std::vector<nlohmann::json>& pilot_rows, const Experiment& e, const PlanTarget& target);

/// The same for one stated effect (difference of means) and sd (both groups): runs needed and the
/// power with each non-control group's planned runs (against the control's).
nlohmann::json plan_from_effect(double effect, double sd, const Experiment& e, const PlanTarget& target);

/// The plan as an aligned text table.
std::string plan_table(const nlohmann::json& plan);

/// The rows of a finished (or pilot) batch: DIR/runs.json. Throws std::runtime_error naming the
/// file when it is missing or not a JSON list of rows.
std::vector<nlohmann::json> load_rows(const std::string& batch_dir);

}  // namespace forehand::tools
