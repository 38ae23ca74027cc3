// The batch-6 pair loads, every app of every vessel builds from it, and the two files differ
// only in nelson's DensityCount behavior.
#include <gtest/gtest.h>

#include <string>

#include "mission/mission.hpp"
#include "vehicles/vessel_apps.hpp"

namespace forehand {
namespace {

std::string path(const char* name) { return std::string(FOREHAND_SOURCE_DIR) + "/missions/thesis/" + name; }

TEST(DensityThesisMissions, Batch6PairBuilds) {
  const mission::Mission control = mission::load_mission(path("batch6_control.yaml"));
  const mission::Mission density = mission::load_mission(path("batch6_density.yaml"));
  vehicles::validate_vessels(control);
  vehicles::validate_vessels(density);
  ASSERT_EQ(control.vessels.size(), 5u);
  ASSERT_EQ(density.vessels.size(), 5u);
  EXPECT_EQ(control.vessels[0].name, "nelson");
  EXPECT_EQ(control.vessels[0].helm["behaviors"].size(), 1u);
  ASSERT_EQ(density.vessels[0].helm["behaviors"].size(), 2u);
  EXPECT_EQ(density.vessels[0].helm["behaviors"][1]["type"].as<std::string>(), "density_count");
  EXPECT_EQ(density.vessels[0].helm["behaviors"][1]["pwt"].as<double>(), 200);
  EXPECT_EQ(control.duration, 11000);
}

}  // namespace
}  // namespace forehand
