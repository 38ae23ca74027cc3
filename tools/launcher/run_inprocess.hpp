#pragma once

#include <nlohmann/json.hpp>

#include "host/inprocess_host.hpp"
#include "mission/mission.hpp"
#include "tools/rundir/run_dir.hpp"

namespace forehand::tools {

/// Adds every community and app of the mission to `h`: the shoreside group, then each vessel's
/// group in mission order (the order fixes the host's iteration order, hence determinism).
void add_mission_apps(host::InProcessHost& h, const mission::Mission& m);

struct InProcessOptions {
  bool progress = true;  // a progress line on stderr
};

/// Runs the whole mission on the in-process host into `dir` and returns its summary (also
/// written to summary.json). Throws mission::ConfigError on a bad mission.
nlohmann::json run_inprocess(const mission::Mission& m, const RunDir& dir, const InProcessOptions& opt = {});

}  // namespace forehand::tools
