// The three textbook MOOS-IvP cases of missions/moos/ on the in-process host, each run as
// `forehand run` runs it, with their figures computed from the run's log and asserted against what
// the physics says (not against an earlier run): the heading step against the sim and PID coupled
// directly (lib/marine/closed_loop.hpp), the speed step against the sim's max_deceleration, the
// waypoint loop against the legs' geometry. Each prints its figures as "MOOS-CASE | ..." lines,
// which scripts/moos_cases.sh collects for the README; with FOREHAND_MOOS_RUNS set, the runs are
// kept there (one directory per mission) for its plots.

#include <gtest/gtest.h>

#include <fhmsg/desired_t.hpp>
#include <fhmsg/nav_t.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "log/log_reader.hpp"
#include "marine/closed_loop.hpp"
#include "marine/step_response.hpp"
#include "mission/mission.hpp"
#include "tools/launcher/run_inprocess.hpp"
#include "tools/rundir/run_dir.hpp"

namespace forehand::tools {
namespace {

namespace fs = std::filesystem;
using marine::Sample;

// One mission of missions/moos/ run into a directory: FOREHAND_MOOS_RUNS/<name> (kept) or the test
// temp dir (removed).
struct CaseRun {
  mission::Mission mission;
  RunDir dir;
  bool keep = false;
  nlohmann::json summary;
  std::vector<fhmsg::nav_t> nav;
  std::vector<fhmsg::desired_t> desired;

  explicit CaseRun(const std::string& name)
      : mission(mission::load_mission(std::string(FOREHAND_SOURCE_DIR) + "/missions/moos/" + name + ".yaml")) {
    const char* keep_in = std::getenv("FOREHAND_MOOS_RUNS");
    keep = keep_in && *keep_in;
    dir.root = keep ? fs::path(keep_in) / name : fs::path(::testing::TempDir()) / ("forehand_moos_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir.root);
    summary = run_inprocess(mission, dir, {false});
    logs::LogReader r(dir.log_of("henry"));
    while (const lcm::LogEvent* ev = r.next()) {
      if (ev->channel == "NAV") {
        fhmsg::nav_t m;
        if (logs::decode_event(*ev, m)) nav.push_back(m);
      } else if (ev->channel == "DESIRED") {
        fhmsg::desired_t m;
        if (logs::decode_event(*ev, m)) desired.push_back(m);
      }
    }
    EXPECT_FALSE(r.damage()) << r.damage_warning();
  }
  ~CaseRun() {
    std::error_code ec;
    if (!keep) fs::remove_all(dir.root, ec);
  }
  template <class F>
  std::vector<Sample> nav_series(F field) const {
    std::vector<Sample> s;
    for (const auto& m : nav) s.push_back({static_cast<double>(m.utime) * 1e-6, field(m)});
    return s;
  }
  /// The first time at or after `from` the helm asked for `pred`; -1 when never.
  template <class F>
  double desired_since(double from, F pred) const {
    for (const auto& d : desired)
      if (static_cast<double>(d.utime) * 1e-6 >= from && !d.allstop && pred(d)) return static_cast<double>(d.utime) * 1e-6;
    return -1;
  }
};

// The last sample at or before t (the first one when none is).
double value_at(const std::vector<Sample>& s, double t) {
  double v = s.empty() ? 0 : s.front().v;
  for (const auto& p : s)
    if (p.t <= t) v = p.v;
  return v;
}

void figure(const char* name, const char* what, double value, const char* unit) {
  std::printf("MOOS-CASE | %s | %s | %.2f %s |\n", name, what, value, unit);
}

TEST(MoosCases, HeadingStep90To180At2Mps) {
  CaseRun run("heading_step");
  ASSERT_TRUE(run.summary["warnings"].empty()) << run.summary["warnings"].dump();
  const double step = run.desired_since(30, [](const fhmsg::desired_t& d) { return d.heading > 179.5; });
  ASSERT_GT(step, 40) << "the POKE at 40 s never reached the helm";
  EXPECT_LT(step, 40.6) << "the POKE took more than half a second through the command path";
  const std::vector<Sample> heading = run.nav_series([](const fhmsg::nav_t& m) { return m.heading; });
  const auto reached = marine::first_crossing(heading, step, 170, true);
  ASSERT_TRUE(reached) << "heading never reached 170";
  const double rise = *reached - step, over = marine::overshoot(heading, step, 180, true);
  // Before the step it held 90 at 2 m/s.
  EXPECT_NEAR(value_at(heading, step), 90, 0.5);
  EXPECT_NEAR(value_at(run.nav_series([](const fhmsg::nav_t& m) { return m.speed; }), step), 2.0, 0.05);

  // The same step with the sim and PID coupled directly, as the hosts deliver: the full stack
  // (helm at 4 Hz, its ZAIC peak, the bus) must answer like the math, within 0.3 s and 1.5 deg.
  const marine::StepInput in = marine::step_input(90, 2, 180, 2, 10, 40);
  const std::vector<Sample> model = marine::headings(marine::run_step(in));
  const double model_rise = *marine::first_crossing(model, in.t_step, 170, true) - in.t_step;
  const double model_over = marine::overshoot(model, in.t_step, 180, true);
  EXPECT_NEAR(rise, model_rise, 0.3);
  EXPECT_NEAR(over, model_over, 1.5);
  EXPECT_GT(rise, 2.0);  // a turn, not a jump
  EXPECT_LT(over, 10.0);
  figure("heading step 90 -> 180 at 2 m/s", "step at (helm's DESIRED 180)", step, "s");
  figure("heading step 90 -> 180 at 2 m/s", "time 90 -> 170", rise, "s");
  figure("heading step 90 -> 180 at 2 m/s", "overshoot past 180", over, "deg");
  figure("heading step 90 -> 180 at 2 m/s", "sim + PID alone: time 90 -> 170", model_rise, "s");
  figure("heading step 90 -> 180 at 2 m/s", "sim + PID alone: overshoot", model_over, "deg");
}

TEST(MoosCases, SpeedStep4To1To4Mps) {
  CaseRun run("speed_step");
  ASSERT_TRUE(run.summary["warnings"].empty()) << run.summary["warnings"].dump();
  const double down = run.desired_since(30, [](const fhmsg::desired_t& d) { return d.speed < 1.01; });
  ASSERT_GT(down, 40);
  const double up = run.desired_since(down, [](const fhmsg::desired_t& d) { return d.speed > 3.99; });
  ASSERT_GT(up, 70);
  const std::vector<Sample> speed = run.nav_series([](const fhmsg::nav_t& m) { return m.speed; });
  EXPECT_NEAR(value_at(speed, down), 4.0, 0.02);
  // Slowing down: the sim limits each step's new speed by max_deceleration (0.5 m/s^2), and keeps
  // the mean of the old and new speeds as uSimMarine does, so the speed falls at half of it.
  const auto rate = marine::mean_rate(speed, down, 3.9, 1.1);
  ASSERT_TRUE(rate);
  const double decel = -*rate;
  EXPECT_NEAR(decel, 0.5 * run.mission.vessels[0].sim["max_deceleration"].as<double>(), 0.01);
  const auto at_1 = marine::first_crossing(speed, down, 1.05, false);
  ASSERT_TRUE(at_1);
  // Speeding up has no limit (max_acceleration 0), but the stored mean halves the gap each sim
  // period: as the sim and PID coupled directly do, within 0.3 s (the helm and the bus add a step).
  const auto at_4 = marine::first_crossing(speed, up, 3.95, true);
  ASSERT_TRUE(at_4);
  const marine::StepInput in = marine::step_input(90, 1, 90, 4, 10, 20);
  const std::vector<Sample> model = marine::speeds(marine::run_step(in));
  const double model_up = *marine::first_crossing(model, in.t_step, 3.95, true) - in.t_step;
  EXPECT_NEAR(*at_4 - up, model_up, 0.3);
  EXPECT_LT(marine::overshoot(speed, up, 4.0, true), 0.01);
  EXPECT_LT(marine::overshoot(speed, down + 15, 1.0, false), 0.01);
  figure("speed step 4 -> 1 -> 4 m/s", "effective deceleration 3.9 -> 1.1 m/s", decel, "m/s^2");
  figure("speed step 4 -> 1 -> 4 m/s", "time 4 -> 1.05 m/s after the step", *at_1 - down, "s");
  figure("speed step 4 -> 1 -> 4 m/s", "time 1 -> 3.95 m/s after the step back", *at_4 - up, "s");
  figure("speed step 4 -> 1 -> 4 m/s", "sim + PID alone: time 1 -> 3.95 m/s", model_up, "s");
}

TEST(MoosCases, WaypointLoopCapturesAndPathLength) {
  CaseRun run("waypoint_loop");
  ASSERT_TRUE(run.summary["warnings"].empty()) << run.summary["warnings"].dump();
  const nlohmann::json& h = run.summary["vessels"]["henry"];
  const std::vector<double> captures = h["capture_times_s"].get<std::vector<double>>();
  // Five loop points, then home (the return behavior's point).
  ASSERT_GE(captures.size(), 6u) << h.dump();
  const auto& modes = h["modes"];
  ASSERT_GE(modes.size(), 2u);
  const double deployed = modes[1][0].get<double>();  // INACTIVE/PARK, then ACTIVE:SURVEYING
  EXPECT_EQ(modes[1][1], "ACTIVE:SURVEYING");
  const std::vector<std::pair<double, double>> points{{0, -20}, {60, -40}, {60, -160}, {150, -160}, {180, -100}, {150, -40}};
  double legs = 0;
  std::vector<std::pair<double, double>> track;
  for (const auto& m : run.nav)
    if (static_cast<double>(m.utime) * 1e-6 >= deployed && static_cast<double>(m.utime) * 1e-6 <= captures[4]) track.emplace_back(m.x, m.y);
  const double path = marine::path_length(track);
  for (size_t i = 1; i < points.size(); ++i) {
    const double leg = std::hypot(points[i].first - points[i - 1].first, points[i].second - points[i - 1].second);
    legs += leg;
    // At 2 m/s the legs so far take legs/2 s; capturing 10 m early (5 s) and the corner turns keep
    // each capture within 6 s of that.
    const double since = captures[i - 1] - deployed;
    EXPECT_NEAR(since, legs / 2.0, 6.0) << "waypoint " << i;
    char what[64];
    std::snprintf(what, sizeof what, "capture of waypoint %zu (%.0f, %.0f) after deploy", i, points[i].first, points[i].second);
    figure("waypoint loop at 2 m/s", what, since, "s");
  }
  // The path from deploy to the last capture: the legs less the capture radius cut at the end,
  // within 3 % (corners cut by the lead, and the turns).
  EXPECT_NEAR(path, legs - 10, 0.03 * legs);
  EXPECT_NEAR(h["distance_m"].get<double>(), marine::path_length([&] {
    std::vector<std::pair<double, double>> all;
    for (const auto& m : run.nav) all.emplace_back(m.x, m.y);
    return all;
  }()), 0.5);
  figure("waypoint loop at 2 m/s", "sum of the legs from the start", legs, "m");
  figure("waypoint loop at 2 m/s", "path length deploy -> waypoint 5 captured", path, "m");
  figure("waypoint loop at 2 m/s", "home captured after deploy", captures[5] - deployed, "s");
}

}  // namespace
}  // namespace forehand::tools
