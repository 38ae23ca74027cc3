#pragma once
// A streaming reader of one LCM log file (the lcm-logger format), event by event, that finds
// where a truncated or corrupt log stops being readable. Every log tool reads through it.
//
// Why not lcm::LogFile's readNextEvent: it returns NULL both at the end of the file and at
// damage, and it skips any garbage up to the next sync word without saying so. This reader
// opens the file with lcm::LogFile but reads the events itself, through a large window (a few
// big reads for a whole log: no seek, no allocation per event): it checks each event's framing
// (sync word at the expected offset, sane channel and data lengths, the whole event inside the
// file) and stops at the first bad event, so a caller keeps exactly the events before the
// damage and can say where it is. An intact event followed by garbage is kept. A caller that
// wants everything readable (the replay) calls resync() after the damage to go on at the next
// intact event.

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace forehand::logs {

/// Where and why a log stops being readable.
struct LogDamage {
  int64_t offset = 0;         // byte offset of the first bad event
  int64_t event_index = 0;    // its number in the file, from 0 (= the intact events before it)
  std::optional<int64_t> last_good_utime;  // log timestamp of the last intact event, microseconds
  std::string reason;         // e.g. "event cut short: 212 of 540 bytes"
};

class LogReader {
 public:
  /// Opens `path`; never throws. A missing or unopenable file leaves is_open() false.
  explicit LogReader(std::filesystem::path path);
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  bool is_open() const { return log_ != nullptr; }
  /// Why the file could not be opened ("missing", "is a directory", ...); empty when open.
  const std::string& open_error() const { return open_error_; }

  /// The next intact event (valid until the next call), or nullptr at the end of the file or at
  /// the first damage (then damage() says where). Bytes appended after opening are not read.
  const lcm::LogEvent* next();

  /// After next() stopped at damage: finds the next intact event after it (a sync word whose
  /// framing holds and that is followed by another sync word or the end of the file) and lets
  /// next() go on from there. False when there is none (or no damage). damage() stays the first.
  bool resync();

  /// Set once next() has stopped at a damaged event (the first one, when resync() went past it).
  const std::optional<LogDamage>& damage() const { return damage_; }
  /// Bytes resync() skipped over in all.
  int64_t skipped_bytes() const { return skipped_bytes_; }
  /// Intact events returned so far.
  int64_t events() const { return events_; }
  /// Byte offset where the event last returned by next() starts.
  int64_t last_offset() const { return last_offset_; }
  /// Size of the file when opened, bytes.
  int64_t size() const { return size_; }
  const std::filesystem::path& path() const { return path_; }

  /// False when nothing usable is in the file: it could not be opened, or its very first event
  /// is already damaged (not an LCM log). An empty file is readable (no events).
  bool readable() const { return is_open() && !(damage_ && damage_->event_index == 0 && events_ == 0); }

  /// One line for the user: "<path>: <reason> at byte N (event K; last good event at log time
  /// T s); the K events before it are used" (after resync(): "N bytes skipped; the E events
  /// before and after the damage are used"). Empty when the log is intact.
  std::string damage_warning() const;
  /// One line explaining why the file is not readable() (missing, not an LCM log, ...).
  std::string unreadable_reason() const;

 private:
  const lcm::LogEvent* fail(std::string reason);  // records the damage; returns nullptr
  // Up to `n` bytes of the file from `at` (`got` says how many: fewer at its end or on a read
  // error), served from the window; valid until the next call.
  const unsigned char* bytes(int64_t at, int64_t n, int64_t& got);
  // The framing of the event at `at`: its whole length, or nullopt with why not in `why`.
  std::optional<int64_t> framed(int64_t at, std::string& why);

  std::filesystem::path path_;
  std::unique_ptr<lcm::LogFile> log_;
  std::string open_error_;
  int64_t size_ = 0;
  int64_t pos_ = 0;  // offset of the next event
  int64_t events_ = 0;
  int64_t last_offset_ = 0;
  std::optional<int64_t> last_utime_;
  std::optional<LogDamage> damage_;
  bool stopped_ = false;    // at damage, until resync()
  bool exhausted_ = false;  // resync() found nothing more
  int64_t resyncs_ = 0;     // times resync() went on past damage
  int64_t skipped_bytes_ = 0;
  lcm::LogEvent event_{};  // the event last returned; its data points into the window
  std::vector<unsigned char> window_;  // bytes [window_at_, window_at_ + window_len_) of the file
  int64_t window_at_ = 0;
  size_t window_len_ = 0;
  int64_t file_pos_ = 0;  // where the FILE stands (-1: unknown), so that reading on needs no seek
};

/// Decodes one logged message; false when the bytes are not exactly one T.
template <class T>
bool decode_event(const lcm::LogEvent& ev, T& out) {
  return out.decode(ev.data, 0, ev.datalen) == ev.datalen;
}

}  // namespace forehand::logs
