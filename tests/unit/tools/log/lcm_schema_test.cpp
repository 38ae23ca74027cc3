// The log tools' decoder reads the project's .lcm files: every struct's fingerprint equals what
// lcm-gen's code computes, every type decodes to the values that were encoded (arrays, nested
// structs, booleans, small ints, floats), and bad bytes or bad definitions are errors, never a crash.
#include "tools/log/lcm_schema.hpp"

#include <fhmsg/actuation_t.hpp>
#include <fhmsg/appcast_t.hpp>
#include <fhmsg/command_ack_t.hpp>
#include <fhmsg/command_t.hpp>
#include <fhmsg/density_sweep_t.hpp>
#include <fhmsg/density_t.hpp>
#include <fhmsg/desired_t.hpp>
#include <fhmsg/encounter_t.hpp>
#include <fhmsg/helm_goal_t.hpp>
#include <fhmsg/helm_state_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <fhmsg/relayed_report_t.hpp>
#include <fhmsg/visual_t.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace forehand::logtools {
namespace {

template <class T>
std::vector<uint8_t> encode(const T& m) {
  std::vector<uint8_t> b(static_cast<size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

template <class T>
void expect_fingerprint(const char* name) {
  const LcmStruct* s = LcmSchema::project().find(name);
  ASSERT_NE(s, nullptr) << name;
  EXPECT_EQ(s->fingerprint, static_cast<uint64_t>(T::getHash())) << name;
}

TEST(LcmSchema, FingerprintsEqualLcmGensForEveryProjectType) {
  EXPECT_EQ(LcmSchema::project().structs().size(), 14u);  // one per lcmtypes/*.lcm
  expect_fingerprint<fhmsg::actuation_t>("fhmsg.actuation_t");
  expect_fingerprint<fhmsg::appcast_t>("fhmsg.appcast_t");
  expect_fingerprint<fhmsg::command_ack_t>("fhmsg.command_ack_t");
  expect_fingerprint<fhmsg::command_t>("fhmsg.command_t");
  expect_fingerprint<fhmsg::density_sweep_t>("fhmsg.density_sweep_t");
  expect_fingerprint<fhmsg::density_t>("fhmsg.density_t");
  expect_fingerprint<fhmsg::desired_t>("fhmsg.desired_t");
  expect_fingerprint<fhmsg::encounter_t>("fhmsg.encounter_t");
  expect_fingerprint<fhmsg::helm_goal_t>("fhmsg.helm_goal_t");
  expect_fingerprint<fhmsg::helm_state_t>("fhmsg.helm_state_t");
  expect_fingerprint<fhmsg::nav_t>("fhmsg.nav_t");
  expect_fingerprint<fhmsg::node_report_t>("fhmsg.node_report_t");
  expect_fingerprint<fhmsg::relayed_report_t>("fhmsg.relayed_report_t");  // has a nested struct
  expect_fingerprint<fhmsg::visual_t>("fhmsg.visual_t");
}

TEST(LcmSchema, DecodesArraysNestedStructsAndEveryPrimitive) {
  fhmsg::visual_t v{};
  v.utime = 1500000;
  v.vessel = "henry";
  v.kind = "polygon";
  v.active = true;
  v.n = 3;
  v.xs = {1.5, -2.25, 1e300};
  v.ys = {0.1, 0.2, 0.3};
  std::string error;
  const auto b = encode(v);
  const auto j = LcmSchema::project().decode(b.data(), static_cast<int>(b.size()), error);
  ASSERT_TRUE(j) << error;
  EXPECT_EQ((*j)["utime"], 1500000);
  EXPECT_EQ((*j)["vessel"], "henry");
  EXPECT_EQ((*j)["active"], true);
  EXPECT_EQ((*j)["xs"][1].get<double>(), -2.25);
  EXPECT_EQ((*j)["xs"][2].get<double>(), 1e300);
  EXPECT_EQ((*j)["ys"][0].get<double>(), 0.1);
  EXPECT_EQ(j->begin().key(), "utime");  // declaration order kept

  fhmsg::relayed_report_t r{};
  r.to = {"abe", "cal"};
  r.num_to = 2;
  r.report.name = "ben";
  r.report.x = 80;
  r.report.index = -7;
  const auto rb = encode(r);
  const auto rj = LcmSchema::project().decode(rb.data(), static_cast<int>(rb.size()), error);
  ASSERT_TRUE(rj) << error;
  EXPECT_EQ((*rj)["to"], nlohmann::json::array({"abe", "cal"}));
  EXPECT_EQ((*rj)["report"]["name"], "ben");
  EXPECT_EQ((*rj)["report"]["x"].get<double>(), 80.0);
  EXPECT_EQ((*rj)["report"]["index"], -7);

  fhmsg::density_sweep_t d{};
  d.num_cells = 2;
  d.peak = {-3, 32000};
  d.utility = {100.0f, 0.5f};
  d.min_range = {-1.0f, 12.25f};
  const auto db = encode(d);
  const auto dj = LcmSchema::project().decode(db.data(), static_cast<int>(db.size()), error);
  ASSERT_TRUE(dj) << error;
  EXPECT_EQ((*dj)["peak"][0], -3);
  EXPECT_EQ((*dj)["peak"][1], 32000);
  EXPECT_FLOAT_EQ((*dj)["min_range"][1].get<float>(), 12.25f);

  fhmsg::nav_t n{};
  n.x = std::nan("");
  const auto nb = encode(n);
  const auto nj = LcmSchema::project().decode(nb.data(), static_cast<int>(nb.size()), error);
  ASSERT_TRUE(nj) << error;
  EXPECT_EQ((*nj)["x"], "nan");  // JSON has no NaN: kept as text, not lost
}

TEST(LcmSchema, CutExtendedOrForeignBytesAreErrors) {
  fhmsg::visual_t v{};
  v.n = 2;
  v.xs = {1, 2};
  v.ys = {3, 4};
  auto b = encode(v);
  std::string error;
  for (size_t cut = 0; cut < b.size(); ++cut) {
    EXPECT_FALSE(LcmSchema::project().decode(b.data(), static_cast<int>(cut), error)) << cut;
  }
  b.push_back(0);
  EXPECT_FALSE(LcmSchema::project().decode(b.data(), static_cast<int>(b.size()), error));
  EXPECT_NE(error.find("left over"), std::string::npos) << error;
  b.pop_back();
  b[8 + 8 + 3] = 0x7f;  // the vessel string's length: far past the end
  EXPECT_FALSE(LcmSchema::project().decode(b.data(), static_cast<int>(b.size()), error));
  const std::vector<uint8_t> foreign{1, 2, 3, 4, 5, 6, 7, 8, 9};
  EXPECT_FALSE(LcmSchema::project().decode(foreign.data(), 9, error));
  EXPECT_EQ(error, "unknown fingerprint");
}

TEST(LcmSchema, MutatedMessagesNeverCrashOrReadOutside) {
  // Seeded: each of a few message kinds with bytes flipped, lengths planted and cuts; decode
  // either succeeds or says why. (Under ASan/valgrind this also proves no read past the end.)
  fhmsg::visual_t v{};
  v.vessel = "henry";
  v.n = 3;
  v.xs = {1, 2, 3};
  v.ys = {4, 5, 6};
  fhmsg::relayed_report_t r{};
  r.report.name = "ben";
  fhmsg::appcast_t a{};
  a.num_lines = 2;
  a.lines = {"one", "two"};
  const std::vector<std::vector<uint8_t>> seeds{encode(v), encode(r), encode(a)};
  uint64_t x = 88172645463325252ull;
  auto next = [&] { return x ^= x << 13, x ^= x >> 7, x ^= x << 17; };
  int decoded = 0;
  for (int i = 0; i < 3000; ++i) {
    std::vector<uint8_t> b = seeds[next() % seeds.size()];
    for (int k = 0, n = 1 + static_cast<int>(next() % 4); k < n; ++k) {
      const size_t at = 8 + next() % (b.size() - 8);  // keep the fingerprint: reach the field decoder
      b[at] = next() % 3 == 0 ? 0xff : static_cast<uint8_t>(next());
    }
    if (next() % 4 == 0) b.resize(8 + next() % (b.size() - 7));
    std::string error;
    decoded += LcmSchema::project().decode(b.data(), static_cast<int>(b.size()), error).has_value();
  }
  EXPECT_GT(decoded, 0);  // some mutations only change values: still messages
}

TEST(LcmSchema, BadDefinitionsNameFileAndLine) {
  auto fails = [](const std::string& text, const std::string& part) {
    try {
      LcmSchema s;
      s.add(text, "x.lcm");
      s.finish();
    } catch (const SchemaError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "no error for: " << text;
  };
  fails("package p;\nstruct a {\n  double xs[n];\n}\n", "x.lcm:3: array size 'n' is not an earlier member");
  fails("struct a {\n  mystery_t m;\n}\n", "a.m: unknown type mystery_t");
  fails("struct a {\n  double x\n}\n", "x.lcm:3: expected ';'");
  fails("struct a { double x; } struct a { double y; }", "defined twice");
  fails("struct a { double x = 1; }", "unexpected '='");
}

}  // namespace
}  // namespace forehand::logtools
