#include "log/log_file_writer.hpp"

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "log/log_reader.hpp"

namespace forehand::logs {
namespace {

namespace fs = std::filesystem;

struct Event {
  int64_t utime;
  std::string channel;
  std::vector<uint8_t> data;
};

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Events of every size class: empty, small, and larger than the writer's buffer.
std::vector<Event> some_events(size_t big) {
  std::mt19937 rng(7);
  std::vector<Event> out;
  for (int i = 0; i < 500; ++i) {
    const size_t n = i % 97 == 0 ? big + static_cast<size_t>(i) : i % 5 == 0 ? 0 : rng() % 300;
    Event e{1'000'000 + 100'000LL * i, "CHANNEL_" + std::to_string(rng() % 7), std::vector<uint8_t>(n)};
    for (auto& b : e.data) b = static_cast<uint8_t>(rng());
    out.push_back(std::move(e));
  }
  out.push_back({-5, std::string(999, 'X'), {1, 2, 3}});  // the longest channel; a negative time
  return out;
}

class LogFileWriterTest : public ::testing::Test {
 protected:
  fs::path dir_ = fs::temp_directory_path() / ("log_file_writer_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
};

TEST_F(LogFileWriterTest, WritesTheSameBytesAsLcmLogFile) {
  const size_t buffer = 4096;  // small, so that events cross buffer flushes and some exceed it
  const auto events = some_events(buffer);
  {
    lcm::LogFile lcm_log((dir_ / "lcm.lcmlog").string(), "w");
    ASSERT_TRUE(lcm_log.good());
    LogFileWriter ours(dir_ / "ours.lcmlog", buffer);
    int64_t n = 0;
    for (const auto& e : events) {
      lcm::LogEvent ev;
      ev.eventnum = n;
      ev.timestamp = e.utime;
      ev.channel = e.channel;
      ev.datalen = static_cast<int32_t>(e.data.size());
      ev.data = const_cast<uint8_t*>(e.data.data());
      ASSERT_EQ(lcm_log.writeEvent(&ev), 0);
      ours.write(n, e.utime, e.channel, e.data.data(), static_cast<int32_t>(e.data.size()));
      ++n;
    }
  }
  const std::string expected = bytes_of(dir_ / "lcm.lcmlog");
  ASSERT_GT(expected.size(), events.size() * 28);
  EXPECT_TRUE(expected == bytes_of(dir_ / "ours.lcmlog")) << "the two logs differ";

  LogReader back(dir_ / "ours.lcmlog");
  size_t i = 0;
  while (const lcm::LogEvent* ev = back.next()) {
    ASSERT_LT(i, events.size());
    EXPECT_EQ(ev->channel, events[i].channel);
    EXPECT_EQ(ev->timestamp, events[i].utime);
    EXPECT_EQ(ev->datalen, static_cast<int32_t>(events[i].data.size()));
    ++i;
  }
  EXPECT_EQ(i, events.size());
  EXPECT_FALSE(back.damage());
}

TEST_F(LogFileWriterTest, FlushMakesEverythingWrittenSoFarReadable) {
  LogFileWriter w(dir_ / "partial.lcmlog");
  const uint8_t payload[3] = {9, 8, 7};
  w.write(0, 10, "NAV", payload, 3);
  w.write(1, 20, "NAV", payload, 3);
  EXPECT_EQ(fs::file_size(dir_ / "partial.lcmlog"), 0u);  // gathered, not yet written
  w.flush();
  LogReader r(dir_ / "partial.lcmlog");
  int n = 0;
  while (r.next()) ++n;
  EXPECT_EQ(n, 2);
}

TEST_F(LogFileWriterTest, RefusesWhatLcmLogFilesCannotHoldNamingTheFile) {
  LogFileWriter w(dir_ / "bad.lcmlog");
  const uint8_t b = 0;
  EXPECT_THROW(w.write(0, 0, "", &b, 1), std::invalid_argument);
  EXPECT_THROW(w.write(0, 0, std::string(1000, 'c'), &b, 1), std::invalid_argument);
  try {
    w.write(0, 0, "NAV", &b, -1);
    FAIL() << "a negative size was written";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bad.lcmlog"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("NAV"), std::string::npos) << e.what();
  }
}

TEST_F(LogFileWriterTest, AnUnwritablePathIsAnErrorNamingIt) {
  const fs::path p = dir_ / "no_such_dir" / "x.lcmlog";
  try {
    LogFileWriter w(p);
    FAIL() << "opened " << p;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
}

TEST_F(LogFileWriterTest, AFullDiskIsAnErrorNamingTheFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  LogFileWriter w("/dev/full", 64 * 1024);
  const std::vector<uint8_t> data(1000);
  try {
    for (int i = 0; i < 1000; ++i) w.write(i, i, "NAV", data.data(), static_cast<int32_t>(data.size()));
    w.flush();
    FAIL() << "writing to /dev/full succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace forehand::logs
