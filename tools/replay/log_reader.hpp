#pragma once
// The one place the replay reads LCM log files. Kept to a single function so it can move onto
// the shared streaming reader of tools/logs without touching the extraction code.

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

namespace forehand::replay {

/// What reading one log found. `problem` is empty for a clean log; otherwise one line saying
/// what is wrong and where (byte offset), with everything before the damage already delivered.
struct LogReadResult {
  bool opened = false;   // false: missing or unreadable, nothing delivered
  int64_t events = 0;    // events delivered to the callback
  int64_t bytes = 0;     // size of the file
  std::string problem;   // "" when the whole file was read cleanly
};

/// Streams every event of the LCM log at `path` to `on_event`, in file order, never holding
/// more than one event. Detects a missing file, bytes that are not LCM events (skipped by the
/// reader's resync) and a truncated tail, and reports them in the result instead of throwing.
LogReadResult read_log(const std::filesystem::path& path, const std::function<void(const lcm::LogEvent&)>& on_event);

}  // namespace forehand::replay
