#pragma once
// What Linux's /proc says about a process, for the launcher and `forehand stop`.

#include <sys/types.h>

namespace forehand::tools {

/// The start time of `pid` in clock ticks after boot (field 22 of /proc/PID/stat); -1 when
/// there is no such process or it has exited (a zombie counts as exited). With the pid it
/// names one process for good: a pid reused by another process has another start time.
long long process_start_ticks(pid_t pid);

/// True while the process that `pid` named when it had `start_ticks` is still running.
bool process_alive(pid_t pid, long long start_ticks);

/// The kernel's high-water mark of a process's resident memory, in KiB; -1 when unknown.
long peak_rss_kb(pid_t pid);

}  // namespace forehand::tools
