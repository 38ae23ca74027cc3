#pragma once
// A run directory: logs/<community>.lcmlog, mission.yaml (as run), apps/ (process output) and
// summary.json, written last, so a directory without it is visibly not a finished run.

#include <filesystem>
#include <string>

#include "mission/mission.hpp"

namespace forehand::tools {

struct RunDir {
  std::filesystem::path root;
  std::filesystem::path logs() const { return root / "logs"; }
  std::filesystem::path apps() const { return root / "apps"; }
  std::filesystem::path log_of(const std::string& community) const { return logs() / (community + ".lcmlog"); }
  std::filesystem::path summary() const { return root / "summary.json"; }
};

/// Creates the run directory: `out` if given (it must not hold a finished run), otherwise
/// runs/<mission>-<host>-<UTC time>. Throws std::runtime_error with the reason.
RunDir create_run_dir(const std::string& out, const mission::Mission& m, const std::string& host);

/// Writes the mission as run: the file's document with the seed, duration and warp actually used.
void write_mission_as_run(const RunDir& dir, const mission::Mission& m);

/// Writes `text` to `path` through a temporary file and a rename, so readers never see half a file.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace forehand::tools
