#pragma once
// The per-metric, per-group statistics of a batch, as a terminal table and as Markdown.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "tools/batch/experiment.hpp"

namespace forehand::tools {

/// For every metric and group: n, mean, sd and, against the control group, % change of the
/// mean, the 95% CI of the difference of means (Welch), Welch's p and Mann-Whitney's p.
/// Runs where a metric is undefined (null) are left out of that metric's figures.
nlohmann::json summarize_batch(const std::vector<nlohmann::json>& rows, const Experiment& e);

/// The summary as an aligned text table.
std::string summary_table(const nlohmann::json& summary);

/// The summary as a Markdown document (summary.md).
std::string summary_markdown(const nlohmann::json& summary, const std::string& header);

/// The values of `metric` for `group`, skipping nulls.
std::vector<double> metric_values(const std::vector<nlohmann::json>& rows, const std::string& group, const std::string& metric);

}  // namespace forehand::tools
