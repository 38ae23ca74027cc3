#pragma once
// Mission isolation at launch. Before it starts anything, `forehand launch` listens on every LCM
// bus it is about to use and on the mission's DDS partition (tools/forehand/launch_check.cpp);
// what it heard decides here whether the launch may go on. Two missions on one bus mix their
// vessels (a vessel "travels" between two tracks); two launches in one partition (the same
// mission id) mix their shoresides and vessels. Both are refused, naming the bus or partition and
// who is there. Pure: no bus code, so every verdict is unit-tested on hand-built hearings.

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace forehand::tools {

/// An app heard by its APPCAST.
struct HeardApp {
  std::string node, app;        // "alder", "sim"
  std::string mission_id;       // "" from builds before APPCASTs named their mission
  std::string mission_digest;
  std::string source;           // "host:pid"
  bool operator<(const HeardApp& o) const;
};

/// What one LCM bus that the launch would use carried while it listened.
struct HeardBus {
  std::string community;                    // "shoreside" or a vessel name
  std::string url;                          // udpm://...
  std::map<std::string, int64_t> channels;  // messages heard per channel
  std::set<HeardApp> apps;                  // from the APPCASTs among them
  std::map<std::string, int64_t> command_ids;  // COMMANDs heard, by the mission id they name
};

/// What the mission's DDS partition carried while the launch listened.
struct HeardPartition {
  std::string where;                          // "DDS domain 0, partition 'two'"
  std::set<std::string> origins;              // groups that sent anything ("shoreside", vessel names)
  std::set<HeardApp> apps;                    // APPCASTs the vessels' bridges carried
  std::set<std::string> shoreside_digests;    // digests of the MISSION texts heard
};

/// The launch about to start.
struct LaunchPlan {
  std::string mission_id, mission_digest;
  std::vector<std::string> starts;          // groups this launch starts
  std::vector<std::string> mission_groups;  // every group of the mission ("shoreside" and vessels)
};

/// Why the launch must not start (one line each, naming the bus or the partition and who is
/// there, with what to do); empty when it may. A group of this mission file that runs elsewhere
/// and that this launch does not start (`--only` spreading a mission over machines) is no reason.
std::vector<std::string> isolation_problems(const LaunchPlan& plan, const std::vector<HeardBus>& buses,
                                            const HeardPartition& partition);

}  // namespace forehand::tools
