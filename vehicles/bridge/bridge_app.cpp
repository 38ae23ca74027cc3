#include "vehicles/bridge/bridge_app.hpp"

#include <iostream>

#include "mission/mission_digest.hpp"
#include "mission/yaml_fields.hpp"

namespace forehand::vehicles {

BridgeApp::BridgeApp(const mission::VesselSpec& vessel, BridgeConfig config, std::string mission_digest)
    : App(vessel.name), config_(config), mission_digest_(std::move(mission_digest)) {}

void BridgeApp::check_mission(const std::vector<uint8_t>& text) {
  const std::string digest = mission::text_digest(std::string(text.begin(), text.end()));
  if (digest == shore_digest_) return;
  shore_digest_ = digest;
  if (!mission_digest_.empty() && digest != mission_digest_) {
    std::cerr << "forehand-bridge: WARNING: the shoreside in this mission's DDS partition runs another mission file (digest "
              << digest << ", this vessel's " << mission_digest_ << ")\n";
  }
}

void BridgeApp::forward(const std::string& channel, app::Lane lane, const uint8_t* data, int size) {
  if (!link_) return;
  app::Envelope e;
  e.origin = node();
  e.destination = "shoreside";
  e.channel = channel;
  e.lane = lane;
  e.payload.assign(data, data + size);
  link_->send(e);
  ++out_;
}

void BridgeApp::on_attach(app::Bus& bus) {
  bus.subscribe_raw("NODE_REPORT_LOCAL", [this](const uint8_t* d, int n) { forward("NODE_REPORT", app::Lane::reports, d, n); });
  bus.subscribe_raw("COMMAND_ACK", [this](const uint8_t* d, int n) { forward("COMMAND_ACK", app::Lane::commands, d, n); });
  bus.subscribe_raw("APPCAST", [this](const uint8_t* d, int n) { forward("APPCAST", app::Lane::reports, d, n); });
  // The helm's shapes go out only when they change, so none may be lost on the way: reliable.
  bus.subscribe_raw("VISUAL", [this](const uint8_t* d, int n) { forward("VISUAL", app::Lane::commands, d, n); });
}

void BridgeApp::iterate(double now) {
  if (!link_) return;
  for (const auto& e : link_->receive()) {
    // Only what a vessel may be told: other vessels' reports and commands. Anything else on the
    // link (a newer peer, a stray writer) is dropped rather than put on the vessel's bus.
    if (e.channel == "MISSION") {
      check_mission(e.payload);
      continue;
    }
    if (e.channel != "NODE_REPORT" && e.channel != "COMMAND") continue;
    bus().publish_raw(e.channel, e.payload);
    ++in_;
    last_inbound_ = now;
  }
}

void BridgeApp::report(app::Report& out) const {
  out.lines.push_back("to shoreside: " + std::to_string(out_) + "  from shoreside: " + std::to_string(in_));
  if (link_) out.lines.push_back(link_->describe());
  if (!link_) out.warnings.push_back("no fleet link");
  if (shore_digest_.empty()) {
    out.lines.push_back("shoreside mission: not heard yet");
  } else if (mission_digest_.empty() || shore_digest_ == mission_digest_) {
    out.lines.push_back("shoreside mission: this file (digest " + shore_digest_ + ")");
  } else {
    out.warnings.push_back("the shoreside runs another mission file with this id (digest " + shore_digest_ + ", this vessel's " +
                           mission_digest_ + "): its commands and relays may be meant for another fleet");
  }
}

const app::AppInfo& BridgeApp::info() {
  static const app::AppInfo i{
      "bridge",
      "pShare / uFldNodeBroker",
      "the vessel's link to the shoreside over Cyclone DDS",
      {{"NODE_REPORT_LOCAL", "fhmsg.node_report_t", "own node report, sent to the shoreside", "name=henry x=12 y=-40"},
       {"COMMAND_ACK", "fhmsg.command_ack_t", "acknowledgements, sent to the shoreside", "vessel=henry verb=DEPLOY"},
       {"APPCAST", "fhmsg.appcast_t", "every app's status, sent to the shoreside", "app=helm node=henry"},
       {"VISUAL", "fhmsg.visual_t", "the helm's shapes, sent to the shoreside (for viewers)", "source=density label=lane kind=polygon"}},
      {{"NODE_REPORT", "fhmsg.node_report_t", "other vessels' reports relayed by shoreside comms", "name=abe x=80 y=20"},
       {"COMMAND", "fhmsg.command_t", "commands from the shoreside", "target=all verb=DEPLOY"}},
      // (MISSION, the shoreside's mission text, is read off the fleet link and put on no bus.)
      [](std::ostream& os) {
        os << "vessels:\n  - name: henry\n    bridge:\n";
        mission::print_example(os, 6, BridgeConfig{});
      },
      [](const mission::Mission& m, const mission::VesselSpec& v) -> std::unique_ptr<app::App> {
        return std::make_unique<BridgeApp>(v, mission::read_checked_block(v.bridge, m.file, v.path + ".bridge", BridgeConfig{},
                                                                          [](const BridgeConfig&) {}, ""),
                                           mission::mission_digest(m));
      }};
  return i;
}

}  // namespace forehand::vehicles
