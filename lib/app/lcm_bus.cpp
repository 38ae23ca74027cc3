#include "app/lcm_bus.hpp"

#include <regex>

namespace forehand::app {

// One LCM subscription per channel; all of the Bus's handlers for it hang off it.
struct LcmBus::Hook {
  LcmBus* bus = nullptr;
  Channel* channel = nullptr;
  lcm::Subscription* subscription = nullptr;
  void on_raw(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    bus->deliver(*channel, rbuf->data, static_cast<int>(rbuf->data_size));
  }
};

LcmBus::LcmBus(lcm::LCM& lcm, std::string community) : Bus(std::move(community)), lcm_(lcm) {}

LcmBus::~LcmBus() {
  for (auto& h : hooks_)
    if (h->subscription) lcm_.unsubscribe(h->subscription);
}

void LcmBus::publish_bytes(const std::string& channel, const uint8_t* data, int size) {
  lcm_.publish(channel, data, static_cast<unsigned>(size));
  if (published_) ++*published_;
}

void LcmBus::open_channel(Channel& ch) {
  auto hook = std::make_unique<Hook>();
  hook->bus = this;
  hook->channel = &ch;
  // LCM takes the channel as a regex anchored at both ends; the Bus's names are literal, so
  // escape them (NODE_REPORT never matches NODE_REPORT_LOCAL either way).
  static const std::regex special(R"([.^$|()\[\]{}*+?\\])");
  const std::string literal = std::regex_replace(ch.name, special, R"(\$&)");
  hook->subscription = lcm_.subscribe(literal, &Hook::on_raw, hook.get());
  // LCM's default queue is 30 messages and drops silently past it (PLATFORM.md).
  if (hook->subscription) hook->subscription->setQueueCapacity(10000);
  hooks_.push_back(std::move(hook));
}

}  // namespace forehand::app
