#pragma once
// One decoded AIS message. Every field a message type does not carry, or carries as "not
// available" (heading 511, speed 1023, latitude 91, longitude 181, course 3600, ...), is nullopt:
// never a sentinel number a caller could mistake for data.

#include <cstdint>
#include <optional>
#include <string>

namespace forehand::ais {

struct Message {
  int type = 0;  // 1..27 (ITU-R M.1371); 0 for a row of a CSV archive
  int repeat = 0;
  uint32_t mmsi = 0;

  // Position (types 1, 2, 3, 18, 19, 27; CSV rows)
  std::optional<double> lat_deg, lon_deg;  // WGS 84
  std::optional<double> sog_knots;         // speed over ground
  std::optional<double> cog_deg;           // course over ground, [0, 360)
  std::optional<double> heading_deg;       // true heading, [0, 360)
  std::optional<double> rot_deg_min;       // rate of turn (types 1-3), degrees a minute, +starboard
  std::optional<int> nav_status;           // 0..14 (15 = not defined is nullopt)
  std::optional<int> utc_second;           // second of the fix within its minute
  bool position_accuracy = false;          // true: better than 10 m

  // Static and voyage data (types 5, 19, 24; CSV rows)
  std::optional<int> part;  // type 24: 0 part A (name), 1 part B (type, call sign, size)
  std::optional<uint32_t> imo;
  std::optional<std::string> callsign, name, destination;
  std::optional<int> ship_type;              // 1..99
  std::optional<double> length_m, beam_m;    // from the antenna offsets to bow+stern, port+starboard
  std::optional<double> draught_m;

  bool has_position() const { return lat_deg.has_value() && lon_deg.has_value(); }
};

/// Types whose fields decode() fills; the others decode only their type, repeat and MMSI.
bool is_decoded_type(int type);

}  // namespace forehand::ais
