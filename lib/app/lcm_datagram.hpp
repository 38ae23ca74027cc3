#pragma once
// LCM's UDP multicast wire format, receiving side (the LCM UDP Multicast Protocol Description):
// small messages in one datagram ("LC02": magic, sequence number, channel, payload) and large ones
// in fragments ("LC03": magic, sequence number, payload size, fragment offset, fragment number and
// count; the channel in fragment 0), all big-endian.
//
// Why by hand: liblcm's udpm receiver runs a thread that wakes on every datagram and hands each
// message to the app's thread through a pipe: about six system calls per message, which on this
// VM is most of a live app's CPU (scripts/profile_fleet.sh). UdpmBus reads the datagrams on the
// app's own thread, many per system call, and puts them together here. Publishing stays liblcm's.

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace forehand::app {

/// One whole LCM message; the views are valid until the next add().
struct LcmMessage {
  std::string_view channel;
  const uint8_t* data = nullptr;
  size_t size = 0;
};

/// Puts LCM datagrams back together into messages. One message in fragments is kept per sender
/// at a time, as liblcm does: a fragment of a newer message from the same sender drops the older
/// one unfinished (datagrams from one sender arrive in order on one host).
class LcmReassembler {
 public:
  static constexpr size_t kMaxChannel = 255;             // bytes; LCM's own limit is 63
  static constexpr uint32_t kMaxPayload = 64u << 20;     // bytes: larger is taken as garbage

  /// One datagram from `sender` (any key naming the sending socket). True when it completes a
  /// message, then in `out`. A datagram that is not LCM's, or whose fields contradict each other
  /// or the message in progress, is counted as malformed with the reason, and dropped.
  bool add(uint64_t sender, const uint8_t* datagram, size_t size, LcmMessage& out);

  int64_t malformed() const { return malformed_; }
  /// Why the last malformed datagram was dropped, e.g. "LC03 fragment 3 of 2".
  const std::string& last_error() const { return last_error_; }
  /// Messages in fragments given up unfinished (a newer message of the same sender began).
  int64_t unfinished() const { return unfinished_; }

 private:
  struct Partial {
    uint32_t sequence = 0;
    uint32_t size = 0;
    uint16_t fragments = 0;
    uint16_t received = 0;
    std::string channel;        // from fragment 0
    std::vector<uint8_t> data;  // size bytes
    std::vector<bool> have;     // per fragment number
  };
  bool reject(std::string why);
  bool add_fragment(uint64_t sender, const uint8_t* d, size_t n, LcmMessage& out);

  std::unordered_map<uint64_t, Partial> partial_;
  std::vector<uint8_t> done_;  // the last completed fragmented message's bytes
  std::string done_channel_;
  int64_t malformed_ = 0, unfinished_ = 0;
  std::string last_error_;
};

}  // namespace forehand::app
