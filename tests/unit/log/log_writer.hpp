#pragma once
// Test helper: an LCM log file written event by event with lcm::LogFile and the messages' own
// encoders, for the tests of every tool that reads logs (encounters, replay).

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace forehand::logs::test_logs {

class LogWriter {
 public:
  explicit LogWriter(const std::filesystem::path& p) : log_(p.string(), "w") { EXPECT_TRUE(log_.good()); }

  /// Logs `msg` at the log time the message carries.
  template <class T>
  void write(const std::string& channel, const T& msg) {
    write(channel, msg.utime, msg);
  }
  /// Logs `msg` at log time `utime` (microseconds).
  template <class T>
  void write(const std::string& channel, int64_t utime, const T& msg) {
    std::vector<uint8_t> buf(static_cast<size_t>(msg.getEncodedSize()));
    msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
    write_raw(channel, utime, buf);
  }
  /// Logs bytes that need not be a message at all (a garbled one).
  void write_raw(const std::string& channel, int64_t utime, std::vector<uint8_t> buf) {
    lcm::LogEvent ev;
    ev.eventnum = n_++;
    ev.timestamp = utime;
    ev.channel = channel;
    ev.datalen = static_cast<int32_t>(buf.size());
    ev.data = buf.data();
    EXPECT_EQ(log_.writeEvent(&ev), 0);
  }

 private:
  lcm::LogFile log_;
  int64_t n_ = 0;
};

}  // namespace forehand::logs::test_logs
