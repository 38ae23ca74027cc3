#include "vehicles/density/density_app.hpp"

#include <fhmsg/density_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <fhmsg/helm_goal_t.hpp>
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <string>
#include <vector>

#include "host/inprocess_host.hpp"
#include "mission/mission.hpp"
#include "unit/support/bus_watch.hpp"

namespace forehand::vehicles {
namespace {

const char* const kMission = R"(name: lane
vessels:
  - name: nelson
    port: 7601
    start: {x: 0, y: 0, heading: 90}
    density: {range_limit: 10, max_speed: 2, speed_step: 1, contact_max_age: 5}
)";

struct Seen {
  std::vector<fhmsg::density_t> density;
  void on(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::density_t* m) { density.push_back(*m); }
};

class DensityAppHost : public ::testing::Test {
 protected:
  void SetUp() override {
    mission_ = mission::parse_mission(kMission, "lane.yaml");
    host_.add_community("nelson");
    auto a = DensityApp::info().make(mission_, mission_.vessels[0]);
    app_ = dynamic_cast<DensityApp*>(a.get());
    host_.add_app("nelson", std::move(a));
    test_support::watch(host_.bus("nelson"), "DENSITY", &Seen::on, &seen_);
  }
  template <class T>
  void publish(const std::string& channel, T msg) {
    host_.bus("nelson").publish(channel, msg);
    host_.drain();
  }
  void nav(double x, double y) {
    fhmsg::nav_t n{};
    n.name = "nelson";
    n.x = x;
    n.y = y;
    n.heading = 90;
    publish("NAV", n);
  }
  void goal(double x, double y, bool active = true, const std::string& vessel = "nelson") {
    fhmsg::helm_goal_t g{};
    g.vessel = vessel;
    g.source = "waypt";
    g.active = active;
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
    app_->report(r);
    EXPECT_TRUE(r.warnings.empty());
    return r.lines;
  }
  static bool has_line(const std::vector<std::string>& lines, const std::string& text) {
    for (const auto& l : lines)
      if (l.find(text) != std::string::npos) return true;
    return false;
  }

  mission::Mission mission_;
  host::InProcessHost host_;
  DensityApp* app_ = nullptr;
  Seen seen_;
};

TEST_F(DensityAppHost, NothingWithoutNavOrGoal) {
  host_.run(1.0);
  EXPECT_TRUE(seen_.density.empty());
  EXPECT_TRUE(has_line(report(), "idle: no NAV yet"));
  nav(0, 0);
  host_.run(2.0);
  EXPECT_TRUE(seen_.density.empty());
  EXPECT_TRUE(has_line(report(), "idle: no goal"));
}

TEST_F(DensityAppHost, PublishesTheTableAtTwoHertzAndSkipsItsOwnReport) {
  nav(0, 0);
  goal(100, 0);
  contact("nelson", 10, 0, 0, 0, 0);      // itself: ignored
  contact("abe", 50, 50, 180, 1, 0);      // crosses at (50, 0) at t = 50 at 1 m/s
  host_.run(2.0);
  ASSERT_EQ(seen_.density.size(), 5u);  // t = 0, 0.5, ..., 2
  const fhmsg::density_t& d = seen_.density.back();
  EXPECT_EQ(d.vessel, "nelson");
  EXPECT_EQ(d.method, "exact");
  EXPECT_EQ(d.num_contacts, 1);
  ASSERT_EQ(d.num_speeds, 2);  // 1 and 2 m/s
  EXPECT_DOUBLE_EQ(d.goal_x, 100);
  // abe is dead-reckoned 2 s on to (50, 48): at 1 m/s ownship still meets it 2 m apart at most.
  EXPECT_EQ(d.peak[0], 1);
  EXPECT_DOUBLE_EQ(d.utility[0], 80);
  EXPECT_EQ(d.closest[0], "abe");
  EXPECT_EQ(d.peak[1], 0);
  EXPECT_DOUBLE_EQ(d.utility[1], 100);
  const auto lines = report();
  EXPECT_TRUE(has_line(lines, "DENSITY_COUNT = \"1:1,2:0\""));
  EXPECT_TRUE(has_line(lines, "DENSITY_UTIL = \"1:80,2:100\""));
  EXPECT_TRUE(has_line(lines, "abe"));
  EXPECT_TRUE(has_line(lines, "goal: x=100.0 y=0.0 (from waypt"));
}

TEST_F(DensityAppHost, ContactsExpireAndGoalsClear) {
  nav(0, 0);
  goal(100, 0);
  contact("abe", 50, 50, 180, 1, 0);
  host_.run(5.0);
  EXPECT_EQ(seen_.density.back().num_contacts, 1);
  host_.run(6.0);  // last heard at 0, max age 5
  EXPECT_EQ(seen_.density.back().num_contacts, 0);
  EXPECT_EQ(app_->contacts(), 0u);
  EXPECT_TRUE(has_line(report(), "1 expired"));
  goal(0, 0, false, "abe");  // another vessel's helm: no effect
  const size_t before = seen_.density.size();
  host_.run(7.0);
  EXPECT_GT(seen_.density.size(), before);
  goal(0, 0, false);  // our helm takes the vessel nowhere: the goal clears
  const size_t after = seen_.density.size();
  host_.run(8.0);
  EXPECT_EQ(seen_.density.size(), after);
}

TEST(DensityAppConfig, RejectsBadBlocks) {
  const std::string head = "name: x\nvessels:\n  - name: nelson\n    port: 7601\n    density: ";
  for (const char* bad : {"{method: fast}", "{range_limit: 0}", "{max_speed: 1, speed_step: 2}", "{rangelimit: 5}",
                          "{floor: 100}"}) {
    const mission::Mission m = mission::parse_mission(head + bad + "\n", "x.yaml");
    EXPECT_THROW(DensityApp::info().make(m, m.vessels[0]), mission::ConfigError) << bad;
  }
}

}  // namespace
}  // namespace forehand::vehicles
