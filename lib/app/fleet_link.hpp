#pragma once
// The link between process groups (vessel <-> shoreside), seen by the bridge apps. The process
// host gives them Cyclone DDS (lib/dds); the in-process host an in-memory hub. The bridges carry
// LCM-encoded messages unchanged, so the link knows nothing of the message set.

#include <cstdint>
#include <string>
#include <vector>

namespace forehand::app {

/// Quality of service classes (ARCHITECTURE.md section 7).
enum class Lane {
  reports,   // node reports, status: best-effort, keep-last
  commands,  // commands and acknowledgements: reliable
  mission,   // mission information: reliable, transient-local (late joiners get it)
};

struct Envelope {
  std::string origin;       // vessel name or "shoreside"
  std::string destination;  // vessel name, "shoreside" or "all"
  std::string channel;      // LCM channel on the receiving bus
  std::vector<uint8_t> payload;
  Lane lane = Lane::reports;
};

class FleetLink {
 public:
  virtual ~FleetLink() = default;
  /// Sends to the other groups; never delivered back to this link.
  virtual void send(const Envelope& e) = 0;
  /// Everything addressed to this link ("all" or its node) since the last call, in arrival order.
  virtual std::vector<Envelope> receive() = 0;
  /// A line for the bridge's status report.
  virtual std::string describe() const = 0;
};

}  // namespace forehand::app
