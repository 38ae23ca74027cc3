#pragma once
// FleetLink over Eclipse Cyclone DDS (C API). One domain per run, one partition per mission id,
// three topics (one per Lane) carrying fhdds::Envelope. A reader thread waits on a waitset and
// queues what arrives; the bridge app drains the queue each iteration.

#include <memory>
#include <string>

#include "app/fleet_link.hpp"
#include "mission/mission.hpp"

namespace forehand::dds {

struct DdsOptions {
  int domain = 0;                 // DDS domain id (one per run)
  std::string mission_id;         // the partition: two missions never see each other
  std::string node;               // this link's vessel name or "shoreside"
  std::string config;             // Cyclone XML; "" = localhost_config() unless CYCLONEDDS_URI is set
  bool monitor = false;           // receive every envelope of the partition, whatever its destination
                                  // (the launch's check for another mission); sends nothing
};

/// The localhost-only Cyclone configuration of PLATFORM.md (0 packets leave the host), with
/// `peers` added as unicast discovery peers to span machines.
std::string localhost_config(const std::vector<std::string>& peers = {}, const std::string& interface = "");

class DdsFleetLink : public app::FleetLink {
 public:
  /// Throws std::runtime_error naming the DDS call that failed.
  explicit DdsFleetLink(const DdsOptions& options);
  ~DdsFleetLink() override;

  void send(const app::Envelope& e) override;
  std::vector<app::Envelope> receive() override;
  std::string describe() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The DDS link of one process group of a mission: the mission's domain, its id as the
/// partition, localhost-only discovery plus the mission's dds_peers.
std::unique_ptr<app::FleetLink> make_link(const mission::Mission& m, const std::string& node);

/// A monitor of that partition (DdsOptions::monitor): what every group of the mission id sends.
std::unique_ptr<app::FleetLink> make_monitor(const mission::Mission& m);

}  // namespace forehand::dds
