#include "log/log_reader.hpp"
#include "log/log_format.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <system_error>

namespace forehand::logs {

namespace {

constexpr uint32_t kSyncWord = format::kSyncWord;
constexpr int64_t kHeaderBytes = static_cast<int64_t>(format::kHeaderBytes);
constexpr int32_t kMaxChannelLength = static_cast<int32_t>(format::kMaxChannelBytes) + 1;  // the first length refused
// The read window: a long run's log has millions of small events, read in a few big reads.
constexpr size_t kWindowBytes = size_t{1} << 20;

uint64_t big_endian(const unsigned char* p, int n) {
  uint64_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | p[i];
  return v;
}

std::string hex(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", v);
  return buf;
}

}  // namespace

LogReader::LogReader(std::filesystem::path path) : path_(std::move(path)) {
  std::error_code ec;
  const auto status = std::filesystem::status(path_, ec);
  if (!std::filesystem::exists(status)) {
    open_error_ = "missing";
    return;
  }
  if (std::filesystem::is_directory(status)) {
    open_error_ = "is a directory, not a log file";
    return;
  }
  size_ = static_cast<int64_t>(std::filesystem::file_size(path_, ec));
  if (ec) {
    open_error_ = "cannot be read: " + ec.message();
    return;
  }
  errno = 0;
  auto log = std::make_unique<lcm::LogFile>(path_.string(), "r");
  if (!log->good()) {
    open_error_ = std::string("cannot be opened: ") + (errno ? std::strerror(errno) : "unknown error");
    return;
  }
  // The window below is the buffer: stdio's own would only copy every byte once more.
  std::setvbuf(log->getFilePtr(), nullptr, _IONBF, 0);
  log_ = std::move(log);
}

LogReader::~LogReader() = default;

const lcm::LogEvent* LogReader::fail(std::string reason) {
  stopped_ = true;
  if (damage_) return nullptr;  // after a resync: the first damage is the one reported
  LogDamage d;
  d.offset = last_offset_;
  d.event_index = events_;
  d.last_good_utime = last_utime_;
  d.reason = std::move(reason);
  damage_ = std::move(d);
  return nullptr;
}

const unsigned char* LogReader::bytes(int64_t at, int64_t n, int64_t& got) {
  got = 0;
  const int64_t want = std::min(n, size_ - at);
  if (want <= 0) return nullptr;
  const int64_t window_end = window_at_ + static_cast<int64_t>(window_len_);
  if (at >= window_at_ && at + want <= window_end) {
    got = want;
    return window_.data() + (at - window_at_);
  }
  // Refill from `at`, keeping what the window already holds from there on.
  size_t keep = 0;
  if (at >= window_at_ && at < window_end) {
    keep = static_cast<size_t>(window_end - at);
    std::memmove(window_.data(), window_.data() + (at - window_at_), keep);
  }
  window_.resize(std::max(window_.size(), std::max<size_t>(kWindowBytes, static_cast<size_t>(want))));
  const int64_t from = at + static_cast<int64_t>(keep);
  FILE* f = log_->getFilePtr();
  window_at_ = at;
  window_len_ = keep;
  if (file_pos_ != from) {
    if (fseeko(f, from, SEEK_SET) != 0) {
      file_pos_ = -1;
      got = std::min<int64_t>(want, static_cast<int64_t>(window_len_));
      return window_.data();
    }
    file_pos_ = from;
  }
  const auto room = static_cast<size_t>(std::min<int64_t>(static_cast<int64_t>(window_.size() - keep), size_ - from));
  const size_t read = std::fread(window_.data() + keep, 1, room, f);
  file_pos_ = read == room ? from + static_cast<int64_t>(read) : -1;  // after a short read: unknown
  window_len_ += read;
  got = std::min<int64_t>(want, static_cast<int64_t>(window_len_));
  return window_.data();
}

std::optional<int64_t> LogReader::framed(int64_t at, std::string& why) {
  const int64_t left = size_ - at;
  int64_t got = 0;
  const unsigned char* h = bytes(at, kHeaderBytes, got);
  if (got >= 4 && big_endian(h, 4) != kSyncWord) {
    why = "no LCM sync word (found " + hex(static_cast<uint32_t>(big_endian(h, 4))) + ")";
    return std::nullopt;
  }
  if (got < kHeaderBytes) {
    why = "event header cut short: " + std::to_string(left) + " of " + std::to_string(kHeaderBytes) + " bytes";
    return std::nullopt;
  }
  const auto channel_len = static_cast<int32_t>(big_endian(h + 20, 4));
  const auto data_len = static_cast<int32_t>(big_endian(h + 24, 4));
  if (channel_len <= 0 || channel_len >= kMaxChannelLength) {
    why = "invalid channel length " + std::to_string(channel_len);
    return std::nullopt;
  }
  if (data_len < 0) {
    why = "invalid data length " + std::to_string(data_len);
    return std::nullopt;
  }
  const int64_t whole = kHeaderBytes + channel_len + data_len;
  if (whole > left) {
    why = "event cut short: " + std::to_string(left) + " of " + std::to_string(whole) + " bytes";
    return std::nullopt;
  }
  return whole;
}

const lcm::LogEvent* LogReader::next() {
  if (!log_ || stopped_) return nullptr;
  const int64_t at = pos_;
  if (at >= size_) return nullptr;  // a clean end: the last event ended exactly at the end of the file
  last_offset_ = at;

  // Check the framing first, so that garbage is never skipped to a later sync word and no data
  // length is believed that the file cannot hold.
  std::string why;
  const std::optional<int64_t> whole = framed(at, why);
  if (!whole) return fail(std::move(why));
  int64_t got = 0;
  const unsigned char* e = bytes(at, *whole, got);
  if (got != *whole) return fail("unreadable event");
  const auto channel_len = static_cast<int32_t>(big_endian(e + 20, 4));
  event_.eventnum = static_cast<int64_t>(big_endian(e + 4, 8));
  event_.timestamp = static_cast<int64_t>(big_endian(e + 12, 8));
  event_.channel.assign(reinterpret_cast<const char*>(e + kHeaderBytes), static_cast<size_t>(channel_len));
  event_.datalen = static_cast<int32_t>(big_endian(e + 24, 4));
  // The data stays in the window (no copy); the event is valid until the next call, as documented.
  event_.data = const_cast<unsigned char*>(e + kHeaderBytes + channel_len);
  pos_ = at + *whole;
  ++events_;
  last_utime_ = event_.timestamp;
  return &event_;
}

bool LogReader::resync() {
  if (!log_ || !stopped_ || exhausted_) return false;
  std::string why;
  // A sync word can also stand inside an event's data by chance, so a candidate counts only when
  // its framing holds and the next event (or the end of the file) starts right after it.
  const auto starts_here = [&](int64_t at) {
    const std::optional<int64_t> whole = framed(at, why);
    if (!whole) return false;
    const int64_t after = at + *whole;
    return after == size_ || size_ - after < kHeaderBytes || framed(after, why).has_value();
  };
  std::vector<unsigned char> buf;  // a copy: starts_here() may move the window
  for (int64_t from = last_offset_ + 1; from + 4 <= size_;) {
    int64_t got = 0;
    const unsigned char* p = bytes(from, int64_t{1} << 16, got);
    if (got < 4) break;
    buf.assign(p, p + got);
    for (size_t i = 0; i + 4 <= buf.size(); ++i) {
      if (big_endian(&buf[i], 4) != kSyncWord || !starts_here(from + static_cast<int64_t>(i))) continue;
      const int64_t at = from + static_cast<int64_t>(i);
      skipped_bytes_ += at - last_offset_;
      pos_ = at;
      stopped_ = false;
      ++resyncs_;
      return true;
    }
    from += got - 3;  // a sync word may straddle two reads
  }
  skipped_bytes_ += size_ - last_offset_;
  exhausted_ = true;
  return false;
}

std::string LogReader::damage_warning() const {
  if (!damage_) return {};
  std::ostringstream os;
  os << path_.string() << ": " << damage_->reason << " at byte " << damage_->offset << " (event "
     << damage_->event_index;
  if (damage_->last_good_utime) {
    os.setf(std::ios::fixed);
    os.precision(3);
    os << "; last good event at log time " << static_cast<double>(*damage_->last_good_utime) * 1e-6 << " s";
  }
  os << ")";
  if (resyncs_ > 0) {
    os << "; " << skipped_bytes_ << " damaged byte(s) skipped in " << resyncs_ << " place(s); the " << events_
       << " event(s) before and after the damage are used";
  } else {
    os << "; the " << damage_->event_index << " event(s) before it are used";
  }
  return os.str();
}

std::string LogReader::unreadable_reason() const {
  if (!log_) return path_.string() + ": " + open_error_;
  if (damage_ && damage_->event_index == 0 && events_ == 0) {
    return path_.string() + ": not an LCM log (" + damage_->reason + " at byte " + std::to_string(damage_->offset) + ")";
  }
  return {};
}

}  // namespace forehand::logs
