#pragma once
// The in-process host's stand-in for DDS: a hub that hands each envelope to every other link
// it is addressed to, in the order sent, so runs stay deterministic.

#include <memory>
#include <string>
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
  void deliver(const app::Envelope& e);

 private:
  MemoryFleetHub& hub_;
  std::string node_;
  std::vector<app::Envelope> inbox_;
  int64_t sent_ = 0, received_ = 0;
};

class MemoryFleetHub {
 public:
  /// A new link for `node`; the hub owns it.
  MemoryFleetLink& connect(const std::string& node);
  void route(const app::Envelope& e);

 private:
  std::vector<std::unique_ptr<MemoryFleetLink>> links_;
};

}  // namespace forehand::host
