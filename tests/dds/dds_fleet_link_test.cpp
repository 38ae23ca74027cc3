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

// Sends `e` from `from` until `to` has received `want` envelopes, then waits for stragglers, so
// that what other readers took (DdsLinkCounts::taken) is final.
void deliver(DdsFleetLink& from, DdsFleetLink& to, const app::Envelope& e, size_t want) {
  ASSERT_GE(exchange(from, to, e, want).size(), want);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
}

// At the DDS level, not only after the defensive for_me check: a reader takes no sample addressed
// to another node (partitions per destination), in either direction.
TEST(DdsFleetLink, AReaderTakesNothingAddressedToAnotherNode) {
  const std::string m = unique_mission("take");
  DdsFleetLink shore(opts(m, "shoreside"));
  DdsFleetLink abe(opts(m, "abe"));
  DdsFleetLink ben(opts(m, "ben"));
  deliver(shore, ben, envelope("shoreside", "ben", app::Lane::reports, 4), 20);
  deliver(shore, ben, envelope("shoreside", "ben", app::Lane::commands, 5), 20);
  deliver(ben, shore, envelope("ben", "shoreside", app::Lane::reports, 6), 20);
  EXPECT_EQ(abe.counts().taken, 0) << "abe's reader took envelopes meant for ben or the shoreside";
  EXPECT_TRUE(abe.receive().empty());
  EXPECT_EQ(ben.counts().taken, ben.counts().received) << "ben took envelopes meant for the shoreside";
  EXPECT_EQ(ben.counts().misaddressed, 0);
  EXPECT_EQ(shore.counts().misaddressed, 0);
  EXPECT_GE(shore.counts().received, 20);
}

TEST(DdsFleetLink, ABroadcastReachesEveryNode) {
  const std::string m = unique_mission("bcast");
  DdsFleetLink shore(opts(m, "shoreside"));
  DdsFleetLink abe(opts(m, "abe"));
  DdsFleetLink ben(opts(m, "ben"));
  // Both readers must be matched before the count: wait until each has one, then send 10 more,
  // told apart from the first ones by their payload.
  ASSERT_FALSE(exchange(shore, abe, envelope("shoreside", "all", app::Lane::commands, 1)).empty());
  ASSERT_FALSE(exchange(shore, ben, envelope("shoreside", "all", app::Lane::commands, 1)).empty());
  for (int i = 0; i < 10; ++i) shore.send(envelope("shoreside", "all", app::Lane::commands, 2));  // reliable
  int at_abe = 0, at_ben = 0;
  const auto count = [](DdsFleetLink& link, int& n) {
    for (const auto& e : link.receive()) n += e.payload[0] == 2 ? 1 : 0;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while ((at_abe < 10 || at_ben < 10) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    count(abe, at_abe);
    count(ben, at_ben);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  count(abe, at_abe);
  count(ben, at_ben);
  EXPECT_EQ(at_abe, 10);
  EXPECT_EQ(at_ben, 10);
}

TEST(DdsFleetLink, TwoMissionsOnOneDomainStayApartAtTheDdsLevel) {
  const std::string m1 = unique_mission("apart1"), m2 = unique_mission("apart2");
  DdsFleetLink shore1(opts(m1, "shoreside"));
  DdsFleetLink abe1(opts(m1, "abe"));
  DdsFleetLink shore2(opts(m2, "shoreside"));
  DdsFleetLink abe2(opts(m2, "abe"));  // the same vessel name in the other mission
  DdsOptions mo = opts(m2, "monitor");
  mo.monitor = true;
  DdsFleetLink monitor2(mo);
  deliver(shore1, abe1, envelope("shoreside", "abe", app::Lane::commands, 1), 10);
  deliver(shore1, abe1, envelope("shoreside", "all", app::Lane::commands, 2), 10);
  deliver(abe1, shore1, envelope("abe", "shoreside", app::Lane::reports, 3), 10);
  EXPECT_EQ(abe2.counts().taken, 0);
  EXPECT_EQ(shore2.counts().taken, 0);
  EXPECT_EQ(monitor2.counts().taken, 0) << "the monitor of mission 2 heard mission 1";
}

TEST(DdsFleetLink, TheMonitorHearsEveryDestinationOfItsMission) {
  const std::string m = unique_mission("mon");
  DdsFleetLink shore(opts(m, "shoreside"));
  DdsFleetLink abe(opts(m, "abe"));
  DdsOptions mo = opts(m, "monitor");
  mo.monitor = true;
  DdsFleetLink monitor(mo);
  const auto to_abe = exchange(shore, monitor, envelope("shoreside", "abe", app::Lane::commands, 1));
  ASSERT_FALSE(to_abe.empty());
  EXPECT_EQ(to_abe[0].destination, "abe");
  const auto to_shore = exchange(abe, monitor, envelope("abe", "shoreside", app::Lane::reports, 2));
  ASSERT_FALSE(to_shore.empty());
  EXPECT_EQ(to_shore[0].origin, "abe");
}

// The defensive check behind the partitions: a second link of one node name (a vessel launched
// twice) takes the other's broadcasts, and they are counted as misaddressed, not delivered.
TEST(DdsFleetLink, WhatReachesTheWrongNodeIsCountedAndDropped) {
  const std::string m = unique_mission("mis");
  DdsFleetLink shore(opts(m, "shoreside"));
  DdsFleetLink abe(opts(m, "abe"));
  DdsFleetLink twin(opts(m, "abe"));
  deliver(abe, shore, envelope("abe", "shoreside", app::Lane::reports, 1), 1);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (twin.counts().misaddressed == 0 && std::chrono::steady_clock::now() < deadline) {
    abe.send(envelope("abe", "all", app::Lane::commands, 2));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_GT(twin.counts().misaddressed, 0);
  EXPECT_TRUE(twin.receive().empty());
  EXPECT_NE(twin.describe().find("misaddressed"), std::string::npos) << twin.describe();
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
