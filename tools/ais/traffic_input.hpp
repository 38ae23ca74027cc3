#pragma once
// What the density tools read, one way for all of them (`forehand ais import|density`, `forehand
// replay --density`): an AIS recording (NMEA, MarineCadastre, Danish CSV), a traffic file from
// `forehand ais import`, or a run directory (the vessels' node reports on its shoreside log), as
// tracks in a local frame; and the density grid as the JSON a page or a test reads.

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "ais/density_grid.hpp"
#include "ais/traffic.hpp"

namespace forehand::aistools {

/// The input and its filters as given on a command line; "" = not given.
struct TrafficQuery {
  std::string input;          // a recording, a traffic file or a run directory
  std::string origin;         // LAT,LON of local (0, 0)
  std::string from, to, box;  // UTC times, LATMIN,LONMIN,LATMAX,LONMAX: recordings only
};

struct TrafficInput {
  ais::Traffic traffic;
  bool run = false;                   // read from a run directory's logged node reports
  ais::DecodeStats stats;             // bad lines of a recording
  std::vector<std::string> warnings;  // a run's damaged or missing logs, one line each naming the file
};

/// Reads `q.input`. A recording or traffic file: filtered by from/to/box, about `origin`, else a
/// traffic file's own origin, else the centre of its positions. A run directory: every vessel's
/// NODE_REPORTs in logs/shoreside.lcmlog (the mission's vessels and any recorded ships), times in
/// mission seconds, in the run's own frame (about its mission's origin: when there is none, 0, 0).
/// Throws std::runtime_error / std::invalid_argument with a message naming the input.
TrafficInput read_traffic_input(const TrafficQuery& q);

/// The replay of each track that the density map samples: recordings are dead-reckoned across a
/// silence for 60 s by default; a run's own reports are its whole story (0 s by default).
ais::ReplayParams density_params(const TrafficInput& in, double max_gap, std::optional<double> dead_reckon);

/// The grid as JSON: {"cell_m", "x0", "y0", "nx", "ny", "vessel_seconds", "peak_cell_s",
/// "occupied_cells", "seconds": [row-major from the south-west, nx * ny]}.
nlohmann::json grid_json(const ais::DensityGrid& g);

}  // namespace forehand::aistools
