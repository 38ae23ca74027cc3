// The mission script (uTimerScript): entries read and checked, and a staged scenario run on the
// in-process host with every app of the mission.
#include "shoreside/script/script_app.hpp"

#include <fhmsg/command_t.hpp>
#include <fhmsg/helm_state_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <gtest/gtest.h>

#include "host/inprocess_host.hpp"
#include "mission/config_error.hpp"
#include "mission/mission.hpp"
#include "tools/launcher/run_inprocess.hpp"
#include "unit/support/bus_watch.hpp"

namespace forehand::shoreside {
namespace {

const char* const kBase = R"(name: staged
id: staged
vessels:
  - name: henry
    port: 7601
    start: {x: 0, y: -20, heading: 180, speed: 0}
    helm:
      behaviors:
        - {type: waypoint, name: survey, mode: SURVEYING, points: [[0, -300]], speed: 2}
        - {type: return, name: home, mode: RETURNING, speed: 2}
        - {type: station_keep, name: station, mode: STATION-KEEPING}
)";

mission::Mission with_script(const std::string& script) { return mission::parse_mission(std::string(kBase) + script, "staged.yaml"); }

std::string error_of(const std::string& script) {
  try {
    read_script(with_script(script));
  } catch (const mission::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScriptEntries, AreReadWithTheirTimesAndConditions) {
  const auto entries = read_script(with_script(
      "script:\n  - {at: 2, vessel: all, command: DEPLOY}\n  - {after: henry=ACTIVE:RETURNING, delay: 20, vessel: henry, command: STATION}\n"));
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_DOUBLE_EQ(entries[0].at, 2);
  EXPECT_EQ(entries[0].vessel, "all");
  EXPECT_EQ(entries[1].after_vessel, "henry");
  EXPECT_EQ(entries[1].after_mode, "ACTIVE:RETURNING");
  EXPECT_DOUBLE_EQ(entries[1].delay, 20);
  EXPECT_TRUE(read_script(mission::parse_mission(kBase, "staged.yaml")).empty());
}

TEST(ScriptEntries, BadEntriesNameTheKeyAndWhatIsAllowed) {
  EXPECT_NE(error_of("script:\n  - {at: 2, after: henry=X, command: DEPLOY}\n").find("script[0]: give exactly one of 'at' and 'after'"),
            std::string::npos);
  EXPECT_NE(error_of("script:\n  - {command: DEPLOY}\n").find("exactly one of 'at' and 'after'"), std::string::npos);
  EXPECT_NE(error_of("script:\n  - {at: 2, vessel: zed, command: DEPLOY}\n").find("script[0].vessel: no vessel named 'zed'; allowed: all, henry"),
            std::string::npos);
  EXPECT_NE(error_of("script:\n  - {at: 2, command: LAUNCH}\n").find("script[0].command"), std::string::npos);
  EXPECT_NE(error_of("script:\n  - {after: henry, command: RETURN}\n").find("'henry' is not VESSEL=MODE"), std::string::npos);
  EXPECT_NE(error_of("script:\n  - {after: bob=ACTIVE:RETURNING, command: RETURN}\n").find("no vessel named 'bob'"), std::string::npos);
  EXPECT_NE(error_of("script:\n  - {at: 2, command: DEPLOY, when: now}\n").find("script[0].when: unknown key"), std::string::npos);
  EXPECT_NE(error_of("script: {at: 2}\n").find("expected a list of entries"), std::string::npos);
  EXPECT_NE(error_of("script:\n  - {at: 2, command: POKE}\n").find("script[0].args: POKE needs args"), std::string::npos);
  EXPECT_NE(error_of("script:\n  - {at: 2, command: DEPLOY, args: [x=1]}\n").find("script[0].args: DEPLOY takes no args"), std::string::npos);
  EXPECT_NE(error_of("script:\n  - {at: 2, command: RESET, args: x=1}\n").find("script[0].args: expected a list of strings"), std::string::npos);
}

struct Navs {
  std::vector<fhmsg::nav_t> all;
  void on(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::nav_t* m) { all.push_back(*m); }
  fhmsg::nav_t at(double t) const {
    fhmsg::nav_t last{};
    for (const auto& n : all)
      if (static_cast<double>(n.utime) * 1e-6 <= t) last = n;
    return last;
  }
};

TEST(ScriptApp, AHeadingStepAndAResetAreOneMissionFile) {
  // The MOOS textbook heading step: hold 90, poke 180 at t = 40; then USM_RESET at t = 100.
  const mission::Mission m = mission::parse_mission(R"(name: step
id: step
vessels:
  - name: henry
    port: 7601
    start: {x: 0, y: 0, heading: 90, speed: 0}
    helm:
      start_deployed: true
      behaviors:
        - {type: constant_heading, name: const_hdg, mode: SURVEYING, heading: 90}
        - {type: constant_speed, name: const_spd, mode: SURVEYING, speed: 2}
script:
  - {at: 40, vessel: henry, command: POKE, args: [helm.behaviors.const_hdg.heading=180]}
  - {at: 100, vessel: henry, command: RESET, args: ["x=500, y=-300"]}
  - {at: 110, vessel: henry, command: POKE, args: [helm.behaviors.const_hdg.heading=400]}
)", "step.yaml");
  host::InProcessHost h;
  tools::add_mission_apps(h, m);
  Navs navs;
  test_support::watch(h.bus("henry"), "NAV", &Navs::on, &navs);
  h.run(120);
  EXPECT_NEAR(navs.at(39).heading, 90, 1.0);
  EXPECT_NEAR(navs.at(99).heading, 180, 1.0);
  EXPECT_GT(navs.at(39).x, 40);                   // it went east before the step
  EXPECT_LT(navs.at(99).y, navs.at(60).y - 40);   // and south after it
  const auto reset = navs.at(100.3);
  EXPECT_NEAR(reset.x, 500, 2);
  EXPECT_NEAR(reset.y, -300, 2);
  EXPECT_NEAR(navs.at(119).heading, 180, 1.0);  // the refused poke changed nothing
  app::Report r;
  for (auto* a : h.apps())
    if (a->kind() == "script") a->report(r);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].rfind("henry refused POKE: vessels[0].helm.behaviors[0].heading: ", 0), 0u) << r.warnings[0];
}

struct States {
  std::vector<fhmsg::helm_state_t> all;
  void on(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::helm_state_t* m) { all.push_back(*m); }
  std::string mode_at(double t) const {
    std::string mode = "?";
    for (const auto& s : all)
      if (static_cast<double>(s.utime) * 1e-6 <= t) mode = s.mode;
    return mode;
  }
};

TEST(ScriptApp, StagesAMissionOnTheInProcessHost) {
  const mission::Mission m = with_script(
      "script:\n"
      "  - {at: 2, vessel: all, command: DEPLOY}\n"
      "  - {at: 60, vessel: henry, command: RETURN}\n"
      "  - {after: henry=ACTIVE:RETURNING, delay: 20, vessel: henry, command: STATION}\n");
  host::InProcessHost h;
  tools::add_mission_apps(h, m);
  States st;
  test_support::watch(h.bus("henry"), "HELM_STATE", &States::on, &st);
  h.run(120);
  EXPECT_EQ(st.mode_at(1.9), "INACTIVE");
  EXPECT_EQ(st.mode_at(3.0), "ACTIVE:SURVEYING");
  EXPECT_EQ(st.mode_at(59.0), "ACTIVE:SURVEYING");
  EXPECT_EQ(st.mode_at(61.5), "ACTIVE:RETURNING");
  // STATION 20 s after the first node report that shows RETURNING (reports come at 2 Hz).
  EXPECT_EQ(st.mode_at(79.5), "ACTIVE:RETURNING");
  EXPECT_EQ(st.mode_at(82.5), "ACTIVE:STATION-KEEPING");
  // Each command acknowledged, none given up.
  app::Report r;
  for (auto* a : h.apps())
    if (a->kind() == "script") a->report(r);
  ASSERT_FALSE(r.lines.empty());
  EXPECT_EQ(r.lines[0], "script: 3/3 entries sent; 3/3 commands acknowledged");
  EXPECT_TRUE(r.warnings.empty());
}

}  // namespace
}  // namespace forehand::shoreside
