#pragma once
// The tests' own AIS encoder (ITU-R M.1371 bit layouts written out again, independently of
// lib/ais's decoder): fields -> bits -> 6-bit armour -> !AIVDM sentences with checksums.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace forehand::ais::testenc {

class Bits {
 public:
  void u(uint64_t v, int len) {
    for (int i = len - 1; i >= 0; --i) bits_.push_back(((v >> i) & 1u) != 0);
  }
  void s(int64_t v, int len) { u(static_cast<uint64_t>(v) & ((uint64_t{1} << len) - 1), len); }
  // 6-bit ASCII, padded with '@'.
  void text(const std::string& t, int chars) {
    for (int i = 0; i < chars; ++i) {
      int c = i < static_cast<int>(t.size()) ? static_cast<unsigned char>(t[static_cast<size_t>(i)]) : '@';
      u(static_cast<uint64_t>(c >= 64 ? c - 64 : c), 6);
    }
  }
  size_t size() const { return bits_.size(); }
  // Armoured payload and its fill bits.
  std::string armour(int& fill) const {
    std::string out;
    fill = static_cast<int>((6 - bits_.size() % 6) % 6);
    for (size_t i = 0; i < bits_.size(); i += 6) {
      int v = 0;
      for (size_t j = i; j < i + 6; ++j) v = v * 2 + (j < bits_.size() && bits_[j] ? 1 : 0);
      out.push_back(static_cast<char>(v < 40 ? v + 48 : v + 56));
    }
    return out;
  }

 private:
  std::vector<bool> bits_;
};

inline std::string with_checksum(const std::string& body) {
  unsigned x = 0;
  for (char c : body) x ^= static_cast<unsigned char>(c);
  char hh[4];
  std::snprintf(hh, sizeof hh, "%02X", x & 0xFF);
  return body + "*" + hh;
}

/// The sentences carrying `b` (fragments of at most `max_chars` payload characters), each with an
/// optional tag block ("c:1700000000,s:station" -> \c:...,s:...*hh\).
inline std::vector<std::string> sentences(const Bits& b, const std::string& seq_id = "3", char channel = 'A', size_t max_chars = 60,
                                          const std::string& tags = "", const char* talker = "AIVDM") {
  int fill = 0;
  const std::string p = b.armour(fill);
  const size_t n = (p.size() + max_chars - 1) / max_chars;
  std::vector<std::string> out;
  for (size_t i = 0; i < n; ++i) {
    const std::string part = p.substr(i * max_chars, max_chars);
    const std::string body = std::string(talker) + "," + std::to_string(n) + "," + std::to_string(i + 1) + "," + (n > 1 ? seq_id : "") + "," +
                             std::string(1, channel) + "," + part + "," + std::to_string(i + 1 == n ? fill : 0);
    std::string line = "!" + with_checksum(body);
    if (!tags.empty() && i == 0) line = "\\" + with_checksum(tags) + "\\" + line;
    out.push_back(line);
  }
  return out;
}

// Scaled values in, raw fields out (the not-available codes when a value is NAN).
inline int64_t raw_lon(double lon, double per_deg = 600000) { return std::isnan(lon) ? static_cast<int64_t>(181 * per_deg) : std::llround(lon * per_deg); }
inline int64_t raw_lat(double lat, double per_deg = 600000) { return std::isnan(lat) ? static_cast<int64_t>(91 * per_deg) : std::llround(lat * per_deg); }
inline uint64_t raw_tenths(double v, uint64_t na) { return std::isnan(v) ? na : static_cast<uint64_t>(std::llround(v * 10)); }
inline uint64_t raw_whole(double v, uint64_t na) { return std::isnan(v) ? na : static_cast<uint64_t>(std::llround(v)); }

struct Ship {
  int type = 1;
  uint32_t mmsi = 244670316;
  int status = 0;
  double sog = 12.3, cog = 45.6, heading = 47, lat = 51.89475, lon = 4.379285;  // NAN = not available
  int second = 30;
  std::string name = "FOREHAND TEST", callsign = "PD1234", destination = "ROTTERDAM";
  uint32_t imo = 9123456;
  int ship_type = 70, bow = 100, stern = 20, port = 10, stbd = 12, draught_dm = 85;
  int part = 0;  // type 24
};

inline void size(Bits& b, const Ship& s) {
  b.u(static_cast<uint64_t>(s.bow), 9);
  b.u(static_cast<uint64_t>(s.stern), 9);
  b.u(static_cast<uint64_t>(s.port), 6);
  b.u(static_cast<uint64_t>(s.stbd), 6);
}
inline void type_and_size(Bits& b, const Ship& s) {
  b.u(static_cast<uint64_t>(s.ship_type), 8);
  size(b, s);
}
// Speed to time stamp: the same in class A and class B position reports.
inline void position(Bits& b, const Ship& s) {
  b.u(raw_tenths(s.sog, 1023), 10);
  b.u(1, 1);
  b.s(raw_lon(s.lon), 28);
  b.s(raw_lat(s.lat), 27);
  b.u(raw_tenths(s.cog, 3600), 12);
  b.u(raw_whole(s.heading, 511), 9);
  b.u(static_cast<uint64_t>(s.second), 6);
}

inline Bits encode(const Ship& s) {
  Bits b;
  b.u(static_cast<uint64_t>(s.type), 6);
  b.u(0, 2);
  b.u(s.mmsi, 30);
  switch (s.type) {
    case 1: case 2: case 3:
      b.u(static_cast<uint64_t>(s.status), 4);
      b.s(-128, 8);  // rate of turn not available
      position(b, s);
      b.u(0, 2);
      b.u(0, 3);
      b.u(0, 1);
      b.u(0, 19);
      break;
    case 5:
      b.u(0, 2);
      b.u(s.imo, 30);
      b.text(s.callsign, 7);
      b.text(s.name, 20);
      type_and_size(b, s);
      b.u(1, 4);
      b.u(12, 4);
      b.u(24, 5);
      b.u(18, 5);
      b.u(30, 6);
      b.u(static_cast<uint64_t>(s.draught_dm), 8);
      b.text(s.destination, 20);
      b.u(0, 1);
      b.u(0, 1);
      break;
    case 18: case 19:
      b.u(0, 8);
      position(b, s);
      if (s.type == 18) {
        b.u(0, 2);
        b.u(1, 1);
        b.u(0, 5);
        b.u(0, 1);
        b.u(0, 1);
        b.u(0, 20);
      } else {
        b.u(0, 4);
        b.text(s.name, 20);
        type_and_size(b, s);
        b.u(1, 4);
        b.u(0, 1);
        b.u(1, 1);
        b.u(0, 1);
        b.u(0, 4);
      }
      break;
    case 24:
      b.u(static_cast<uint64_t>(s.part), 2);
      if (s.part == 0) {
        b.text(s.name, 20);
      } else {
        b.u(static_cast<uint64_t>(s.ship_type), 8);
        b.text("ABC", 3);
        b.u(1, 4);
        b.u(12345, 20);
        b.text(s.callsign, 7);
        size(b, s);
        b.u(0, 6);
      }
      break;
    case 27:
      b.u(1, 1);
      b.u(0, 1);
      b.u(static_cast<uint64_t>(s.status), 4);
      b.s(raw_lon(s.lon, 600), 18);
      b.s(raw_lat(s.lat, 600), 17);
      b.u(raw_whole(s.sog, 63), 6);
      b.u(raw_whole(s.cog, 511), 9);
      b.u(0, 1);
      b.u(0, 1);
      break;
    default: break;
  }
  return b;
}

}  // namespace forehand::ais::testenc
