#pragma once
// The outputs of `forehand colregs`: an alogcd-like text report, JSON and CSV.

#include <nlohmann/json.hpp>

#include <string>

#include "tools/colregs/colregs_analysis.hpp"

namespace forehand::tools::colregs {

/// JSON of the analysis:
///   {"runs": [{"run", "vessels": {name: "NAV" | "NODE_REPORT"},
///              "ownships": [{"vessel", "from", "alert_range_m", "safe_cpa_m", "collision_range_m",
///                            "in_extremis_range_m"}],
///              "ignored_pairs": [[a, b]] (pairs the shoreside's ignore_groups leaves out)}],
///    "encounters": [{"run", "ownship", "contact", "t_alert", "range_alert_m", "t_end",
///                    "os_cn_rel_bng_deg", "cn_os_rel_bng_deg", "predicted_cpa_m", "situation", "role",
///                    "manoeuvre": null | {"t", "range_m", "side", "course_change_deg",
///                                         "speed_change", "apparent"},
///                    "manoeuvring_at_alert" (bool: a manoeuvre was under way at the alert),
///                    "cpa_m", "t_cpa", "pass", "collision", "starboard_first" (null | bool),
///                    "port_turn_for_starboard_contact", "stand_on_kept" (null | bool), "round_turn",
///                    "thrash", "scores": {"safety", "delay", "starboard", "apparent", "stand_on"
///                    (each null when the rule does not apply), "protocol", "score"}}],
///    "totals": {"encounters", "by_situation": {situation: n}, "starboard_required",
///               "starboard_first", "starboard_first_rate" (null without any), "stand_on_required",
///               "stand_on_kept", "collisions", "round_turns", "thrashes", "mean_safety",
///               "mean_protocol", "mean_score"},
///    "warnings": [...], "errors": [...]}
/// Times are mission seconds, angles degrees, speed_change a signed fraction of the alert speed.
nlohmann::json to_json(const Analysis& a);

/// The JSON "totals" object alone (also what `forehand batch` could add per run).
nlohmann::json totals_json(const forehand::colregs::EvalTotals& t);

/// A header per run (vessels, sources, parameters), one line per encounter, the totals block.
std::string format_report(const Analysis& a);

/// A header row, then one row per encounter (unset values empty).
std::string format_csv(const Analysis& a);

}  // namespace forehand::tools::colregs
