#pragma once
// A small run directory written by the test itself with real LCM log files: two vessels with
// known straight tracks, three encounter events (one of each class), a lane in the mission and
// a VISUAL polygon in a vessel log.

#include <fhmsg/encounter_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <fhmsg/visual_t.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "unit/log/log_writer.hpp"

namespace forehand::replay::testing {

namespace fs = std::filesystem;

using logs::test_logs::LogWriter;

inline int64_t utime(double t) { return static_cast<int64_t>(t * 1e6 + 0.5); }

inline fhmsg::nav_t nav(const std::string& name, double t, double x, double y, double heading) {
  fhmsg::nav_t n{};
  n.utime = utime(t);
  n.name = name;
  n.x = x;
  n.y = y;
  n.heading = heading;
  n.speed = 1;
  return n;
}

inline fhmsg::node_report_t report(const std::string& name, double t, double x, double y, double heading) {
  fhmsg::node_report_t r{};
  r.utime = utime(t);
  r.name = name;
  r.type = "kayak";
  r.x = x;
  r.y = y;
  r.heading = heading;
  r.speed = 1;
  r.mode = "ACTIVE:SURVEYING";
  r.allstop = "clear";
  return r;
}

inline fhmsg::encounter_t encounter(double t, const std::string& cls, double cpa, double x, double y) {
  fhmsg::encounter_t e{};
  e.utime = utime(t);
  e.a = "ann";
  e.b = "bob";
  e.cpa = cpa;
  e.event_class = cls;
  e.x = x;
  e.y = y;
  return e;
}

inline fhmsg::visual_t polygon(const std::string& label, std::vector<double> xs, std::vector<double> ys) {
  fhmsg::visual_t v{};
  v.utime = 0;
  v.vessel = "ann";
  v.source = "density_count";
  v.label = label;
  v.kind = "polygon";
  v.active = true;
  v.n = static_cast<int32_t>(xs.size());
  v.xs = std::move(xs);
  v.ys = std::move(ys);
  return v;
}

inline constexpr const char* kMission = R"(# mission as run, from test
name: replay_fixture
duration: 100
vessels:
  - name: ann
    group: own
    port: 7701
    helm:
      behaviors:
        - {type: waypoint, name: wpt, points: [[100, 0]]}
        - {type: density_count, name: lane_count, polygon: "40,-10:60,-10:60,10:40,10"}
  - name: bob
    group: contacts
    port: 7702
)";

// ann: (t, 0) heading 90 for t = 0..100 s at 10 Hz; bob: (50, t - 50) heading 0.
// The shoreside's NODE_REPORTs (1 Hz) are 1000 m off the NAV, so a test can tell them apart.
struct RunFixture {
  fs::path dir;
  static constexpr int kNav = 1001;
  static constexpr int kReports = 101;

  RunFixture() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = fs::path(::testing::TempDir()) /
          ("forehand_replay_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir / "logs");
    std::ofstream(dir / "mission.yaml") << kMission;
    std::ofstream(dir / "summary.json") << R"({"mission": "replay_fixture", "host": "inprocess"})";
    {
      LogWriter ann(log("ann"));
      ann.write("VISUAL", polygon("lane", {40, 60, 60, 40}, {-10, -10, 10, 10}));  // the mission's lane again
      ann.write("VISUAL", polygon("zone", {0, 10, 5}, {20, 20, 30}));
      for (int i = 0; i < kNav; ++i) ann.write("NAV", nav("ann", i * 0.1, i * 0.1, 0, 90));
    }
    {
      LogWriter bob(log("bob"));
      for (int i = 0; i < kNav; ++i) bob.write("NAV", nav("bob", i * 0.1, 50, i * 0.1 - 50, 0));
    }
    {
      LogWriter shore(log("shoreside"));
      for (int i = 0; i < kReports; ++i) {
        shore.write("NODE_REPORT", report("ann", i, 1000 + i, 0, 90));
        shore.write("NODE_REPORT", report("bob", i, 1050, i - 50, 0));
        if (i == 20) shore.write("ENCOUNTER", encounter(20, "encounter", 40, 35, -15));
        if (i == 50) shore.write("ENCOUNTER", encounter(50, "near_miss", 10, 50, 0));
        if (i == 60) shore.write("ENCOUNTER", encounter(60, "collision", 3, 55, 5));
      }
    }
  }
  ~RunFixture() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  fs::path log(const std::string& community) const { return dir / "logs" / (community + ".lcmlog"); }
};

}  // namespace forehand::replay::testing
