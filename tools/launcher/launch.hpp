#pragma once
// forehand launch: the mission as real processes. Per vessel, one OS process per app in the
// vessel's own process group; per community an lcm-logger; one shared mission-time epoch.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "mission/mission.hpp"
#include "tools/rundir/run_dir.hpp"

namespace forehand::tools {

struct LaunchOptions {
  std::filesystem::path bin_dir;  // where forehand-sim, forehand-pid, forehand-helm live
  bool quiet = false;
  /// Groups to start ("shoreside" or vessel names); empty = every group. Loggers run for the
  /// started groups' communities only, so groups can run on different machines.
  std::vector<std::string> only;
  /// Wall-clock epoch seconds of mission time 0; 0 = one second from now. Launches of one
  /// mission on several machines pass the same value (and keep their clocks in sync, e.g. NTP),
  /// so every host's apps agree on mission time.
  double wall0 = 0;
};

/// Runs the mission until its duration, SIGINT or SIGTERM; stops every process it started;
/// writes summary.json. Returns the exit code (0 ok, 1 an app died). The caller checks the bus first.
int launch(const mission::Mission& m, const std::string& mission_file, const RunDir& dir, const LaunchOptions& opt,
           nlohmann::json* summary_out = nullptr);

/// Directory of the running executable (to find the app executables next to it).
std::filesystem::path executable_dir();

}  // namespace forehand::tools
