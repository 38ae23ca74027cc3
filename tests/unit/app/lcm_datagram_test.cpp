#include "app/lcm_datagram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace forehand::app {
namespace {

using Bytes = std::vector<uint8_t>;

void put32(Bytes& b, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<uint8_t>(v >> s));
}
void put16(Bytes& b, uint16_t v) {
  b.push_back(static_cast<uint8_t>(v >> 8));
  b.push_back(static_cast<uint8_t>(v));
}

Bytes payload(size_t n, uint8_t seed) {
  Bytes p(n);
  for (size_t i = 0; i < n; ++i) p[i] = static_cast<uint8_t>(seed + i * 7);
  return p;
}

Bytes short_datagram(uint32_t seq, const std::string& channel, const Bytes& data) {
  Bytes b;
  put32(b, 0x4c433032);
  put32(b, seq);
  b.insert(b.end(), channel.begin(), channel.end());
  b.push_back(0);
  b.insert(b.end(), data.begin(), data.end());
  return b;
}

// A message in fragments of at most `chunk` payload bytes, as LCM's protocol lays them out.
std::vector<Bytes> fragments(uint32_t seq, const std::string& channel, const Bytes& data, size_t chunk) {
  const size_t count = (data.size() + chunk - 1) / chunk;
  std::vector<Bytes> out;
  for (size_t i = 0; i < count; ++i) {
    Bytes b;
    put32(b, 0x4c433033);
    put32(b, seq);
    put32(b, static_cast<uint32_t>(data.size()));
    put32(b, static_cast<uint32_t>(i * chunk));
    put16(b, static_cast<uint16_t>(i));
    put16(b, static_cast<uint16_t>(count));
    if (i == 0) {
      b.insert(b.end(), channel.begin(), channel.end());
      b.push_back(0);
    }
    const size_t end = std::min(data.size(), (i + 1) * chunk);
    b.insert(b.end(), data.begin() + static_cast<long>(i * chunk), data.begin() + static_cast<long>(end));
    out.push_back(std::move(b));
  }
  return out;
}

bool add(LcmReassembler& r, uint64_t sender, const Bytes& d, LcmMessage& m) { return r.add(sender, d.data(), d.size(), m); }

TEST(LcmReassembler, ASmallMessageIsWholeInOneDatagram) {
  LcmReassembler r;
  LcmMessage m;
  const Bytes data = payload(300, 1);
  const Bytes nav = short_datagram(5, "NAV", data), empty = short_datagram(6, "EMPTY", {});  // m views into them
  ASSERT_TRUE(add(r, 1, nav, m));
  EXPECT_EQ(m.channel, "NAV");
  EXPECT_EQ(Bytes(m.data, m.data + m.size), data);
  ASSERT_TRUE(add(r, 1, empty, m));
  EXPECT_EQ(m.channel, "EMPTY");
  EXPECT_EQ(m.size, 0u);
  EXPECT_EQ(r.malformed(), 0);
}

TEST(LcmReassembler, FragmentsInAnyOrderMakeTheMessageOnceEach) {
  LcmReassembler r;
  LcmMessage m;
  const Bytes data = payload(5000, 3);
  auto parts = fragments(9, "DENSITY", data, 1400);
  ASSERT_EQ(parts.size(), 4u);
  std::swap(parts[0], parts[2]);  // fragment 0 (the channel) arrives third
  int done = 0;
  for (size_t i = 0; i < parts.size(); ++i) {
    if (add(r, 7, parts[i], m)) {
      ++done;
      EXPECT_EQ(i, parts.size() - 1);
      EXPECT_EQ(m.channel, "DENSITY");
      EXPECT_EQ(Bytes(m.data, m.data + m.size), data);
    }
    if (i == 1) {
      EXPECT_FALSE(add(r, 7, parts[i], m)) << "a repeated fragment adds nothing";
    }
  }
  EXPECT_EQ(done, 1);
  EXPECT_EQ(r.malformed(), 0);
}

TEST(LcmReassembler, SendersAreKeptApartAndANewerMessageDropsTheUnfinishedOne) {
  LcmReassembler r;
  LcmMessage m;
  const Bytes a = payload(3000, 10), b = payload(3000, 20), c = payload(2000, 30);
  const auto pa = fragments(1, "A", a, 1000), pb = fragments(1, "B", b, 1000), pc = fragments(2, "C", c, 1000);
  for (size_t i = 0; i < 2; ++i) {  // interleaved senders 1 and 2
    EXPECT_FALSE(add(r, 1, pa[i], m));
    EXPECT_FALSE(add(r, 2, pb[i], m));
  }
  ASSERT_TRUE(add(r, 2, pb[2], m));
  EXPECT_EQ(Bytes(m.data, m.data + m.size), b);
  // Sender 1 starts message 2 before finishing message 1: message 1 is given up.
  EXPECT_FALSE(add(r, 1, pc[0], m));
  EXPECT_EQ(r.unfinished(), 1);
  EXPECT_FALSE(add(r, 1, pa[2], m)) << "the rest of a given-up message completes nothing";
  EXPECT_EQ(r.unfinished(), 2);
  EXPECT_FALSE(add(r, 1, pc[0], m));
  ASSERT_TRUE(add(r, 1, pc[1], m));
  EXPECT_EQ(m.channel, "C");
  EXPECT_EQ(Bytes(m.data, m.data + m.size), c);
}

TEST(LcmReassembler, MalformedDatagramsAreCountedWithTheReasonAndDropped) {
  LcmReassembler r;
  LcmMessage m;
  const Bytes ok = short_datagram(1, "NAV", payload(10, 0));
  struct Case {
    Bytes d;
    const char* reason;
  };
  Bytes no_nul = ok;
  no_nul.resize(8 + 3);  // "NAV" and no NUL
  Bytes empty_channel = short_datagram(1, "", payload(4, 0));
  Bytes bad_magic = ok;
  bad_magic[3] = 'X';
  Bytes frag = fragments(3, "BIG", payload(3000, 0), 1400)[1];
  Bytes count_zero = frag;
  count_zero[18] = count_zero[19] = 0;
  Bytes number_past = frag;
  number_past[17] = 9;  // fragment 9 of 3
  Bytes beyond = frag;
  beyond[12] = 0x7f;  // offset far past the payload
  Bytes huge = frag;
  huge[8] = 0xff;  // payload of ~4 GB
  const std::vector<Case> cases = {
      {Bytes{1, 2, 3}, "shorter than an LCM header"},
      {bad_magic, "not an LCM datagram"},
      {no_nul, "without a channel name"},
      {empty_channel, "without a channel name"},
      {Bytes(frag.begin(), frag.begin() + 12), "shorter than its header"},
      {count_zero, "fragment 1 of 0"},
      {number_past, "fragment 9 of 3"},
      {beyond, "beyond its payload"},
      {huge, "at most 64 MiB"},
  };
  int64_t n = 0;
  for (const auto& c : cases) {
    EXPECT_FALSE(add(r, 1, c.d, m));
    EXPECT_EQ(r.malformed(), ++n) << c.reason;
    EXPECT_NE(r.last_error().find(c.reason), std::string::npos) << r.last_error();
  }
  EXPECT_TRUE(add(r, 1, ok, m)) << "a good datagram after bad ones";
}

TEST(LcmReassembler, RandomlyDamagedDatagramsNeverCrashOrOverrun) {
  std::mt19937 rng(11);
  LcmReassembler r;
  LcmMessage m;
  const auto parts = fragments(4, "DENSITY", payload(6000, 5), 1400);
  for (int i = 0; i < 20000; ++i) {
    Bytes d = parts[rng() % parts.size()];
    if (rng() % 2) d = short_datagram(static_cast<uint32_t>(rng()), "NAV", payload(rng() % 200, 1));
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f) d[rng() % d.size()] = static_cast<uint8_t>(rng());
    if (rng() % 4 == 0) d.resize(rng() % (d.size() + 1));
    if (add(r, rng() % 3, d, m)) {
      ASSERT_LE(m.size, LcmReassembler::kMaxPayload);
    }
  }
  EXPECT_GT(r.malformed(), 0);
}

}  // namespace
}  // namespace forehand::app
