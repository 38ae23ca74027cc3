#pragma once
// The in-process host's stand-in for DDS: a hub that hands each envelope to every other link
// it is addressed to, in the order sent, so runs stay deterministic. With 1000 vessels the hub
// must not look at every link per envelope (a relayed report has one addressee), nor hold one
// copy per vessel of a message to "all" (the MISSION text is O(vessels) long itself): links are
// found by node name, and an envelope to several links is shared until each takes it.

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "app/fleet_link.hpp"

namespace forehand::host {

class MemoryFleetHub;

class MemoryFleetLink : public app::FleetLink {
 public:
  MemoryFleetLink(MemoryFleetHub& hub, std::string node) : hub_(hub), node_(std::move(node)) {}
  void send(const app::Envelope& e) override;
  std::vector<app::Envelope> receive() override;
  std::string describe() const override;
  const std::string& node() const { return node_; }
  void deliver(const std::shared_ptr<app::Envelope>& e);

 private:
  MemoryFleetHub& hub_;
  std::string node_;
  std::vector<std::shared_ptr<app::Envelope>> inbox_;
  int64_t sent_ = 0, received_ = 0;
};

class MemoryFleetHub {
 public:
  /// A new link for `node`; the hub owns it.
  MemoryFleetLink& connect(const std::string& node);
  void route(const app::Envelope& e);

 private:
  std::vector<std::unique_ptr<MemoryFleetLink>> links_;                      // in connect order
  std::unordered_map<std::string, std::vector<MemoryFleetLink*>> by_node_;  // the same, by node
};

}  // namespace forehand::host
