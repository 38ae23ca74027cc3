#include "app/local_bus.hpp"

#include <algorithm>
#include <cstring>

namespace forehand::app {

namespace {
// A step's messages on one bus take a few KiB; the chunk is zeroed when made, so 1 MiB per
// community was 1 GiB resident for 1000 vessels. A bigger message gets a chunk of its size.
constexpr size_t kChunkBytes = size_t{64} << 10;
}  // namespace

LocalHub::Route& LocalHub::route(const std::string& channel) {
  auto& r = routes_[channel];
  if (!r) {
    r = std::make_unique<Route>();
    r->name = channel;
  }
  return *r;
}

uint8_t* LocalHub::store(const uint8_t* data, int size, size_t& chunk, size_t& offset) {
  const size_t n = static_cast<size_t>(size);
  if (chunk_ < chunks_.size() && used_ + n > chunks_[chunk_].size()) {
    ++chunk_;
    used_ = 0;
  }
  if (chunk_ == chunks_.size()) chunks_.emplace_back(std::max(kChunkBytes, n));
  if (chunks_[chunk_].size() < n) chunks_[chunk_].resize(n);  // a reused chunk too small for a big message
  chunk = chunk_;
  offset = used_;
  uint8_t* at = chunks_[chunk_].data() + used_;
  if (n) std::memcpy(at, data, n);
  used_ += n;
  return at;
}

void LocalHub::publish(Route& r, const uint8_t* data, int size) {
  Queued q{&r, 0, 0, size};
  store(data, size, q.chunk, q.offset);
  queue_.push_back(q);
}

bool LocalHub::deliver_one() {
  if (head_ == queue_.size()) return false;
  const Queued q = queue_[head_++];
  const uint8_t* data = chunks_[q.chunk].data() + q.offset;
  if (tap_) tap_(q.route->name, data, q.size);
  // By index: a receiver may subscribe (rarely) while this runs.
  for (size_t i = 0; i < q.route->receivers.size(); ++i) q.route->receivers[i](data, q.size);
  if (head_ == queue_.size()) {  // empty: start the store over
    queue_.clear();
    head_ = 0;
    chunk_ = 0;
    used_ = 0;
  }
  return true;
}

void LocalBus::publish_bytes(const std::string& channel, const uint8_t* data, int size) {
  auto& r = routes_[channel];
  if (!r) r = &hub_.route(channel);
  hub_.publish(*r, data, size);
}

void LocalBus::open_channel(Channel& ch) {
  auto& r = routes_[ch.name];
  if (!r) r = &hub_.route(ch.name);
  r->receivers.push_back([this, &ch](const uint8_t* data, int size) { deliver(ch, data, size); });
}

}  // namespace forehand::app
