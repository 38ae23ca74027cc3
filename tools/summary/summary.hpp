#pragma once
// summary.json of a run (ARCHITECTURE.md section 8), computed from the run's LCM logs alone,
// so both hosts are summarised by the same code from the same evidence.

#include <nlohmann/json.hpp>

#include <string>

#include "mission/mission.hpp"
#include "tools/rundir/run_dir.hpp"

namespace forehand::tools {

/// Reads logs/<vessel>.lcmlog for every vessel and builds the summary. A missing or damaged
/// log gives a "warnings" entry and the figures of whatever could be read.
nlohmann::json summarize_run(const RunDir& dir, const mission::Mission& m, const std::string& host);

/// The human-readable report printed at the end of run and launch.
std::string format_report(const nlohmann::json& summary);

}  // namespace forehand::tools
