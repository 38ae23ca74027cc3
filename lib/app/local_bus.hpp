#pragma once
// The in-process host's bus: one LocalHub per community, a FIFO of LCM-encoded messages, and a
// LocalBus per app (and per test) on it. Written by hand because LCM's memq provider costs a pipe
// write and read, a malloc and a copy per message and a regex lookup per channel (a third of a
// batch run's CPU, issue 18); no library offers an in-process LCM queue.
//
// Semantics are memq's, the in-process host's before: every published message is queued, in
// publish order; deliver_one() hands the oldest to the hub's tap (the log) and then to every
// subscribed handler of its channel in subscription order; a handler may publish, and that message
// queues behind the others.

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "app/bus.hpp"

namespace forehand::app {

class LocalHub {
 public:
  LocalHub() = default;
  LocalHub(const LocalHub&) = delete;
  LocalHub& operator=(const LocalHub&) = delete;

  /// A channel's entry, resolved once per name and kept for the hub's life.
  struct Route {
    std::string name;
    std::vector<std::function<void(const uint8_t*, int)>> receivers;  // in subscription order
  };
  Route& route(const std::string& channel);

  void publish(Route& r, const uint8_t* data, int size);
  /// Delivers the oldest queued message; false when none is queued.
  bool deliver_one();
  size_t pending() const { return queue_.size() - head_; }

  /// Sees every message first, as it is delivered (the host's log and event tap).
  using Tap = std::function<void(const std::string& channel, const uint8_t* data, int size)>;
  void set_tap(Tap tap) { tap_ = std::move(tap); }

 private:
  struct Queued {
    Route* route;
    size_t chunk, offset;
    int size;
  };
  // Message bytes live in chunks that never move, so a handler publishing while a message is
  // delivered cannot invalidate it; the chunks are reused once the queue is empty.
  uint8_t* store(const uint8_t* data, int size, size_t& chunk, size_t& offset);

  std::unordered_map<std::string, std::unique_ptr<Route>> routes_;
  std::vector<Queued> queue_;
  size_t head_ = 0;
  std::vector<std::vector<uint8_t>> chunks_;
  size_t chunk_ = 0, used_ = 0;  // where the next message goes
  Tap tap_;
};

class LocalBus : public Bus {
 public:
  LocalBus(LocalHub& hub, std::string community) : Bus(std::move(community)), hub_(hub) {}

 protected:
  void publish_bytes(const std::string& channel, const uint8_t* data, int size) override;
  void open_channel(Channel& ch) override;

 private:
  LocalHub& hub_;
  std::unordered_map<std::string, LocalHub::Route*> routes_;  // this app's channels, resolved once
};

}  // namespace forehand::app
