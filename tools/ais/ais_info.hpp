#pragma once
// `forehand ais info`: what an AIS recording holds (like alogscan for logs).

#include <nlohmann/json.hpp>

#include <optional>
#include <ostream>
#include <string>

#include "ais/recording.hpp"

namespace forehand::aistools {

struct AisInfo {
  std::string file;
  ais::FileKind kind = ais::FileKind::kNmea;
  ais::DecodeStats stats;
  size_t ships = 0, ships_with_position = 0, positions = 0, timed = 0;
  std::optional<double> t_first, t_last;                       // UNIX seconds
  std::optional<double> lat_min, lat_max, lon_min, lon_max;    // degrees
};

/// Reads the whole file; std::runtime_error when it cannot be read at all.
AisInfo scan_ais(const std::string& path);
void print_info(std::ostream& os, const AisInfo& i, size_t max_bad = 10);
nlohmann::json info_json(const AisInfo& i);

}  // namespace forehand::aistools
