#pragma once
// What `forehand status` knows of a launched mission: the last NODE_REPORT of every vessel and the
// last APPCAST of every app heard on the shoreside bus, compared with what the mission says should
// run (uMAC shows what it hears; a dead app is simply missing there - here it is a warning).

#include <fhmsg/appcast_t.hpp>
#include <fhmsg/node_report_t.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "fleet/sender_tracker.hpp"
#include "mission/mission.hpp"

namespace forehand::tools {

/// An app the mission runs: `node` is a vessel name or "shoreside", `kind` the app kind ("helm").
struct ExpectedApp {
  std::string node, kind;
  std::string key() const { return node + "/" + kind; }
};

/// Every app of the mission's process groups (the shoreside's, then each vessel's `apps:`), as
/// `forehand launch` starts them. Throws mission::ConfigError for a bad `apps:` list.
std::vector<ExpectedApp> expected_apps(const mission::Mission& m);

struct StatusBoard {
  std::map<std::string, fhmsg::node_report_t> vessels;  // by name
  std::map<std::string, fhmsg::appcast_t> apps;         // by "node/app"
  int64_t newest = 0;  // newest utime heard, microseconds of mission time
  int64_t garbled = 0;
  fleet::SenderTracker senders;  // by "node/app", on the listener's clock
  double last_received = 0;      // the listener's clock at the last add, seconds

  void add(const fhmsg::node_report_t& r);
  /// `received`: the listener's clock (e.g. wall seconds) when `a` arrived, for telling two
  /// senders apart; without it the APPCAST's own mission time stands in.
  void add(const fhmsg::appcast_t& a);
  void add(const fhmsg::appcast_t& a, double received);
  double now() const { return static_cast<double>(newest) * 1e-6; }

 private:
  void note(const fhmsg::appcast_t& a, double received, double period);
};

/// The mission a listener belongs to: APPCASTs naming another id or another digest of the same id
/// come from another mission.
struct MissionIdentity {
  std::string id, digest;
};

/// One app's standing against the mission.
struct AppHealth {
  ExpectedApp app;
  bool heard = false;
  double silent_s = 0;  // mission seconds since its last APPCAST (when heard)
  bool stale = false;   // heard, but silent for longer than the limit
  bool ok() const { return heard && !stale; }
};

/// Health of every expected app: an app never heard, or silent for more than `stale_after_s`
/// mission seconds (<= 0: host::kSilentPeriods of the period its last APPCAST states), is not ok. Also lists apps heard that the
/// mission does not run (another mission on the same port, or a stray process) as `strays`.
struct MissionHealth {
  std::vector<AppHealth> apps;
  std::vector<std::string> strays;  // "node/app" keys
  std::vector<std::string> foreign;  // "alder/sim: mission 'x'" for APPCASTs of another mission
  std::vector<fleet::SenderConflict> conflicts;  // two senders of one app at once
  /// Human lines, one per problem: "alder/helm: silent for 12.5 s (dead or hung?)", ...
  std::vector<std::string> warnings() const;
  /// True when the vessel's helm is not ok: the mode its node report carries is stale.
  bool helm_stale(const std::string& vessel) const;
};

/// `identity` empty: mission ids and digests are not checked.
MissionHealth mission_health(const StatusBoard& b, const std::vector<ExpectedApp>& expected, double stale_after_s,
                             const MissionIdentity& identity = {});

}  // namespace forehand::tools
