#include "tools/missiongen/traffic_mission.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>

#include "mission/mission.hpp"
#include "shoreside/shoreside_apps.hpp"
#include "tools/launcher/run_inprocess.hpp"
#include "vehicles/vessel_apps.hpp"

namespace forehand::missiongen {
namespace {

namespace fs = std::filesystem;

TrafficParams traffic(int vessels, int seed) {
  TrafficParams p;
  p.vessels = vessels;
  p.seed = seed;
  return p;
}

// The checks `forehand run` and `forehand launch` make before running (tools/forehand/mission_args.cpp).
mission::Mission load_fully(const std::string& text) {
  mission::Mission m = mission::parse_mission(text, "generated.yaml");
  vehicles::validate_vessels(m);
  shoreside::validate_shoreside(m);
  return m;
}

TEST(TrafficMission, LoadsWithOneUniquePortPerVesselAndTheOwnshipFirst) {
  for (const int n : {2, 10, 300}) {
    const mission::Mission m = load_fully(traffic_mission_yaml(traffic(n, 4)));
    ASSERT_EQ(m.vessels.size(), static_cast<size_t>(n));
    EXPECT_EQ(m.shoreside_port, 9000);
    EXPECT_EQ(m.seed, 4);
    std::set<int> ports{m.shoreside_port};
    for (size_t i = 0; i < m.vessels.size(); ++i) {
      EXPECT_EQ(m.vessels[i].port, 9001 + static_cast<int>(i)) << m.vessels[i].name;
      ports.insert(m.vessels[i].port);
    }
    EXPECT_EQ(ports.size(), static_cast<size_t>(n) + 1);
    EXPECT_EQ(m.vessels[0].name, "own");
    EXPECT_TRUE(m.vessels[0].density.IsDefined()) << "density on the ownship";
    EXPECT_EQ(m.vessels[0].helm["behaviors"].size(), 3u);  // waypoint, density_count, avd_colregs
    EXPECT_EQ(m.vessels[1].helm["behaviors"][1]["type"].as<std::string>(), "avd_colregs");
    EXPECT_FALSE(m.vessels[1].density.IsDefined());
  }
}

TEST(TrafficMission, TheLargestFleetFitsTheMissionReadersLimit) {
  EXPECT_LT(traffic_mission_yaml(traffic(kMaxVessels, 1)).size(), size_t{1} << 20);  // yaml_load.cpp: at most 1 MiB
}

TEST(TrafficMission, SameSeedSameFileOtherSeedOtherLayout) {
  EXPECT_EQ(traffic_mission_yaml(traffic(50, 3)), traffic_mission_yaml(traffic(50, 3)));
  EXPECT_NE(traffic_mission_yaml(traffic(50, 3)), traffic_mission_yaml(traffic(50, 4)));
}

TEST(TrafficMission, StartsEveryVesselInsideTheAreaAndApartFromTheOthers) {
  TrafficParams p = traffic(200, 9);
  p.area = 4000;
  const mission::Mission m = load_fully(traffic_mission_yaml(p));
  for (size_t i = 0; i < m.vessels.size(); ++i) {
    const auto& a = m.vessels[i].start;
    EXPECT_LE(std::abs(a.x), 2000) << m.vessels[i].name;
    EXPECT_LE(std::abs(a.y), 2000) << m.vessels[i].name;
    for (size_t j = 0; j < i; ++j) {
      const auto& b = m.vessels[j].start;
      EXPECT_GE(std::hypot(a.x - b.x, a.y - b.y), 39.8) << m.vessels[i].name << " and " << m.vessels[j].name;
    }
  }
}

struct BadCase {
  const char* name;
  TrafficParams params;
  const char* option;  // the option the message must name
};

// gtest names a failing case by this, not by its bytes.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class TrafficMissionBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(TrafficMissionBad, NamesTheOption) {
  try {
    traffic_mission_yaml(GetParam().params);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().option), std::string::npos) << e.what();
  }
}

TrafficParams changed(void (*change)(TrafficParams&)) {
  TrafficParams p;
  change(p);
  return p;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, TrafficMissionBad,
    ::testing::Values(BadCase{"one_vessel", changed([](TrafficParams& p) { p.vessels = 1; }), "--vessels"},
                      BadCase{"too_many", changed([](TrafficParams& p) { p.vessels = 1501; }), "--vessels"},
                      BadCase{"negative_seed", changed([](TrafficParams& p) { p.seed = -1; }), "--seed"},
                      BadCase{"tiny_area", changed([](TrafficParams& p) { p.area = 100; }), "--area"},
                      BadCase{"crowded_area", changed([](TrafficParams& p) { p.vessels = 1000; p.area = 600; }), "--area"},
                      BadCase{"zero_duration", changed([](TrafficParams& p) { p.duration = 0; }), "--duration"},
                      BadCase{"low_port", changed([](TrafficParams& p) { p.base_port = 80; }), "--base-port"},
                      BadCase{"ports_past_65535", changed([](TrafficParams& p) { p.vessels = 600; p.base_port = 65000; }),
                              "--base-port"}),
    [](const auto& tp) { return std::string(tp.param.name); });

TEST(TrafficMission, RunsOnTheInProcessHost) {
  const tools::RunDir dir{fs::path(::testing::TempDir()) / ("forehand_traffic_" + std::to_string(::getpid()))};
  fs::remove_all(dir.root);
  mission::Mission m = load_fully(traffic_mission_yaml(traffic(12, 2)));
  m.duration = 60;
  const nlohmann::json summary = tools::run_inprocess(m, dir, {false});
  ASSERT_EQ(summary["vessels"].size(), 12u);
  EXPECT_GT(summary["vessels"]["own"]["distance_m"].get<double>(), 60);  // under way at about 2.3 m/s
  EXPECT_TRUE(fs::exists(dir.root / "logs" / "v011.lcmlog"));
  std::error_code ec;
  fs::remove_all(dir.root, ec);
}

}  // namespace
}  // namespace forehand::missiongen
