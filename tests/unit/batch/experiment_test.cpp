// Experiment files: paths into the mission, draws, validation of bad files, common random numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "mission/config_error.hpp"
#include "tools/batch/batch_summary.hpp"
#include "tools/batch/power_plan.hpp"
#include "tools/batch/experiment.hpp"

namespace forehand::tools {
namespace {

namespace fs = std::filesystem;
const std::string kSrc = FOREHAND_SOURCE_DIR;

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "forehand_experiment_test";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

// An experiment over batch 6 with the given groups/draws text.
std::string experiment(const std::string& body) {
  return "mission: " + kSrc + "/missions/thesis/batch6_density.yaml\nseed: 3\n" + body;
}

TEST(BatchYamlPath, SetsByKeyIndexAndName) {
  YAML::Node doc = YAML::Load("vessels: [{name: a, start: {x: 1}, pts: [[1, 2], [3, 4]]}, {name: b, start: {x: 2}}]");
  set_at_path(doc, "vessels.b.start.x", YAML::Node("7.5"));
  set_at_path(doc, "vessels.a.pts.1.0", YAML::Node("30"));
  set_at_path(doc, "vessels.0.start.y", YAML::Node("9"));  // a new last key in an existing mapping
  EXPECT_EQ(doc["vessels"][1]["start"]["x"].as<double>(), 7.5);
  EXPECT_EQ(doc["vessels"][0]["pts"][1][0].as<double>(), 30);
  EXPECT_EQ(doc["vessels"][0]["pts"][1][1].as<double>(), 4);
  EXPECT_EQ(doc["vessels"][0]["start"]["y"].as<double>(), 9);
  unset_at_path(doc, "vessels.a.pts.0");
  ASSERT_EQ(doc["vessels"][0]["pts"].size(), 1u);
  EXPECT_EQ(doc["vessels"][0]["pts"][0][0].as<double>(), 30);
  unset_at_path(doc, "vessels.a");
  ASSERT_EQ(doc["vessels"].size(), 1u);
  EXPECT_EQ(doc["vessels"][0]["name"].as<std::string>(), "b");
}

TEST(BatchYamlPath, MissingStepsAreNamed) {
  const YAML::Node doc = YAML::Load("vessels: [{name: a, start: {x: 1}}]");
  struct Case {
    const char* path;
    const char* says;
  };
  const Case cases[] = {
      {"vessels.zed.start.x", "without entry 'zed'"},
      {"vessels.3.start", "without entry '3'"},
      {"vessel.a.start.x", "no key 'vessel'"},
      {"vessels.a.start.x.deeper", "is a value"},
      {"vessels..a", "empty step"},
  };
  for (const auto& c : cases) {
    try {
      set_at_path(YAML::Clone(doc), c.path, YAML::Node("1"));
      ADD_FAILURE() << c.path;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(unset_at_path(YAML::Clone(doc), "vessels.a.start.y"), std::invalid_argument);
}

TEST(BatchExperiment, BadFilesAreRejectedWithTheKeyNamed) {
  struct Case {
    const char* name;
    std::string text;
    const char* key;  // must appear in the message
  };
  const Case cases[] = {
      {"unknown_top", experiment("groups: {a: {runs: 1}}\nrepeats: 3\n"), "repeats"},
      {"unknown_group_key", experiment("groups: {a: {runs: 1, runz: 2}}\n"), "groups.a.runz"},
      {"zero_runs", experiment("groups: {a: {runs: 0}}\n"), "groups.a.runs"},
      {"no_runs", experiment("groups: {a: {set: {seed: 1}}}\n"), "groups.a.runs"},
      {"no_groups", experiment(""), "groups"},
      {"no_mission", "seed: 1\ngroups: {a: {runs: 1}}\n", "mission"},
      {"bad_seed", "mission: " + kSrc + "/missions/thesis/batch6_density.yaml\nseed: -1\ngroups: {a: {runs: 1}}\n", "seed"},
      {"bad_draw_name", experiment("draws: {\"a,b\": {uniform: [1, 2], at: x}}\ngroups: {a: {runs: 1}}\n"), "draws.a,b"},
      {"bad_bounds", experiment("draws: {s: {uniform: [5, 1], at: vessels.nelson.start.x}}\ngroups: {a: {runs: 1}}\n"),
       "draws.s.uniform"},
      {"two_dists", experiment("draws: {s: {uniform: [1, 2], choice: [1], at: x}}\ngroups: {a: {runs: 1}}\n"), "draws.s.choice"},
      {"no_dist", experiment("draws: {s: {at: x}}\ngroups: {a: {runs: 1}}\n"), "draws.s"},
      {"no_at", experiment("draws: {s: {uniform: [1, 2]}}\ngroups: {a: {runs: 1}}\n"), "draws.s.at"},
      {"round_choice", experiment("draws: {s: {choice: [1, 2], round: 1, at: x}}\ngroups: {a: {runs: 1}}\n"), "draws.s.round"},
      {"draw_key", experiment("draws: {s: {uniform: [1, 2], at: x, spread: 2}}\ngroups: {a: {runs: 1}}\n"), "draws.s.spread"},
      {"bad_control", experiment("control: b\ngroups: {a: {runs: 1}}\n"), "control"},
      {"bad_group_name", experiment("groups: {\"a b\": {runs: 1}}\n"), "groups.a b"},
      {"syntax", experiment("groups: {a: {runs: 1}\n"), "YAML syntax"},
  };
  for (const auto& c : cases) {
    const std::string file = write_temp(std::string(c.name) + ".yaml", c.text);
    try {
      load_experiment(file);
      ADD_FAILURE() << c.name << " was accepted";
    } catch (const mission::ConfigError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(file), std::string::npos) << msg;
      EXPECT_NE(msg.find(c.key), std::string::npos) << c.name << ": " << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  }
}

TEST(BatchExperiment, BadPathsAndValuesAreRejectedWhenPlanned) {
  struct Case {
    const char* name;
    std::string text;
    std::vector<std::string> says;
  };
  const Case cases[] = {
      {"draw_path", experiment("draws: {s: {uniform: [1, 2], at: vessels.nelson.helm.behaviors.wpt.speed}}\ngroups: {a: {runs: 1}}\n"),
       {"draws.s.at", "without entry 'wpt'"}},
      {"set_path", experiment("groups: {a: {runs: 1, set: {vessels.zed.start.x: 1}}}\n"), {"groups.a.set", "vessels.zed"}},
      {"unset_path", experiment("groups: {a: {runs: 1, unset: [vessels.nelson.pidd]}}\n"), {"groups.a.unset", "pidd"}},
      // A drawn value the mission does not allow: the run and the mission key are named.
      {"bad_value", experiment("draws: {h: {uniform: [400, 500], at: vessels.nelson.start.heading}}\ngroups: {a: {runs: 1}}\n"),
       {"run a-0", "heading"}},
      {"bad_key", experiment("groups: {a: {runs: 1, set: {vessels.nelson.sim.warp_drive: 9}}}\n"), {"run a-0", "warp_drive"}},
  };
  for (const auto& c : cases) {
    const std::string file = write_temp(std::string(c.name) + ".yaml", c.text);
    try {
      plan_runs(load_experiment(file), 1);
      ADD_FAILURE() << c.name << " was accepted";
    } catch (const mission::ConfigError& e) {
      for (const auto& s : c.says) EXPECT_NE(std::string(e.what()).find(s), std::string::npos) << c.name << ": " << e.what();
    }
  }
}

TEST(BatchExperiment, Batch6DrawsArePairedBoundedAndWrittenEverywhere) {
  const Experiment e = load_experiment(kSrc + "/missions/experiments/batch6.yaml");
  ASSERT_EQ(e.groups.size(), 2u);
  EXPECT_EQ(e.groups[0].runs, 44);
  EXPECT_EQ(e.groups[1].runs, 46);
  const auto runs = plan_runs(e, 3);
  ASSERT_EQ(runs.size(), 6u);
  for (int i = 0; i < 3; ++i) {
    const PlannedRun& c = runs[static_cast<size_t>(i)];
    const PlannedRun& d = runs[static_cast<size_t>(3 + i)];
    EXPECT_EQ(c.seed, d.seed);  // common random numbers: same seed and draws for run i of each group
    ASSERT_EQ(c.draws.size(), d.draws.size());
    for (size_t k = 0; k < c.draws.size(); ++k) EXPECT_EQ(c.draws[k].text, d.draws[k].text);
    const YAML::Node& nelson = d.mission.root["vessels"][0];
    const double speed = nelson["helm"]["behaviors"][0]["speed"].as<double>();
    EXPECT_GE(speed, 1.0);
    EXPECT_LE(speed, 5.0);
    EXPECT_NEAR(speed * 10, std::round(speed * 10), 1e-9);  // rounded to 0.1
    EXPECT_EQ(nelson["helm"]["behaviors"][1]["transit_speed"].as<double>(), speed);
    // control: no DensityCount (waypoint + the AvdColregs template remain)
    ASSERT_EQ(c.mission.root["vessels"][0]["helm"]["behaviors"].size(), 2u);
    EXPECT_EQ(c.mission.root["vessels"][0]["helm"]["behaviors"][1]["type"].as<std::string>(), "avd_colregs");
    const double heading = d.mission.vessels[0].start.heading;
    EXPECT_GE(heading, 80);
    EXPECT_LE(heading, 100);
    const YAML::Node& abe = d.mission.root["vessels"][1];
    const YAML::Node pts = abe["helm"]["behaviors"][0]["points"];
    // the drawn outbound speed is also the first leg's speed; the return leg stays 1.3 m/s
    EXPECT_EQ(abe["helm"]["behaviors"][0]["leg_speeds"][0].as<double>(), abe["helm"]["behaviors"][0]["speed"].as<double>());
    EXPECT_EQ(abe["helm"]["behaviors"][0]["leg_speeds"][1].as<double>(), 1.3);
    EXPECT_EQ(pts[1][0].as<double>(), d.mission.vessels[1].start.x);  // start = the waypoint it returns to
    EXPECT_EQ(pts[1][1].as<double>(), d.mission.vessels[1].start.y);
    EXPECT_GE(pts[0][1].as<double>(), -290);
    EXPECT_LE(pts[0][1].as<double>(), -270);
    EXPECT_GE(d.mission.vessels[1].start.y, 70);
    EXPECT_LE(d.mission.vessels[1].start.y, 90);
  }
  EXPECT_NE(runs[0].draws[0].text + runs[0].draws[2].text, runs[1].draws[0].text + runs[1].draws[2].text);
  // Draws depend only on (seed, name, index): the same again, and the same with fewer runs planned.
  EXPECT_EQ(draw_values(e, 2)[5].text, runs[2].draws[5].text);
  EXPECT_EQ(plan_runs(e, 1)[0].draws[3].text, runs[0].draws[3].text);
  EXPECT_EQ(ownship_of(e, runs[0].mission), "nelson");
}

TEST(BatchExperiment, EveryThesisBatchPlansAtFullSize) {
  // Every run of every batch, not a sample: full-size batch 6 once met a run seed (2127820013)
  // that the mission reader refused.
  for (int n = 1; n <= 6; ++n) {
    const Experiment e = load_experiment(kSrc + "/missions/experiments/batch" + std::to_string(n) + ".yaml");
    size_t runs = 0;
    EXPECT_NO_THROW(runs = plan_runs(e, std::nullopt).size()) << n;
    size_t want = 0;
    for (const auto& g : e.groups) want += static_cast<size_t>(g.runs);
    EXPECT_EQ(runs, want) << n;
  }
}

TEST(BatchSummary, StatisticsOfRows) {
  const std::string file = write_temp("summary.yaml", experiment("groups: {control: {runs: 2}, density: {runs: 2}}\n"));
  const Experiment e = load_experiment(file);
  auto row = [](const char* g, int i, double enc, nlohmann::json coll_cpa) {
    return nlohmann::json{{"group", g}, {"index", i}, {"metrics", {{"encounters", enc}, {"collision_cpa_mean_m", coll_cpa}}}};
  };
  // control encounters 0, 2; density 3, 5: the Welch case of the stats tests (t = 3 / sqrt 2, df 2).
  const std::vector<nlohmann::json> rows = {row("control", 0, 0, nullptr), row("control", 1, 2, 4.0), row("density", 0, 3, nullptr),
                                            row("density", 1, 5, nullptr)};
  const auto s = summarize_batch(rows, e);
  const auto& enc = s["metrics"][0];
  ASSERT_EQ(enc["metric"], "encounters");
  EXPECT_EQ(enc["groups"][0]["n"], 2);
  EXPECT_DOUBLE_EQ(enc["groups"][0]["mean"].get<double>(), 1.0);
  EXPECT_NEAR(enc["groups"][0]["sd"].get<double>(), std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(enc["groups"][0]["welch_p"].is_null());  // the control is not compared with itself
  EXPECT_NEAR(enc["groups"][1]["change_pct"].get<double>(), 300.0, 1e-9);  // 1 -> 4
  EXPECT_NEAR(enc["groups"][1]["welch_p"].get<double>(), 0.1679497056621564, 1e-9);
  EXPECT_NEAR(enc["groups"][1]["ci95_lo"].get<double>(), -3.084869844593311, 1e-7);
  // Mann-Whitney: control {0, 2}, density {3, 5}: U = 0, var = 2x2/12 x 5 = 5/3,
  // z = (2 - 0.5) / sqrt(5/3) = 1.161895, p = erfc(z / sqrt 2) = 0.245278.
  EXPECT_NEAR(enc["groups"][1]["mann_whitney_p"].get<double>(), std::erfc(1.5 / std::sqrt(5.0 / 3) / std::sqrt(2.0)), 1e-12);
  // A metric undefined in most runs: n counts only defined values; no test with n < 2.
  const nlohmann::json* coll = nullptr;
  for (const auto& m : s["metrics"])
    if (m["metric"] == "collision_cpa_mean_m") coll = &m;
  ASSERT_TRUE(coll);
  EXPECT_EQ((*coll)["groups"][0]["n"], 1);
  EXPECT_EQ((*coll)["groups"][1]["n"], 0);
  EXPECT_TRUE((*coll)["groups"][1]["mean"].is_null());
  EXPECT_TRUE((*coll)["groups"][1]["welch_p"].is_null());
  EXPECT_NE(summary_table(s).find("encounters"), std::string::npos);
}

// Count metrics: the exact Poisson rate test over runs and over lane transits, the power of the
// Welch comparison at the observed difference and the flags. Hand values (python3 fractions and
// Simpson's rule, as in tests/unit/stats/power_rate_test.cpp):
//   encounters, per run: control 0 + 2 in 2 runs, density 3 + 5 in 2: K = 10, p0 = 1/2,
//   P(X >= 8) doubled = 2 x 56/1024 = 0.109375; rate ratio 4.
//   per transit: control 2 in 8 transits, density 8 in 4: p0 = 1/3, p = 0.00340395.
//   power: delta 3, sd sqrt 2 in both, 2 + 2 runs (df 2, ncp 3 / sqrt 2, t_crit 4.302653): V ~ chi2(2)
//   is exponential, so with v = -2 ln u the power is a plain integral over u in (0, 1): midpoint
//   rule, 2e6 points: 0.2371305; 80 % first reached with 5 runs (Simpson: 4 runs 0.707, 5 runs 0.835).
TEST(BatchSummary, CountTestsPowerAndFlags) {
  const std::string file = write_temp("counts.yaml", experiment("groups: {control: {runs: 2}, density: {runs: 2}}\n"));
  const Experiment e = load_experiment(file);
  auto row = [](const char* g, int i, double enc, double transits) {
    return nlohmann::json{{"group", g}, {"index", i},
                          {"metrics", {{"encounters", enc}, {"lane_transits", transits}, {"encounters_per_transit", enc / transits}}}};
  };
  const std::vector<nlohmann::json> rows = {row("control", 0, 0, 4), row("control", 1, 2, 4), row("density", 0, 3, 2),
                                            row("density", 1, 5, 2)};
  const auto s = summarize_batch(rows, e);
  auto metric = [&](const char* key) -> const nlohmann::json& {
    for (const auto& m : s["metrics"])
      if (m["metric"] == key) return m;
    throw std::runtime_error(std::string("no metric ") + key);
  };
  const auto& enc = metric("encounters")["groups"];
  EXPECT_NEAR(enc[1]["rate_p"].get<double>(), 0.109375, 1e-12);
  EXPECT_NEAR(enc[1]["rate_ratio"].get<double>(), 4.0, 1e-12);
  EXPECT_TRUE(enc[0]["rate_p"].is_null());  // the control is not tested against itself
  EXPECT_NEAR(enc[1]["power"].get<double>(), 0.2371305, 1e-6);
  EXPECT_EQ(enc[1]["runs_for_80pct"], 5);
  ASSERT_EQ(enc[0]["flags"].size(), 1u);  // 2 events in the control: fewer than 5
  EXPECT_EQ(enc[0]["flags"][0], "few events (2)");
  EXPECT_TRUE(enc[1]["flags"].empty());   // 8 events, dispersion 2/4 = 0.5
  EXPECT_NEAR(enc[0]["dispersion"].get<double>(), 2.0, 1e-12);  // var 2 / mean 1: not above 2
  const auto& per = metric("encounters_per_transit")["groups"];
  EXPECT_NEAR(per[1]["rate_p"].get<double>(), 0.00340395265, 1e-10);
  EXPECT_NEAR(per[1]["rate_ratio"].get<double>(), 8.0, 1e-12);  // 2/4 against 2/8
  // A metric that is not a count has no rate test.
  EXPECT_TRUE(metric("encounter_cpa_mean_m")["groups"][1]["rate_p"].is_null());
  const std::string table = summary_table(s);
  EXPECT_NE(table.find("4.00 (0.1094)"), std::string::npos) << table;
  EXPECT_NE(table.find("few events (2)"), std::string::npos);
}

TEST(BatchPlan, FromPilotAndFromAStatedEffect) {
  const std::string file = write_temp("plan.yaml", experiment("groups: {control: {runs: 20}, density: {runs: 20}}\n"));
  const Experiment e = load_experiment(file);
  auto row = [](const char* g, int i, double enc) { return nlohmann::json{{"group", g}, {"index", i}, {"metrics", {{"encounters", enc}}}}; };
  // Pilot: 2 + 2 runs, difference 3, sd sqrt 2 in both (as above): 5 runs needed; with the 20 + 20
  // runs the experiment plans, the power at that difference is ~1.
  const auto p = plan_from_pilot({row("control", 0, 0), row("control", 1, 2), row("density", 0, 3), row("density", 1, 5)}, e, {});
  const nlohmann::json* enc = nullptr;
  for (const auto& m : p["metrics"])
    if (m["metric"] == "encounters") enc = &m;
  ASSERT_TRUE(enc);
  EXPECT_NEAR((*enc)["diff"].get<double>(), 3, 1e-12);
  EXPECT_NEAR((*enc)["pilot_power"].get<double>(), 0.2371305, 1e-6);
  EXPECT_EQ((*enc)["runs_needed"], 5);
  EXPECT_GT((*enc)["planned_power"].get<double>(), 0.999);
  // Stated: effect 1 sd: 17 runs per group (R's power.t.test(delta = 1, power = .8): n = 16.71);
  // 20 + 20 planned runs give 0.869.
  const auto st = plan_from_effect(1, 1, e, {});
  ASSERT_EQ(st["metrics"].size(), 1u);
  EXPECT_EQ(st["metrics"][0]["runs_needed"], 17);
  EXPECT_NEAR(st["metrics"][0]["planned_power"].get<double>(), 0.8689528, 1e-6);
  EXPECT_NE(plan_table(st).find("87%"), std::string::npos) << plan_table(st);
}

}  // namespace
}  // namespace forehand::tools
