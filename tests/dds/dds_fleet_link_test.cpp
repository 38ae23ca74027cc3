// Real Cyclone DDS on loopback: envelopes cross between participants, stay inside their
// mission's partition, and are addressed by destination.
#include "dds/dds_fleet_link.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <thread>

namespace forehand::dds {
namespace {

std::string unique_mission(const std::string& tag) { return tag + "-" + std::to_string(getpid()); }

DdsOptions opts(const std::string& mission, const std::string& node) {
  DdsOptions o;
  o.mission_id = mission;
  o.node = node;
  return o;
}

app::Envelope envelope(const std::string& from, const std::string& to, app::Lane lane, uint8_t byte) {
  app::Envelope e;
  e.origin = from;
  e.destination = to;
  e.channel = "NODE_REPORT";
  e.lane = lane;
  e.payload = {byte, 0, 255, byte};
  return e;
}

// Sends until `link` has received `want` envelopes or 5 s pass (discovery takes a few ms).
std::vector<app::Envelope> exchange(DdsFleetLink& from, DdsFleetLink& to, const app::Envelope& e, size_t want = 1) {
  std::vector<app::Envelope> got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (got.size() < want && std::chrono::steady_clock::now() < deadline) {
    from.send(e);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (auto& r : to.receive()) got.push_back(r);
  }
  return got;
}

TEST(DdsConfig, LoopbackOnlyWithoutPeersAndTheGivenInterfaceWithThem) {
  const std::string local = localhost_config();
  EXPECT_NE(local.find("<NetworkInterface name=\"lo\"/>"), std::string::npos) << local;
  EXPECT_NE(local.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos) << local;
  const std::string auto_iface = localhost_config({"10.0.0.2", "10.0.0.3"});
  EXPECT_NE(auto_iface.find("<NetworkInterface autodetermine=\"true\"/>"), std::string::npos) << auto_iface;
  EXPECT_NE(auto_iface.find("<Peer Address=\"10.0.0.2\"/><Peer Address=\"10.0.0.3\"/>"), std::string::npos) << auto_iface;
  EXPECT_NE(localhost_config({"10.0.0.2"}, "eth1").find("<NetworkInterface name=\"eth1\"/>"), std::string::npos);
  EXPECT_NE(localhost_config({"10.0.0.2"}, "10.0.0.1").find("<NetworkInterface address=\"10.0.0.1\"/>"), std::string::npos);
  EXPECT_NE(localhost_config({}, "eth1").find("<NetworkInterface name=\"lo\"/>"), std::string::npos);  // no peers: lo whatever
}

TEST(DdsFleetLink, EnvelopeCrossesBetweenParticipantsUnchanged) {
  const std::string m = unique_mission("cross");
  DdsFleetLink vessel(opts(m, "henry"));
  DdsFleetLink shore(opts(m, "shoreside"));
  const auto got = exchange(vessel, shore, envelope("henry", "shoreside", app::Lane::reports, 7));
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got[0].origin, "henry");
  EXPECT_EQ(got[0].channel, "NODE_REPORT");
  EXPECT_EQ(got[0].payload, (std::vector<uint8_t>{7, 0, 255, 7}));
  EXPECT_EQ(got[0].lane, app::Lane::reports);
  EXPECT_TRUE(vessel.receive().empty()) << "a link must not hear itself";
}

TEST(DdsFleetLink, OnlyTheAddressedVesselReceives) {
  const std::string m = unique_mission("addr");
  DdsFleetLink shore(opts(m, "shoreside"));
  DdsFleetLink abe(opts(m, "abe"));
  DdsFleetLink ben(opts(m, "ben"));
  const auto got = exchange(shore, abe, envelope("shoreside", "abe", app::Lane::commands, 1));
  ASSERT_FALSE(got.empty());
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_TRUE(ben.receive().empty());
  const auto all = exchange(shore, ben, envelope("shoreside", "all", app::Lane::commands, 2));
  EXPECT_FALSE(all.empty());
}

TEST(DdsFleetLink, TwoMissionsNeverMix) {
  const std::string m1 = unique_mission("one"), m2 = unique_mission("two");
  DdsFleetLink a(opts(m1, "henry"));
  DdsFleetLink shore1(opts(m1, "shoreside"));
  DdsFleetLink shore2(opts(m2, "shoreside"));
  const auto got = exchange(a, shore1, envelope("henry", "shoreside", app::Lane::reports, 3));
  ASSERT_FALSE(got.empty());
  EXPECT_TRUE(shore2.receive().empty());
}

TEST(DdsFleetLink, LateJoinerGetsMissionInformation) {
  const std::string m = unique_mission("late");
  DdsFleetLink shore(opts(m, "shoreside"));
  shore.send(envelope("shoreside", "all", app::Lane::mission, 9));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  DdsFleetLink late(opts(m, "henry"));  // joins after the write
  std::vector<app::Envelope> got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (got.empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    got = late.receive();
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].lane, app::Lane::mission);
}

}  // namespace
}  // namespace forehand::dds
