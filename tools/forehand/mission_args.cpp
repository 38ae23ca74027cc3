#include "tools/forehand/mission_args.hpp"

#include <iostream>

#include "shoreside/shoreside_apps.hpp"
#include "vehicles/vessel_apps.hpp"

namespace forehand::cli {

std::optional<mission::Mission> load_checked(const std::string& file, std::optional<double> duration,
                                             std::optional<int> seed, std::optional<double> warp) {
  try {
    mission::Mission m = mission::load_mission(file);
    vehicles::validate_vessels(m);
    shoreside::validate_shoreside(m);
    if (duration) m.duration = *duration;
    if (seed) m.seed = *seed;
    if (warp) m.warp = *warp;
    return m;
  } catch (const mission::ConfigError& e) {
    std::cerr << "forehand: " << e.what() << "\n";
    return std::nullopt;
  }
}

}  // namespace forehand::cli
