#include "host/memory_fleet_link.hpp"

namespace forehand::host {

void MemoryFleetLink::send(const app::Envelope& e) {
  ++sent_;
  hub_.route(e);
}

std::vector<app::Envelope> MemoryFleetLink::receive() {
  std::vector<app::Envelope> out;
  out.swap(inbox_);
  return out;
}

void MemoryFleetLink::deliver(const app::Envelope& e) {
  ++received_;
  inbox_.push_back(e);
}

std::string MemoryFleetLink::describe() const {
  return "in-memory fleet link: " + std::to_string(sent_) + " sent, " + std::to_string(received_) + " received";
}

MemoryFleetLink& MemoryFleetHub::connect(const std::string& node) {
  links_.push_back(std::make_unique<MemoryFleetLink>(*this, node));
  return *links_.back();
}

void MemoryFleetHub::route(const app::Envelope& e) {
  for (auto& l : links_) {
    if (l->node() == e.origin) continue;
    if (e.destination == "all" || e.destination == l->node()) l->deliver(e);
  }
}

}  // namespace forehand::host
