// A seeded fuzz test of the mission loader: mutations of the shipped missions go through
// everything `forehand run` does to a mission before it starts (parse_mission, validate_vessels,
// validate_shoreside). The only acceptable failure is a ConfigError; any other exception, or a
// crash, is a bug. Runs for 5 s (FOREHAND_FUZZ_SECONDS); every input that ever failed is kept in
// fuzz_cases/ and replayed by MissionFuzz.RegressionCases.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "mission/config_error.hpp"
#include "mission/mission.hpp"
#include "shoreside/shoreside_apps.hpp"
#include "unit/support/yaml_fuzz.hpp"
#include "vehicles/vessel_apps.hpp"

namespace forehand::mission {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = FOREHAND_SOURCE_DIR;
const fs::path kCases = kSource / "tests/unit/mission/fuzz_cases";

using testing_support::read_file;

// "" when the loader accepts the text or rejects it with a ConfigError; else what went wrong.
std::string load_problem(const std::string& text) {
  try {
    const Mission m = parse_mission(text, "fuzz.yaml");
    vehicles::validate_vessels(m);
    shoreside::validate_shoreside(m);
  } catch (const ConfigError&) {
  } catch (const std::exception& e) {
    return std::string("uncaught ") + typeid(e).name() + ": " + e.what();
  } catch (...) {
    return "uncaught non-std exception";
  }
  return "";
}

TEST(MissionFuzz, MutatedMissionsGiveConfigErrorsOnly) {
  std::vector<std::string> seeds;
  for (const char* m : {"missions/alpha.yaml", "missions/fleet/two.yaml", "missions/fleet/five.yaml",
                        "missions/thesis/batch6_density.yaml", "missions/thesis/batch6_sweep.yaml"}) {
    seeds.push_back(read_file(kSource / m));
    ASSERT_FALSE(seeds.back().empty()) << m;
    ASSERT_EQ(load_problem(seeds.back()), "") << m;
  }
  const auto report = testing_support::fuzz_yaml("mission_fuzz", seeds, load_problem, 5);
  RecordProperty("inputs", static_cast<int>(report.inputs));
  RecordProperty("inputs_per_second", static_cast<int>(static_cast<double>(report.inputs) / report.seconds));
  EXPECT_GT(report.inputs, 100);
  for (const auto& f : report.failures) ADD_FAILURE() << f << "; add it to " << kCases.string();
}

// Every input the fuzzer ever broke the loader with stays a test.
TEST(MissionFuzz, RegressionCases) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kCases)) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    EXPECT_EQ(load_problem(read_file(e.path())), "") << e.path();
  }
  EXPECT_GT(n, 0) << "no cases in " << kCases;
}

}  // namespace
}  // namespace forehand::mission
