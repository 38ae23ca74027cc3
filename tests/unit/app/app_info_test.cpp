#include "app/app.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <memory>
#include <set>
#include <sstream>
#include <string>

#include "mission/config_error.hpp"
#include "mission/mission.hpp"
#include "vehicles/vessel_apps.hpp"

namespace forehand::app {
namespace {

class AppInfoEach : public ::testing::TestWithParam<const AppInfo*> {};

std::string example_text(const AppInfo& info) {
  std::ostringstream os;
  info.example(os);
  return os.str();
}

TEST_P(AppInfoEach, DescribesItself) {
  const AppInfo& info = *GetParam();
  EXPECT_FALSE(info.kind.empty());
  EXPECT_FALSE(info.moos_name.empty());
  EXPECT_FALSE(info.synopsis.empty());
  EXPECT_TRUE(static_cast<bool>(info.example));
  EXPECT_TRUE(static_cast<bool>(info.make));
}

TEST_P(AppInfoEach, ChannelsHaveTypeMeaningAndSample) {
  const AppInfo& info = *GetParam();
  EXPECT_FALSE(info.subscribes.empty());
  EXPECT_FALSE(info.publishes.empty());
  for (const auto* list : {&info.subscribes, &info.publishes}) {
    for (const ChannelUse& c : *list) {
      SCOPED_TRACE(info.kind + " " + c.channel);
      EXPECT_FALSE(c.channel.empty());
      EXPECT_EQ(c.type.rfind("fhmsg.", 0), 0u) << c.type;
      EXPECT_GT(c.type.size(), std::string("fhmsg.").size());
      EXPECT_FALSE(c.meaning.empty());
      EXPECT_FALSE(c.sample.empty());
    }
  }
}

TEST_P(AppInfoEach, ExampleIsValidYamlWithOneVessel) {
  const AppInfo& info = *GetParam();
  const std::string text = example_text(info);
  YAML::Node doc;
  ASSERT_NO_THROW(doc = YAML::Load(text)) << text;
  ASSERT_TRUE(doc.IsMap()) << text;
  ASSERT_TRUE(doc["vessels"].IsSequence()) << text;
  ASSERT_EQ(doc["vessels"].size(), 1u) << text;
  const YAML::Node v = doc["vessels"][0];
  ASSERT_TRUE(v.IsMap()) << text;
  EXPECT_TRUE(v["name"].IsScalar()) << text;
  // The example is about this app's own block.
  EXPECT_TRUE(v[info.kind].IsMap()) << text;
}

TEST_P(AppInfoEach, ExampleBlockBuildsTheApp) {
  const AppInfo& info = *GetParam();
  const std::string text = example_text(info);
  const YAML::Node vessel = YAML::Load(text)["vessels"][0];

  // Wrap the vessel block in a whole mission, as a user pasting it would.
  YAML::Node doc(YAML::NodeType::Map);
  doc["name"] = "example_" + info.kind;
  doc["vessels"].push_back(vessel);
  YAML::Emitter e;
  e << doc;
  const std::string file = info.kind + "_example.yaml";
  mission::Mission m;
  try {
    m = mission::parse_mission(e.c_str(), file);
  } catch (const mission::ConfigError& err) {
    FAIL() << err.what() << "\n--- example:\n" << text;
  }
  ASSERT_EQ(m.vessels.size(), 1u);
  std::unique_ptr<App> a;
  try {
    a = info.make(m, m.vessels[0]);
  } catch (const mission::ConfigError& err) {
    FAIL() << err.what() << "\n--- example:\n" << text;
  }
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->kind(), info.kind);
  EXPECT_EQ(a->node(), m.vessels[0].name);
  EXPECT_GT(a->rate_hz(), 0);
  // The other apps must accept the same vessel too (their blocks default).
  EXPECT_NO_THROW(vehicles::validate_vessels(m));
}

INSTANTIATE_TEST_SUITE_P(AppInfoVessel, AppInfoEach, ::testing::ValuesIn(vehicles::vessel_apps()),
                         [](const ::testing::TestParamInfo<const AppInfo*>& p) { return p.param->kind; });

TEST(AppInfoVesselApps, SimPidHelmInIterationOrder) {
  const auto& apps = vehicles::vessel_apps();
  // sim, pid, helm, then density (its DENSITY reaches the helm's next iteration); the bridge may follow.
  ASSERT_GE(apps.size(), 4u);
  EXPECT_EQ(apps[0]->kind, "sim");
  EXPECT_EQ(apps[1]->kind, "pid");
  EXPECT_EQ(apps[2]->kind, "helm");
  EXPECT_EQ(apps[3]->kind, "density");
  std::set<std::string> kinds;
  for (const auto* a : apps) EXPECT_TRUE(kinds.insert(a->kind).second) << a->kind;
}

}  // namespace
}  // namespace forehand::app
