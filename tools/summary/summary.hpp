#pragma once
// summary.json of a run (ARCHITECTURE.md section 8), tallied from the run's LCM log events:
// read back from the logs (process host), or live as the in-process host writes them. The same
// code and the same evidence for both hosts.

#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "density/lane.hpp"
#include "geom/track_point.hpp"
#include "mission/mission.hpp"
#include "tools/rundir/run_dir.hpp"

namespace forehand::tools {

/// The figures of summary.json, tallied event by event: from the logs read back, or live from
/// the in-process host's buses as the logs are written (the same events in the same order, so
/// the same summary without reading the logs again).
class RunTally {
 public:
  explicit RunTally(const mission::Mission& m);
  ~RunTally();
  RunTally(const RunTally&) = delete;
  RunTally& operator=(const RunTally&) = delete;

  /// Also tallies `vessel`'s exposure to `lane` from its NAV (density::LaneExposure):
  /// vessels.VESSEL.lane = {"transits", "visits", "time_s", "distance_m"} in the summary. Call before add().
  void track_lane(const std::string& vessel, density::ConvexPolygon lane);

  /// Also keeps every vessel's own NAV samples with finite values, in log order, for
  /// take_nav_tracks(): a batch evaluates COLREGS from them instead of reading the logs back.
  void keep_nav_tracks();
  /// The samples kept since keep_nav_tracks(), per vessel of the mission (empty when it logged
  /// no NAV); the tally's copy is moved out.
  std::map<std::string, std::vector<geom::TrackPoint>> take_nav_tracks();

  /// One event of `community`'s bus (a vessel or "shoreside"), in its log's order.
  void add(const std::string& community, const lcm::LogEvent& ev);
  /// The summary, with `warnings` (e.g. damaged logs) and the tally's own.
  nlohmann::json summary(const std::string& host, nlohmann::json warnings) const;

 private:
  struct Shore;
  struct Vessel;
  const mission::Mission& m_;
  std::unique_ptr<Shore> shore_;
  std::map<std::string, std::unique_ptr<Vessel>> vessels_;
  Vessel* last_ = nullptr;  // the community of the previous event: most events follow their kin
  std::string last_name_;
};

/// Reads logs/<vessel>.lcmlog for every vessel and builds the summary. A missing or damaged
/// log gives a "warnings" entry and the figures of whatever could be read.
nlohmann::json summarize_run(const RunDir& dir, const mission::Mission& m, const std::string& host);

/// The human-readable report printed at the end of run and launch.
std::string format_report(const nlohmann::json& summary);

}  // namespace forehand::tools
