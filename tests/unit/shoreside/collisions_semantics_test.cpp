// shoreside.collisions.semantics: the live detector counting as Forehand does (cpa, the true CPA
// between successive reports) or as uFldCollisionDetect does (moos, sampled ranges each
// iteration), on a MockBus with hand-built tracks where the two differ; a bad value is an error
// naming the key; and on a real in-process run of thesis batch 6 the live MOOS events are the
// ones `forehand encounters --semantics moos` recomputes from the logs (summary.json's
// "encounters_moos").
#include <fhmsg/encounter_t.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "mission/config_error.hpp"
#include "mission/mission.hpp"
#include "shoreside/collisions/collisions_app.hpp"
#include "tools/launcher/run_inprocess.hpp"
#include "unit/support/mock_bus.hpp"
#include "unit/support/node_report.hpp"

namespace forehand::shoreside {
namespace {

namespace fs = std::filesystem;

struct Pose {
  double x, y;
};

// Feeds one report a second of each vessel (abe, then ben) and iterates after each second, as the
// in-process host does; returns the ENCOUNTER events the app published.
std::vector<fhmsg::encounter_t> run(const std::string& semantics, const std::vector<Pose>& abe, const std::vector<Pose>& ben,
                                    std::vector<std::string>* appcast = nullptr) {
  CollisionsConfig c;
  c.params.encounter_range = 50;
  c.params.near_miss_range = 10;
  c.params.collision_range = 5;
  c.semantics = semantics;
  CollisionsApp app(c);
  test_support::MockBus bus("shoreside");
  app.attach(bus);
  for (size_t i = 0; i < abe.size(); ++i) {
    const double t = static_cast<double>(i);
    bus.set_time(t);
    EXPECT_TRUE(bus.inject("NODE_REPORT", test_support::node_report("abe", t, abe[i].x, abe[i].y)));
    EXPECT_TRUE(bus.inject("NODE_REPORT", test_support::node_report("ben", t, ben[i].x, ben[i].y)));
    app.iterate(t);
  }
  app.finish(static_cast<double>(abe.size()));
  if (appcast) {
    app::Report r;
    app.report(r);
    *appcast = r.lines;
  }
  return bus.sent_on<fhmsg::encounter_t>("ENCOUNTER");
}

// A fast pass between reports: ben runs south at 20 m/s along x = 3 past abe (still at 0, 0),
// reported at y = 12 and y = -8. Before it, ben opened from abe inside the ignore range (75 m),
// so MOOS's running maximum is set and the pass is seen closing.
TEST(CollisionsSemantics, AFastPassBetweenReportsIsACollisionByCpaAndANearMissByMoos) {
  std::vector<Pose> abe, ben;
  for (int t = 0; t <= 6; ++t) ben.push_back({3, 10.0 + 10 * t});  // opening to 70 m
  for (int t = 7; t <= 10; ++t) ben.push_back({3, 150});            // far off (beyond 75 m: reset)
  for (const double y : {70, 52, 32, 12, -8, -28, -48, -68, -88, -150, -150}) ben.push_back({3, y});
  abe.assign(ben.size(), Pose{0, 0});

  const auto cpa = run("cpa", abe, ben);
  ASSERT_EQ(cpa.size(), 1u);
  EXPECT_EQ(cpa[0].event_class, "collision");
  EXPECT_NEAR(cpa[0].cpa, 3.0, 1e-6);  // the true CPA, between the reports at y = 12 and y = -8
  EXPECT_NEAR(static_cast<double>(cpa[0].utime) * 1e-6, 14.6, 1e-6);  // y = 0 at t = 14 + 12/20

  std::vector<std::string> lines;
  const auto moos = run("moos", abe, ben, &lines);
  ASSERT_EQ(moos.size(), 1u);
  EXPECT_EQ(moos[0].event_class, "near_miss");
  EXPECT_NEAR(moos[0].cpa, std::hypot(3.0, 8.0), 1e-9);  // the smallest sampled range
  EXPECT_EQ(moos[0].utime, 16'000'000);                  // the round that saw it open (y = -28)
  EXPECT_EQ(moos[0].encounters, 1);
  EXPECT_EQ(moos[0].near_misses, 1);
  EXPECT_EQ(moos[0].collisions, 0);
  EXPECT_NE(std::find(lines.begin(), lines.end(), "ENCOUNTER_TOTAL = 1  NEAR_MISS_TOTAL = 1  COLLISION_TOTAL = 0"), lines.end());
  EXPECT_NE(std::find(lines.begin(), lines.end(), "UCD_REPORT = cpa=8.54,vname1=abe,vname2=ben,rank=near_miss"), lines.end());
}

// A pair first seen inside the range and closing: Forehand counts the pass; uFldCollisionDetect's
// running maximum is still 0, so it never turns "closing" and posts nothing.
TEST(CollisionsSemantics, APairFirstSeenClosingIsCountedByCpaOnly) {
  std::vector<Pose> abe, ben;
  for (int t = 0; t <= 40; ++t) ben.push_back({3, 40.0 - 2 * t});
  abe.assign(ben.size(), Pose{0, 0});
  const auto cpa = run("cpa", abe, ben);
  ASSERT_EQ(cpa.size(), 1u);
  EXPECT_EQ(cpa[0].event_class, "collision");
  EXPECT_TRUE(run("moos", abe, ben).empty());
}

std::string error_of(const std::string& collisions) {
  const fs::path dir = fs::path(::testing::TempDir());
  try {
    const auto m = mission::parse_mission("name: t\nshoreside:\n  collisions: " + collisions +
                                              "\nvessels:\n  - name: henry\n    port: 7601\n    start: {x: 0, y: 0, heading: 0, speed: 0}\n",
                                          (dir / "m.yaml").string());
    collisions_config(m);
  } catch (const mission::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CollisionsSemantics, ABadValueIsAnErrorNamingTheKeyAndTheChoices) {
  const std::string e = error_of("{semantics: sampled}");
  EXPECT_NE(e.find("m.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("semantics"), std::string::npos) << e;
  EXPECT_NE(e.find("sampled"), std::string::npos) << e;
  EXPECT_NE(e.find("cpa"), std::string::npos) << e;
  EXPECT_NE(e.find("moos"), std::string::npos) << e;
  EXPECT_EQ(error_of("{semantics: moos}"), "");
  EXPECT_EQ(error_of("{semantics: cpa}"), "");
}

// The live detector with semantics: moos on a real in-process run gives exactly the events the
// recomputation from the logs gives (RunTally's "encounters_moos"), and the summary says how
// "encounters" was counted.
TEST(CollisionsSemantics, LiveMoosEventsOfARunAreTheRecomputedOnes) {
  const fs::path root = fs::path(::testing::TempDir()) / ("forehand_semantics_run_" + std::to_string(::getpid()));
  fs::remove_all(root);
  mission::Mission m = mission::load_mission(std::string(FOREHAND_SOURCE_DIR) + "/missions/thesis/batch6_density.yaml");
  m.duration = 900;
  m.root["shoreside"]["collisions"]["semantics"] = "moos";
  const nlohmann::json s = tools::run_inprocess(m, tools::RunDir{root}, {false});
  fs::remove_all(root);
  EXPECT_EQ(s["encounters_semantics"], "moos");
  ASSERT_GE(s["encounters"]["encounters"].get<int>(), 2) << s["encounters"].dump();
  EXPECT_EQ(s["encounters"], s["encounters_moos"]);
}

}  // namespace
}  // namespace forehand::shoreside
