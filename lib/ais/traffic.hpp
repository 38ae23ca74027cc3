#pragma once
// Recorded traffic as tracks in a local frame, the traffic file `forehand ais import` writes, and
// the state of a recorded ship at any time: interpolated between reports, dead-reckoned across a
// gap up to a limit, absent (silent) after it.

#include <cstdint>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "ais/local_frame.hpp"
#include "ais/recording.hpp"
#include "geom/track_point.hpp"

namespace forehand::ais {

constexpr double kKnot = 1852.0 / 3600.0;  // metres a second

struct Fix {
  double t = 0;            // UNIX seconds
  double lat = 0, lon = 0;  // degrees
  double x = 0, y = 0;      // metres in the traffic's local frame
  std::optional<double> sog_mps, cog_deg, heading_deg;
};

struct Track {
  uint32_t mmsi = 0;
  std::string name;                 // from type 5 / 19 / 24 or the archive's name column; "" unknown
  std::optional<double> length_m;
  std::vector<Fix> fixes;           // by time, one per time
};

struct Traffic {
  LatLon origin;
  std::vector<Track> tracks;  // by MMSI
  double t0 = 0, t1 = 0;      // first and last fix times
  size_t fixes() const;
};

struct ImportFilter {
  std::optional<double> from, to;                       // UNIX seconds
  std::optional<double> lat_min, lat_max, lon_min, lon_max;  // degrees
};

/// Position records -> tracks about `origin`. Untimed records (an NMEA feed without tag blocks) take
/// the last time seen before them, or 0.
Traffic build_traffic(const std::vector<Record>& records, LatLon origin, const ImportFilter& filter = {});

/// The traffic file: "# forehand-traffic 1", "# origin: LAT,LON", a CSV header and one row a fix.
void write_traffic(std::ostream& out, const Traffic& t);
/// Reads a traffic file; std::runtime_error naming the file and line of the first bad row.
Traffic read_traffic(std::istream& in, const std::string& name);

/// Any traffic input: a traffic file as written, or an AIS recording (NMEA, MarineCadastre,
/// Danish) imported on the fly about `origin` (about the recording's first position when none).
Traffic load_traffic(const std::string& path, std::optional<LatLon> origin, DecodeStats& stats);

/// The same traffic in another frame (positions recomputed from latitude and longitude).
void reproject(Traffic& t, LatLon origin);

/// A vessel's logged poses (mission seconds, local metres; e.g. a run's node reports) as a track
/// of `frame`: speed and heading become its SOG, COG and heading, latitude and longitude come from
/// the frame. The poses are sorted, one per time. MMSI 0: the track is known by `name`.
Track track_of_poses(std::string name, std::vector<geom::TrackPoint> poses, const LocalFrame& frame);

struct ReplayParams {
  double max_interpolation_gap = 120;  // seconds between two reports still joined by a straight line
  double dead_reckon_limit = 60;       // seconds a ship is dead-reckoned past its last report before it is dropped
};

struct ShipState {
  double x = 0, y = 0;      // metres
  double heading = 0;       // compass degrees [0, 360)
  double speed = 0;         // metres a second
  bool dead_reckoned = false;
};

/// The ship's state at `t`, or nullopt before its first report and once it has been silent too long.
/// `cursor` (optional) caches the fix index between calls with rising `t`.
std::optional<ShipState> state_at(const Track& track, double t, const ReplayParams& p, size_t* cursor = nullptr);

}  // namespace forehand::ais
