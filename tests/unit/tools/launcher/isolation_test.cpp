// The launch's isolation verdicts, on hand-built hearings: every case the issue found mixing
// missions (another id on a bus, another file with the same id in the partition, a second launch
// of a running group) is refused naming the bus or partition; an empty hearing, and the groups of
// this very mission running elsewhere (--only), are not.
#include "tools/launcher/isolation.hpp"

#include <gtest/gtest.h>

namespace forehand::tools {
namespace {

LaunchPlan plan(std::vector<std::string> starts = {"shoreside", "alder", "birch"}) {
  return {"two", "d1", std::move(starts), {"shoreside", "alder", "birch"}};
}

HeardBus bus_with(const std::string& community, std::set<HeardApp> apps,
                  std::map<std::string, int64_t> channels = {{"APPCAST", 3}, {"NAV", 40}}) {
  return {community, "udpm://239.255.76.67:7721?ttl=0", std::move(channels), std::move(apps), {}};
}

HeardBus quiet_bus(const std::string& community) { return bus_with(community, {}, {}); }

HeardPartition partition() { return {"DDS domain 0, partition 'two'", {}, {}, {}}; }

bool mentions(const std::vector<std::string>& lines, const std::string& part) {
  for (const auto& l : lines)
    if (l.find(part) != std::string::npos) return true;
  return false;
}

TEST(Isolation, NothingHeardMayStart) { EXPECT_TRUE(isolation_problems(plan(), {quiet_bus("alder")}, partition()).empty()); }

TEST(Isolation, ADeployOfThisMissionSentWhileItStartsIsNoReason) {
  // `forehand launch M & forehand deploy M`: the deploy resends COMMANDs naming this mission.
  HeardBus b = bus_with("shoreside", {}, {{"COMMAND", 15}, {"LCM_SELF_TEST", 1}});
  b.command_ids = {{"two", 15}};
  EXPECT_TRUE(isolation_problems(plan(), {b}, partition()).empty());
  b.command_ids = {{"other", 15}};  // another mission's CLI on these ports
  EXPECT_FALSE(isolation_problems(plan(), {b}, partition()).empty());
  b.command_ids = {{"two", 10}};    // five COMMANDs that did not decode: not ours for sure
  EXPECT_FALSE(isolation_problems(plan(), {b}, partition()).empty());
}

TEST(Isolation, LcmsSelfTestOfAnotherProcessOpeningTheBusIsNoReason) {
  // `forehand status` polling the bus, or a second launch's own check, opens it: LCM self-tests.
  EXPECT_TRUE(isolation_problems(plan(), {bus_with("alder", {}, {{"LCM_SELF_TEST", 4}})}, partition()).empty());
  EXPECT_FALSE(isolation_problems(plan(), {bus_with("alder", {}, {{"LCM_SELF_TEST", 4}, {"NAV", 1}})}, partition()).empty());
}

TEST(Isolation, AnotherMissionIdOnABusIsRefusedNamingBusAndMission) {
  const auto p = isolation_problems(plan(), {bus_with("alder", {{"alder", "sim", "other", "d9", "h:7"}})}, partition());
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(mentions(p, "LCM bus of alder (udpm://239.255.76.67:7721?ttl=0) already carries mission 'other'")) << p[0];
  EXPECT_TRUE(mentions(p, "alder/sim from h:7"));
  EXPECT_TRUE(mentions(p, "forehand stop other"));
}

TEST(Isolation, ThisMissionAlreadyOnItsBusIsRefused) {
  const auto p = isolation_problems(plan(), {bus_with("shoreside", {{"shoreside", "comms", "two", "d1", "h:3"}})}, partition());
  EXPECT_TRUE(mentions(p, "already carries this mission")) << (p.empty() ? "" : p[0]);
}

TEST(Isolation, AnotherFileWithTheSameIdOnABusIsRefused) {
  const auto p = isolation_problems(plan(), {bus_with("alder", {{"alder", "sim", "two", "d2", "h:3"}})}, partition());
  EXPECT_TRUE(mentions(p, "another mission file with the id 'two'")) << (p.empty() ? "" : p[0]);
}

TEST(Isolation, TrafficNotFromForehandIsRefusedWithItsChannels) {
  const auto p = isolation_problems(plan(), {bus_with("birch", {}, {{"POSE", 12}})}, partition());
  EXPECT_TRUE(mentions(p, "traffic not from Forehand apps (12 message(s) on POSE)")) << (p.empty() ? "" : p[0]);
}

TEST(Isolation, AnotherFileInThePartitionIsRefused) {
  HeardPartition part = partition();
  part.origins = {"shoreside", "alder"};
  part.shoreside_digests = {"d2"};
  const auto p = isolation_problems(plan({"birch"}), {}, part);
  EXPECT_TRUE(mentions(p, "DDS domain 0, partition 'two' already carries another mission file with the id 'two' (digest d2, this file d1)"));
}

TEST(Isolation, ASecondLaunchOfARunningGroupIsRefused) {
  HeardPartition part = partition();
  part.origins = {"alder"};
  part.apps = {{"alder", "sim", "two", "d1", "h:5"}};
  const auto p = isolation_problems(plan(), {}, part);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(mentions(p, "vessel alder of this mission id is already running (alder/sim from h:5)")) << p[0];
}

TEST(Isolation, AVesselTheMissionDoesNotHaveMeansAnotherMissionWithThisId) {
  HeardPartition part = partition();
  part.origins = {"oak"};
  const auto p = isolation_problems(plan(), {}, part);
  EXPECT_TRUE(mentions(p, "carries vessel 'oak', which this mission does not have")) << (p.empty() ? "" : p[0]);
}

TEST(Isolation, GroupsOfThisMissionRunningElsewhereAreFine) {
  // --only birch, with the shoreside and alder of the same file running on other machines.
  HeardPartition part = partition();
  part.origins = {"shoreside", "alder"};
  part.apps = {{"alder", "sim", "two", "d1", "other-host:5"}};
  part.shoreside_digests = {"d1"};
  EXPECT_TRUE(isolation_problems(plan({"birch"}), {quiet_bus("birch")}, part).empty());
}

}  // namespace
}  // namespace forehand::tools
