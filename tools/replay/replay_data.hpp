#pragma once
// What a replay shows, read from a run directory of either host: every vessel's track, the
// shoreside's encounter events and the lane polygon(s). No HTML here (see replay_html.hpp).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ais/density_grid.hpp"
#include "tools/encounters/encounter_events.hpp"
#include "tools/replay/decimate.hpp"

namespace forehand::replay {

struct Track {
  std::string name;
  std::string group;        // from the mission ("" when unknown)
  std::string source;       // "NAV" (the vessel's own log) or "NODE_REPORT" (the shoreside's)
  size_t samples_read = 0;  // before decimation
  std::vector<Pose> poses;  // in time order, thinned by decimate()
};

/// One ENCOUNTER event of the shoreside's collision detector, as `forehand encounters` reads it.
using Encounter = tools::encounters::EventRow;

/// A polygon to draw, e.g. the DensityCount behavior's traffic lane.
struct Polygon {
  std::string label;   // "lane", or the VISUAL label
  std::string source;  // where it came from, e.g. "mission.yaml nelson/density_count" or "VISUAL nelson/density_count"
  std::vector<std::pair<double, double>> points;
};

/// The traffic-density layer: vessel-seconds per cell (ais::density_grid, as `forehand ais density`).
struct DensityLayer {
  std::string source;     // the traffic file, or "NODE_REPORT of logs/shoreside.lcmlog"
  size_t tracks = 0;      // vessels or ships mapped
  ais::DensityGrid grid;
};

struct ReplayData {
  std::string mission;  // mission name ("" when the run has no readable mission.yaml)
  std::string host;     // "inprocess" | "process" | "" (from summary.json)
  std::string run_dir;
  double t_begin = 0, t_end = 0;  // span of everything shown, s
  std::vector<Track> tracks;      // mission order
  std::vector<Encounter> encounters;
  std::vector<Polygon> polygons;
  std::optional<DensityLayer> density;
  std::vector<std::string> warnings;  // one line each, naming the file
};

struct DensityOptions {
  std::string traffic;  // an AIS recording or traffic file; "" = the run's own logged node reports
  double cell = 50;     // metres
};

/// The density layer could not be made (unreadable traffic, a grid too large for a page).
class DensityError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ReplayOptions {
  std::optional<double> from;  // mission seconds; nothing earlier is shown
  std::optional<double> to;    // nothing later is shown
  size_t max_points = 4000;    // per track, after the time window (>= 2); see decimate()
  double tolerance_m = 0.01;   // poses this close to the thinned track are dropped; < 0 keeps all up to max_points
  std::optional<DensityOptions> density;  // a density layer, computed as `forehand ais density` does
};

/// The directory is not a run directory at all (not a directory, or neither mission.yaml nor logs/).
class NotARunDir : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Reads a run directory. Vessels come from its mission.yaml (or, without one, from the log
/// names). A vessel's track is NAV from logs/<vessel>.lcmlog; when that log is missing or has
/// no NAV, the shoreside's NODE_REPORTs of that vessel. Encounters are the ENCOUNTER events of
/// logs/shoreside.lcmlog; polygons the mission's density_count lanes and any VISUAL polygon.
/// Missing, corrupt or truncated logs become warnings and the rest is still read. With
/// options.density, the density grid of the traffic file (in the mission's frame when the mission
/// has an origin:) or of the run's logged NODE_REPORTs, over the whole of it.
/// Throws NotARunDir, std::invalid_argument for bad options, DensityError.
ReplayData extract_replay(const std::filesystem::path& run_dir, const ReplayOptions& options);

}  // namespace forehand::replay
