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
  LogDamage d;
  d.offset = last_offset_;
  d.event_index = events_;
  d.last_good_utime = last_utime_;
  d.reason = std::move(reason);
  damage_ = std::move(d);
  return nullptr;
}

const lcm::LogEvent* LogReader::next() {
  if (!log_ || damage_) return nullptr;
  FILE* f = log_->getFilePtr();
  // The position is tracked here rather than asked of the FILE: every ftello or fseeko is a
  // system call, and a long run's log has millions of events.
  const int64_t at = pos_;
  if (at >= size_) return nullptr;  // a clean end: the last event ended exactly at the end of the file
  last_offset_ = at;

  // Check the framing first, so that lcm::LogFile never skips garbage to a later sync word and
  // never allocates a data length that the file cannot hold.
  std::array<unsigned char, kHeaderBytes> h{};
  const int64_t left = size_ - at;
  const size_t got = std::fread(h.data(), 1, static_cast<size_t>(std::min<int64_t>(left, kHeaderBytes)), f);
  if (fseeko(f, at, SEEK_SET) != 0) return fail("cannot seek back");
  if (got >= 4 && big_endian(h.data(), 4) != kSyncWord) {
    return fail("no LCM sync word (found " + hex(static_cast<uint32_t>(big_endian(h.data(), 4))) + ")");
  }
  if (static_cast<int64_t>(got) < kHeaderBytes) {
    return fail("event header cut short: " + std::to_string(left) + " of " + std::to_string(kHeaderBytes) + " bytes");
  }
  const auto channel_len = static_cast<int32_t>(big_endian(h.data() + 20, 4));
  const auto data_len = static_cast<int32_t>(big_endian(h.data() + 24, 4));
  if (channel_len <= 0 || channel_len >= kMaxChannelLength) {
    return fail("invalid channel length " + std::to_string(channel_len));
  }
  if (data_len < 0) return fail("invalid data length " + std::to_string(data_len));
  const int64_t whole = kHeaderBytes + channel_len + data_len;
  if (whole > left) {
    return fail("event cut short: " + std::to_string(left) + " of " + std::to_string(whole) + " bytes");
  }

  // lcm::LogFile also looks at the 4 bytes after the event: it refuses an intact event that is
  // followed by garbage, so that one is read here instead and the damage is reported after it;
  // and when 1 to 3 bytes follow it leaves the file position inside them, so it is put back.
  const lcm::LogEvent* ev = log_->readNextEvent();
  if (!ev) ev = read_here(at, h.data(), channel_len, data_len);
  if (!ev) return fail("unreadable event");
  pos_ = at + whole;
  if ((ev == &own_event_ || size_ - pos_ < 4) && fseeko(f, pos_, SEEK_SET) != 0) return fail("cannot seek");
  ++events_;
  last_utime_ = ev->timestamp;
  return ev;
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
  os << "); the " << damage_->event_index << " event(s) before it are used";
  return os.str();
}

std::string LogReader::unreadable_reason() const {
  if (!log_) return path_.string() + ": " + open_error_;
  if (damage_ && damage_->event_index == 0) {
    return path_.string() + ": not an LCM log (" + damage_->reason + " at byte " + std::to_string(damage_->offset) + ")";
  }
  return {};
}

}  // namespace forehand::tools
