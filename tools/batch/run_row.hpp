#pragma once
// One result row per run: group, index, seed, every drawn value and every metric of MISSION.md,
// taken from the run's summary.json. Undefined metrics (the mean CPA of no collisions) are null.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "geom/track_point.hpp"
#include "mission/mission.hpp"
#include "tools/batch/experiment.hpp"

namespace forehand::tools {

struct Metric {
  const char* key;    // column name in runs.csv / runs.json
  const char* label;  // in the summary table
  // Count metrics (events a run has): the raw count's key, so the summary can test the rate of
  // the events and flag too few of them; nullptr for a metric that is not a count.
  const char* count = nullptr;
  // For a count per exposure (per transit, km, lane-hour): the exposure's key; nullptr for a
  // count per run.
  const char* exposure = nullptr;
};

/// The per-run metrics of MISSION.md, in report order.
const std::vector<Metric>& batch_metrics();

/// The row of `run` from its summary. Encounters count only pairs with the ownship in them; the
/// moos_* metrics are the same passes counted as uFldCollisionDetect does (summary.json
/// "encounters_moos"); the exposure metrics come from vessels.OWNSHIP.lane (null without a lane),
/// and every count also per lane transit, per km travelled and per hour in the lane (null when
/// the exposure is 0).
/// Also holds "encounter_cpas_m" (every encounter's CPA, for the plots; not a CSV column).
nlohmann::json make_row(const PlannedRun& run, const nlohmann::json& summary, const std::string& ownship);

/// Adds the COLREGS evaluation of the ownship in the run directory's logs (`forehand colregs
/// RUN_DIR --ownship OWNSHIP`) to row["metrics"]: colregs_encounters, colregs_starboard_first_rate,
/// colregs_stand_on_kept_rate, colregs_mean_protocol, colregs_mean_score (null when undefined or the
/// logs cannot be read).
void add_colregs_metrics(nlohmann::json& row, const std::filesystem::path& run_dir, const std::string& ownship);

/// The same, from the run's NAV samples tallied live (RunTally::keep_nav_tracks) and its mission,
/// without reading the logs back; the same figures (RunRow test). A vessel without samples makes it
/// read the logs after all (its track then comes from the shoreside's NODE_REPORTs).
void add_colregs_metrics(nlohmann::json& row, const std::filesystem::path& run_dir, const std::string& ownship,
                         const mission::Mission& m, std::map<std::string, std::vector<geom::TrackPoint>> nav_tracks);

/// runs.csv: a header and one line per row, columns group, index, seed, the draws, the metrics.
std::string rows_csv(const std::vector<nlohmann::json>& rows, const Experiment& e);

}  // namespace forehand::tools
