#pragma once
// One line of an NMEA 0183 AIS feed: an optional NMEA 4.0 tag block (\c:TIME,s:SOURCE*hh\), then
// !AIVDM (other ships) or !AIVDO (own ship), fields, and the *hh checksum.
//   \s:2573345,c:1671620143*0B\!AIVDM,1,1,,A,13HOI:0P0000VOHLCnHQKwvL05Ip,0*23

#include <cstdint>
#include <optional>
#include <string_view>

namespace forehand::ais {

struct TagBlock {
  std::optional<double> time_s;  // c: UNIX seconds (milliseconds when the number is that large)
  std::string_view source;       // s: the receiving station
};

struct Sentence {
  TagBlock tags;
  bool own_ship = false;     // !AIVDO
  int fragments = 1;         // total fragments of the message (1..9)
  int fragment = 1;          // this fragment's number (1..fragments)
  std::string_view seq_id;   // sequential message id joining the fragments ("" for single ones)
  char channel = 0;          // radio channel 'A' / 'B' (or '1' / '2'), 0 when empty
  std::string_view payload;  // armoured 6-bit characters
  int fill_bits = 0;         // 0..5
};

/// Why a line is not a usable sentence; kNone when it is.
enum class SentenceError { kNone, kNoSentence, kBadChecksum, kBadTagBlock, kBadField, kNotAis };

const char* to_string(SentenceError e);

/// Parses `line` (trailing CR/LF and spaces allowed). The views point into `line`.
SentenceError parse_sentence(std::string_view line, Sentence& out);

/// The two hex digits of an NMEA checksum: XOR of every character of `body`.
uint8_t nmea_checksum(std::string_view body);

}  // namespace forehand::ais
