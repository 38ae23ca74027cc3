// The in-process host summarises a run live, from the events as they are logged. Reading the
// same run's logs back must give the very same summary.json figures.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "mission/mission.hpp"
#include "tools/launcher/run_inprocess.hpp"
#include "tools/summary/summary.hpp"

namespace forehand::tools {
namespace {

namespace fs = std::filesystem;

TEST(LiveSummary, EqualsTheSummaryReadFromTheLogs) {
  const RunDir dir{fs::path(::testing::TempDir()) / ("forehand_live_summary_" + std::to_string(::getpid()))};
  fs::remove_all(dir.root);
  mission::Mission m = mission::load_mission(std::string(FOREHAND_SOURCE_DIR) + "/missions/thesis/batch6_density.yaml");
  m.duration = 400;
  nlohmann::json live = run_inprocess(m, dir, {false});
  nlohmann::json read_back = summarize_run(dir, m, "inprocess");
  // Only the wall-clock figures are the live run's own.
  live.erase("wall_s");
  live.erase("sim_seconds_per_wall_second");
  EXPECT_GT(live["vessels"]["nelson"]["log_events"].get<int64_t>(), 1000);
  EXPECT_GT(live["vessels"]["nelson"]["distance_m"].get<double>(), 100);
  EXPECT_FALSE(live["app_rates"].empty());
  EXPECT_EQ(live, read_back) << "live:\n" << live.dump(1) << "\nread back:\n" << read_back.dump(1);
  std::error_code ec;
  fs::remove_all(dir.root, ec);
}

}  // namespace
}  // namespace forehand::tools
