// The density app's optional course x speed sweep (DENSITY_SWEEP): off by default, at its
// period when on, the same numbers as density::sweep, config errors naming the key, and the
// appcast section.
#include <fhmsg/density_sweep_t.hpp>
#include <fhmsg/density_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <fhmsg/helm_goal_t.hpp>
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "density/sweep.hpp"
#include "host/inprocess_host.hpp"
#include "mission/mission.hpp"
#include "vehicles/density/density_app.hpp"
#include "vehicles/density/sweep_report.hpp"
#include "vehicles/vessel_apps.hpp"
#include "unit/support/bus_watch.hpp"

namespace forehand::vehicles {
namespace {

const std::string kHead = "name: lane\nvessels:\n  - name: nelson\n    port: 7601\n    start: {x: 0, y: 0, heading: 90}\n"
                          "    density: ";

struct Seen {
  std::vector<fhmsg::density_sweep_t> sweeps;
  std::vector<fhmsg::density_t> density;
  void on_sweep(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::density_sweep_t* m) { sweeps.push_back(*m); }
  void on_density(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::density_t* m) { density.push_back(*m); }
};

class SweepHost {
 public:
  explicit SweepHost(const std::string& density_block) : mission_(mission::parse_mission(kHead + density_block + "\n", "lane.yaml")) {
    host_.add_community("nelson");
    auto a = DensityApp::info().make(mission_, mission_.vessels[0]);
    app = dynamic_cast<DensityApp*>(a.get());
    host_.add_app("nelson", std::move(a));
    test_support::watch(host_.bus("nelson"), "DENSITY_SWEEP", &Seen::on_sweep, &seen);
    test_support::watch(host_.bus("nelson"), "DENSITY", &Seen::on_density, &seen);
  }
  template <class T>
  void publish(const std::string& channel, T msg) {
    host_.bus("nelson").publish(channel, msg);
    host_.drain();
  }
  void nav(double x, double y, double heading = 90, double speed = 0) {
    fhmsg::nav_t n{};
    n.name = "nelson";
    n.x = x;
    n.y = y;
    n.heading = heading;
    n.speed = speed;
    publish("NAV", n);
  }
  void goal(double x, double y) {
    fhmsg::helm_goal_t g{};
    g.vessel = "nelson";
    g.source = "waypt";
    g.active = true;
    g.x = x;
    g.y = y;
    publish("HELM_GOAL", g);
  }
  void contact(const std::string& name, double x, double y, double heading, double speed, double t) {
    fhmsg::node_report_t r{};
    r.utime = static_cast<int64_t>(t * 1e6);
    r.name = name;
    r.x = x;
    r.y = y;
    r.heading = heading;
    r.speed = speed;
    publish("NODE_REPORT", r);
  }
  std::vector<std::string> report() const {
    app::Report r;
    app->report(r);
    return r.lines;
  }
  void run(double until) { host_.run(until); }

  DensityApp* app = nullptr;
  Seen seen;

 private:
  mission::Mission mission_;
  host::InProcessHost host_;
};

bool has_line(const std::vector<std::string>& lines, const std::string& text) {
  for (const auto& l : lines)
    if (l.find(text) != std::string::npos) return true;
  return false;
}

TEST(DensityAppSweep, OffByDefault) {
  SweepHost h("{range_limit: 10, max_speed: 2, speed_step: 1}");
  h.nav(0, 0);
  h.goal(100, 0);
  h.contact("abe", 50, 50, 180, 1, 0);
  h.run(3.0);
  EXPECT_FALSE(h.seen.density.empty());
  EXPECT_TRUE(h.seen.sweeps.empty());
  EXPECT_FALSE(h.app->last_sweep());
  EXPECT_FALSE(has_line(h.report(), "sweep"));
}

TEST(DensityAppSweep, PublishedAtThePeriodWithTheDomainAndTheValuesOfDensitySweep) {
  // Rate 2 Hz, sweep every 1 s over courses 0, 90, 180, 270 and speeds 0, 1, 2.
  SweepHost h("{range_limit: 10, max_speed: 2, speed_step: 1, sweep_period: 1, sweep_distance: 200, sweep_max_time: 150,"
              " sweep_course_max: 270, sweep_course_step: 90, sweep_speed_max: 2, sweep_speed_step: 1}");
  h.nav(0, 0);
  h.contact("abe", 50, 50, 180, 1, 0);  // crosses (50, 0) at t = 50
  h.contact("bob", -40, 0, 90, 0, 0);   // sits 40 m west
  h.run(3.0);
  // No goal: no DENSITY, but the sweep needs only NAV. Iterations at 0, 0.5, ..., 3: sweeps at 0, 1, 2, 3.
  EXPECT_TRUE(h.seen.density.empty());
  ASSERT_EQ(h.seen.sweeps.size(), 4u);
  for (size_t k = 0; k < h.seen.sweeps.size(); ++k) EXPECT_EQ(h.seen.sweeps[k].utime, static_cast<int64_t>(k) * 1000000);
  const fhmsg::density_sweep_t& m = h.seen.sweeps[2];  // t = 2: abe dead-reckoned to (50, 48)
  EXPECT_EQ(m.vessel, "nelson");
  EXPECT_EQ(m.n_course, 4);
  EXPECT_DOUBLE_EQ(m.course_min, 0);
  EXPECT_DOUBLE_EQ(m.course_step, 90);
  EXPECT_EQ(m.n_speed, 3);
  EXPECT_DOUBLE_EQ(m.speed_min, 0);
  EXPECT_DOUBLE_EQ(m.speed_step, 1);
  EXPECT_EQ(m.num_cells, 12);
  EXPECT_EQ(m.num_contacts, 2);
  EXPECT_DOUBLE_EQ(m.range_limit, 10);
  EXPECT_DOUBLE_EQ(m.distance, 200);
  EXPECT_DOUBLE_EQ(m.max_time, 150);

  ivp::Domain d;
  d.course = ivp::Axis::from_step("c", 0, 270, 90);
  d.speed = ivp::Axis::from_step("s", 0, 2, 1);
  density::SweepParams p;
  p.range_limit = 10;
  p.distance = 200;
  p.max_time = 150;
  const std::vector<density::ContactState> contacts{{{50, 48}, 180, 1}, {{-40, 0}, 90, 0}};
  const density::Sweep want = density::sweep(d, {0, 0}, contacts, p);
  ASSERT_EQ(m.peak.size(), 12u);
  int crowded = 0;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 3; ++j) {
      const size_t k = static_cast<size_t>(i * 3 + j);
      EXPECT_EQ(m.peak[k], want.peak(i, j)) << i << "," << j;
      EXPECT_FLOAT_EQ(m.utility[k], static_cast<float>(want.utility(i, j)));
      EXPECT_FLOAT_EQ(m.min_range[k], want.closest(i, j) >= 0 ? static_cast<float>(want.min_range(i, j)) : -1.0f);
      crowded += want.peak(i, j) > 0;
    }
  }
  // East at 1 m/s meets abe; west at 1 or 2 m/s runs into bob: the grid is not trivial.
  EXPECT_EQ(want.peak(1, 1), 1);
  EXPECT_EQ(want.peak(3, 1), 1);
  EXPECT_EQ(want.peak(0, 0), 0);
  EXPECT_GE(crowded, 3);
  EXPECT_DOUBLE_EQ(want.utility(1, 1), 80);
}

TEST(DensityAppSweep, APeriodShorterThanAnIterationSweepsEveryIteration) {
  SweepHost h("{sweep_period: 0.1, sweep_course_max: 270, sweep_course_step: 90}");
  h.nav(0, 0);
  h.run(2.0);
  EXPECT_EQ(h.seen.sweeps.size(), 5u);  // 0, 0.5, 1, 1.5, 2
}

TEST(DensityAppSweep, NoSweepWithoutNav) {
  SweepHost h("{sweep_period: 1}");
  h.run(2.0);
  EXPECT_TRUE(h.seen.sweeps.empty());
  EXPECT_TRUE(has_line(h.report(), "none yet"));
}

TEST(DensityAppSweep, AppcastShowsTheSweep) {
  SweepHost h("{range_limit: 10, sweep_period: 2}");  // the helm's default domain
  h.nav(0, 0, 90, 1);
  h.goal(100, 0);
  h.contact("abe", 50, 50, 180, 1, 0);
  h.run(1.0);
  ASSERT_EQ(h.seen.sweeps.size(), 1u);
  EXPECT_EQ(h.seen.sweeps[0].n_course, 360);
  EXPECT_EQ(h.seen.sweeps[0].n_speed, 26);
  const auto lines = h.report();
  EXPECT_TRUE(has_line(lines, "sweep: every 2 s, 360 courses x 26 speeds, runs of 500 m or 600 s; last at t=0.0 (1.0 s old)"))
      << lines.front();
  EXPECT_TRUE(has_line(lines, "peak at course 90: 0 m/s:0 1 m/s:1 2 m/s:0"));
  // Lowest peak 0; course 90 itself at speed 1 is the nearest such cell? No: 90 at 1 m/s meets
  // abe, so the nearest is course 90 at 1.2 m/s (nearest speed first among equal courses).
  const density::Sweep& s = *h.app->last_sweep();
  const SweepCell c = least_crowded_near(h.app->sweep_domain(), s, 90, 1);
  EXPECT_EQ(s.peak(c.course_index, c.speed_index), 0);
  EXPECT_EQ(c.course_index, 90);
  EXPECT_NE(c.speed_index, 5);
  EXPECT_TRUE(has_line(lines, "least crowded near hdg 90: course 90 speed"));
  EXPECT_TRUE(has_line(lines, "course\\speed    0    1    2    3    4    5"));
  EXPECT_TRUE(has_line(lines, "           90     0    1    0    0    0    0"));
  EXPECT_TRUE(has_line(lines, "          270     0    0    0    0    0    0"));
  int rows = 0;
  for (const auto& l : lines) rows += l.size() == 44 && l.find_first_not_of(" 0123456789+") == std::string::npos;
  EXPECT_EQ(rows, 12);  // courses 0, 30, ..., 330
}

TEST(DensityAppSweep, SpreadIndicesCoverTheAxis) {
  EXPECT_EQ(spread_indices(ivp::Axis{0, 5, 26}, 6), (std::vector<int>{0, 5, 10, 15, 20, 25}));
  EXPECT_EQ(spread_indices(ivp::Axis{0, 2, 3}, 6), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(spread_indices(ivp::Axis{1, 1, 1}, 6), (std::vector<int>{0}));
}

TEST(DensityAppSweep, BadKeysGiveErrorsNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> bad{
      {"{sweep_period: -1}", "sweep_period"},
      {"{sweep_distance: 0}", "sweep_distance"},
      {"{sweep_max_time: -5}", "sweep_max_time"},
      {"{sweep_course_step: 7}", "sweep_course_step"},
      {"{sweep_course_max: 400}", "sweep_course_max"},
      {"{sweep_speed_min: 3, sweep_speed_max: 2}", "sweep_speed_max"},
      {"{sweep_speed_step: 0.3}", "sweep_speed_step"},
      {"{sweep_perod: 1}", "sweep_perod"},
  };
  for (const auto& [block, key] : bad) {
    const mission::Mission m = mission::parse_mission(kHead + block + "\n", "x.yaml");
    try {
      DensityApp::info().make(m, m.vessels[0]);
      ADD_FAILURE() << block << " was accepted";
    } catch (const mission::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << block << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("x.yaml"), std::string::npos) << e.what();
    }
  }
}

TEST(DensityAppSweep, ExampleListsTheSweepKeys) {
  std::ostringstream os;
  DensityApp::info().example(os);
  for (const char* key : {"sweep_period: 0", "sweep_distance: 500", "sweep_max_time: 600", "sweep_course_step: 1",
                          "sweep_speed_step: 0.2"})
    EXPECT_NE(os.str().find(key), std::string::npos) << key << "\n" << os.str();
  const auto& pubs = DensityApp::info().publishes;
  EXPECT_TRUE(std::any_of(pubs.begin(), pubs.end(), [](const app::ChannelUse& c) { return c.channel == "DENSITY_SWEEP"; }));
}

TEST(DensityAppSweep, Batch6SweepMissionIsBatch6DensityWithTheSweepOn) {
  const std::string dir = std::string(FOREHAND_SOURCE_DIR) + "/missions/thesis/";
  const mission::Mission sweep = mission::load_mission(dir + "batch6_sweep.yaml");
  const mission::Mission base = mission::load_mission(dir + "batch6_density.yaml");
  validate_vessels(sweep);
  ASSERT_EQ(sweep.vessels.size(), base.vessels.size());
  const mission::VesselSpec& nelson = sweep.vessels[0];
  EXPECT_EQ(nelson.density["sweep_period"].as<double>(), 2);
  const YAML::Node dc = nelson.helm["behaviors"][1];
  EXPECT_EQ(dc["type"].as<std::string>(), "density_count");
  EXPECT_TRUE(dc["use_sweep"].as<bool>());
  // The contacts are batch 6's, unchanged.
  for (size_t i = 1; i < sweep.vessels.size(); ++i)
    EXPECT_EQ(YAML::Dump(sweep.vessels[i].helm), YAML::Dump(base.vessels[i].helm)) << sweep.vessels[i].name;
  // nelson's density app builds with the helm's default domain, so the helm can use the sweep.
  const auto app = DensityApp::info().make(sweep, nelson);
  const auto& d = dynamic_cast<const DensityApp&>(*app).sweep_domain();
  EXPECT_EQ(d.course.n, ivp::Domain{}.course.n);
  EXPECT_EQ(d.speed.n, ivp::Domain{}.speed.n);
}

}  // namespace
}  // namespace forehand::vehicles
