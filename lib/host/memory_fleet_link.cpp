#include "host/memory_fleet_link.hpp"

namespace forehand::host {

void MemoryFleetLink::send(const app::Envelope& e) {
  ++sent_;
  hub_.route(e);
}

std::vector<app::Envelope> MemoryFleetLink::receive() {
  std::vector<app::Envelope> out;
  out.reserve(inbox_.size());
  for (auto& e : inbox_) {
    if (e.use_count() == 1) {
      out.push_back(std::move(*e));  // the last addressee: no copy
    } else {
      out.push_back(*e);
    }
  }
  inbox_.clear();
  return out;
}

void MemoryFleetLink::deliver(const std::shared_ptr<app::Envelope>& e) {
  ++received_;
  inbox_.push_back(e);
}

std::string MemoryFleetLink::describe() const {
  return "in-memory fleet link: " + std::to_string(sent_) + " sent, " + std::to_string(received_) + " received";
}

MemoryFleetLink& MemoryFleetHub::connect(const std::string& node) {
  links_.push_back(std::make_unique<MemoryFleetLink>(*this, node));
  by_node_[node].push_back(links_.back().get());
  return *links_.back();
}

void MemoryFleetHub::route(const app::Envelope& e) {
  const auto shared = std::make_shared<app::Envelope>(e);
  if (e.destination == "all") {
    for (auto& l : links_) {
      if (l->node() != e.origin) l->deliver(shared);
    }
    return;
  }
  const auto it = by_node_.find(e.destination);
  if (it == by_node_.end()) return;
  for (MemoryFleetLink* l : it->second) {
    if (l->node() != e.origin) l->deliver(shared);
  }
}

}  // namespace forehand::host
