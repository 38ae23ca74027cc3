// The MOOS-IvP alpha mission end to end on the in-process host: three laps of the survey,
// home, station keeping; and a deterministic log.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

#include "mission/mission.hpp"
#include "tools/launcher/run_inprocess.hpp"
#include "tools/rundir/run_dir.hpp"

namespace forehand::tools {
namespace {

namespace fs = std::filesystem;

std::string alpha_path() { return std::string(FOREHAND_SOURCE_DIR) + "/missions/alpha.yaml"; }

// A fresh run directory under the test temp dir, removed again on destruction.
struct ScratchRun {
  RunDir dir;
  explicit ScratchRun(const std::string& name) {
    // The pid keeps ctest -j, which runs each test in its own process, from sharing a directory.
    dir.root = fs::path(::testing::TempDir()) / ("forehand_alpha_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir.root);
  }
  ~ScratchRun() {
    std::error_code ec;
    fs::remove_all(dir.root, ec);
  }
};

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// One run of alpha shared by the tests of the suite (1500 mission seconds take a few wall seconds).
class MissionAlphaScenario : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mission_ = new mission::Mission(mission::load_mission(alpha_path()));
    run_ = new ScratchRun("shared");
    summary_ = new nlohmann::json(run_inprocess(*mission_, run_->dir, {false}));
  }
  static void TearDownTestSuite() {
    delete summary_;
    delete run_;
    delete mission_;
  }
  static mission::Mission* mission_;
  static ScratchRun* run_;
  static nlohmann::json* summary_;
};
mission::Mission* MissionAlphaScenario::mission_ = nullptr;
ScratchRun* MissionAlphaScenario::run_ = nullptr;
nlohmann::json* MissionAlphaScenario::summary_ = nullptr;

TEST_F(MissionAlphaScenario, ThreeLapsHomeThenStation) {
  ASSERT_NE(summary_, nullptr) << "the shared run failed";
  const ScratchRun& run = *run_;
  const nlohmann::json& s = *summary_;

  EXPECT_TRUE(fs::exists(run.dir.summary()));
  EXPECT_TRUE(fs::exists(run.dir.log_of("henry")));
  EXPECT_TRUE(fs::exists(run.dir.log_of("shoreside")));
  EXPECT_TRUE(fs::exists(run.dir.root / "mission.yaml"));
  EXPECT_EQ(s["mission"], "alpha");
  EXPECT_EQ(s["host"], "inprocess");
  EXPECT_TRUE(s["warnings"].empty()) << s["warnings"].dump();

  ASSERT_TRUE(s["vessels"].contains("henry")) << s.dump(2);
  const nlohmann::json& h = s["vessels"]["henry"];
  EXPECT_EQ(h["laps"].get<int>(), 3) << h.dump(2);
  EXPECT_EQ(h["waypoints_captured"].get<int>(), 16) << h.dump(2);  // 15 route points + home
  EXPECT_EQ(h["final_mode"].get<std::string>(), "ACTIVE:STATION-KEEPING") << h.dump(2);
  const double x = h["final"]["x"].get<double>();
  const double y = h["final"]["y"].get<double>();
  EXPECT_LT(std::hypot(x - 0.0, y - (-20.0)), 15.0) << "final (" << x << ", " << y << ")";

  // The mode history: deployed at the start, then surveying, returning, station keeping.
  std::vector<std::string> modes;
  for (const auto& entry : h["modes"]) modes.push_back(entry[1].get<std::string>());
  const std::vector<std::string> want{"ACTIVE:SURVEYING", "ACTIVE:RETURNING", "ACTIVE:STATION-KEEPING"};
  EXPECT_EQ(modes, want) << h["modes"].dump();
  EXPECT_GT(h["distance_m"].get<double>(), 1000.0);  // three laps of a 434 m loop, cut at the corners
}

TEST_F(MissionAlphaScenario, SameSeedGivesByteIdenticalLogs) {
  ASSERT_NE(summary_, nullptr) << "the shared run failed";
  ScratchRun again("again");
  const nlohmann::json s = run_inprocess(*mission_, again.dir, {false});
  EXPECT_EQ(s["vessels"], (*summary_)["vessels"]);
  const std::string a = read_bytes(run_->dir.log_of("henry"));
  const std::string b = read_bytes(again.dir.log_of("henry"));
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "henry.lcmlog differs between two runs with seed " << mission_->seed;
}

}  // namespace
}  // namespace forehand::tools
