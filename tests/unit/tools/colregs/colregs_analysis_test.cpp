// `forehand colregs` as a library, on run directories written here (mission.yaml and LCM logs with
// known tracks): parameters from the mission, the report, JSON and CSV, NODE_REPORT fallback,
// damaged logs, non-finite messages, bad inputs and the exit codes.
#include "tools/colregs/colregs_analysis.hpp"

#include <fhmsg/nav_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "geom/angles.hpp"
#include "tools/batch/run_row.hpp"
#include "tools/colregs/colregs_report.hpp"
#include "unit/log/log_writer.hpp"

namespace forehand::tools::colregs {
namespace {

namespace fs = std::filesystem;
using logs::test_logs::LogWriter;

fs::path scratch(const std::string& name) {
  const auto p = fs::path(::testing::TempDir()) / ("forehand_colregs_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p / "logs");
  return p;
}

// The vessels' avd_colregs template sets the alert range (pwt_outer_dist 80) and safe CPA (25 m);
// the shoreside's collision range is 4 m.
constexpr const char* kMission = R"(name: colregs_unit
shoreside:
  collisions: {encounter_range: 50, near_miss_range: 10, collision_range: 4}
vessels:
  - name: a
    port: 7651
    start: {x: 0, y: 0, heading: 0, speed: 0}
    helm:
      behaviors:
        - {type: avd_colregs, name: avdcol_, mode: SURVEYING, pwt_outer_dist: 80, pwt_inner_dist: 20,
           completed_dist: 90, max_util_cpa_dist: 25, min_util_cpa_dist: 10, inextremis_range: 25}
  - name: b
    port: 7652
    start: {x: 100, y: 100, heading: 270, speed: 0}
)";

// A pose every second from t 0 to 100: heading(t), speed 2, integrated from (x, y).
using Heading = std::function<double(double)>;

fhmsg::nav_t nav(const std::string& name, double t, double x, double y, double heading, double speed) {
  fhmsg::nav_t n{};
  n.utime = static_cast<int64_t>(std::llround(t * 1e6));
  n.name = name;
  n.x = x;
  n.y = y;
  n.heading = heading;
  n.speed = speed;
  return n;
}

template <class Write>
void sail(double x, double y, const Heading& heading, Write write) {
  for (int t = 0; t <= 100; ++t) {
    if (t > 0) {
      const geom::Vec2 v = geom::velocity(heading(t - 1), 2);
      x += v.x();
      y += v.y();
    }
    write(t, x, y, heading(t));
  }
}

void write_nav_log(const fs::path& log, const std::string& name, double x, double y, const Heading& heading) {
  LogWriter w(log);
  sail(x, y, heading, [&](double t, double px, double py, double h) { w.write("NAV", nav(name, t, px, py, h, 2)); });
}

// a crosses north with b coming west on its starboard bow; a turns to 60 at t 32 and passes astern.
const Heading kGiveWay = [](double t) { return t < 32 ? 0.0 : 60.0; };
const Heading kWest = [](double) { return 270.0; };

fs::path crossing_run(const std::string& name) {
  const fs::path run = scratch(name);
  std::ofstream(run / "mission.yaml") << kMission;
  write_nav_log(run / "logs" / "a.lcmlog", "a", 0, 0, kGiveWay);
  write_nav_log(run / "logs" / "b.lcmlog", "b", 100, 100, kWest);
  return run;
}

const eval::Encounter& of(const Analysis& a, const std::string& ownship) {
  for (const auto& r : a.runs)
    for (const auto& e : r.encounters)
      if (e.ownship == ownship) return e;
  throw std::runtime_error("no encounter of " + ownship);
}

bool any_warning(const Analysis& a, const std::string& part) {
  for (const auto& w : a.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

TEST(ColregsAnalysis, RunDirWithTheMissionsParameters) {
  const auto run = crossing_run("params");
  const Analysis a = analyse({run.string()}, {});
  EXPECT_TRUE(a.errors.empty());
  EXPECT_TRUE(a.warnings.empty()) << a.warnings.front();
  ASSERT_EQ(a.runs.size(), 1u);
  EXPECT_EQ(a.runs[0].source.at("a"), "NAV");
  ASSERT_EQ(a.runs[0].ownships.size(), 2u);
  const auto& pa = a.runs[0].ownships[0].params;
  EXPECT_EQ(a.runs[0].ownships[0].vessel, "a");
  EXPECT_DOUBLE_EQ(pa.alert_range, 80);
  EXPECT_DOUBLE_EQ(pa.safe_cpa, 25);
  EXPECT_DOUBLE_EQ(pa.in_extremis_range, 25);  // the template's inextremis_range (default: halfway, 52.5)
  EXPECT_DOUBLE_EQ(pa.collision_range, 4);
  // b has no template: the defaults, but the shoreside's collision range.
  EXPECT_DOUBLE_EQ(a.runs[0].ownships[1].params.alert_range, 60);
  EXPECT_DOUBLE_EQ(a.runs[0].ownships[1].params.collision_range, 4);

  const auto& e = of(a, "a");
  EXPECT_DOUBLE_EQ(e.t_alert, 22);  // sqrt(2) (100 - 2t) <= 80
  EXPECT_EQ(e.situation, eval::Situation::crossing_giveway);
  ASSERT_TRUE(e.manoeuvre);
  EXPECT_DOUBLE_EQ(e.manoeuvre->t, 32);
  EXPECT_EQ(e.manoeuvre->side, eval::Side::starboard);
  EXPECT_EQ(e.pass, eval::Pass::astern);
  EXPECT_EQ(of(a, "b").situation, eval::Situation::crossing_standon);
  EXPECT_EQ(a.totals.encounters, 2);
  EXPECT_EQ(exit_code(a), 0);

  const std::string report = format_report(a);
  EXPECT_NE(report.find("Evaluating COLREGS encounters in run : " + run.string()), std::string::npos);
  EXPECT_NE(report.find("ownship a: alert_range 80.0 m, safe_cpa 25.0 m, collision_range 4.0 m"), std::string::npos) << report;
  EXPECT_NE(report.find("crossing_giveway giveway"), std::string::npos) << report;
  EXPECT_NE(report.find("Encounters:      2  (safe 0, headon 0, overtaking 0, overtaken 0, crossing_giveway 1, crossing_standon 1)"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("Starboard first: 1/1  (100%)"), std::string::npos) << report;

  const auto j = to_json(a);
  ASSERT_EQ(j["encounters"].size(), 2u);
  EXPECT_EQ(j["encounters"][0]["situation"], "crossing_giveway");
  EXPECT_EQ(j["encounters"][0]["manoeuvre"]["side"], "starboard");
  EXPECT_TRUE(j["encounters"][1]["manoeuvre"].is_null());
  EXPECT_TRUE(j["encounters"][1]["scores"]["delay"].is_null());
  EXPECT_EQ(j["totals"]["by_situation"]["crossing_standon"], 1);
  EXPECT_EQ(j["runs"][0]["ownships"][0]["alert_range_m"], 80.0);

  const std::string csv = format_csv(a);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_EQ(csv.rfind("run,t_alert,ownship,contact,situation,role,", 0), 0u);
  // b's row: no manoeuvre (empty), stand-on kept (1), no delay score (empty).
  std::vector<std::string> fields;
  std::stringstream row(csv.substr(csv.find('\n', csv.find('\n') + 1) + 1));
  for (std::string f; std::getline(row, f, ',') && fields.size() < 30;) fields.push_back(f);
  ASSERT_GE(fields.size(), 25u);
  EXPECT_EQ(fields[2], "b");
  EXPECT_EQ(fields[8], "");   // manoeuvre_t
  EXPECT_EQ(fields[20], "1");  // stand_on_kept
  EXPECT_EQ(fields[24], "");  // delay
}

Thresholds alert_range(double m) {
  Thresholds t;
  t.alert_range = m;
  return t;
}

TEST(ColregsAnalysis, AlertRangeOptionAndOwnshipFilter) {
  const auto run = crossing_run("options");
  const Analysis a = analyse({run.string()}, {"a", alert_range(60.0)});
  ASSERT_EQ(a.totals.encounters, 1);
  EXPECT_DOUBLE_EQ(of(a, "a").t_alert, 29);  // sqrt(2) (100 - 2t) <= 60
  EXPECT_NE(a.runs[0].ownships[0].from.find("--alert-range"), std::string::npos);
  const Analysis none = analyse({run.string()}, {"zed", {}});
  EXPECT_TRUE(any_warning(none, "--ownship zed: no such vessel"));
  EXPECT_EQ(exit_code(none), 3);
}

TEST(ColregsAnalysis, MissionValuesThatMakeNoValidParametersWarn) {
  // max_util_cpa_dist 2 m is below the 4 m collision range: safe_cpa would be < collision_range.
  std::string m = kMission;
  m.replace(m.find("max_util_cpa_dist: 25, min_util_cpa_dist: 10"), 44, "max_util_cpa_dist: 2, min_util_cpa_dist: 1");
  const auto mission = mission::parse_mission(m, "bad.yaml");
  std::vector<std::string> warnings;
  const auto op = ownship_params(&mission, "a", {}, warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("bad.yaml: ownship a: need 0 <= collision_range < safe_cpa"), std::string::npos) << warnings[0];
  EXPECT_EQ(op.from, "defaults");
  EXPECT_DOUBLE_EQ(op.params.safe_cpa, 30);
  // Without a mission: the defaults; --alert-range still applies.
  const auto plain = ownship_params(nullptr, "a", alert_range(45.0), warnings);
  EXPECT_DOUBLE_EQ(plain.params.alert_range, 45);
  EXPECT_EQ(plain.from, "defaults, --alert-range");
}

TEST(ColregsAnalysis, CommandLineThresholdsOverrideTheMission) {
  const auto mission = mission::parse_mission(kMission, "m.yaml");
  std::vector<std::string> warnings;
  Thresholds t;
  t.safe_cpa = 20;
  t.collision_range = 2;
  t.in_extremis_range = 15;
  t.headon_bearing = 8;
  t.course_change = 3;
  t.speed_change_frac = 0.1;
  t.apparent_course = 45;
  t.apparent_speed_frac = 0.3;
  t.round_turn = 200;
  const auto op = ownship_params(&mission, "a", t, warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_DOUBLE_EQ(op.params.alert_range, 80);  // the mission's: not given
  EXPECT_DOUBLE_EQ(op.params.safe_cpa, 20);
  EXPECT_DOUBLE_EQ(op.params.collision_range, 2);
  EXPECT_DOUBLE_EQ(op.params.in_extremis_range, 15);
  EXPECT_DOUBLE_EQ(op.params.headon_bearing, 8);
  EXPECT_DOUBLE_EQ(op.params.course_change, 3);
  EXPECT_DOUBLE_EQ(op.params.speed_change_frac, 0.1);
  EXPECT_DOUBLE_EQ(op.params.apparent_course, 45);
  EXPECT_DOUBLE_EQ(op.params.apparent_speed_frac, 0.3);
  EXPECT_DOUBLE_EQ(op.params.round_turn, 200);
  EXPECT_NE(op.from.find(", --safe-cpa, --collision-range, --in-extremis-range, --headon-bearing, --course-change, "
                         "--speed-change, --apparent-course, --apparent-speed, --round-turn"),
            std::string::npos)
      << op.from;
  // Thresholds that do not fit together fail in the evaluation, an error of the analysis.
  Thresholds bad;
  bad.collision_range = 50;  // above the mission's safe_cpa (25)
  eval::EvalParams p = ownship_params(&mission, "a", bad, warnings).params;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(ColregsAnalysis, BatchRowMetrics) {
  // a gives way (starboard first) to b; as ownship a has one encounter and no stand-on role.
  nlohmann::json row{{"metrics", nlohmann::json::object()}};
  add_colregs_metrics(row, crossing_run("batch"), "a");
  const auto& m = row["metrics"];
  EXPECT_EQ(m["colregs_encounters"], 1);
  EXPECT_EQ(m["colregs_starboard_first_rate"], 1.0);
  EXPECT_TRUE(m["colregs_stand_on_kept_rate"].is_null());
  EXPECT_GT(m["colregs_mean_score"].get<double>(), 0);
  for (const char* key : {"colregs_encounters", "colregs_mean_protocol", "colregs_mean_score"}) {
    EXPECT_TRUE(std::any_of(batch_metrics().begin(), batch_metrics().end(),
                            [&](const Metric& x) { return std::string(x.key) == key; }))
        << key;
  }
  EXPECT_EQ(std::string(batch_metrics()[9].key), "time_per_crossing_s");  // existing columns keep their places
  nlohmann::json bad{{"metrics", nlohmann::json::object()}};
  add_colregs_metrics(bad, fs::path(::testing::TempDir()) / "forehand_colregs_no_such_run", "a");
  EXPECT_TRUE(bad["metrics"]["colregs_encounters"].is_null());
}

TEST(ColregsAnalysis, PairsTheShoresideIgnoresAreNotEvaluated) {
  const auto run = crossing_run("ignored");
  std::string m = kMission;
  m.replace(m.find("collision_range: 4}"), 19, "collision_range: 4, ignore_groups: contacts}");
  for (const char* name : {"  - name: a\n", "  - name: b\n"}) m.insert(m.find(name) + std::string(name).size(), "    group: contacts\n");
  std::ofstream(run / "mission.yaml") << m;
  const Analysis a = analyse({run.string()}, {});
  EXPECT_TRUE(a.warnings.empty()) << a.warnings.front();
  ASSERT_EQ(a.runs.at(0).ignored_pairs.size(), 1u);
  EXPECT_EQ(a.runs[0].ignored_pairs[0], std::make_pair(std::string("a"), std::string("b")));
  EXPECT_EQ(a.totals.encounters, 0);
  EXPECT_EQ(exit_code(a), 3);
  EXPECT_NE(format_report(a).find("pairs not evaluated (shoreside ignore_groups): a/b"), std::string::npos);
}

TEST(ColregsAnalysis, TruncatedLogWarnsAndUsesWhatIsBeforeTheDamage) {
  const auto run = crossing_run("truncated");
  const fs::path b = run / "logs" / "b.lcmlog";
  fs::resize_file(b, fs::file_size(b) / 2 + 7);  // cut in the middle of an event near t 50
  const Analysis a = analyse({run.string()}, {});
  EXPECT_TRUE(a.errors.empty());
  ASSERT_TRUE(any_warning(a, "b.lcmlog: ")) << (a.warnings.empty() ? "" : a.warnings.front());
  EXPECT_TRUE(any_warning(a, " at byte "));
  const auto& e = of(a, "a");
  EXPECT_DOUBLE_EQ(e.t_alert, 22);
  EXPECT_LE(e.t_end, 51);  // b's track stops at the damage
  EXPECT_GT(e.t_end, 40);
}

TEST(ColregsAnalysis, NodeReportsWhenAVesselLogHasNoNav) {
  const fs::path run = scratch("reports");
  std::ofstream(run / "mission.yaml") << kMission;
  write_nav_log(run / "logs" / "a.lcmlog", "a", 0, 0, kGiveWay);
  {
    LogWriter w(run / "logs" / "shoreside.lcmlog");
    sail(100, 100, kWest, [&](double t, double x, double y, double h) {
      fhmsg::node_report_t r{};
      r.utime = static_cast<int64_t>(std::llround(t * 1e6));
      r.name = "b";
      r.x = x;
      r.y = y;
      r.heading = h;
      r.speed = 2;
      w.write("NODE_REPORT", r);
      w.write("NODE_REPORT", r);  // relayed twice: one sample per time
    });
  }
  const Analysis a = analyse({run.string()}, {});
  EXPECT_EQ(a.runs.at(0).source.at("b"), "NODE_REPORT");
  EXPECT_TRUE(any_warning(a, "b.lcmlog"));  // the missing vessel log is named
  EXPECT_EQ(of(a, "a").situation, eval::Situation::crossing_giveway);
}

TEST(ColregsAnalysis, NonFiniteMessagesAreSkipped) {
  const fs::path run = scratch("nan");
  std::ofstream(run / "mission.yaml") << kMission;
  {
    LogWriter w(run / "logs" / "a.lcmlog");
    sail(0, 0, kGiveWay, [&](double t, double x, double y, double h) {
      w.write("NAV", nav("a", t, t == 40 ? NAN : x, y, t == 41 ? INFINITY : h, 2));
    });
  }
  write_nav_log(run / "logs" / "b.lcmlog", "b", 100, 100, kWest);
  const Analysis a = analyse({run.string()}, {});
  EXPECT_TRUE(any_warning(a, "2 NAV message(s) with a non-finite"));
  EXPECT_EQ(of(a, "a").situation, eval::Situation::crossing_giveway);
}

TEST(ColregsAnalysis, BadInputsAndExitCodes) {
  const Analysis missing = analyse({(fs::path(::testing::TempDir()) / "forehand_colregs_no_such_run").string()}, {});
  ASSERT_EQ(missing.errors.size(), 1u);
  EXPECT_NE(missing.errors[0].find("no such directory"), std::string::npos);
  EXPECT_EQ(exit_code(missing), 1);

  const fs::path empty = fs::path(::testing::TempDir()) / ("forehand_colregs_empty_" + std::to_string(::getpid()));
  fs::create_directories(empty);
  const Analysis not_run = analyse({empty.string()}, {});
  ASSERT_EQ(not_run.errors.size(), 1u);
  EXPECT_NE(not_run.errors[0].find("not a run directory"), std::string::npos);

  // A garbage vessel log and no shoreside log: no track at all.
  const fs::path garbage = scratch("garbage");
  std::ofstream(garbage / "logs" / "a.lcmlog") << std::string(3000, '\x5a');
  const Analysis g = analyse({garbage.string()}, {});
  EXPECT_EQ(exit_code(g), 1);
  EXPECT_TRUE(any_warning(g, "a.lcmlog: not an LCM log"));

  // Straight at each other: a collision (exit 2).
  const fs::path crash = scratch("crash");
  std::ofstream(crash / "mission.yaml") << kMission;
  write_nav_log(crash / "logs" / "a.lcmlog", "a", 0, 0, [](double) { return 0.0; });
  write_nav_log(crash / "logs" / "b.lcmlog", "b", 100, 100, kWest);
  const Analysis c = analyse({crash.string()}, {});
  EXPECT_EQ(c.totals.collisions, 2);
  EXPECT_EQ(exit_code(c), 2);

  // Far apart: no encounter (exit 3).
  const fs::path far = scratch("far");
  write_nav_log(far / "logs" / "a.lcmlog", "a", 0, 0, kWest);
  write_nav_log(far / "logs" / "b.lcmlog", "b", 0, 1000, kWest);
  const Analysis f = analyse({far.string()}, {});
  EXPECT_TRUE(any_warning(f, "mission.yaml: missing"));
  EXPECT_EQ(f.totals.encounters, 0);
  EXPECT_EQ(exit_code(f), 3);
}

}  // namespace
}  // namespace forehand::tools::colregs
