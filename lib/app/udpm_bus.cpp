#include "app/udpm_bus.hpp"

namespace forehand::app {

UdpmBus::UdpmBus(lcm::LCM& lcm, const std::string& url, std::string community)
    : Bus(std::move(community)), lcm_(lcm), socket_(url) {
  on_message_ = [this](const LcmMessage& m) {
    const auto it = channels_.find(m.channel);
    if (it != channels_.end()) deliver(*it->second, m.data, static_cast<int>(m.size));
  };
}

int UdpmBus::receive() { return socket_.receive(on_message_); }

void UdpmBus::publish_bytes(const std::string& channel, const uint8_t* data, int size) {
  lcm_.publish(channel, data, static_cast<unsigned>(size));
}

void UdpmBus::open_channel(Channel& ch) { channels_.emplace(ch.name, &ch); }

}  // namespace forehand::app
