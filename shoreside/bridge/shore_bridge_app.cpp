#include "shoreside/bridge/shore_bridge_app.hpp"

#include <fhmsg/command_t.hpp>
#include <fhmsg/relayed_report_t.hpp>

#include "mission/mission_digest.hpp"
#include "mission/yaml_fields.hpp"

namespace forehand::shoreside {

namespace {
template <class T>
std::vector<uint8_t> encode(const T& msg) {
  std::vector<uint8_t> out(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(out.data(), 0, static_cast<int>(out.size()));
  return out;
}
}  // namespace

ShoreBridgeApp::ShoreBridgeApp(const mission::Mission& m, ShoreBridgeConfig config)
    : App("shoreside"), config_(config), mission_id_(m.id), mission_text_(mission::mission_text(m)) {}

void ShoreBridgeApp::send(const std::string& to, const std::string& channel, app::Lane lane, std::vector<uint8_t> payload) {
  if (!link_) return;
  app::Envelope e;
  e.origin = "shoreside";
  e.destination = to;
  e.channel = channel;
  e.lane = lane;
  e.payload = std::move(payload);
  link_->send(e);
  ++out_;
}

void ShoreBridgeApp::relay(const fhmsg::relayed_report_t& r) {
  if (!link_ || r.to.empty()) return;
  // One encoding and one envelope for all of the report's destinations: only the address changes
  // between the writes (each to that vessel's partition), so the bytes are neither re-encoded nor
  // copied per vessel.
  app::Envelope e;
  e.origin = "shoreside";
  e.channel = "NODE_REPORT";
  e.lane = app::Lane::reports;
  e.payload = encode(r.report);
  for (const auto& to : r.to) {
    e.destination = to;
    link_->send(e);
    ++out_;
  }
}

void ShoreBridgeApp::on_attach(app::Bus& bus) {
  bus.subscribe<fhmsg::command_t>("COMMAND", [this](const fhmsg::command_t& c) {
    send(c.target.empty() ? "all" : c.target, "COMMAND", app::Lane::commands, encode(c));
  });
  bus.subscribe<fhmsg::relayed_report_t>("NODE_REPORT_RELAY", [this](const fhmsg::relayed_report_t& r) { relay(r); });
}

void ShoreBridgeApp::iterate(double) {
  if (!link_) return;
  if (!announced_) {
    // Mission information for late joiners (transient-local): the mission as the shoreside runs it.
    send("all", "MISSION", app::Lane::mission, std::vector<uint8_t>(mission_text_.begin(), mission_text_.end()));
    announced_ = true;
  }
  for (const auto& e : link_->receive()) {
    if (e.channel != "NODE_REPORT" && e.channel != "COMMAND_ACK" && e.channel != "APPCAST" && e.channel != "VISUAL") continue;
    bus().publish_raw(e.channel, e.payload);
    ++from_vessel_[e.origin];
  }
}

void ShoreBridgeApp::report(app::Report& out) const {
  out.lines.push_back("mission id " + mission_id_ + ", " + std::to_string(out_) + " sent to vessels");
  for (const auto& [v, n] : from_vessel_) out.lines.push_back("  from " + v + ": " + std::to_string(n));
  if (link_) out.lines.push_back(link_->describe());
  if (!link_) out.warnings.push_back("no fleet link");
}

const app::AppInfo& ShoreBridgeApp::info() {
  static const app::AppInfo i{
      "shore-bridge",
      "pShare / uFldShoreBroker",
      "the shoreside's link to every vessel over Cyclone DDS",
      {{"COMMAND", "fhmsg.command_t", "commands from the CLI, sent to their target", "target=all verb=DEPLOY"},
       {"NODE_REPORT_RELAY", "fhmsg.relayed_report_t", "comms' relay decisions: a report and the vessels it goes to", "to=[abe,cal] report.name=ben"}},
      {{"NODE_REPORT", "fhmsg.node_report_t", "every vessel's node report", "name=abe x=80 y=20"},
       {"COMMAND_ACK", "fhmsg.command_ack_t", "vessels' acknowledgements", "vessel=abe verb=DEPLOY accepted=true"},
       {"APPCAST", "fhmsg.appcast_t", "every vessel app's status", "app=helm node=abe"},
       {"VISUAL", "fhmsg.visual_t", "every vessel helm's shapes (for the viewer)", "vessel=nelson label=lane kind=polygon"}},
      [](std::ostream& os) {
        os << "shoreside:\n  bridge:\n";
        mission::print_example(os, 4, ShoreBridgeConfig{});
      },
      [](const mission::Mission& m, const mission::VesselSpec&) -> std::unique_ptr<app::App> {
        const YAML::Node block = mission::shoreside_block(m, "bridge");
        ShoreBridgeConfig c;
        mission::read_block(block, m.file, "shoreside.bridge", c);
        return std::make_unique<ShoreBridgeApp>(m, c);
      },
      true};
  return i;
}

}  // namespace forehand::shoreside
