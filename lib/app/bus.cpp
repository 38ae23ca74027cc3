#include "app/bus.hpp"

namespace forehand::app {

Bus::~Bus() = default;

void Bus::deliver(Channel& ch, const void* data, int size) {
  ++messages_in_;
  bool ok = true;
  for (auto& h : ch.handlers) ok = h(data, size) && ok;
  if (!ok) {
    ++garbled_;
    ++garbled_by_channel_[ch.name];
  }
}

void Bus::add_handler(const std::string& channel, RawHandler h) {
  auto& slot = channels_[channel];
  const bool fresh = !slot;
  if (fresh) {
    slot = std::make_unique<Channel>();
    slot->name = channel;
  }
  slot->handlers.push_back(std::move(h));
  if (fresh) open_channel(*slot);
}

}  // namespace forehand::app
