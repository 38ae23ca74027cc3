#pragma once
// An app's view of its community: typed publish and subscribe of LCM-encoded messages. The
// interface is the same for every host; what carries the bytes differs:
//   LcmBus   (lcm_bus.hpp)    an lcm::LCM - udpm:// for the process host (memq:// kept for comparison)
//   LocalBus (local_bus.hpp)  the in-process host's FIFO per community, no LCM at all
//   MockBus  (tests/unit/support/mock_bus.hpp)  app unit tests, no host at all
// Encoded bytes flow on every one, so logs, garbled-message counting and "the same encode and
// decode on both hosts" hold whichever carries them.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace forehand::app {

class Bus {
 public:
  virtual ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  /// Encodes and publishes; the message's utime is the caller's business.
  template <class T>
  void publish(const std::string& channel, const T& msg) {
    const int n = msg.getEncodedSize();
    buffer_.resize(static_cast<size_t>(n));
    msg.encode(buffer_.data(), 0, n);
    publish_bytes(channel, buffer_.data(), n);
  }

  /// Publishes bytes that are already LCM-encoded (the bridges forward messages unchanged).
  void publish_raw(const std::string& channel, const std::vector<uint8_t>& bytes) {
    publish_bytes(channel, bytes.data(), static_cast<int>(bytes.size()));
  }

  /// Calls `handler` with the raw bytes of every message on `channel` (no decoding).
  void subscribe_raw(const std::string& channel, std::function<void(const uint8_t*, int)> handler) {
    add_handler(channel, [h = std::move(handler)](const void* data, int size) {
      h(static_cast<const uint8_t*>(data), size);
      return true;
    });
  }

  /// Calls `handler` with every message on `channel` that decodes as T. A message that does
  /// not decode is counted as garbled (per channel) and dropped: it never reaches the app.
  template <class T>
  void subscribe(const std::string& channel, std::function<void(const T&)> handler) {
    add_handler(channel, [h = std::move(handler)](const void* data, int size) {
      T msg;
      if (msg.decode(data, 0, size) != size) return false;
      h(msg);
      return true;
    });
  }

  /// Mission time now, seconds: the host's clock (stepped or warped wall time).
  double now() const { return clock_ ? clock_() : 0.0; }
  void set_clock(std::function<double()> clock) { clock_ = std::move(clock); }

  const std::string& community() const { return community_; }
  int64_t messages_in() const { return messages_in_; }
  int64_t garbled() const { return garbled_; }
  /// Garbled counts per channel, for the app's status.
  const std::map<std::string, int64_t>& garbled_by_channel() const { return garbled_by_channel_; }

 protected:
  using RawHandler = std::function<bool(const void*, int)>;
  /// Every handler of this Bus for one channel. Channel names are literal (no patterns).
  struct Channel {
    std::string name;
    std::vector<RawHandler> handlers;
  };

  explicit Bus(std::string community) : community_(std::move(community)) {}

  /// The transport: put `size` encoded bytes on `channel`.
  virtual void publish_bytes(const std::string& channel, const uint8_t* data, int size) = 0;
  /// The transport: start delivering `channel` to deliver(ch, ...) (called once per channel, at
  /// its first handler, in subscription order).
  virtual void open_channel(Channel& ch) = 0;
  /// Hands one message to every handler of `ch`, counting it and, when any handler could not
  /// decode it, counting it garbled.
  void deliver(Channel& ch, const void* data, int size);

 private:
  void add_handler(const std::string& channel, RawHandler h);

  std::string community_;
  std::vector<uint8_t> buffer_;
  std::map<std::string, std::unique_ptr<Channel>> channels_;
  std::function<double()> clock_;
  int64_t messages_in_ = 0;
  int64_t garbled_ = 0;
  std::map<std::string, int64_t> garbled_by_channel_;
};

}  // namespace forehand::app
