#include "tools/logs/log_reader.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <system_error>

namespace forehand::tools {

namespace {

// The lcm-logger event header: sync word, event number, timestamp, channel and data lengths,
// all big-endian.
constexpr uint32_t kSyncWord = 0xEDA1DA01;
constexpr int64_t kHeaderBytes = 4 + 8 + 8 + 4 + 4;
constexpr int32_t kMaxChannelLength = 1000;  // lcm::LogFile rejects longer (or empty) channels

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

std::optional<int64_t> LogReader::framed(int64_t at, unsigned char* h, std::string& why) {
  FILE* f = log_->getFilePtr();
  const int64_t left = size_ - at;
  const size_t got = std::fread(h, 1, static_cast<size_t>(std::min<int64_t>(left, kHeaderBytes)), f);
  if (fseeko(f, at, SEEK_SET) != 0) {
    why = "cannot seek back";
    return std::nullopt;
  }
  if (got >= 4 && big_endian(h, 4) != kSyncWord) {
    why = "no LCM sync word (found " + hex(static_cast<uint32_t>(big_endian(h, 4))) + ")";
    return std::nullopt;
  }
  if (static_cast<int64_t>(got) < kHeaderBytes) {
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
  FILE* f = log_->getFilePtr();
  // The position is tracked here rather than asked of the FILE: every ftello or fseeko is a
  // system call, and a long run's log has millions of events.
  const int64_t at = pos_;
  if (at >= size_) return nullptr;  // a clean end: the last event ended exactly at the end of the file
  last_offset_ = at;

  // Check the framing first, so that lcm::LogFile never skips garbage to a later sync word and
  // never allocates a data length that the file cannot hold.
  std::array<unsigned char, kHeaderBytes> h{};
  std::string why;
  const std::optional<int64_t> whole = framed(at, h.data(), why);
  if (!whole) return fail(std::move(why));
  const auto channel_len = static_cast<int32_t>(big_endian(h.data() + 20, 4));
  const auto data_len = static_cast<int32_t>(big_endian(h.data() + 24, 4));

  // lcm::LogFile also looks at the 4 bytes after the event: it refuses an intact event that is
  // followed by garbage, so that one is read here instead and the damage is reported after it;
  // and when 1 to 3 bytes follow it leaves the file position inside them, so it is put back.
  const lcm::LogEvent* ev = log_->readNextEvent();
  if (!ev) ev = read_here(at, h.data(), channel_len, data_len);
  if (!ev) return fail("unreadable event");
  pos_ = at + *whole;
  if ((ev == &own_event_ || size_ - pos_ < 4) && fseeko(f, pos_, SEEK_SET) != 0) return fail("cannot seek");
  ++events_;
  last_utime_ = ev->timestamp;
  return ev;
}

bool LogReader::resync() {
  if (!log_ || !stopped_ || exhausted_) return false;
  FILE* f = log_->getFilePtr();
  std::array<unsigned char, kHeaderBytes> h{};
  std::string why;
  // A sync word can also stand inside an event's data by chance, so a candidate counts only when
  // its framing holds and the next event (or the end of the file) starts right after it.
  const auto framed_at = [&](int64_t at) {
    return fseeko(f, at, SEEK_SET) == 0 ? framed(at, h.data(), why) : std::nullopt;
  };
  const auto starts_here = [&](int64_t at) {
    const std::optional<int64_t> whole = framed_at(at);
    if (!whole) return false;
    const int64_t after = at + *whole;
    return after == size_ || size_ - after < kHeaderBytes || framed_at(after).has_value();
  };
  std::vector<unsigned char> buf(size_t{1} << 16);
  for (int64_t from = last_offset_ + 1; from + 4 <= size_;) {
    if (fseeko(f, from, SEEK_SET) != 0) break;
    const size_t got = std::fread(buf.data(), 1, static_cast<size_t>(std::min<int64_t>(size_ - from, static_cast<int64_t>(buf.size()))), f);
    if (got < 4) break;
    for (size_t i = 0; i + 4 <= got; ++i) {
      if (big_endian(&buf[i], 4) != kSyncWord || !starts_here(from + static_cast<int64_t>(i))) continue;
      const int64_t at = from + static_cast<int64_t>(i);
      if (fseeko(f, at, SEEK_SET) != 0) break;
      skipped_bytes_ += at - last_offset_;
      pos_ = at;
      stopped_ = false;
      ++resyncs_;
      return true;
    }
    from += static_cast<int64_t>(got) - 3;  // a sync word may straddle two reads
  }
  skipped_bytes_ += size_ - last_offset_;
  exhausted_ = true;
  return false;
}

const lcm::LogEvent* LogReader::read_here(int64_t at, const unsigned char* header, int32_t channel_len, int32_t data_len) {
  FILE* f = log_->getFilePtr();
  std::string channel(static_cast<size_t>(channel_len), '\0');
  own_data_.resize(static_cast<size_t>(data_len));
  if (fseeko(f, at + kHeaderBytes, SEEK_SET) != 0 ||
      std::fread(channel.data(), 1, channel.size(), f) != channel.size() ||
      std::fread(own_data_.data(), 1, own_data_.size(), f) != own_data_.size()) {
    return nullptr;
  }
  own_event_.eventnum = static_cast<int64_t>(big_endian(header + 4, 8));
  own_event_.timestamp = static_cast<int64_t>(big_endian(header + 12, 8));
  own_event_.channel = std::move(channel);
  own_event_.datalen = data_len;
  own_event_.data = own_data_.data();
  return &own_event_;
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

}  // namespace forehand::tools
