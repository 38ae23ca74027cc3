#pragma once
// Test helper: an app::Bus with no host behind it. A test sets the time, injects messages (they
// reach the app's handlers at once, encoded and decoded as on a real bus) and reads back what the
// app published. An app's own publishes are not looped back to its handlers.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "app/bus.hpp"

namespace forehand::test_support {

class MockBus : public app::Bus {
 public:
  explicit MockBus(std::string community = "test") : Bus(std::move(community)) {
    set_clock([this] { return now_; });
  }
  void set_time(double t) { now_ = t; }

  struct Sent {
    std::string channel;
    std::vector<uint8_t> bytes;
  };
  const std::vector<Sent>& sent() const { return sent_; }
  void clear_sent() { sent_.clear(); }

  /// Everything published on `channel`, decoded as T (a message that does not decode fails the
  /// caller's expectations through a default T).
  template <class T>
  std::vector<T> sent_on(const std::string& channel) const {
    std::vector<T> out;
    for (const auto& s : sent_) {
      if (s.channel != channel) continue;
      T m;
      m.decode(s.bytes.data(), 0, static_cast<int>(s.bytes.size()));
      out.push_back(m);
    }
    return out;
  }

  /// Delivers `msg` on `channel` to the app's handlers now; false when it has none there.
  template <class T>
  bool inject(const std::string& channel, const T& msg) {
    std::vector<uint8_t> b(static_cast<size_t>(msg.getEncodedSize()));
    msg.encode(b.data(), 0, static_cast<int>(b.size()));
    return inject_raw(channel, b);
  }
  bool inject_raw(const std::string& channel, const std::vector<uint8_t>& bytes) {
    const auto it = open_.find(channel);
    if (it == open_.end()) return false;
    deliver(*it->second, bytes.data(), static_cast<int>(bytes.size()));
    return true;
  }
  bool subscribed(const std::string& channel) const { return open_.count(channel) > 0; }

 protected:
  void publish_bytes(const std::string& channel, const uint8_t* data, int size) override {
    sent_.push_back({channel, std::vector<uint8_t>(data, data + size)});
  }
  void open_channel(Channel& ch) override { open_[ch.name] = &ch; }

 private:
  double now_ = 0;
  std::vector<Sent> sent_;
  std::map<std::string, Channel*> open_;
};

}  // namespace forehand::test_support
