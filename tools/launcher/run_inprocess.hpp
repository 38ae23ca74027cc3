#pragma once

#include <nlohmann/json.hpp>

#include <functional>

#include "mission/mission.hpp"
#include "tools/rundir/run_dir.hpp"

namespace forehand::tools {

struct InProcessOptions {
  bool progress = true;  // a progress line on stderr
};

/// Runs the whole mission on the in-process host into `dir` and returns its summary (also
/// written to summary.json). Throws mission::ConfigError on a bad mission. `on_time`, if given,
/// is called with the mission time as the run goes (forehand batch's progress).
nlohmann::json run_inprocess(const mission::Mission& m, const RunDir& dir, const InProcessOptions& opt = {},
                             const std::function<void(double)>& on_time = {});

}  // namespace forehand::tools
