#include "app/bus.hpp"

namespace forehand::app {

// One LCM subscription per channel; all of an app's handlers for it hang off it.
struct Bus::Channel {
  Bus* bus = nullptr;
  std::string name;
  std::vector<RawHandler> handlers;
  lcm::Subscription* subscription = nullptr;

  void on_raw(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    ++bus->messages_in_;
    bool ok = true;
    for (auto& h : handlers) ok = h(rbuf->data, static_cast<int>(rbuf->data_size)) && ok;
    if (!ok) {
      ++bus->garbled_;
      ++bus->garbled_by_channel_[name];
    }
  }
};

Bus::Bus(lcm::LCM& lcm, std::string community) : lcm_(lcm), community_(std::move(community)) {}

Bus::~Bus() {
  for (auto& [name, ch] : channels_)
    if (ch->subscription) lcm_.unsubscribe(ch->subscription);
}

void Bus::add_handler(const std::string& channel, RawHandler h) {
  auto& slot = channels_[channel];
  if (!slot) {
    slot = std::make_unique<Channel>();
    slot->bus = this;
    slot->name = channel;
    // LCM treats the channel as a regex anchored at both ends, so NODE_REPORT never matches NODE_REPORT_LOCAL.
    slot->subscription = lcm_.subscribe(channel, &Channel::on_raw, slot.get());
    // LCM's default queue is 30 messages and drops silently past it (PLATFORM.md).
    if (slot->subscription) slot->subscription->setQueueCapacity(10000);
  }
  slot->handlers.push_back(std::move(h));
}

}  // namespace forehand::app
