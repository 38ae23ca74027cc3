// The mission digest tells two files apart and agrees for the same file, whatever overrides the
// loader's caller applies afterwards.
#include "mission/mission_digest.hpp"

#include <gtest/gtest.h>

namespace forehand::mission {
namespace {

const char* kA = "name: d\nvessels:\n  - name: alder\n    port: 7701\n    start: {x: 0, y: 0, heading: 0}\n";
const char* kB = "name: d\nvessels:\n  - name: alder\n    port: 7801\n    start: {x: 0, y: 0, heading: 0}\n";

TEST(MissionDigest, SameFileSameDigestOtherPortsOtherDigest) {
  Mission a = parse_mission(kA, "a.yaml");
  const Mission a2 = parse_mission(kA, "elsewhere/a.yaml");
  const Mission b = parse_mission(kB, "b.yaml");
  EXPECT_EQ(mission_digest(a), mission_digest(a2));
  EXPECT_NE(mission_digest(a), mission_digest(b));
  EXPECT_EQ(a.id, b.id);  // the case the digest is for: one id, two files
  const std::string before = mission_digest(a);
  a.duration = 5;  // --duration on the command line: the document as read is unchanged
  EXPECT_EQ(mission_digest(a), before);
  EXPECT_EQ(before.size(), 16u);
}

TEST(MissionDigest, KnownValues) {
  // FNV-1a 64 of "" and "a": stable across compilers and machines.
  EXPECT_EQ(text_digest(""), "cbf29ce484222325");
  EXPECT_EQ(text_digest("a"), "af63dc4c8601ec8c");
}

}  // namespace
}  // namespace forehand::mission
