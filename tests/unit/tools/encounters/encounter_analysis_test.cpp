// `forehand encounters` as a library, on LCM logs written here with known events and node
// reports: exact counts, averages and exit codes; recomputation; damaged and garbage logs.
#include "tools/encounters/encounter_analysis.hpp"

#include <fhmsg/encounter_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tools/encounters/encounter_report.hpp"
#include "unit/log/log_writer.hpp"

namespace forehand::tools::encounters {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return fs::path(::testing::TempDir()) / ("forehand_encounters_" + std::to_string(::getpid()) + "_" + name);
}

using logs::test_logs::LogWriter;

fhmsg::encounter_t encounter(double t, const std::string& a, const std::string& b, double cpa, const std::string& cls) {
  fhmsg::encounter_t e{};
  e.utime = static_cast<int64_t>(t * 1e6);
  e.a = a;
  e.b = b;
  e.cpa = cpa;
  e.event_class = cls;
  e.x = 10 * t;
  e.y = -t;
  return e;
}

fhmsg::node_report_t report(const std::string& name, const std::string& group, double t, double x, double y) {
  fhmsg::node_report_t r{};
  r.utime = static_cast<int64_t>(t * 1e6);
  r.name = name;
  r.type = "kayak";
  r.group = group;
  r.x = x;
  r.y = y;
  r.mode = "ACTIVE";
  r.allstop = "clear";
  return r;
}

// Five logged events of three pairs (ranges 50 / 15 / 5): 40 m, 10 m, 12 m, 4 m, 2 m.
fs::path known_events_log(const std::string& name) {
  const auto p = scratch(name);
  LogWriter w(p);
  w.write("NODE_REPORT", 1'000'000, report("abe", "", 1, 0, 0));
  w.write("ENCOUNTER", 100'000'000, encounter(99.5, "abe", "nelson", 40, "encounter"));
  w.write("ENCOUNTER", 200'000'000, encounter(199.25, "ben", "nelson", 10, "near_miss"));
  w.write("APPCAST", 210'000'000, report("x", "", 0, 0, 0));  // another channel: not counted
  w.write("ENCOUNTER", 300'000'000, encounter(299, "abe", "ben", 12, "near_miss"));
  w.write("ENCOUNTER", 400'000'000, encounter(399, "abe", "nelson", 4, "collision"));
  w.write("ENCOUNTER", 500'000'000, encounter(499, "ben", "nelson", 2, "collision"));
  return p;
}

TEST(EncounterTally, KnownLoggedEventsGiveExactCountsAveragesAndExitTwo) {
  const auto p = known_events_log("known");
  const Analysis a = analyse({p.string()}, {});
  EXPECT_TRUE(a.errors.empty());
  EXPECT_TRUE(a.warnings.empty());
  ASSERT_EQ(a.events.size(), 5u);
  const Figures f = tally(a.events);
  EXPECT_EQ(f.encounters, 5);
  EXPECT_DOUBLE_EQ(f.encounter_avg_m, (40 + 10 + 12 + 4 + 2) / 5.0);
  EXPECT_EQ(f.near_misses, 4);  // near misses and collisions, as alogcd
  EXPECT_DOUBLE_EQ(f.near_miss_avg_m, (10 + 12 + 4 + 2) / 4.0);
  EXPECT_EQ(f.collisions, 2);
  EXPECT_DOUBLE_EQ(f.collision_avg_m, 3.0);
  ASSERT_TRUE(f.collision_worst_m);
  EXPECT_DOUBLE_EQ(*f.collision_worst_m, 2.0);
  EXPECT_EQ(exit_code(a), 2);
  EXPECT_EQ(a.log_events, 7);

  EXPECT_EQ(format_terse(a), "5/4/2\n");
  const std::string text = format_report(a);
  EXPECT_NE(text.find("Analyzing collision encounters in file : " + p.string() + "\n"), std::string::npos);
  EXPECT_NE(text.find("Encounters:  5  (avg 13.60 m)\nNear Misses: 4  (avg 7.00 m)\nCollisions:  2  (avg 3.00 m)\n"
                      "Collision Worst: 2.00\n"),
            std::string::npos)
      << text;

  const nlohmann::json j = to_json(a);
  EXPECT_EQ(j["encounters"], 5);
  EXPECT_DOUBLE_EQ(j["encounter_avg_m"].get<double>(), 13.6);
  EXPECT_EQ(j["near_misses"], 4);
  EXPECT_DOUBLE_EQ(j["near_miss_avg_m"].get<double>(), 7.0);
  EXPECT_EQ(j["collisions"], 2);
  EXPECT_DOUBLE_EQ(j["collision_avg_m"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(j["collision_worst_m"].get<double>(), 2.0);
  ASSERT_EQ(j["events"].size(), 5u);
  const auto& e1 = j["events"][1];
  EXPECT_DOUBLE_EQ(e1["t"].get<double>(), 199.25);
  EXPECT_EQ(e1["a"], "ben");
  EXPECT_EQ(e1["b"], "nelson");
  EXPECT_DOUBLE_EQ(e1["cpa_m"].get<double>(), 10.0);
  EXPECT_EQ(e1["class"], "near_miss");
  EXPECT_DOUBLE_EQ(e1["x"].get<double>(), 1992.5);
  EXPECT_DOUBLE_EQ(e1["y"].get<double>(), -199.25);
  EXPECT_TRUE(j["warnings"].is_array());

  const std::string csv = format_csv(a);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,a,b,cpa_m,class,x,y,log");
  EXPECT_NE(csv.find("\n199.250000,ben,nelson,10.0000,near_miss,1992.500,-199.250," + p.string() + "\n"), std::string::npos)
      << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  fs::remove(p);
}

TEST(EncounterTally, OwnshipKeepsOnlyItsPairsAndWarnsOfAnUnknownName) {
  const auto p = known_events_log("ownship");
  Options o;
  o.ownship = "abe";
  const Analysis a = analyse({p.string()}, o);
  EXPECT_EQ(format_terse(a), "3/2/1\n");
  EXPECT_TRUE(a.warnings.empty());
  o.ownship = "nelsn";
  const Analysis none = analyse({p.string()}, o);
  EXPECT_EQ(format_terse(none), "0/0/0\n");
  EXPECT_EQ(exit_code(none), 3);
  ASSERT_EQ(none.warnings.size(), 1u);
  EXPECT_EQ(none.warnings[0], "--ownship nelsn: no such vessel in " + p.string() + " (vessels: abe, ben, nelson)");
  fs::remove(p);
}

TEST(EncounterTally, ExitCodesFollowAlogcd) {
  const auto quiet = scratch("quiet");
  {
    LogWriter w(quiet);
    w.write("NODE_REPORT", 0, report("abe", "", 0, 0, 0));
  }
  EXPECT_EQ(exit_code(analyse({quiet.string()}, {})), 3);
  const auto clear = scratch("clear");
  {
    LogWriter w(clear);
    w.write("ENCOUNTER", 1, encounter(1, "abe", "ben", 30, "encounter"));
    w.write("ENCOUNTER", 2, encounter(2, "abe", "ben", 8, "near_miss"));
  }
  EXPECT_EQ(exit_code(analyse({clear.string()}, {})), 0);
  const auto garbage = scratch("garbage");
  { std::ofstream(garbage) << "this is not an LCM log, it is a MOOS alog line\n"; }
  const Analysis g = analyse({garbage.string()}, {});
  EXPECT_EQ(exit_code(g), 1);
  ASSERT_EQ(g.errors.size(), 1u);
  EXPECT_NE(g.errors[0].find("not an LCM log"), std::string::npos) << g.errors[0];
  const Analysis missing = analyse({scratch("no_such_run").string()}, {});
  EXPECT_EQ(exit_code(missing), 1);
  // One unreadable input among good ones still fails the whole report (its figures are partial).
  const Analysis mixed = analyse({clear.string(), garbage.string()}, {});
  EXPECT_EQ(exit_code(mixed), 1);
  EXPECT_EQ(format_terse(mixed), "2/1/0\n");
  fs::remove(quiet);
  fs::remove(clear);
  fs::remove(garbage);
}

// Intact framing, garbage inside: the message is skipped with a warning, the rest is counted.
TEST(EncounterTally, AGarbledEncounterMessageIsSkippedWithAWarning) {
  const auto p = scratch("garbled");
  {
    LogWriter w(p);
    w.write("ENCOUNTER", 1, encounter(1, "abe", "ben", 30, "encounter"));
    w.write_raw("ENCOUNTER", 2, {0xde, 0xad, 0xbe, 0xef, 1, 2, 3});
    w.write("ENCOUNTER", 3, encounter(3, "abe", "ben", 4, "collision"));
  }
  const Analysis a = analyse({p.string()}, {});
  EXPECT_EQ(format_terse(a), "2/1/1\n");
  ASSERT_EQ(a.warnings.size(), 1u);
  EXPECT_EQ(a.warnings[0], p.string() + ": 1 garbled ENCOUNTER message(s) skipped");
  EXPECT_EQ(exit_code(a), 2);
  fs::remove(p);
}

// abe runs east along y = 0 at 2 m/s from x = -100, reporting at 1 Hz; ben sits at (0, 8), cal
// at (0, -30) in abe's group. The detector's CPA is exact: 8 m to ben and 30 m to cal, both at t = 50.
fs::path passing_reports_log(const std::string& name) {
  const auto p = scratch(name);
  LogWriter w(p);
  for (int k = 0; k <= 100; ++k) {
    const double t = k;
    w.write("NODE_REPORT", k * 1'000'000, report("abe", "blue", t, -100 + 2 * t, 0));
    w.write("NODE_REPORT", k * 1'000'000, report("ben", "red", t, 0, 8));
    w.write("NODE_REPORT", k * 1'000'000, report("cal", "blue", t, 0, -30));
  }
  return p;
}

TEST(EncounterRecompute, NodeReportsGiveTheDetectorsEventsWithTheNewRanges) {
  const auto p = passing_reports_log("pass");
  Options o;
  o.ranges = Ranges{40, 10, 3};
  const Analysis a = analyse({p.string()}, o);
  ASSERT_TRUE(a.errors.empty());
  ASSERT_EQ(a.events.size(), 2u);
  EXPECT_EQ(a.events[0].a, "abe");
  EXPECT_EQ(a.events[0].b, "ben");
  EXPECT_NEAR(a.events[0].cpa_m, 8, 1e-9);
  EXPECT_NEAR(a.events[0].t, 50, 1e-6);
  EXPECT_EQ(a.events[0].event_class, "near_miss");
  EXPECT_NEAR(a.events[0].y, 4, 1e-9);
  EXPECT_EQ(a.events[1].b, "cal");
  EXPECT_NEAR(a.events[1].cpa_m, 30, 1e-9);
  EXPECT_EQ(a.events[1].event_class, "encounter");
  EXPECT_EQ(format_terse(a), "2/1/0\n");
  EXPECT_EQ(exit_code(a), 0);
  ASSERT_EQ(a.notes.size(), 1u);
  EXPECT_NE(a.notes[0].find("Recomputed from 303 node reports: encounter_range 40 m"), std::string::npos) << a.notes[0];
  // A plain log has no mission: say that the groups and hysteresis are the defaults.
  ASSERT_EQ(a.warnings.size(), 1u);
  EXPECT_NE(a.warnings[0].find("give --mission"), std::string::npos);

  o.ranges = Ranges{20, 10, 8};
  const Analysis tighter = analyse({p.string()}, o);
  EXPECT_EQ(format_terse(tighter), "1/1/1\n");
  EXPECT_EQ(exit_code(tighter), 2);
  o.ranges = Ranges{5, 5, 5};
  EXPECT_EQ(exit_code(analyse({p.string()}, o)), 3);
  fs::remove(p);
}

TEST(EncounterRecompute, RangesOutOfOrderAreRejected) {
  EXPECT_THROW(recompute_params(std::nullopt, Ranges{10, 20, 3}), std::invalid_argument);
  EXPECT_THROW(recompute_params(std::nullopt, Ranges{20, 10, 15}), std::invalid_argument);
  const auto p = recompute_params(std::nullopt, Ranges{20, 10, 3});
  EXPECT_EQ(p.encounter_range, 20);
  EXPECT_TRUE(p.ignore_groups.empty());
}

TEST(EncounterRecompute, TheMissionsIgnoreGroupsApply) {
  const auto p = passing_reports_log("groups");
  const auto mission = scratch("groups_mission.yaml");
  {
    std::ofstream m(mission);
    m << "name: groups\nid: groups\nshoreside_port: 7900\n"
         "shoreside:\n  collisions: {encounter_range: 70, near_miss_range: 15, collision_range: 5, ignore_groups: blue}\n"
         "vessels:\n  - {name: abe, port: 7901, group: blue}\n";
  }
  Options o;
  o.ranges = Ranges{40, 10, 3};
  o.mission = mission;
  const Analysis a = analyse({p.string()}, o);
  ASSERT_TRUE(a.errors.empty()) << a.errors[0];
  EXPECT_TRUE(a.warnings.empty());
  EXPECT_EQ(format_terse(a), "1/1/0\n");  // abe-cal (both blue) is not counted, abe-ben (blue-red) is
  EXPECT_EQ(a.events[0].b, "ben");
  EXPECT_NE(a.notes[0].find("ignore_groups blue"), std::string::npos) << a.notes[0];
  fs::remove(p);
  fs::remove(mission);
}

}  // namespace
}  // namespace forehand::tools::encounters
