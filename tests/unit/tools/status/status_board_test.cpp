// forehand status against the mission: expected apps from the process groups, an app never heard
// or silent past the limit is a warning, strays are named, and a silent helm makes the mode stale.
#include "tools/status/status_board.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "clock/clock.hpp"

namespace forehand::tools {
namespace {

const char* kMission = R"(name: st
vessels:
  - name: alder
    port: 7701
    start: {x: 0, y: 0, heading: 0}
  - name: birch
    port: 7702
    apps: [sim, pid, helm, bridge]
    start: {x: 50, y: 0, heading: 0}
)";

fhmsg::appcast_t cast(const std::string& node, const std::string& app, double t) {
  fhmsg::appcast_t a{};
  a.utime = clock::to_utime(t);
  a.node = node;
  a.app = app;
  return a;
}

bool has(const std::vector<std::string>& lines, const std::string& part) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(part) != std::string::npos; });
}

TEST(StatusBoard, ExpectedAppsAreTheProcessGroups) {
  const auto m = mission::parse_mission(kMission, "st.yaml");
  std::vector<std::string> keys;
  for (const auto& e : expected_apps(m)) keys.push_back(e.key());
  // The shoreside group, alder's five apps, birch's four (its apps: list has no density).
  EXPECT_NE(std::find(keys.begin(), keys.end(), "shoreside/collisions"), keys.end());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "alder/density"), keys.end());
  EXPECT_EQ(std::find(keys.begin(), keys.end(), "birch/density"), keys.end());
  EXPECT_EQ(std::count_if(keys.begin(), keys.end(), [](const std::string& k) { return k.rfind("alder/", 0) == 0; }), 5);
  EXPECT_EQ(std::count_if(keys.begin(), keys.end(), [](const std::string& k) { return k.rfind("birch/", 0) == 0; }), 4);
}

TEST(StatusBoard, DeadSilentAndStrayAppsAreWarnings) {
  const auto m = mission::parse_mission(kMission, "st.yaml");
  const auto expected = expected_apps(m);
  StatusBoard b;
  for (const auto& e : expected) {
    if (e.key() != "birch/helm") b.add(cast(e.node, e.kind, 100));  // birch's helm never heard
  }
  b.add(cast("alder", "helm", 80));       // alder's helm last heard 20 s ago
  b.add(cast("zed", "sim", 100));         // a vessel of some other mission
  const MissionHealth h = mission_health(b, expected, 5);
  const auto w = h.warnings();
  EXPECT_TRUE(has(w, "birch/helm: no APPCAST heard")) << w.size();
  EXPECT_TRUE(has(w, "alder/helm: silent for 20.0 s of mission time")) << w.size();
  EXPECT_TRUE(has(w, "zed/sim: heard, but the mission runs no such app"));
  EXPECT_EQ(w.size(), 3u);
  EXPECT_TRUE(h.helm_stale("alder"));
  EXPECT_TRUE(h.helm_stale("birch"));
}

TEST(StatusBoard, EverythingFreshIsQuiet) {
  const auto m = mission::parse_mission(kMission, "st.yaml");
  const auto expected = expected_apps(m);
  StatusBoard b;
  for (const auto& e : expected) b.add(cast(e.node, e.kind, 100));
  b.add(cast("alder", "helm", 96));  // 4 s old: within the 5 s limit
  const MissionHealth h = mission_health(b, expected, 5);
  EXPECT_TRUE(h.warnings().empty());
  EXPECT_FALSE(h.helm_stale("alder"));
}

TEST(StatusBoard, ByDefaultEachAppIsJudgedByItsOwnPeriod) {
  // At warp 10 APPCASTs come every 10 mission s: 20 s of silence is two periods, not a death;
  // 60 s is six. An APPCAST without a period (an older build) counts as 1 s.
  const auto m = mission::parse_mission(kMission, "st.yaml");
  const auto expected = expected_apps(m);
  StatusBoard b;
  for (const auto& e : expected) {
    fhmsg::appcast_t a = cast(e.node, e.kind, 100);
    a.period = 10;
    b.add(a);
  }
  fhmsg::appcast_t helm = cast("alder", "helm", 80);
  helm.period = 10;
  b.add(helm);
  EXPECT_TRUE(mission_health(b, expected, 0).warnings().empty());
  helm.utime = clock::to_utime(40);
  b.apps["alder/helm"] = helm;
  EXPECT_TRUE(has(mission_health(b, expected, 0).warnings(), "alder/helm: silent for 60.0 s"));
  EXPECT_TRUE(mission_health(b, expected, 100).warnings().empty());  // an explicit --stale wins
  b.apps["alder/helm"].period = 0;
  b.apps["alder/helm"].utime = clock::to_utime(94);
  EXPECT_TRUE(has(mission_health(b, expected, 0).warnings(), "alder/helm: silent for 6.0 s"));
}

fhmsg::appcast_t from(const std::string& node, const std::string& app, double t, const std::string& source,
                      const std::string& id = "st", const std::string& digest = "d1") {
  fhmsg::appcast_t a = cast(node, app, t);
  a.source = source;
  a.mission_id = id;
  a.mission_digest = digest;
  return a;
}

TEST(StatusBoard, AppcastsOfAnotherMissionOrFileAreWarnings) {
  const auto m = mission::parse_mission(kMission, "st.yaml");
  const auto expected = expected_apps(m);
  StatusBoard b;
  for (const auto& e : expected) b.add(from(e.node, e.kind, 100, "h:1"));
  b.add(from("alder", "sim", 100, "h:1", "other"));        // another mission id on this bus
  b.add(from("birch", "sim", 100, "h:1", "st", "d2"));     // the same id, another file
  b.add(from("birch", "helm", 100, "h:1", "", ""));       // an older build: says nothing
  const auto w = mission_health(b, expected, 5, {"st", "d1"}).warnings();
  EXPECT_TRUE(has(w, "alder/sim: APPCAST of mission 'other', not 'st'"));
  EXPECT_TRUE(has(w, "birch/sim: runs another mission file with the id 'st' (digest d2, this file d1)"));
  EXPECT_EQ(w.size(), 2u);
  // Without an identity to check against, nothing is judged.
  EXPECT_TRUE(mission_health(b, expected, 5).warnings().empty());
}

TEST(StatusBoard, TwoSendersOfOneAppAtOnceAreAWarningARestartIsNot) {
  const auto m = mission::parse_mission(kMission, "st.yaml");
  const auto expected = expected_apps(m);
  StatusBoard b;
  for (double t = 0; t <= 10; t += 1) {
    for (const auto& e : expected) b.add(from(e.node, e.kind, t, "h:" + e.key()), t);
  }
  // alder's helm restarted at 11 s: a new pid after the old one went quiet.
  for (double t = 11; t <= 14; t += 1) b.add(from("alder", "helm", t, "h:new-helm"), t);
  EXPECT_TRUE(mission_health(b, expected, 5, {"st", "d1"}).conflicts.empty());
  // Another launch's birch starts sending beside ours.
  for (double t = 11; t <= 14; t += 1) {
    b.add(from("birch", "sim", t, "h:birch/sim"), t);
    b.add(from("birch", "sim", t + 0.5, "h:second-birch"), t + 0.5);
  }
  const auto h = mission_health(b, expected, 5, {"st", "d1"});
  ASSERT_EQ(h.conflicts.size(), 1u);
  EXPECT_EQ(h.conflicts[0].key, "birch/sim");
  EXPECT_EQ(h.conflicts[0].sources, (std::vector<std::string>{"h:birch/sim", "h:second-birch"}));
  EXPECT_TRUE(has(h.warnings(), "birch/sim: 2 senders at once (h:birch/sim, h:second-birch)"));
}

}  // namespace
}  // namespace forehand::tools
