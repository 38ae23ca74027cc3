#pragma once
// The traffic mission generator behind `forehand mission traffic`: N vessels on crossing routes
// for scale tests (issue 18 item 4). The ownship crosses the area west -> east along y = 0 with
// DensityCount, pTrafficDensity and AvdColregs; every other vessel shuttles on a straight route
// through a random point of the central traffic zone (half the area's side), so the routes
// cross there, and avoids every vessel with AvdColregs. The output is one mission YAML that
// `forehand run` and `forehand launch` load; the same parameters always give the same bytes.

#include <string>

namespace forehand::missiongen {

/// The generator's parameters; the option names of `forehand mission traffic` in comments.
struct TrafficParams {
  int vessels = 10;     // --vessels: ownship included, >= 2
  int seed = 1;         // --seed: drives the layout and is the mission's seed, >= 0
  double area = 0;      // --area: side of the square area in metres; 0 = 400 m x sqrt(vessels),
                        //   one vessel per 400 m x 400 m whatever N, so per-vessel work stays alike
  double duration = 600;  // --duration: the mission's duration, s
  int base_port = 9000;   // --base-port: shoreside port; vessel i (from 1) gets base_port + i
};

inline constexpr int kMinVessels = 2;
inline constexpr int kMaxVessels = 1500;  // ~0.53 KB a vessel: the file stays under the reader's 1 MiB
inline constexpr double kMinArea = 500;      // m: room for the ownship's run-up and the zone
inline constexpr double kMaxArea = 1000000;  // m

/// The area side actually used: p.area, or the density-keeping default when p.area is 0.
double area_side(const TrafficParams& p);

/// Throws std::invalid_argument naming the option (--vessels, --area, ...) and the allowed values.
void validate(const TrafficParams& p);

/// The mission file's text. Throws like validate() for bad parameters.
std::string traffic_mission_yaml(const TrafficParams& p);

}  // namespace forehand::missiongen
