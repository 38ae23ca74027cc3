// LogReader on real LCM log files written here with lcm::LogFile: intact, cut short at every
// kind of place, overwritten with garbage, empty, missing.
#include "log/log_reader.hpp"

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace forehand::logs {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return fs::path(::testing::TempDir()) / ("forehand_log_reader_" + std::to_string(::getpid()) + "_" + name);
}

// Writes `n` events, event k on channel "CH<k % 3>" with k + 5 bytes of data, timestamp 1000 k;
// returns each event's start offset and, last, the file size.
// Writes n events with the given payloads and channels; returns each event's start offset and,
// last, the file size.
template <class Payload, class Channel>
std::vector<int64_t> write_events(const fs::path& p, int n, Payload payload, Channel channel) {
  std::vector<int64_t> offsets;
  {
    lcm::LogFile log(p.string(), "w");
    EXPECT_TRUE(log.good());
    for (int k = 0; k < n; ++k) {
      const std::vector<uint8_t> data = payload(k);
      lcm::LogEvent ev;
      ev.timestamp = 1000 * k;
      ev.channel = channel(k);
      ev.datalen = static_cast<int32_t>(data.size());
      ev.data = const_cast<uint8_t*>(data.data());
      offsets.push_back(ftello(log.getFilePtr()));
      EXPECT_EQ(log.writeEvent(&ev), 0);
    }
  }
  offsets.push_back(static_cast<int64_t>(fs::file_size(p)));
  return offsets;
}

std::vector<int64_t> write_log(const fs::path& p, int n) {
  return write_events(
      p, n, [](int k) { return std::vector<uint8_t>(static_cast<size_t>(k + 5), static_cast<uint8_t>(k)); },
      [](int k) { return "CH" + std::to_string(k % 3); });
}

void cut(const fs::path& p, int64_t size) { fs::resize_file(p, static_cast<uintmax_t>(size)); }

void overwrite(const fs::path& p, int64_t at, const std::string& bytes) {
  std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(at);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

int64_t read_all(LogReader& r) {
  int64_t n = 0;
  while (r.next()) ++n;
  return n;
}

TEST(LogReader, ReadsEveryEventOfAnIntactLog) {
  const auto p = scratch("intact");
  write_log(p, 20);
  LogReader r(p);
  ASSERT_TRUE(r.is_open());
  int k = 0;
  while (const lcm::LogEvent* ev = r.next()) {
    EXPECT_EQ(ev->channel, "CH" + std::to_string(k % 3));
    EXPECT_EQ(ev->datalen, k + 5);
    EXPECT_EQ(ev->timestamp, 1000 * k);
    EXPECT_EQ(static_cast<const uint8_t*>(ev->data)[0], k);
    ++k;
  }
  EXPECT_EQ(k, 20);
  EXPECT_EQ(r.events(), 20);
  EXPECT_FALSE(r.damage());
  EXPECT_TRUE(r.readable());
  EXPECT_EQ(r.damage_warning(), "");
  fs::remove(p);
}

// Cut at every byte of event 7 (header, channel, data): the 7 events before it are kept and the
// damage is reported at event 7's first byte with event 6's timestamp.
TEST(LogReader, ALogCutInsideAnEventKeepsEveryEventBeforeIt) {
  const auto p = scratch("cut");
  const auto offsets = write_log(p, 12);
  for (int64_t size = offsets[7] + 1; size < offsets[8]; ++size) {
    write_log(p, 12);
    cut(p, size);
    LogReader r(p);
    EXPECT_EQ(read_all(r), 7) << "cut at " << size;
    ASSERT_TRUE(r.damage()) << "cut at " << size;
    EXPECT_EQ(r.damage()->offset, offsets[7]);
    EXPECT_EQ(r.damage()->event_index, 7);
    ASSERT_TRUE(r.damage()->last_good_utime);
    EXPECT_EQ(*r.damage()->last_good_utime, 6000);
    EXPECT_TRUE(r.readable());
    EXPECT_NE(r.damage()->reason.find("cut short"), std::string::npos) << r.damage()->reason;
    EXPECT_NE(r.damage_warning().find("at byte " + std::to_string(offsets[7]) + " (event 7; last good event at log time 0.006 s)"),
              std::string::npos)
        << r.damage_warning();
  }
  fs::remove(p);
}

// Larger than the reader's 1 MiB window several times over: events of 1 to 4000 bytes and, as
// event 700, one of 3 MiB; each event's bytes derive from its number.
std::vector<int64_t> write_big_log(const fs::path& p, int n) {
  return write_events(
      p, n,
      [](int k) {
        const size_t size = k == 700 ? size_t{3} << 20 : static_cast<size_t>(1 + (k * 7919) % 4000);
        std::vector<uint8_t> data(size);
        for (size_t i = 0; i < size; ++i) data[i] = static_cast<uint8_t>(k + i);
        return data;
      },
      [](int k) { return "CHANNEL_NUMBER_" + std::to_string(k % 5); });
}

bool is_big_log_event(const lcm::LogEvent& ev, int k) {
  const size_t size = k == 700 ? size_t{3} << 20 : static_cast<size_t>(1 + (k * 7919) % 4000);
  if (ev.timestamp != 1000 * k || ev.channel != "CHANNEL_NUMBER_" + std::to_string(k % 5) ||
      ev.datalen != static_cast<int32_t>(size))
    return false;
  const auto* d = static_cast<const uint8_t*>(ev.data);
  for (size_t i = 0; i < size; ++i)
    if (d[i] != static_cast<uint8_t>(k + i)) return false;
  return true;
}

TEST(LogReader, ReadsALogManyTimesItsWindowIncludingAnEventLargerThanIt) {
  const auto p = scratch("big");
  const auto offsets = write_big_log(p, 2000);
  ASSERT_GT(offsets.back(), int64_t{6} << 20);
  LogReader r(p);
  int k = 0;
  while (const lcm::LogEvent* ev = r.next()) {
    ASSERT_TRUE(is_big_log_event(*ev, k)) << "event " << k;
    EXPECT_EQ(r.last_offset(), offsets[static_cast<size_t>(k)]);
    ++k;
  }
  EXPECT_EQ(k, 2000);
  EXPECT_FALSE(r.damage());
  fs::remove(p);
}

TEST(LogReader, DamageFarIntoABigLogIsFoundAndResyncedPast) {
  const auto p = scratch("big_damage");
  const auto offsets = write_big_log(p, 2000);
  ASSERT_GT(offsets[1500], int64_t{4} << 20);  // past several windows and the large event
  overwrite(p, offsets[1500], "XXXX");
  LogReader r(p);
  EXPECT_EQ(read_all(r), 1500);
  ASSERT_TRUE(r.damage());
  EXPECT_EQ(r.damage()->offset, offsets[1500]);
  EXPECT_EQ(r.damage()->reason, "no LCM sync word (found 0x58585858)");
  ASSERT_TRUE(r.resync());
  int k = 1501;
  while (const lcm::LogEvent* ev = r.next()) {
    ASSERT_TRUE(is_big_log_event(*ev, k)) << "event " << k;
    ++k;
  }
  EXPECT_EQ(k, 2000);
  EXPECT_EQ(r.skipped_bytes(), offsets[1501] - offsets[1500]);
  fs::remove(p);
}

TEST(LogReader, ALogCutBetweenEventsIsIntact) {
  const auto p = scratch("between");
  const auto offsets = write_log(p, 12);
  cut(p, offsets[5]);
  LogReader r(p);
  EXPECT_EQ(read_all(r), 5);
  EXPECT_FALSE(r.damage());
  fs::remove(p);
}

// lcm::LogFile alone would skip the garbage to the next sync word and carry on silently.
TEST(LogReader, GarbageInTheMiddleStopsThereInsteadOfBeingSkipped) {
  const auto p = scratch("garbage_middle");
  const auto offsets = write_log(p, 12);
  overwrite(p, offsets[4], "XXXX");
  LogReader r(p);
  const lcm::LogEvent* ev = nullptr;
  for (int k = 0; k < 4; ++k) ASSERT_NE(ev = r.next(), nullptr) << k;
  // Event 3, the one right before the garbage, is intact and kept.
  EXPECT_EQ(ev->channel, "CH0");
  EXPECT_EQ(ev->datalen, 8);
  EXPECT_EQ(ev->timestamp, 3000);
  EXPECT_EQ(static_cast<const uint8_t*>(ev->data)[7], 3);
  EXPECT_EQ(r.next(), nullptr);
  ASSERT_TRUE(r.damage());
  EXPECT_EQ(r.damage()->offset, offsets[4]);
  EXPECT_EQ(r.damage()->reason, "no LCM sync word (found 0x58585858)");
  fs::remove(p);
}

TEST(LogReader, ResyncGoesOnAtTheNextIntactEventAfterGarbage) {
  const auto p = scratch("resync_middle");
  const auto offsets = write_log(p, 12);
  overwrite(p, offsets[4], "XXXX");
  // A sync word inside the damaged event whose framing does not hold is not taken for an event.
  overwrite(p, offsets[4] + 8, "\xED\xA1\xDA\x01");
  LogReader r(p);
  EXPECT_EQ(read_all(r), 4);
  ASSERT_TRUE(r.resync());
  const lcm::LogEvent* ev = r.next();
  ASSERT_NE(ev, nullptr);
  EXPECT_EQ(ev->timestamp, 5000);
  EXPECT_EQ(r.last_offset(), offsets[5]);
  EXPECT_EQ(read_all(r), 6);
  EXPECT_EQ(r.events(), 11);
  EXPECT_FALSE(r.resync());
  ASSERT_TRUE(r.damage());
  EXPECT_EQ(r.damage()->offset, offsets[4]);
  EXPECT_EQ(r.damage()->event_index, 4);
  EXPECT_EQ(r.skipped_bytes(), offsets[5] - offsets[4]);
  EXPECT_TRUE(r.readable());
  EXPECT_NE(r.damage_warning().find(std::to_string(offsets[5] - offsets[4]) +
                                    " damaged byte(s) skipped in 1 place(s); the 11 event(s) before and after"),
            std::string::npos)
      << r.damage_warning();
  fs::remove(p);
}

TEST(LogReader, ResyncFindsNothingAfterATruncatedTail) {
  const auto p = scratch("resync_tail");
  const auto offsets = write_log(p, 6);
  cut(p, offsets[5] + 10);
  LogReader r(p);
  EXPECT_EQ(read_all(r), 5);
  EXPECT_FALSE(r.resync());
  EXPECT_EQ(r.next(), nullptr);
  EXPECT_EQ(r.skipped_bytes(), 10);
  EXPECT_NE(r.damage_warning().find("the 5 event(s) before it are used"), std::string::npos) << r.damage_warning();
  fs::remove(p);
}

TEST(LogReader, ResyncOnAnIntactLogDoesNothing) {
  const auto p = scratch("resync_intact");
  write_log(p, 3);
  LogReader r(p);
  EXPECT_EQ(read_all(r), 3);
  EXPECT_FALSE(r.resync());
  EXPECT_FALSE(r.damage());
  EXPECT_EQ(r.skipped_bytes(), 0);
  fs::remove(p);
}

TEST(LogReader, AnImpossibleChannelLengthIsDamage) {
  const auto p = scratch("channel_length");
  const auto offsets = write_log(p, 6);
  overwrite(p, offsets[2] + 20, std::string("\x00\x00\x10\x00", 4));  // 4096-byte channel name
  LogReader r(p);
  EXPECT_EQ(read_all(r), 2);
  ASSERT_TRUE(r.damage());
  EXPECT_EQ(r.damage()->reason, "invalid channel length 4096");
  fs::remove(p);
}

TEST(LogReader, AHugeDataLengthIsCaughtBeforeAnyAllocation) {
  const auto p = scratch("data_length");
  const auto offsets = write_log(p, 6);
  overwrite(p, offsets[3] + 24, std::string("\x7f\xff\xff\xff", 4));
  LogReader r(p);
  EXPECT_EQ(read_all(r), 3);
  ASSERT_TRUE(r.damage());
  EXPECT_NE(r.damage()->reason.find("event cut short"), std::string::npos) << r.damage()->reason;
  fs::remove(p);
}

TEST(LogReader, RandomBytesAreNotAnLcmLog) {
  const auto p = scratch("random");
  {
    std::ofstream out(p, std::ios::binary);
    std::mt19937 rng(3);
    for (int i = 0; i < 5000; ++i) out.put(static_cast<char>(rng() & 0xff));
  }
  LogReader r(p);
  ASSERT_TRUE(r.is_open());
  EXPECT_EQ(read_all(r), 0);
  EXPECT_FALSE(r.readable());
  EXPECT_NE(r.unreadable_reason().find("not an LCM log"), std::string::npos) << r.unreadable_reason();
  fs::remove(p);
}

TEST(LogReader, AnEmptyFileIsReadableWithNoEvents) {
  const auto p = scratch("empty");
  { std::ofstream out(p); }
  LogReader r(p);
  EXPECT_EQ(read_all(r), 0);
  EXPECT_TRUE(r.readable());
  EXPECT_FALSE(r.damage());
  fs::remove(p);
}

TEST(LogReader, AMissingFileOrADirectoryIsNotOpen) {
  LogReader missing(scratch("no_such_file"));
  EXPECT_FALSE(missing.is_open());
  EXPECT_FALSE(missing.readable());
  EXPECT_EQ(missing.next(), nullptr);
  EXPECT_EQ(missing.unreadable_reason(), scratch("no_such_file").string() + ": missing");
  LogReader dir(fs::path(::testing::TempDir()));
  EXPECT_FALSE(dir.is_open());
  EXPECT_NE(dir.open_error().find("directory"), std::string::npos);
}

}  // namespace
}  // namespace forehand::logs
