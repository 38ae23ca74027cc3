#pragma once
// A feed of NMEA lines -> AIS messages: checksums, tag blocks, multi-fragment assembly (by
// channel, sequence id and source, with a timeout), and a tally of every bad line with its
// number. A bad line never stops decoding.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ais/message.hpp"
#include "ais/payload.hpp"

namespace forehand::ais {

struct BadLine {
  size_t line = 0;     // 1-based line number in the input
  std::string reason;  // e.g. "checksum mismatch or missing"
};

/// What a decoder saw. `bad` counts every rejected line; `bad_lines` keeps the first kKeptBad.
struct DecodeStats {
  static constexpr size_t kKeptBad = 100;
  uint64_t lines = 0, sentences = 0, messages = 0, bad = 0;
  uint64_t incomplete = 0;  // multi-fragment messages never completed (timed out, out of order, cut off)
  std::array<uint64_t, 64> by_type{};
  std::vector<BadLine> bad_lines;

  void add_bad(size_t line, std::string reason);
};

struct DecoderOptions {
  /// A message's later fragments must arrive within this many seconds (tag-block time) ...
  double fragment_timeout_s = 10;
  /// ... and within this many lines (feeds without tag blocks).
  size_t fragment_timeout_lines = 50;
};

struct Decoded {
  Message msg;
  std::optional<double> time_s;  // tag block c: of the message's first fragment (UNIX seconds)
  std::string source;            // tag block s:
  bool own_ship = false;         // !AIVDO
  size_t line = 0;               // line of the last fragment
};

class NmeaDecoder {
 public:
  explicit NmeaDecoder(DecoderOptions options = {});

  /// Feeds line number `line_no`; returns the message it completes, if any.
  std::optional<Decoded> feed(std::string_view line, size_t line_no);
  /// End of input: pending fragments count as incomplete.
  void finish();
  const DecodeStats& stats() const { return stats_; }

 private:
  struct Pending {
    bool used = false;
    std::string key;  // channel + sequence id
    int fragments = 0, next = 0;
    size_t first_line = 0;
    std::optional<double> time_s;
    std::string source;
    bool own_ship = false;
    Payload payload;
  };
  std::optional<Decoded> complete(const Payload& p, std::optional<double> time_s, std::string_view source, bool own_ship,
                                  size_t line_no);
  void expire(size_t line_no, std::optional<double> time_s);

  DecoderOptions options_;
  DecodeStats stats_;
  Payload single_;
  std::array<Pending, 16> pending_{};  // feeds interleave few multi-fragment messages at once
};

}  // namespace forehand::ais
