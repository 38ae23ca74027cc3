#pragma once

#include <fhmsg/appcast_t.hpp>

#include "app/app.hpp"

namespace forehand::host {

/// Per-app counters a host keeps for the status report.
struct AppStats {
  int64_t iterations = 0;
  int64_t iterations_at_last_report = 0;
  double last_report_time = 0;
};

/// Who sends an APPCAST: the mission it belongs to and the sending process, so a listener can
/// tell another mission on the same bus, and two senders of one vessel name, apart.
struct Sender {
  std::string mission_id;
  std::string mission_digest;  // mission::mission_digest
  std::string source;          // "host:pid", or "inprocess"
};

/// "hostname:pid" of this process.
std::string this_process_source();

/// Builds the APPCAST message for `a`: its report plus the host's counters and the bus's
/// garbled-message counts (a warning per channel that received garbage).
/// `period`: mission seconds to the next one (the message says so, for listeners judging silence).
fhmsg::appcast_t make_appcast(const app::App& a, const app::Bus& bus, double now, AppStats& stats, const Sender& sender,
                              double period);

inline constexpr double kAppcastPeriod = 1.0;  // seconds between APPCAST messages (mission s at warp <= 1)

/// Mission seconds between a process-host app's APPCASTs at `warp`: kAppcastPeriod of wall time
/// at warps above 1 (people read appcasts in wall time), kAppcastPeriod of mission time below.
double appcast_period(double warp);

/// How many of an app's periods without an APPCAST make it silent (forehand status, and the
/// collision detector's two-senders check).
inline constexpr double kSilentPeriods = 5;

}  // namespace forehand::host
