#pragma once
// The one page that draws the fleet: live (forehand-viewer serves it and feeds it over a
// WebSocket) and replay (forehand replay writes it with a finished run's data inside, and
// forehand view RUN_DIR serves that). One template, so the two never drift.

#include <nlohmann/json.hpp>

#include <string>

namespace forehand::shoreside {

/// The page with `boot` as its data block: a replay's whole data, or {"live": {...}} for the
/// live viewer. Self-contained: inline CSS and script, no request to anything but the server
/// that served it (live) or none at all (replay).
std::string fleet_page(const nlohmann::json& boot);

/// `j` as text that is safe inside a <script> block: '<' becomes \u003c (only "</script" or
/// "<!--" could end the block early) and invalid UTF-8 from a damaged log becomes U+FFFD.
std::string script_safe_json(const nlohmann::json& j);

}  // namespace forehand::shoreside
