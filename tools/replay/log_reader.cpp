#include "tools/replay/log_reader.hpp"

#include <cstdio>
#include <system_error>

namespace forehand::replay {

namespace {
// On disk an event is: sync word, event number, timestamp (4 + 8 + 8 bytes), channel length and
// data length (4 + 4), then the channel name and the data.
constexpr int64_t kEventHeaderBytes = 28;

std::string at(int64_t offset) { return "at byte " + std::to_string(offset); }
}  // namespace

LogReadResult read_log(const std::filesystem::path& path, const std::function<void(const lcm::LogEvent&)>& on_event) {
  LogReadResult r;
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) {
    r.problem = std::filesystem::exists(path) ? "cannot be read (" + ec.message() + ")" : "missing";
    return r;
  }
  r.bytes = static_cast<int64_t>(size);
  lcm::LogFile log(path.string(), "r");
  if (!log.good()) {
    r.problem = "cannot be opened as an LCM log";
    return r;
  }
  r.opened = true;
  FILE* fp = log.getFilePtr();
  int64_t end_of_last = 0;  // where the last whole event ended
  int64_t failed_at = -1;   // where the reader last gave up
  for (;;) {
    const lcm::LogEvent* ev = log.readNextEvent();
    if (ev == nullptr) {
      // The LCM reader gives up on bytes that are not an event (and on the event just before
      // them); asked again, it searches for the next sync word. Go on while that makes progress.
      const int64_t pos = static_cast<int64_t>(std::ftell(fp));
      if (pos < 0 || pos >= r.bytes || pos <= failed_at) break;
      failed_at = pos;
      continue;
    }
    const int64_t end = static_cast<int64_t>(std::ftell(fp));
    const int64_t start = end - kEventHeaderBytes - static_cast<int64_t>(ev->channel.size()) - ev->datalen;
    if (start > end_of_last && r.problem.empty()) {
      r.problem = "corrupt: " + std::to_string(start - end_of_last) + " bytes could not be read as LCM events " +
                  at(end_of_last) + " (skipped; the events before and after them were read)";
    }
    end_of_last = end;
    ++r.events;
    on_event(*ev);
  }
  if (end_of_last < r.bytes && r.problem.empty()) {
    r.problem = r.events == 0 ? "not an LCM log (no event in " + std::to_string(r.bytes) + " bytes)"
                              : "truncated or corrupt " + at(end_of_last) + " of " + std::to_string(r.bytes) +
                                    " (the " + std::to_string(r.events) + " events before it were read)";
  }
  return r;
}

}  // namespace forehand::replay
