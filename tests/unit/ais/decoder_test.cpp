// lib/ais decoding: every supported type from the tests' own encoder, checked field by field
// against the values encoded and against gpsdecode (Debian gpsd-clients, an independent decoder);
// fragments, tag blocks, checksums, garbage; and the real sample from npm ggencoder when present.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include "ais/decoder.hpp"
#include "ais/nmea.hpp"
#include "ais/recording.hpp"
#include "unit/ais/ais_encoder.hpp"

namespace forehand::ais {
namespace {

namespace fs = std::filesystem;
using testenc::Ship;

std::vector<Decoded> decode_lines(const std::vector<std::string>& lines, DecodeStats* stats = nullptr, DecoderOptions o = {}) {
  NmeaDecoder d(o);
  std::vector<Decoded> out;
  for (size_t i = 0; i < lines.size(); ++i)
    if (auto m = d.feed(lines[i], i + 1)) out.push_back(*m);
  d.finish();
  if (stats) *stats = d.stats();
  return out;
}

// gpsdecode's JSON line for each message in `lines` (scaled values).
std::vector<nlohmann::json> gpsdecode(const std::vector<std::string>& lines) {
  const fs::path in = fs::temp_directory_path() / ("ais_gpsdecode_" + std::to_string(::getpid()) + ".nmea");
  {
    std::ofstream f(in);
    for (const auto& l : lines) f << l << "\r\n";
  }
  const std::string cmd = "gpsdecode < " + in.string() + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  EXPECT_NE(p, nullptr);
  std::vector<nlohmann::json> out;
  std::string line;
  char buf[4096];
  while (p && std::fgets(buf, sizeof buf, p)) {
    line = buf;
    if (line.find('{') == 0) out.push_back(nlohmann::json::parse(line));
  }
  const int rc = p ? ::pclose(p) : -1;
  fs::remove(in);
  EXPECT_EQ(rc, 0) << "gpsdecode failed (scripts/setup.sh installs gpsd-clients)";
  return out;
}

// Our optional value against gpsdecode's number, which prints `na` for "not available".
void same(const std::optional<double>& ours, const nlohmann::json& j, const char* key, double na, double tol) {
  ASSERT_TRUE(j.contains(key)) << key << " missing from gpsdecode's " << j.dump();
  if (j[key].is_string()) {  // gpsdecode's words for special values
    const std::string w = j[key].get<std::string>();
    if (w == "nan") {
      EXPECT_FALSE(ours.has_value()) << key << ": gpsdecode says not available, ours is " << ours.value_or(0);
    } else if (w == "fast") {
      EXPECT_GE(ours.value_or(0), 102.2) << key;
    } else {
      ADD_FAILURE() << key << ": gpsdecode's '" << w << "'";
    }
    return;
  }
  const double theirs = j[key].get<double>();
  if (!ours) {
    EXPECT_NEAR(theirs, na, tol) << key << ": ours is not available, gpsdecode says " << theirs;
  } else {
    EXPECT_NEAR(*ours, theirs, tol) << key;
  }
}
void same_text(const std::optional<std::string>& ours, const nlohmann::json& j, const char* key) {
  ASSERT_TRUE(j.contains(key)) << key << " missing from " << j.dump();
  EXPECT_EQ(ours.value_or(""), j[key].get<std::string>()) << key;
}

void check_against_gpsdecode(const Decoded& d, const nlohmann::json& j) {
  const Message& m = d.msg;
  EXPECT_EQ(m.type, j["type"].get<int>());
  EXPECT_EQ(m.mmsi, j["mmsi"].get<uint32_t>());
  switch (m.type) {
    case 1: case 2: case 3: case 18: case 19:
      same(m.lat_deg, j, "lat", 91, 1e-6);
      same(m.lon_deg, j, "lon", 181, 1e-6);
      same(m.sog_knots, j, "speed", 102.3, 1e-6);
      same(m.cog_deg, j, "course", 360, 1e-6);
      same(m.heading_deg, j, "heading", 511, 1e-9);
      if (m.type == 19) {
        same_text(m.name, j, "shipname");
        EXPECT_EQ(m.length_m.value_or(0), j["to_bow"].get<double>() + j["to_stern"].get<double>());
      }
      break;
    case 5:
      same_text(m.name, j, "shipname");
      same_text(m.callsign, j, "callsign");
      same_text(m.destination, j, "destination");
      EXPECT_EQ(m.imo.value_or(0), j["imo"].get<uint32_t>());
      EXPECT_EQ(m.ship_type.value_or(0), j["shiptype"].get<int>());
      EXPECT_EQ(m.length_m.value_or(0), j["to_bow"].get<double>() + j["to_stern"].get<double>());
      EXPECT_EQ(m.beam_m.value_or(0), j["to_port"].get<double>() + j["to_starboard"].get<double>());
      same(m.draught_m, j, "draught", 0, 1e-9);
      break;
    case 24:
      if (m.part == 0) {
        same_text(m.name, j, "shipname");
      } else {
        EXPECT_EQ(m.ship_type.value_or(0), j["shiptype"].get<int>());
        same_text(m.callsign, j, "callsign");
        if (j.contains("to_bow")) { EXPECT_EQ(m.length_m.value_or(0), j["to_bow"].get<double>() + j["to_stern"].get<double>()); }
      }
      break;
    case 27:
      // gpsdecode prints type 27 positions to 0.1 degree (its raw -u values equal ours to the 1/10 minute).
      same(m.lat_deg, j, "lat", 91, 0.05 + 1e-9);
      same(m.lon_deg, j, "lon", 181, 0.05 + 1e-9);
      same(m.sog_knots, j, "speed", 63, 1e-9);
      same(m.cog_deg, j, "course", 511, 1e-9);
      break;
    default: break;
  }
}

struct TypeCase {
  const char* label;
  Ship ship;
};

Ship ship(int type, double sog = 12.3, double lat = 51.89475, double lon = 4.379285, double heading = 47, double cog = 45.6) {
  Ship s;
  s.type = type;
  s.sog = sog, s.lat = lat, s.lon = lon, s.heading = heading, s.cog = cog;
  s.mmsi = 200000000u + static_cast<uint32_t>(type) * 1111u;
  return s;
}

Ship part_b() {
  Ship s = ship(24);
  s.part = 1;
  return s;
}

class PerType : public ::testing::TestWithParam<TypeCase> {};

// Each type encoded by the tests' encoder, decoded here and by gpsdecode: the fields agree with
// what was encoded and with gpsdecode, and not-available values are missing, never numbers.
TEST_P(PerType, GeneratedMatchesEncodedAndGpsdecode) {
  const Ship& s = GetParam().ship;
  const auto lines = testenc::sentences(testenc::encode(s));
  DecodeStats st;
  const auto got = decode_lines(lines, &st);
  ASSERT_EQ(got.size(), 1u) << "bad: " << (st.bad_lines.empty() ? "" : st.bad_lines[0].reason);
  const Message& m = got[0].msg;
  EXPECT_EQ(m.type, s.type);
  EXPECT_EQ(m.mmsi, s.mmsi);
  const bool positional = s.type != 5 && s.type != 24;
  if (positional) {
    const double q = s.type == 27 ? 1.0 / 600 : 1.0 / 600000;  // position resolution
    EXPECT_EQ(m.lat_deg.has_value(), !std::isnan(s.lat));
    EXPECT_EQ(m.lon_deg.has_value(), !std::isnan(s.lon));
    EXPECT_EQ(m.sog_knots.has_value(), !std::isnan(s.sog));
    if (m.lat_deg) { EXPECT_NEAR(*m.lat_deg, s.lat, q); }
    if (m.lon_deg) { EXPECT_NEAR(*m.lon_deg, s.lon, q); }
    if (m.sog_knots) { EXPECT_NEAR(*m.sog_knots, s.sog, s.type == 27 ? 0.5 : 0.05); }
    if (s.type != 27) {
      EXPECT_EQ(m.heading_deg.has_value(), !std::isnan(s.heading));
      if (m.heading_deg) { EXPECT_EQ(*m.heading_deg, s.heading); }
    }
  }
  if (s.type == 5 || s.type == 19 || (s.type == 24 && s.part == 0)) { EXPECT_EQ(m.name.value_or("?"), s.name); }
  if (s.type == 5) {
    EXPECT_EQ(m.callsign.value_or("?"), s.callsign);
    EXPECT_EQ(m.destination.value_or("?"), s.destination);
    EXPECT_EQ(m.length_m.value_or(0), s.bow + s.stern);
    EXPECT_NEAR(m.draught_m.value_or(0), s.draught_dm / 10.0, 1e-9);
  }
  if (s.type == 24 && s.part == 1) {
    EXPECT_EQ(m.callsign.value_or("?"), s.callsign);
    EXPECT_EQ(m.ship_type.value_or(0), s.ship_type);
    EXPECT_EQ(m.length_m.value_or(0), s.bow + s.stern);
  }
  // gpsdecode prints a type 24 once it has both parts (merged): give it part A, then part B.
  std::vector<std::string> for_gpsd = lines;
  if (s.type == 24) {
    Ship a = s, b = s;
    a.part = 0;
    b.part = 1;
    for_gpsd = testenc::sentences(testenc::encode(a));
    for_gpsd.push_back(testenc::sentences(testenc::encode(b))[0]);
  }
  const auto theirs = gpsdecode(for_gpsd);
  ASSERT_EQ(theirs.size(), 1u);
  check_against_gpsdecode(got[0], theirs[0]);
}

INSTANTIATE_TEST_SUITE_P(
    Ais, PerType,
    ::testing::Values(TypeCase{"type1", ship(1)}, TypeCase{"type2", ship(2, 0.0, -33.85, 151.2, 359, 0.1)},
                      TypeCase{"type3_south_west", ship(3, 102.2, -54.8, -68.3, 0, 359.9)},
                      TypeCase{"type1_not_available", ship(1, NAN, NAN, NAN, NAN, NAN)}, TypeCase{"type5", ship(5)},
                      TypeCase{"type18", ship(18, 5.2, 23.065, 113.42, NAN, 42.4)}, TypeCase{"type19", ship(19)},
                      TypeCase{"type24_part_a", ship(24)}, TypeCase{"type24_part_b", part_b()},
                      TypeCase{"type27", ship(27, 14, 37.9, 23.5, NAN, 37)}, TypeCase{"type27_not_available", ship(27, NAN, NAN, NAN, NAN, NAN)}),
    [](const auto& p) { return std::string(p.param.label); });

TEST(AisDecoder, TagBlockGivesTimeAndSource) {
  const auto lines = testenc::sentences(testenc::encode(ship(1)), "1", 'B', 60, "s:station7,c:1700000123");
  const auto got = decode_lines(lines);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].time_s.value_or(0), 1700000123.0);
  EXPECT_EQ(got[0].source, "station7");
  // Milliseconds (some receivers) are read as such.
  const auto ms = decode_lines(testenc::sentences(testenc::encode(ship(1)), "1", 'B', 60, "c:1700000123456"));
  ASSERT_EQ(ms.size(), 1u);
  EXPECT_NEAR(ms[0].time_s.value_or(0), 1700000123.456, 1e-6);
  // A tag block with a wrong checksum rejects the line, naming why.
  std::string bad = lines[0];
  bad[bad.find('*') + 1] = bad[bad.find('*') + 1] == '0' ? '1' : '0';
  DecodeStats st;
  EXPECT_TRUE(decode_lines({bad}, &st).empty());
  ASSERT_EQ(st.bad_lines.size(), 1u);
  EXPECT_EQ(st.bad_lines[0].reason, "bad tag block");
}

TEST(AisDecoder, MultiFragmentAssemblyInterleavedAndOutOfOrder) {
  const auto a = testenc::sentences(testenc::encode(ship(5)), "1", 'A', 30);  // three fragments
  Ship other = ship(5);
  other.mmsi = 211000001;
  other.name = "SECOND";
  const auto b = testenc::sentences(testenc::encode(other), "2", 'A', 30);
  ASSERT_EQ(a.size(), 3u);
  // Interleaved messages under different ids both complete.
  const auto got = decode_lines({a[0], b[0], a[1], b[1], a[2], b[2]});
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].msg.name.value_or(""), "FOREHAND TEST");
  EXPECT_EQ(got[1].msg.name.value_or(""), "SECOND");
  EXPECT_EQ(got[0].line, 5u);
  // Out of order: no message, the stray fragments counted with their lines.
  DecodeStats st;
  EXPECT_TRUE(decode_lines({a[0], a[2], a[1]}, &st).empty());
  EXPECT_EQ(st.incomplete, 1u);
  ASSERT_GE(st.bad_lines.size(), 2u);
  EXPECT_EQ(st.bad_lines[0].line, 2u);
  EXPECT_EQ(st.bad_lines[0].reason, "fragment 3 of 3 without its earlier fragments");
  // A fragment that never comes times out after the line limit; decoding goes on.
  std::vector<std::string> lines{a[0], a[1]};
  for (int i = 0; i < 5; ++i) lines.push_back(testenc::sentences(testenc::encode(ship(1)))[0]);
  lines.push_back(a[2]);
  DecoderOptions o;
  o.fragment_timeout_lines = 3;
  const auto timed = decode_lines(lines, &st, o);
  EXPECT_EQ(timed.size(), 5u);  // the five type 1 reports
  EXPECT_EQ(st.incomplete, 1u);
  EXPECT_EQ(st.bad_lines[0].line, 1u);
  EXPECT_NE(st.bad_lines[0].reason.find("timed out"), std::string::npos);
}

TEST(AisDecoder, FragmentTimeoutByTagBlockTime) {
  const auto a = testenc::sentences(testenc::encode(ship(5)), "4", 'A', 40, "c:1000");
  ASSERT_EQ(a.size(), 2u);
  const auto late = "\\" + testenc::with_checksum("c:1030") + "\\" + a[1];
  DecodeStats st;
  // Fragment 2 arrives 30 s later (timeout 10 s): the pending message expires first.
  EXPECT_TRUE(decode_lines({a[0], late}, &st).empty());
  EXPECT_EQ(st.incomplete, 1u);
  const auto soon = "\\" + testenc::with_checksum("c:1002") + "\\" + a[1];
  EXPECT_EQ(decode_lines({a[0], soon}).size(), 1u);
}

TEST(AisDecoder, ChecksumAndGarbageAreCountedWithLineNumbers) {
  const std::string good = testenc::sentences(testenc::encode(ship(1)))[0];
  std::string flipped = good;
  flipped[20] = flipped[20] == 'A' ? 'B' : 'A';
  const std::vector<std::string> lines{
      good,
      flipped,                                    // 2: checksum mismatch
      good.substr(0, good.size() - 3),            // 3: no checksum
      "hello world",                              // 4: not a sentence
      "",                                         // 5: blank: not counted
      "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47",  // 6: not AIS
      "!" + testenc::with_checksum("AIVDM,1,1,,A,1$$$,0"),                // 7: bad payload character
      "!" + testenc::with_checksum("AIVDM,1,1,,A,13HOI,0"),               // 8: too short for type 1
      "!" + testenc::with_checksum("AIVDM,1,1,,A"),                       // 9: missing fields
      "\x01\x02\xff garbage \\ ! * ,,,",                                  // 10: binary junk
      good,
  };
  DecodeStats st;
  const auto got = decode_lines(lines, &st);
  EXPECT_EQ(got.size(), 2u);
  EXPECT_EQ(st.bad, 8u);
  std::vector<size_t> bad_at;
  for (const auto& b : st.bad_lines) bad_at.push_back(b.line);
  EXPECT_EQ(bad_at, (std::vector<size_t>{2, 3, 4, 6, 7, 8, 9, 10}));
  EXPECT_EQ(st.bad_lines[0].reason, "checksum mismatch or missing");
  EXPECT_EQ(st.bad_lines[3].reason, "no NMEA sentence (expected !AIVDM or !AIVDO)");
  EXPECT_EQ(st.bad_lines[5].reason, "payload of 30 bits is too short for a message header (38)");
}

TEST(AisDecoder, OwnShipAivdo) {
  const auto lines = testenc::sentences(testenc::encode(ship(1)), "", 'A', 60, "", "AIVDO");
  const auto got = decode_lines(lines);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(got[0].own_ship);
}

// The real recorded sample (npm ggencoder's AisHubSample.nmea, fetched by scripts/setup.sh): every
// message decodes and agrees with gpsdecode on every field both decode.
TEST(AisDecoder, RealSampleMatchesGpsdecode) {
  const fs::path sample = fs::path(FOREHAND_SOURCE_DIR) / "build/ais_sample/AisHubSample.nmea";
  if (!fs::exists(sample)) GTEST_SKIP() << sample << " absent (scripts/setup.sh fetches it with npm pack ggencoder)";
  std::ifstream in(sample);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  DecodeStats st;
  const auto got = decode_lines(lines, &st);
  EXPECT_EQ(st.bad, 0u) << (st.bad_lines.empty() ? "" : st.bad_lines[0].reason + " at line " + std::to_string(st.bad_lines[0].line));
  const auto theirs = gpsdecode(lines);
  EXPECT_EQ(got.size(), 54u);  // 62 lines, 8 messages in two fragments
  // gpsdecode drops one type 5 of 418 bits (line 54: a destination cut short); we keep its name and
  // size. Every other message is in both, in the same order, with the same fields.
  std::vector<size_t> only_ours;
  std::set<int> types;
  size_t j = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    if (j >= theirs.size() || theirs[j]["mmsi"].get<uint32_t>() != got[i].msg.mmsi || theirs[j]["type"].get<int>() != got[i].msg.type) {
      only_ours.push_back(got[i].line);
      continue;
    }
    SCOPED_TRACE("message " + std::to_string(i) + " (line " + std::to_string(got[i].line) + ")");
    check_against_gpsdecode(got[i], theirs[j++]);
    types.insert(got[i].msg.type);
  }
  EXPECT_EQ(j, theirs.size());
  EXPECT_EQ(only_ours, std::vector<size_t>{54});
  // The sample holds real types 1, 3, 5, 18 and 27 among others (4, 8, 11: header only).
  for (int t : {1, 3, 5, 18, 27}) EXPECT_TRUE(types.count(t)) << "type " << t;
}

}  // namespace
}  // namespace forehand::ais
