#pragma once
// The outputs of `forehand encounters`: alogcd's collision report, its terse line, JSON with the
// ARCHITECTURE.md section 8 field names, and CSV with one row per event.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "tools/encounters/encounter_analysis.hpp"

namespace forehand::tools::encounters {

/// The figures and events as JSON: {"encounters", "encounter_avg_m", "near_misses",
/// "near_miss_avg_m", "collisions", "collision_avg_m", "collision_worst_m" (-1 when there is no
/// collision), "events": [{"t", "a", "b", "cpa_m", "class", "x", "y"}]}. Also summary.json's
/// "encounters" block.
nlohmann::json figures_json(const std::vector<EventRow>& events);

/// figures_json plus "logs", "warnings", "errors", "notes" and each event's "log".
nlohmann::json to_json(const Analysis& a);

/// alogcd's report: one "Analyzing ..." line per log, the event count, then the Collision Report
/// block (Encounters / Near Misses / Collisions, averages with 2 decimals, Collision Worst).
std::string format_report(const Analysis& a);

/// "<encounters>/<near misses>/<collisions>"
std::string format_terse(const Analysis& a);

/// Header "t,a,b,cpa_m,class,x,y,log", then one row per event.
std::string format_csv(const Analysis& a);

}  // namespace forehand::tools::encounters
