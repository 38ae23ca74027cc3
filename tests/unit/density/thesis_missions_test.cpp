// The batch 5 and 6 pairs load, every app of every vessel builds from them, the two files of a
// pair differ only in nelson's DensityCount behavior, and every vessel carries the AvdColregs
// template (the contacts avoiding nelson only).
#include <gtest/gtest.h>

#include <string>

#include "mission/mission.hpp"
#include "vehicles/vessel_apps.hpp"

namespace forehand {
namespace {

std::string path(const char* name) { return std::string(FOREHAND_SOURCE_DIR) + "/missions/thesis/" + name; }

class DensityThesisMissions : public ::testing::TestWithParam<int> {};

TEST_P(DensityThesisMissions, PairBuilds) {
  const std::string batch = "batch" + std::to_string(GetParam());
  const mission::Mission control = mission::load_mission(path((batch + "_control.yaml").c_str()));
  const mission::Mission density = mission::load_mission(path((batch + "_density.yaml").c_str()));
  vehicles::validate_vessels(control);
  vehicles::validate_vessels(density);
  ASSERT_EQ(control.vessels.size(), 5u);
  ASSERT_EQ(density.vessels.size(), 5u);
  EXPECT_EQ(control.vessels[0].name, "nelson");
  ASSERT_EQ(control.vessels[0].helm["behaviors"].size(), 2u);
  ASSERT_EQ(density.vessels[0].helm["behaviors"].size(), 3u);
  EXPECT_EQ(density.vessels[0].helm["behaviors"][1]["type"].as<std::string>(), "density_count");
  EXPECT_EQ(density.vessels[0].helm["behaviors"][1]["pwt"].as<double>(), 200);
  EXPECT_EQ(control.duration, 11000);
  for (const auto* m : {&control, &density}) {
    for (const auto& v : m->vessels) {
      const YAML::Node avd = v.helm["behaviors"][v.helm["behaviors"].size() - 1];
      EXPECT_EQ(avd["type"].as<std::string>(), "avd_colregs") << v.name;
      EXPECT_EQ(avd["pwt"].as<double>(), 300) << v.name;
      if (v.name != "nelson") {
        EXPECT_EQ(avd["match_group"].as<std::string>(), "own") << v.name;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Batches, DensityThesisMissions, ::testing::Values(5, 6));

}  // namespace
}  // namespace forehand
