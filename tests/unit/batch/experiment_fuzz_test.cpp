// A seeded fuzz test of the experiment loader: mutations of the six thesis experiments go
// through load_experiment and plan_runs (every group's base mission, every drawn value applied,
// every run's mission checked), as `forehand batch` does before its first run. Only ConfigError
// may come out. Runs for 3 s (FOREHAND_FUZZ_SECONDS).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "mission/config_error.hpp"
#include "tools/batch/experiment.hpp"
#include "unit/support/yaml_fuzz.hpp"

namespace forehand::tools {
namespace {

namespace fs = std::filesystem;

using testing_support::read_file;

TEST(ExperimentFuzz, MutatedExperimentsGiveConfigErrorsOnly) {
  // The experiments name their base missions as ../thesis/..., so the scratch copy keeps that layout.
  const fs::path src = FOREHAND_SOURCE_DIR;
  const fs::path dir = fs::temp_directory_path() / ("forehand_experiment_fuzz_" + std::to_string(getpid()));
  fs::create_directories(dir / "experiments");
  fs::copy(src / "missions/thesis", dir / "thesis", fs::copy_options::recursive);
  std::vector<std::string> seeds;
  for (int b = 1; b <= 6; ++b) seeds.push_back(read_file(src / ("missions/experiments/batch" + std::to_string(b) + ".yaml")));
  const std::string file = (dir / "experiments" / "fuzz.yaml").string();
  const auto problem = [&](const std::string& text) -> std::string {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
    try {
      plan_runs(load_experiment(file), 2);
    } catch (const mission::ConfigError&) {
    } catch (const std::exception& e) {
      return std::string("uncaught ") + typeid(e).name() + ": " + e.what();
    }
    return "";
  };
  for (size_t b = 0; b < seeds.size(); ++b) {  // the shipped experiments themselves plan cleanly
    std::ofstream(file, std::ios::binary | std::ios::trunc) << seeds[b];
    EXPECT_NO_THROW(plan_runs(load_experiment(file), 2)) << "batch" << b + 1;
  }
  const auto report = testing_support::fuzz_yaml("experiment_fuzz", seeds, problem, 3);
  fs::remove_all(dir);
  EXPECT_GT(report.inputs, 20);
  for (const auto& f : report.failures) ADD_FAILURE() << f;
}

}  // namespace
}  // namespace forehand::tools
