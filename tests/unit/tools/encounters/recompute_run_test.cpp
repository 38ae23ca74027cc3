// `forehand encounters` on a real in-process run of thesis batch 6 (density group, 900 s):
// recomputing with the run's own ranges reproduces the logged tally event for event, and a
// log cut in the middle of an event is handled.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "mission/mission.hpp"
#include "tools/encounters/encounter_analysis.hpp"
#include "tools/encounters/encounter_report.hpp"
#include "tools/launcher/run_inprocess.hpp"
#include "log/log_reader.hpp"

namespace forehand::tools::encounters {
namespace {

namespace fs = std::filesystem;

bool same(const EventRow& l, const EventRow& r) {
  return l.t == r.t && l.a == r.a && l.b == r.b && l.cpa_m == r.cpa_m && l.event_class == r.event_class && l.x == r.x &&
         l.y == r.y;
}

class EncountersOfARun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new RunDir{fs::path(::testing::TempDir()) / ("forehand_encounters_run_" + std::to_string(::getpid()))};
    fs::remove_all(dir_->root);
    mission::Mission m = mission::load_mission(std::string(FOREHAND_SOURCE_DIR) + "/missions/thesis/batch6_density.yaml");
    m.duration = 900;  // nine events by then, one a collision; keeps the test short
    summary_ = new nlohmann::json(run_inprocess(m, *dir_, {false}));
    logged_ = new Analysis(analyse({dir_->root.string()}, {}));
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_->root, ec);
    delete logged_;
    delete summary_;
    delete dir_;
  }
  static Options with_ranges(double enc, double near, double coll) {
    Options o;
    o.ranges = Ranges{enc, near, coll};
    return o;
  }
  static RunDir* dir_;
  static nlohmann::json* summary_;
  static Analysis* logged_;
};
RunDir* EncountersOfARun::dir_ = nullptr;
nlohmann::json* EncountersOfARun::summary_ = nullptr;
Analysis* EncountersOfARun::logged_ = nullptr;

TEST_F(EncountersOfARun, RecomputingWithTheRunsOwnRangesReproducesTheLoggedTally) {
  ASSERT_TRUE(logged_->errors.empty());
  EXPECT_TRUE(logged_->warnings.empty());
  ASSERT_GE(logged_->events.size(), 2u) << "the run should have encounters to compare";
  const Analysis again = analyse({dir_->root.string()}, with_ranges(70, 15, 5));  // batch 6's ranges
  ASSERT_TRUE(again.errors.empty());
  EXPECT_TRUE(again.warnings.empty());  // the run's mission.yaml gave the groups and hysteresis
  ASSERT_EQ(again.events.size(), logged_->events.size());
  for (size_t i = 0; i < again.events.size(); ++i) EXPECT_TRUE(same(again.events[i], logged_->events[i])) << "event " << i;
  EXPECT_EQ(format_terse(again), format_terse(*logged_));
  EXPECT_EQ(exit_code(again), exit_code(*logged_));
  // summary.json's block is the same tally.
  EXPECT_EQ((*summary_)["encounters"], figures_json(logged_->events));
}

// MOOS counting of the same run: summary.json's "encounters_moos" (tallied live as the logs were
// written) is the recomputation from the logs, event for event. The sampled CPA of a pass is
// never smaller than its true CPA, and MOOS misses the first pass of every pair (its running
// maximum starts at 0), so every MOOS event has a CPA event of the same pair no farther off.
TEST_F(EncountersOfARun, MoosSemanticsLiveAndFromTheLogsAgree) {
  Options o;
  o.semantics = Semantics::moos;
  const Analysis moos = analyse({dir_->root.string()}, o);
  ASSERT_TRUE(moos.errors.empty());
  EXPECT_TRUE(moos.warnings.empty());
  ASSERT_EQ(moos.notes.size(), 1u);
  EXPECT_NE(moos.notes[0].find("rounds every 0.25 s"), std::string::npos) << moos.notes[0];
  EXPECT_EQ((*summary_)["encounters_moos"], figures_json(moos.events));
  EXPECT_LE(moos.events.size(), logged_->events.size());
  for (const auto& m : moos.events) {
    bool matched = false;
    for (const auto& c : logged_->events) matched = matched || (c.a == m.a && c.b == m.b && c.cpa_m <= m.cpa_m + 1e-9);
    EXPECT_TRUE(matched) << m.a << "/" << m.b << " at " << m.t << " cpa " << m.cpa_m;
  }
}

// The passes do not depend on encounter_range, only which of them are events: smaller ranges give
// exactly the logged events within them, reclassified.
TEST_F(EncountersOfARun, SmallerRangesGiveTheLoggedPassesWithinThem) {
  const Analysis small = analyse({dir_->root.string()}, with_ranges(40, 20, 10));
  std::vector<EventRow> expected;
  for (auto e : logged_->events) {
    if (e.cpa_m > 40) continue;
    e.event_class = e.cpa_m <= 10 ? "collision" : e.cpa_m <= 20 ? "near_miss" : "encounter";
    expected.push_back(e);
  }
  ASSERT_EQ(small.events.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_TRUE(same(small.events[i], expected[i])) << "event " << i;
}

// batch 6 counts only ownship-contact pairs (ignore_groups: contacts). A bare log without the
// mission counts the contacts' passes of each other too.
TEST_F(EncountersOfARun, TheRunsIgnoreGroupsApplyAndOwnshipFilters) {
  for (const auto& e : logged_->events) EXPECT_TRUE(e.a == "nelson" || e.b == "nelson") << e.a << "/" << e.b;
  const Analysis bare = analyse({dir_->log_of("shoreside").string()}, with_ranges(70, 15, 5));
  EXPECT_GT(bare.events.size(), logged_->events.size());
  Options own = with_ranges(70, 15, 5);
  own.ownship = "abe";
  const Analysis abe = analyse({dir_->root.string()}, own);
  for (const auto& e : abe.events) EXPECT_TRUE(e.a == "abe" && e.b == "nelson");
  size_t with_abe = 0;
  for (const auto& e : logged_->events) with_abe += e.a == "abe";
  EXPECT_EQ(abe.events.size(), with_abe);
}

// Cut the shoreside log in the middle of its k-th ENCOUNTER event: a warning names the byte where
// that event starts, and the report is the k events before it.
TEST_F(EncountersOfARun, ALogCutInTheMiddleOfAnEventKeepsEverythingBeforeIt) {
  ASSERT_GE(logged_->events.size(), 2u);
  const fs::path cut = dir_->root / "cut.lcmlog";
  fs::copy_file(dir_->log_of("shoreside"), cut, fs::copy_options::overwrite_existing);
  // The log order of ENCOUNTER events is the order the app published them: by time here.
  std::vector<std::pair<int64_t, int64_t>> spans;  // start, size of each ENCOUNTER event
  {
    logs::LogReader r(cut);
    while (const lcm::LogEvent* ev = r.next())
      if (ev->channel == "ENCOUNTER") spans.emplace_back(r.last_offset(), static_cast<int64_t>(28 + ev->channel.size()) + ev->datalen);
  }
  ASSERT_EQ(spans.size(), logged_->events.size());
  const size_t k = spans.size() / 2;
  fs::resize_file(cut, static_cast<uintmax_t>(spans[k].first + spans[k].second / 2));

  const Analysis a = analyse({cut.string()}, {});
  ASSERT_TRUE(a.errors.empty());
  ASSERT_EQ(a.warnings.size(), 1u);
  EXPECT_NE(a.warnings[0].find("event cut short"), std::string::npos) << a.warnings[0];
  EXPECT_NE(a.warnings[0].find("at byte " + std::to_string(spans[k].first) + " (event "), std::string::npos) << a.warnings[0];
  EXPECT_NE(a.warnings[0].find("last good event at log time"), std::string::npos) << a.warnings[0];
  ASSERT_EQ(a.events.size(), k);
  for (size_t i = 0; i < k; ++i) EXPECT_TRUE(same(a.events[i], logged_->events[i])) << "event " << i;

  // Recomputed from the reports before the cut: a subset of the full run's events.
  Options o = with_ranges(70, 15, 5);
  o.mission = dir_->root / "mission.yaml";
  const Analysis re = analyse({cut.string()}, o);
  ASSERT_FALSE(re.warnings.empty());
  EXPECT_NE(re.warnings[0].find("at byte"), std::string::npos);
  EXPECT_GE(re.events.size(), k);
  for (const auto& e : re.events) {
    bool found = false;
    for (const auto& f : logged_->events) found = found || same(e, f);
    EXPECT_TRUE(found) << e.a << "/" << e.b << " at " << e.t;
  }
}

}  // namespace
}  // namespace forehand::tools::encounters
