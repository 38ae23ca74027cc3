#pragma once
// forehand-bridge (pShare toward the shoreside): the vessel group's only door to the fleet.
// Forwards NODE_REPORT_LOCAL, COMMAND_ACK and APPCAST to the shoreside, and publishes what
// the shoreside sends (relayed NODE_REPORTs of other vessels, COMMANDs) on the vessel's bus.
// The shoreside's MISSION (sent reliable and transient-local, so a vessel group started late gets
// it too) is checked against the vessel's own mission file: another file with the same id is a
// warning, the one way two missions can still meet once each launch has checked its buses.

#include "app/app.hpp"
#include "mission/fields.hpp"

namespace forehand::vehicles {

struct BridgeConfig {
  double rate = 10;  // Hz: how often the fleet link is drained onto the bus
};

template <class V>
void visit(V& v, BridgeConfig& c) {
  v("rate", c.rate, "iterations per mission second (inbound latency is at most one period)",
    mission::Limits{0, 1000, true, false});
}

class BridgeApp : public app::App {
 public:
  /// `mission_digest`: mission::mission_digest of the vessel's mission, to check the shoreside's by.
  BridgeApp(const mission::VesselSpec& vessel, BridgeConfig config, std::string mission_digest = "");
  static const app::AppInfo& info();

  void iterate(double now) override;
  double rate_hz() const override { return config_.rate; }
  std::string kind() const override { return "bridge"; }
  void report(app::Report& out) const override;
  bool needs_fleet_link() const override { return true; }
  void set_fleet_link(app::FleetLink* link) override { link_ = link; }

 protected:
  void on_attach(app::Bus& bus) override;

 private:
  void forward(const std::string& channel, app::Lane lane, const uint8_t* data, int size);
  void check_mission(const std::vector<uint8_t>& text);

  BridgeConfig config_;
  app::FleetLink* link_ = nullptr;
  int64_t out_ = 0, in_ = 0;
  double last_inbound_ = -1;
  std::string mission_digest_;
  std::string shore_digest_;  // digest of the shoreside's MISSION text, once heard
};

}  // namespace forehand::vehicles
