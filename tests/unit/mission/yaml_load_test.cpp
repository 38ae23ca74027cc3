#include "mission/yaml_load.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "mission/config_error.hpp"
#include "mission/mission.hpp"

namespace forehand::mission {
namespace {

namespace fs = std::filesystem;

std::string error_loading(const std::string& path) {
  try {
    load_mission(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(loaded)";
}

class YamlLoadFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("forehand_yaml_load_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  fs::path dir_;
};

// /dev/zero never ends: the loader must refuse it before reading, not hang or fill memory.
TEST_F(YamlLoadFiles, DevZeroIsNotARegularFile) {
  EXPECT_EQ(error_loading("/dev/zero"), "/dev/zero: the mission file is not a regular file");
}

TEST_F(YamlLoadFiles, DirectoryAndFifoAreNotRegularFiles) {
  EXPECT_EQ(error_loading(dir_.string()), dir_.string() + ": the mission file is not a regular file");
  const std::string fifo = (dir_ / "fifo.yaml").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_loading(fifo), fifo + ": the mission file is not a regular file");  // and does not block on open
}

TEST_F(YamlLoadFiles, MissingFileNamesThePath) {
  const std::string p = (dir_ / "none.yaml").string();
  EXPECT_EQ(error_loading(p), p + ": cannot read the mission file (missing or unreadable)");
}

TEST_F(YamlLoadFiles, FileOverOneMebibyteIsRefused) {
  // A valid mission padded with a comment to just over the limit.
  std::string text = "name: t\nvessels:\n  - name: a\n#";
  text += std::string(kMaxYamlFileBytes + 1 - text.size(), 'x');
  ASSERT_EQ(text.size(), kMaxYamlFileBytes + 1);
  const std::string big = write("big.yaml", text);
  EXPECT_EQ(error_loading(big), big + ": the mission file is larger than 1 MiB; allowed: at most 1048576 bytes");
  text.pop_back();  // exactly at the limit: accepted
  const std::string edge = write("edge.yaml", text);
  EXPECT_EQ(load_mission(edge).vessels.size(), 1u);
}

TEST_F(YamlLoadFiles, ReadStopsAtTheLimitPlusOne) {
  const std::string p = write("ten.yaml", "0123456789");
  EXPECT_EQ(read_yaml_text(p, "mission file", 10), "0123456789");
  EXPECT_THROW(read_yaml_text(p, "mission file", 9), ConfigError);
}

TEST(YamlDuplicateKeys, InsideSequencesAndFlowMappings) {
  try {
    parse_yaml("vessels:\n  - name: a\n  - {name: b, port: 1, port: 2}\n", "m.yaml");
    FAIL() << "duplicate accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "m.yaml:3: vessels[1].port: duplicate key (first at line 3); allowed: each key once in a mapping");
  }
  EXPECT_NO_THROW(parse_yaml("a: {x: 1}\nb: {x: 1}\nc: [{x: 1}, {x: 2}]\n", "m.yaml"));  // same key, different mappings
}

// An alias is the anchored node itself: nested aliases ("billion laughs") give 9^12 paths through
// a hundred nodes, and the check must visit each node once, not each path.
TEST(YamlDuplicateKeys, NestedAliasesAreCheckedOnceEach) {
  std::string text = "a: &a [x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 12; ++i) {
    const std::string prev = i == 1 ? "a" : "b" + std::to_string(i - 1);
    text += "b" + std::to_string(i) + ": &b" + std::to_string(i) + " [";
    for (int k = 0; k < 9; ++k) text += (k ? ", *" : "*") + prev;
    text += "]\n";
  }
  EXPECT_NO_THROW(parse_yaml(text, "laughs.yaml"));
  EXPECT_THROW(parse_yaml(text + "c: {d: *a, d: 2}\n", "laughs.yaml"), ConfigError);
}

}  // namespace
}  // namespace forehand::mission
