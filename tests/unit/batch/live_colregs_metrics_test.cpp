// A batch run's COLREGS metrics come from the NAV samples tallied live as the logs are written.
// Reading the same run's logs back (forehand colregs RUN_DIR) must give the very same figures.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "mission/mission.hpp"
#include "tools/batch/run_row.hpp"
#include "tools/launcher/run_inprocess.hpp"

namespace forehand::tools {
namespace {

namespace fs = std::filesystem;

TEST(LiveColregsMetrics, EqualTheMetricsReadFromTheLogs) {
  const RunDir dir{fs::path(::testing::TempDir()) / ("forehand_live_colregs_" + std::to_string(::getpid()))};
  fs::remove_all(dir.root);
  mission::Mission m = mission::load_mission(std::string(FOREHAND_SOURCE_DIR) + "/missions/thesis/batch6_density.yaml");
  m.duration = 900;
  std::map<std::string, std::vector<geom::TrackPoint>> nav;
  InProcessOptions o;
  o.progress = false;
  o.nav_tracks = &nav;
  run_inprocess(m, dir, o);
  ASSERT_EQ(nav.size(), m.vessels.size());
  EXPECT_GT(nav.at("nelson").size(), 1000u);

  nlohmann::json live{{"metrics", nlohmann::json::object()}}, read_back = live;
  add_colregs_metrics(live, dir.root, "nelson", m, nav);
  add_colregs_metrics(read_back, dir.root, "nelson");
  EXPECT_GT(read_back["metrics"]["colregs_encounters"].get<int>(), 0) << "no encounter to compare";
  EXPECT_EQ(live, read_back) << "live:\n" << live.dump(1) << "\nread back:\n" << read_back.dump(1);

  // A vessel without NAV samples: its track comes from the logs after all, as forehand colregs reads it.
  nav.at("abe").clear();
  nlohmann::json fallback{{"metrics", nlohmann::json::object()}};
  add_colregs_metrics(fallback, dir.root, "nelson", m, nav);
  EXPECT_EQ(fallback, read_back);
  std::error_code ec;
  fs::remove_all(dir.root, ec);
}

}  // namespace
}  // namespace forehand::tools
