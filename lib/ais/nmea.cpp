#include "ais/nmea.hpp"

#include <charconv>

namespace forehand::ais {

namespace {

int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// "body*hh" -> checks hh against body; false when absent or wrong.
bool checked(std::string_view s, std::string_view& body) {
  const size_t star = s.rfind('*');
  if (star == std::string_view::npos || star + 3 != s.size()) return false;
  const int hi = hex(s[star + 1]), lo = hex(s[star + 2]);
  if (hi < 0 || lo < 0) return false;
  body = s.substr(0, star);
  return nmea_checksum(body) == static_cast<uint8_t>(hi * 16 + lo);
}

bool small_int(std::string_view f, int lo, int hi, int& out) {
  if (f.size() != 1 || f[0] < '0' || f[0] > '9') return false;
  out = f[0] - '0';
  return out >= lo && out <= hi;
}

SentenceError parse_tags(std::string_view body, TagBlock& t) {
  while (!body.empty()) {
    const size_t comma = body.find(',');
    const std::string_view item = body.substr(0, comma);
    if (item.size() < 2 || item[1] != ':') return SentenceError::kBadTagBlock;
    const std::string_view value = item.substr(2);
    if (item[0] == 'c') {
      double v = 0;
      const auto r = std::from_chars(value.data(), value.data() + value.size(), v);
      if (r.ec != std::errc() || r.ptr != value.data() + value.size()) return SentenceError::kBadTagBlock;
      t.time_s = v > 1e11 ? v / 1000.0 : v;  // some receivers stamp milliseconds
    } else if (item[0] == 's') {
      t.source = value;
    }  // g: (sentence groups), n: (line counts), d:, r:, t: carry nothing the decoder needs
    if (comma == std::string_view::npos) break;
    body.remove_prefix(comma + 1);
  }
  return SentenceError::kNone;
}

}  // namespace

const char* to_string(SentenceError e) {
  switch (e) {
    case SentenceError::kNone: return "ok";
    case SentenceError::kNoSentence: return "no NMEA sentence (expected !AIVDM or !AIVDO)";
    case SentenceError::kBadChecksum: return "checksum mismatch or missing";
    case SentenceError::kBadTagBlock: return "bad tag block";
    case SentenceError::kBadField: return "bad field";
    case SentenceError::kNotAis: return "not an AIS sentence";
  }
  return "?";
}

uint8_t nmea_checksum(std::string_view body) {
  uint8_t x = 0;
  for (const char c : body) x ^= static_cast<uint8_t>(c);
  return x;
}

SentenceError parse_sentence(std::string_view line, Sentence& out) {
  out = Sentence{};
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n' || line.back() == ' ')) line.remove_suffix(1);
  if (line.empty()) return SentenceError::kNoSentence;
  if (line[0] == '\\') {
    const size_t end = line.find('\\', 1);
    if (end == std::string_view::npos) return SentenceError::kBadTagBlock;
    std::string_view tag_body;
    if (!checked(line.substr(1, end - 1), tag_body)) return SentenceError::kBadTagBlock;
    if (const auto e = parse_tags(tag_body, out.tags); e != SentenceError::kNone) return e;
    line.remove_prefix(end + 1);
  }
  if (line.empty() || line[0] != '!') return line.find("!AIVD") == std::string_view::npos ? SentenceError::kNoSentence : SentenceError::kBadField;
  std::string_view body;
  if (!checked(line.substr(1), body)) return SentenceError::kBadChecksum;
  // body: "AIVDM,1,1,,A,PAYLOAD,0" (any talker: AI, AB, BS, ...)
  std::string_view f[7];
  int n = 0;
  for (size_t start = 0; n < 7; ++n) {
    const size_t comma = body.find(',', start);
    f[n] = body.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (comma == std::string_view::npos) {
      ++n;
      break;
    }
    start = comma + 1;
  }
  if (f[0].size() != 5 || (f[0].substr(2) != "VDM" && f[0].substr(2) != "VDO")) return SentenceError::kNotAis;
  if (n != 7) return SentenceError::kBadField;
  out.own_ship = f[0].substr(2) == "VDO";
  if (!small_int(f[1], 1, 9, out.fragments) || !small_int(f[2], 1, out.fragments, out.fragment)) return SentenceError::kBadField;
  out.seq_id = f[3];
  if (f[4].size() > 1) return SentenceError::kBadField;
  out.channel = f[4].empty() ? 0 : f[4][0];
  out.payload = f[5];
  if (!small_int(f[6], 0, 5, out.fill_bits) || out.payload.empty()) return SentenceError::kBadField;
  return SentenceError::kNone;
}

}  // namespace forehand::ais
