// The relay path on the shoreside, alone on MockBuses: the comms app sends each report once,
// naming every vessel that gets it, and the shore bridge delivers it to exactly those vessels.
#include <fhmsg/node_report_t.hpp>
#include <fhmsg/relayed_report_t.hpp>
#include <gtest/gtest.h>

#include "clock/clock.hpp"
#include "mission/mission.hpp"
#include "shoreside/bridge/shore_bridge_app.hpp"
#include "shoreside/comms/comms_app.hpp"
#include "unit/support/mock_bus.hpp"
#include "unit/support/node_report.hpp"

namespace forehand::shoreside {
namespace {

// Keeps what the bridge sends; delivers nothing.
class RecordingLink : public app::FleetLink {
 public:
  void send(const app::Envelope& e) override { sent.push_back(e); }
  std::vector<app::Envelope> receive() override { return {}; }
  std::string describe() const override { return "recording"; }
  std::vector<app::Envelope> sent;
};

// abe at 0, ben 60 m east, cal 150 m east, dan 1 km away: with comms_range 100, abe reaches ben,
// ben reaches abe and cal, cal reaches ben, dan reaches nobody.
std::vector<fhmsg::relayed_report_t> relays_of_one_round() {
  CommsConfig c;
  c.params.comms_range = 100;
  c.params.critical_range = 0;
  CommsApp comms(c);
  test_support::MockBus bus("shoreside");
  comms.attach(bus);
  bus.set_time(1);
  using test_support::node_report;
  for (const auto& r : {node_report("abe", 1, 0, 0), node_report("ben", 1, 60, 0), node_report("cal", 1, 150, 0), node_report("dan", 1, 0, 1000)}) {
    EXPECT_TRUE(bus.inject("NODE_REPORT", r));
  }
  comms.iterate(1);
  return bus.sent_on<fhmsg::relayed_report_t>("NODE_REPORT_RELAY");
}

TEST(RelayOnMockBus, CommsSendsEachReportOnceWithAllItsReceivers) {
  const auto relays = relays_of_one_round();
  ASSERT_EQ(relays.size(), 3u);  // dan's report reaches nobody: no message at all
  EXPECT_EQ(relays[0].report.name, "abe");
  EXPECT_EQ(relays[0].to, std::vector<std::string>({"ben"}));
  EXPECT_EQ(relays[1].report.name, "ben");
  EXPECT_EQ(relays[1].to, std::vector<std::string>({"abe", "cal"}));
  EXPECT_EQ(relays[1].num_to, 2);
  EXPECT_EQ(relays[1].report.x, 60);
  EXPECT_EQ(relays[2].report.name, "cal");
  EXPECT_EQ(relays[2].to, std::vector<std::string>({"ben"}));
  for (const auto& r : relays) EXPECT_EQ(r.utime, 1'000'000);
}

TEST(RelayOnMockBus, ShoreBridgeDeliversTheReportToEachNamedVesselUnchanged) {
  const auto relays = relays_of_one_round();
  ShoreBridgeApp bridge(mission::parse_mission("name: relay\nvessels: [{name: abe, port: 9101}]\n", "relay.yaml"), {});
  RecordingLink link;
  bridge.set_fleet_link(&link);
  test_support::MockBus bus("shoreside");
  bridge.attach(bus);
  for (const auto& r : relays) ASSERT_TRUE(bus.inject("NODE_REPORT_RELAY", r));
  std::vector<std::pair<std::string, std::string>> delivered;  // (to, report's vessel)
  for (const auto& e : link.sent) {
    ASSERT_EQ(e.channel, "NODE_REPORT");
    EXPECT_EQ(e.lane, app::Lane::reports);
    fhmsg::node_report_t r;
    ASSERT_EQ(r.decode(e.payload.data(), 0, static_cast<int>(e.payload.size())), static_cast<int>(e.payload.size()));
    delivered.emplace_back(e.destination, r.name);
  }
  const std::vector<std::pair<std::string, std::string>> expected{{"ben", "abe"}, {"abe", "ben"}, {"cal", "ben"}, {"ben", "cal"}};
  EXPECT_EQ(delivered, expected);
}

}  // namespace
}  // namespace forehand::shoreside
