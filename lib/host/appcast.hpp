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

/// Builds the APPCAST message for `a`: its report plus the host's counters and the bus's
/// garbled-message counts (a warning per channel that received garbage).
fhmsg::appcast_t make_appcast(const app::App& a, const app::Bus& bus, double now, AppStats& stats);

inline constexpr double kAppcastPeriod = 1.0;  // mission seconds between APPCAST messages

}  // namespace forehand::host
