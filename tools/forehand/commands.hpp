#pragma once

#include <CLI/CLI.hpp>

namespace forehand::cli {

/// Each subcommand registers its options and the function that runs it.
void add_run(CLI::App& app, int& exit_code);
void add_launch(CLI::App& app, int& exit_code);
void add_vessel_commands(CLI::App& app, int& exit_code);
void add_status(CLI::App& app, int& exit_code);
void add_encounters(CLI::App& app, int& exit_code);
void add_colregs(CLI::App& app, int& exit_code);
void add_replay(CLI::App& app, int& exit_code);
void add_view(CLI::App& app, int& exit_code);
void add_batch(CLI::App& app, int& exit_code);
void add_stop(CLI::App& app, int& exit_code);
void add_log(CLI::App& app, int& exit_code);
void add_plot(CLI::App& app, int& exit_code);
void add_mission(CLI::App& app, int& exit_code);
void add_ais(CLI::App& app, int& exit_code);

/// Exit codes shared by every subcommand.
inline constexpr int kOk = 0;
inline constexpr int kFailed = 1;
inline constexpr int kUsage = 2;
/// `forehand encounters` and `forehand colregs` keep alogcd's codes (2 = collisions), so their usage
/// errors are 1.
inline constexpr int kEncountersUnreadable = 1;

}  // namespace forehand::cli
