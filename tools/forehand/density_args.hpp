#pragma once
// --density [TRAFFIC] and --cell, for the pages of a finished run (forehand replay, forehand view RUN_DIR).

#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <string>

#include "tools/replay/replay_data.hpp"

namespace forehand::cli {

struct DensityArgs {
  CLI::Option* flag = nullptr;
  std::string traffic;
  double cell = replay::DensityOptions{}.cell;

  /// The layer asked for, or nullopt.
  std::optional<replay::DensityOptions> options() const {
    if (!flag || flag->count() == 0) return std::nullopt;
    return replay::DensityOptions{traffic, cell};
  }
};

inline void add_density_options(CLI::App* sub, DensityArgs& a) {
  a.flag = sub->add_option("--density", a.traffic,
                           "add a traffic-density layer (vessel-seconds per cell, as forehand ais density): of TRAFFIC (an AIS "
                           "recording or traffic file) when given, else of the run's own logged node reports")
               ->expected(0, 1)
               ->type_name("[TRAFFIC]");
  sub->add_option("--cell", a.cell, "density cell size, metres")->capture_default_str()->check(CLI::PositiveNumber);
}

}  // namespace forehand::cli
