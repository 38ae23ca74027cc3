// The vessel bridge reads the shoreside's MISSION off the fleet link: the same mission file is a
// status line, another file with the same id a warning.
#include "vehicles/bridge/bridge_app.hpp"

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <algorithm>

#include "app/lcm_bus.hpp"
#include "mission/mission_digest.hpp"

namespace forehand::vehicles {
namespace {

struct FakeLink : app::FleetLink {
  std::vector<app::Envelope> inbox;
  void send(const app::Envelope&) override {}
  std::vector<app::Envelope> receive() override { return std::exchange(inbox, {}); }
  std::string describe() const override { return "fake"; }
};

app::Envelope mission_envelope(const std::string& text) {
  return {"shoreside", "all", "MISSION", std::vector<uint8_t>(text.begin(), text.end()), app::Lane::mission};
}

bool has(const std::vector<std::string>& lines, const std::string& part) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(part) != std::string::npos; });
}

TEST(BridgeMissionCheck, SameFileIsALineAnotherFileAWarning) {
  const std::string ours = "name: m\nid: m\n", theirs = "name: m\nid: m\nshoreside_port: 7800\n";
  mission::VesselSpec v;
  v.name = "alder";
  BridgeApp bridge(v, BridgeConfig{}, mission::text_digest(ours));
  FakeLink link;
  bridge.set_fleet_link(&link);
  lcm::LCM lcm("memq://");
  app::LcmBus bus(lcm, "alder");
  bridge.attach(bus);

  app::Report before;
  bridge.report(before);
  EXPECT_TRUE(has(before.lines, "shoreside mission: not heard yet"));

  link.inbox.push_back(mission_envelope(ours));
  bridge.iterate(1);
  app::Report same;
  bridge.report(same);
  EXPECT_TRUE(has(same.lines, "shoreside mission: this file (digest " + mission::text_digest(ours) + ")"));
  EXPECT_TRUE(same.warnings.empty());

  link.inbox.push_back(mission_envelope(theirs));
  bridge.iterate(2);
  app::Report other;
  bridge.report(other);
  EXPECT_TRUE(has(other.warnings, "the shoreside runs another mission file with this id (digest " + mission::text_digest(theirs)));
}

}  // namespace
}  // namespace forehand::vehicles
