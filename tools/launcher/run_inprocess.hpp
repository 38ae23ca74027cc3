#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "geom/track_point.hpp"
#include "host/appcast.hpp"
#include "host/inprocess_host.hpp"
#include "mission/mission.hpp"
#include "tools/rundir/run_dir.hpp"

namespace forehand::tools {

/// Adds every community and app of the mission to `h`: the shoreside group, then each vessel's
/// group in mission order (the order fixes the host's iteration order, hence determinism).
void add_mission_apps(host::InProcessHost& h, const mission::Mission& m);

struct InProcessOptions {
  bool progress = true;  // a progress line on stderr
  double appcast_period = host::kAppcastPeriod;  // mission s between APPCASTs (batch: longer)
  host::BusKind bus = host::BusKind::local;      // memq only to measure the LocalBus against
  // Tally this vessel's exposure to the lane polygon (summary.json vessels.VESSEL.lane).
  std::string lane_vessel{};
  std::vector<geom::Vec2> lane{};  // empty: no exposure tally
  // When given: filled with every vessel's own NAV samples (RunTally::take_nav_tracks).
  std::map<std::string, std::vector<geom::TrackPoint>>* nav_tracks = nullptr;
};

/// Runs the whole mission on the in-process host into `dir` and returns its summary (also
/// written to summary.json). Throws mission::ConfigError on a bad mission. `on_time`, if given,
/// is called with the mission time as the run goes (forehand batch's progress).
nlohmann::json run_inprocess(const mission::Mission& m, const RunDir& dir, const InProcessOptions& opt = {},
                             const std::function<void(double)>& on_time = {});

}  // namespace forehand::tools
