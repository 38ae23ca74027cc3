#pragma once
// The process host: one app in this OS process on a real LCM udpm:// bus, mission time from
// the wall clock x warp with an epoch shared by every process of the run.

#include <limits>
#include <string>

#include "app/app.hpp"
#include "clock/clock.hpp"
#include "host/appcast.hpp"

namespace forehand::host {

struct ProcessOptions {
  std::string url;          // udpm://239.255.76.67:<port>?ttl=0
  std::string community;    // the community's name
  clock::WarpClock clock;
  double duration = std::numeric_limits<double>::infinity();  // mission seconds, then exit 0
  Sender sender;            // stamped on every APPCAST (source: this process when empty)
  std::string run_dir;      // the launch's run directory ("" = none): App::recover reads it
};

/// Exit codes of an app process.
inline constexpr int kExitOk = 0;
inline constexpr int kExitConfig = 2;   // bad mission file or arguments
inline constexpr int kExitBus = 3;      // the LCM bus could not be opened

struct ResumeResult {
  int64_t resumed = 0, undecodable = 0;
  std::string warning;  // damage in the log before its live tail
};
/// Hands `a` the messages of its resume_channels() that the log at `log_path` holds (App::resume);
/// a missing log resumes nothing.
ResumeResult resume_from_run_log(app::App& a, const std::string& log_path);

/// Opens the bus (failing fast with the exact fix when multicast has no route), runs the app
/// until SIGINT/SIGTERM or the duration, and returns the exit code.
int run_process(app::App& a, const ProcessOptions& options);

/// Opens an LCM udpm bus or explains why not: on failure returns false and fills `error`
/// with the command that fixes a missing multicast route (PLATFORM.md).
bool preflight_udpm(const std::string& url, std::string& error);
/// The one-line explanation and fix for a udpm bus that failed to open.
std::string udpm_failure_message(const std::string& url);

/// Installs SIGINT/SIGTERM handlers that set stop_requested().
void install_stop_handlers();
bool stop_requested();

/// FOREHAND_RECEIVER=liblcm in the environment: the apps receive with liblcm's own udpm receiver
/// and launch logs with lcm-logger, as before UdpmBus; only to measure UdpmBus against.
bool uses_liblcm_receiver();

}  // namespace forehand::host
