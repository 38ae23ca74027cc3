#pragma once
// An app's view of its community: typed publish and subscribe over one LCM bus.
// The same class serves both hosts: only the LCM URL behind it differs (udpm:// or memq://).

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace forehand::app {

class Bus {
 public:
  /// `lcm` must outlive the Bus. `community` names the bus in reports and errors.
  Bus(lcm::LCM& lcm, std::string community);
  ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  /// Encodes and publishes; the message's utime is the caller's business.
  template <class T>
  void publish(const std::string& channel, const T& msg) {
    const int n = msg.getEncodedSize();
    buffer_.resize(static_cast<size_t>(n));
    msg.encode(buffer_.data(), 0, n);
    lcm_.publish(channel, buffer_.data(), static_cast<unsigned>(n));
    if (published_) ++*published_;
  }

  /// Publishes bytes that are already LCM-encoded (the bridges forward messages unchanged).
  void publish_raw(const std::string& channel, const std::vector<uint8_t>& bytes) {
    lcm_.publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
    if (published_) ++*published_;
  }

  /// Counts every publish into `*counter` (nullptr: none). The in-process host knows from it how
  /// many messages wait on its memq bus, so it can deliver exactly those without asking the bus
  /// with a select() system call each time.
  void count_publishes(int64_t* counter) { published_ = counter; }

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

 private:
  using RawHandler = std::function<bool(const void*, int)>;
  struct Channel;
  void add_handler(const std::string& channel, RawHandler h);

  lcm::LCM& lcm_;
  std::string community_;
  std::vector<uint8_t> buffer_;
  std::map<std::string, std::unique_ptr<Channel>> channels_;
  std::function<double()> clock_;
  int64_t* published_ = nullptr;
  int64_t messages_in_ = 0;
  int64_t garbled_ = 0;
  std::map<std::string, int64_t> garbled_by_channel_;
};

}  // namespace forehand::app
