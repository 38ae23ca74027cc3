// A seeded fuzz test of the one log reader every tool uses: mutations of a real LCM log (bytes
// flipped, length fields set to extremes, sync words planted, cuts, garbage spliced in) are read
// to the end with next() and resync(). Whatever the bytes, the reader must end, stay inside the
// file and return only events whose framing holds; a crash fails the test. Runs for
// FOREHAND_FUZZ_SECONDS (default 3, shared with the mission fuzz test) with FOREHAND_FUZZ_SEED.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "log/log_reader.hpp"
#include "unit/log/log_writer.hpp"

namespace forehand::logs {
namespace {

namespace fs = std::filesystem;

constexpr int64_t kEventHeader = 28;  // sync, event number, timestamp, channel length, data length

std::string read_bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void put_be32(std::string& s, size_t at, uint32_t v) {
  for (int i = 0; i < 4 && at + static_cast<size_t>(i) < s.size(); ++i) s[at + static_cast<size_t>(i)] = static_cast<char>(v >> (24 - 8 * i));
}

std::string mutate(std::string s, std::mt19937_64& rng) {
  auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  const int rounds = 1 + static_cast<int>(pick(4));
  for (int i = 0; i < rounds && !s.empty(); ++i) {
    const size_t at = pick(s.size());
    switch (pick(6)) {
      case 0: s[at] = static_cast<char>(pick(256)); break;
      case 1: put_be32(s, at, static_cast<uint32_t>(std::vector<uint64_t>{0, 1, 0x7fffffff, 0x80000000, 0xffffffff, 28}[pick(6)])); break;
      case 2: put_be32(s, at, 0xEDA1DA01); break;  // an LCM sync word where none belongs
      case 3: s.resize(at); break;
      case 4: s.insert(at, std::string(pick(64), static_cast<char>(pick(256)))); break;
      default: s.erase(at, pick(100)); break;
    }
  }
  return s;
}

TEST(LogReaderFuzz, MutatedLogsAreReadToTheEndWithinTheFile) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("forehand_log_fuzz_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path original = dir / "original.lcmlog";
  {
    test_logs::LogWriter w(original);
    for (int k = 0; k < 60; ++k) {
      w.write_raw(k % 2 ? "NODE_REPORT" : "ENCOUNTER", 100000 * k, std::vector<uint8_t>(static_cast<size_t>(k % 7) * 13, static_cast<uint8_t>(k)));
    }
  }
  const std::string base = read_bytes(original);
  const char* sec = std::getenv("FOREHAND_FUZZ_SECONDS");
  const char* seed_text = std::getenv("FOREHAND_FUZZ_SEED");
  const double seconds = sec && *sec ? std::atof(sec) : 3;
  std::mt19937_64 rng(seed_text && *seed_text ? std::strtoull(seed_text, nullptr, 10) : 1);
  const fs::path p = dir / "mutated.lcmlog";
  long runs = 0;
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::duration<double>(seconds)) {
    const std::string bytes = mutate(base, rng);
    std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
    LogReader r(p);
    ASSERT_TRUE(r.is_open());
    int64_t returned = 0;
    // Each event takes at least a header, and resync() goes past at least one byte each time.
    const int64_t bound = 2 * static_cast<int64_t>(bytes.size()) + 10;
    for (int64_t steps = 0; steps < bound; ++steps) {
      const lcm::LogEvent* ev = r.next();
      if (!ev) {
        if (!r.resync()) break;
        continue;
      }
      ++returned;
      ASSERT_GE(ev->datalen, 0);
      ASSERT_LE(r.last_offset() + kEventHeader + static_cast<int64_t>(ev->channel.size()) + ev->datalen, r.size())
          << "event beyond the end of the file, run " << runs;
    }
    ASSERT_EQ(r.next(), nullptr) << "reader did not end within " << bound << " steps, run " << runs;
    ASSERT_EQ(r.events(), returned);
    (void)r.damage_warning();
    ++runs;
  }
  fs::remove_all(dir);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("log reader fuzz: %ld logs in %.1f s (%.0f per second)\n", runs, wall, static_cast<double>(runs) / wall);
  EXPECT_GT(runs, 50);
}

}  // namespace
}  // namespace forehand::logs
