// The five-vessel thesis mission with batch 5 parameters (missions/thesis/batch5_density.yaml:
// DensityCount on nelson, AvdColregs on every vessel, the contacts avoiding nelson only) runs
// three simulated hours on the in-process host without a collision, and the avoidance really
// engaged: nelson met the contacts at close range many times.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "mission/mission.hpp"
#include "tools/launcher/run_inprocess.hpp"
#include "tools/rundir/run_dir.hpp"

namespace forehand::tools {
namespace {

namespace fs = std::filesystem;

TEST(ThesisColregsScenario, Batch5ThreeHoursWithoutCollision) {
  mission::Mission m = mission::load_mission(std::string(FOREHAND_SOURCE_DIR) + "/missions/thesis/batch5_density.yaml");
  m.duration = 3 * 3600;
  RunDir dir;
  dir.root = fs::path(::testing::TempDir()) / ("forehand_batch5_" + std::to_string(::getpid()));
  fs::remove_all(dir.root);
  const nlohmann::json s = run_inprocess(m, dir, {false});
  const auto& e = s["encounters"];
  std::printf("batch 5, 3 h: %d encounters (avg %.1f m), %d near misses, %d collisions, nelson %d laps\n",
              e["encounters"].get<int>(), e.value("encounter_avg_m", 0.0), e["near_misses"].get<int>(),
              e["collisions"].get<int>(), s["vessels"]["nelson"]["laps"].get<int>());
  EXPECT_EQ(e["collisions"].get<int>(), 0) << e.dump();
  EXPECT_GE(e["encounters"].get<int>(), 20) << "too few encounters for the test to mean anything";
  EXPECT_GE(s["vessels"]["nelson"]["laps"].get<int>(), 10) << "nelson stopped shuttling";
  std::error_code ec;
  fs::remove_all(dir.root, ec);
}

}  // namespace
}  // namespace forehand::tools
