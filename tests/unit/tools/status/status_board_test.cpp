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

}  // namespace
}  // namespace forehand::tools
