#pragma once
// The tracks `forehand colregs` evaluates, read from a run directory: each vessel's NAV from its
// own log (logs/<vessel>.lcmlog), or, when that log holds none, the NODE_REPORTs of it that the
// shoreside logged (logs/shoreside.lcmlog). Through tools/logs's reader: a damaged log gives a
// warning naming the damage, and the samples before it are used.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "colregs/evaluation.hpp"
#include "mission/mission.hpp"

namespace forehand::tools::colregs {

struct RunTracks {
  forehand::colregs::Tracks tracks;         // vessels with at least one sample
  std::map<std::string, std::string> source;  // per vessel in tracks: "NAV" or "NODE_REPORT"
  std::optional<mission::Mission> mission;  // the run's mission.yaml, when it loads
  std::vector<std::string> warnings;        // damaged logs, garbled or non-finite messages, ...
  std::string error;                        // set when the run cannot be read at all (exit 1)
};

/// Reads a run directory; never throws. A missing directory, one that is not a run directory (no
/// mission.yaml and no logs/), or a run without any vessel sample sets `error`. The vessels are the
/// mission's, or without a usable mission.yaml every logs/<name>.lcmlog but the shoreside's.
/// Samples are in time order, one per time, every value finite (others dropped with a warning).
RunTracks read_run_tracks(const std::filesystem::path& run_dir);

}  // namespace forehand::tools::colregs
