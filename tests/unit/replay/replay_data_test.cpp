#include "tools/replay/replay_data.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>

#include "unit/replay/replay_fixture.hpp"

namespace forehand::replay {
namespace {

using testing::RunFixture;
namespace fs = std::filesystem;

bool any_warning(const ReplayData& d, const std::string& a, const std::string& b = "") {
  return std::any_of(d.warnings.begin(), d.warnings.end(), [&](const std::string& w) {
    return w.find(a) != std::string::npos && w.find(b) != std::string::npos;
  });
}

std::string all_warnings(const ReplayData& d) {
  std::string s;
  for (const auto& w : d.warnings) s += w + "\n";
  return s;
}

void truncate_to(const fs::path& p, double fraction) {
  fs::resize_file(p, static_cast<uintmax_t>(static_cast<double>(fs::file_size(p)) * fraction));
}

TEST(ReplayExtract, TracksComeFromEachVesselsNavInMissionOrder) {
  RunFixture f;
  const ReplayData d = extract_replay(f.dir, {});
  EXPECT_TRUE(d.warnings.empty()) << all_warnings(d);
  EXPECT_EQ(d.mission, "replay_fixture");
  EXPECT_EQ(d.host, "inprocess");
  ASSERT_EQ(d.tracks.size(), 2u);
  const Track& ann = d.tracks[0];
  const Track& bob = d.tracks[1];
  EXPECT_EQ(ann.name, "ann");
  EXPECT_EQ(ann.group, "own");
  EXPECT_EQ(bob.name, "bob");
  EXPECT_EQ(bob.group, "contacts");
  for (const Track* t : {&ann, &bob}) {
    EXPECT_EQ(t->source, "NAV");
    EXPECT_EQ(t->samples_read, size_t{RunFixture::kNav});
    ASSERT_GE(t->poses.size(), 2u);
    for (size_t i = 1; i < t->poses.size(); ++i) ASSERT_GT(t->poses[i].t, t->poses[i - 1].t);
  }
  EXPECT_DOUBLE_EQ(ann.poses.front().x, 0);
  EXPECT_NEAR(ann.poses.back().x, 100, 1e-9);
  EXPECT_DOUBLE_EQ(ann.poses.back().y, 0);
  EXPECT_DOUBLE_EQ(ann.poses.front().heading, 90);
  EXPECT_DOUBLE_EQ(bob.poses.back().heading, 0);
  EXPECT_DOUBLE_EQ(bob.poses.front().x, 50);  // NAV, not the shoreside's reports 1000 m away
  EXPECT_NEAR(bob.poses.back().y, 50, 1e-9);
  EXPECT_DOUBLE_EQ(d.t_begin, 0);
  EXPECT_NEAR(d.t_end, 100, 1e-9);
}

TEST(ReplayExtract, EncountersKeepClassCpaPlaceAndTime) {
  RunFixture f;
  const ReplayData d = extract_replay(f.dir, {});
  ASSERT_EQ(d.encounters.size(), 3u);
  const std::vector<std::string> classes = {"encounter", "near_miss", "collision"};
  const std::vector<double> times = {20, 50, 60}, cpas = {40, 10, 3}, xs = {35, 50, 55};
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(d.encounters[i].event_class, classes[i]);
    EXPECT_DOUBLE_EQ(d.encounters[i].t, times[i]);
    EXPECT_DOUBLE_EQ(d.encounters[i].cpa_m, cpas[i]);
    EXPECT_DOUBLE_EQ(d.encounters[i].x, xs[i]);
    EXPECT_EQ(d.encounters[i].a, "ann");
    EXPECT_EQ(d.encounters[i].b, "bob");
  }
}

TEST(ReplayExtract, LaneFromTheMissionAndOtherPolygonsFromVisualOnce) {
  RunFixture f;
  const ReplayData d = extract_replay(f.dir, {});
  ASSERT_EQ(d.polygons.size(), 2u);  // the VISUAL copy of the mission's lane is not drawn twice
  const Polygon& lane = d.polygons[0];
  EXPECT_EQ(lane.label, "lane");
  EXPECT_EQ(lane.source, "mission.yaml ann/lane_count");
  const std::vector<std::pair<double, double>> expected = {{40, -10}, {60, -10}, {60, 10}, {40, 10}};
  EXPECT_EQ(lane.points, expected);
  EXPECT_EQ(d.polygons[1].label, "zone");
  EXPECT_EQ(d.polygons[1].source, "VISUAL ann/density_count");
  EXPECT_EQ(d.polygons[1].points.size(), 3u);
}

TEST(ReplayExtract, LaneFromVisualWhenTheMissionHasNone) {
  RunFixture f;
  fs::remove(f.dir / "mission.yaml");
  const ReplayData d = extract_replay(f.dir, {});
  ASSERT_EQ(d.polygons.size(), 2u);
  EXPECT_EQ(d.polygons[0].label, "lane");
  EXPECT_EQ(d.polygons[0].source, "VISUAL ann/density_count");
}

TEST(ReplayExtract, WithoutMissionVesselsAreTheLogNames) {
  RunFixture f;
  fs::remove(f.dir / "mission.yaml");
  const ReplayData d = extract_replay(f.dir, {});
  EXPECT_TRUE(any_warning(d, "mission.yaml", "missing")) << all_warnings(d);
  ASSERT_EQ(d.tracks.size(), 2u);
  EXPECT_EQ(d.tracks[0].name, "ann");
  EXPECT_EQ(d.tracks[1].name, "bob");
  EXPECT_EQ(d.tracks[1].samples_read, size_t{RunFixture::kNav});
}

TEST(ReplayExtract, MissingShoresideLogLeavesTracksAndWarns) {
  RunFixture f;
  fs::remove(f.log("shoreside"));
  const ReplayData d = extract_replay(f.dir, {});
  EXPECT_TRUE(d.encounters.empty());
  ASSERT_EQ(d.tracks.size(), 2u);
  EXPECT_EQ(d.tracks[0].samples_read, size_t{RunFixture::kNav});
  EXPECT_TRUE(any_warning(d, "shoreside.lcmlog", "missing")) << all_warnings(d);
}

TEST(ReplayExtract, MissingVesselLogFallsBackToShoresideReports) {
  RunFixture f;
  fs::remove(f.log("bob"));
  const ReplayData d = extract_replay(f.dir, {});
  ASSERT_EQ(d.tracks.size(), 2u);
  EXPECT_EQ(d.tracks[0].source, "NAV");
  const Track& bob = d.tracks[1];
  EXPECT_EQ(bob.source, "NODE_REPORT");
  ASSERT_EQ(bob.samples_read, size_t{RunFixture::kReports});
  EXPECT_DOUBLE_EQ(bob.poses.front().x, 1050);
  EXPECT_TRUE(any_warning(d, "bob.lcmlog", "missing")) << all_warnings(d);
  EXPECT_TRUE(any_warning(d, "bob", "NODE_REPORT")) << all_warnings(d);
}

TEST(ReplayExtract, MissingVesselLogAndNoShoresideMeansNoTrackForThatVesselOnly) {
  RunFixture f;
  fs::remove(f.log("bob"));
  fs::remove(f.log("shoreside"));
  const ReplayData d = extract_replay(f.dir, {});
  ASSERT_EQ(d.tracks.size(), 2u);
  EXPECT_EQ(d.tracks[0].samples_read, size_t{RunFixture::kNav});
  EXPECT_TRUE(d.tracks[1].poses.empty());
  EXPECT_TRUE(any_warning(d, "bob", "no track")) << all_warnings(d);
}

TEST(ReplayExtract, TruncatedVesselLogKeepsWhatCameBefore) {
  RunFixture f;
  truncate_to(f.log("ann"), 0.5);
  const ReplayData d = extract_replay(f.dir, {});
  const Track& ann = d.tracks[0];
  EXPECT_EQ(ann.source, "NAV");
  EXPECT_GT(ann.samples_read, size_t{RunFixture::kNav} / 3);
  EXPECT_LT(ann.samples_read, size_t{RunFixture::kNav} * 2 / 3);
  EXPECT_TRUE(any_warning(d, "ann.lcmlog", "cut short: ")) << all_warnings(d);
  EXPECT_EQ(d.tracks[1].samples_read, size_t{RunFixture::kNav});
}

TEST(ReplayExtract, GarbageVesselLogIsReportedAndReplacedByReports) {
  RunFixture f;
  {
    std::mt19937 rng(3);
    std::ofstream out(f.log("bob"), std::ios::binary | std::ios::trunc);
    for (int i = 0; i < 5000; ++i) out.put(static_cast<char>(rng() & 0xff));
  }
  const ReplayData d = extract_replay(f.dir, {});
  EXPECT_TRUE(any_warning(d, "bob.lcmlog", "not an LCM log")) << all_warnings(d);
  EXPECT_EQ(d.tracks[1].source, "NODE_REPORT");
  EXPECT_EQ(d.tracks[0].samples_read, size_t{RunFixture::kNav});
}

TEST(ReplayExtract, DamageInTheMiddleOfAVesselLogLosesOnlyTheDamagedEvent) {
  RunFixture f;
  const fs::path p = f.log("bob");
  std::string bytes;
  {
    std::ifstream in(p, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // Overwrite the sync word of event 500 (every event of the fixture's log has the same size):
  // the shared reader keeps the 500 before it, skips it and goes on with the 500 after it.
  const size_t event_size = bytes.size() / RunFixture::kNav;
  ASSERT_EQ(event_size * RunFixture::kNav, bytes.size());
  const size_t at = event_size * 500;
  for (size_t i = 0; i < 10; ++i) bytes[at + 2 + i] = static_cast<char>(0xA5);
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
  const ReplayData d = extract_replay(f.dir, {});
  EXPECT_EQ(d.tracks[1].source, "NAV");
  EXPECT_EQ(d.tracks[1].samples_read, size_t{RunFixture::kNav - 1});
  EXPECT_TRUE(any_warning(d, "bob.lcmlog", "at byte " + std::to_string(at) + " (event 500;")) << all_warnings(d);
  EXPECT_TRUE(any_warning(d, "bob.lcmlog", std::to_string(event_size) + " damaged byte(s) skipped in 1 place(s)"))
      << all_warnings(d);
}

TEST(ReplayExtract, TimeWindowKeepsOnlyWhatFallsInside) {
  RunFixture f;
  ReplayOptions opt;
  opt.from = 20;
  opt.to = 55;
  const ReplayData d = extract_replay(f.dir, opt);
  ASSERT_EQ(d.encounters.size(), 2u);  // 20 and 50, not 60
  EXPECT_EQ(d.encounters[1].event_class, "near_miss");
  for (const auto& t : d.tracks) {
    ASSERT_FALSE(t.poses.empty());
    EXPECT_GE(t.poses.front().t, 20);
    EXPECT_LE(t.poses.back().t, 55);
    EXPECT_EQ(t.source, "NAV");
  }
  EXPECT_DOUBLE_EQ(d.t_begin, 20);
  EXPECT_NEAR(d.t_end, 55, 1e-9);
  EXPECT_TRUE(d.warnings.empty()) << all_warnings(d);
}

TEST(ReplayExtract, MaxPointsThinsTracksWithoutMovingThem) {
  RunFixture f;
  ReplayOptions opt;
  opt.max_points = 1'000'000;
  opt.tolerance_m = -1;  // keep every pose
  const ReplayData full = extract_replay(f.dir, opt);
  ASSERT_EQ(full.tracks[0].poses.size(), size_t{RunFixture::kNav});
  opt.max_points = 50;
  opt.tolerance_m = 0.01;
  const ReplayData d = extract_replay(f.dir, opt);
  ASSERT_EQ(d.tracks.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const Track& t = d.tracks[k];
    EXPECT_EQ(t.samples_read, size_t{RunFixture::kNav});
    ASSERT_LE(t.poses.size(), 50u);
    ASSERT_GE(t.poses.size(), 2u);
    EXPECT_DOUBLE_EQ(t.poses.front().t, 0);
    EXPECT_NEAR(t.poses.back().t, 100, 1e-9);
    EXPECT_LT(interpolation_error(full.tracks[k].poses, t.poses), 0.01);
  }
}

TEST(ReplayExtract, NotARunDirectoryIsAnError) {
  RunFixture f;
  const fs::path empty = f.dir / "empty";
  fs::create_directories(empty);
  EXPECT_THROW(extract_replay(empty, {}), NotARunDir);
  EXPECT_THROW(extract_replay(f.dir / "no_such_dir", {}), NotARunDir);
  EXPECT_THROW(extract_replay(f.dir / "mission.yaml", {}), NotARunDir);
  try {
    extract_replay(empty, {});
  } catch (const NotARunDir& e) {
    EXPECT_NE(std::string(e.what()).find("not a run directory"), std::string::npos) << e.what();
  }
}

TEST(ReplayExtract, BadOptionsAreRejected) {
  RunFixture f;
  ReplayOptions opt;
  opt.max_points = 1;
  EXPECT_THROW(extract_replay(f.dir, opt), std::invalid_argument);
  opt.max_points = 100;
  opt.from = 50;
  opt.to = 50;
  EXPECT_THROW(extract_replay(f.dir, opt), std::invalid_argument);
}

}  // namespace
}  // namespace forehand::replay
