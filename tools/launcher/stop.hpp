#pragma once
// Live launches on this host and `forehand stop`: every `forehand launch` registers its run
// directory while it runs, so a launch can be found from its mission file and ended from its
// launch.json (launcher pid and start time, every process it started).

#include <sys/types.h>

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace forehand::tools {

/// Where running launches register: $FOREHAND_STATE_DIR, else $XDG_RUNTIME_DIR/forehand, else
/// /tmp/forehand-<uid>. Tests point FOREHAND_STATE_DIR at their own directory.
std::filesystem::path launches_dir();

/// Registers a running launch (an entry named by the launcher's pid pointing at its run
/// directory) for as long as it lives. Registration is best effort: a launch that cannot
/// register still runs, and `forehand stop RUN_DIR` still ends it.
class LaunchRegistration {
 public:
  explicit LaunchRegistration(const std::filesystem::path& run_dir);
  ~LaunchRegistration();
  LaunchRegistration(const LaunchRegistration&) = delete;
  LaunchRegistration& operator=(const LaunchRegistration&) = delete;

 private:
  std::filesystem::path entry_;
};

/// Run directories of the running launches of the mission with this id and shoreside port
/// (the two facts that make two launches the same mission on this host's buses). Entries of
/// launchers that are gone are removed on the way.
std::vector<std::filesystem::path> running_launches(const std::string& mission_id, int shoreside_port);

/// Exit codes of `forehand stop`.
inline constexpr int kStopOk = 0;           // the launcher ended by itself, summary.json written
inline constexpr int kStopKilled = 1;       // something had to be killed, or could not be
inline constexpr int kStopBadArgs = 2;      // not a run directory, no launch.json, bad mission
inline constexpr int kStopNotRunning = 3;   // nothing of that launch is running

/// Ends the launch of `run_dir`: SIGTERM to its launcher, which stops its processes and writes
/// summary.json; after `timeout_s` SIGKILL to the launcher and to every process of launch.json
/// still running. Reports each step on `out` and returns one of the codes above.
int stop_launch(const std::filesystem::path& run_dir, double timeout_s, std::ostream& out);

}  // namespace forehand::tools
