#pragma once
// FleetLink over Eclipse Cyclone DDS (C API). One domain per run, three topics (one per Lane)
// carrying fhdds::Envelope, and a partition per mission id and destination: "<id>/<node>" for what
// is addressed to one vessel or the shoreside, "<id>/all" for broadcasts. Each link reads only its
// own node's partition and "<id>/all", so Cyclone delivers it nothing meant for another node. A
// reader thread waits on a waitset and queues what arrives; the bridge app drains the queue each
// iteration.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/fleet_link.hpp"
#include "mission/mission.hpp"

namespace forehand::dds {

struct DdsOptions {
  int domain = 0;                 // DDS domain id (one per run)
  std::string mission_id;         // the partitions' prefix: two missions never see each other
  std::string node;               // this link's vessel name or "shoreside"
  std::string config;             // Cyclone XML; "" = localhost_config() unless CYCLONEDDS_URI is set
  bool monitor = false;           // receive every envelope of the mission id, whatever its destination
                                  // (the launch's check for another mission); sends nothing
  std::vector<std::string> destinations;  // nodes (or "all") written to: their writers are made at
                                          // once, others' at their first envelope
};

/// What a link has done: envelopes written; samples its readers took (valid data, any destination);
/// envelopes delivered by receive(); of those taken, ones not for this node (dropped).
struct DdsLinkCounts {
  int64_t sent = 0, taken = 0, received = 0, misaddressed = 0;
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
  DdsLinkCounts counts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The DDS link of one process group of a mission: the mission's domain, its id as the
/// partitions' prefix, localhost-only discovery plus the mission's dds_peers.
std::unique_ptr<app::FleetLink> make_link(const mission::Mission& m, const std::string& node);

/// A monitor of those partitions (DdsOptions::monitor, "<id>/*"): what every group of the mission id sends.
std::unique_ptr<app::FleetLink> make_monitor(const mission::Mission& m);

}  // namespace forehand::dds
