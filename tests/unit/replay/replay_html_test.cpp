#include "tools/replay/replay_html.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "unit/replay/replay_fixture.hpp"

namespace forehand::replay {
namespace {

using testing::RunFixture;

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

// The JSON the page carries, cut out of the page the way a browser's parser would see it.
nlohmann::json embedded_json(const std::string& page) {
  const std::string open = "<script id=\"fleet-data\" type=\"application/json\">";
  const size_t from = page.find(open);
  EXPECT_NE(from, std::string::npos);
  const size_t start = from + open.size();
  const size_t end = page.find("</script", start);
  return nlohmann::json::parse(page.substr(start, end - start));
}

TEST(ReplayHtml, PageIsSelfContainedAndCarriesTheRun) {
  RunFixture f;
  const ReplayData d = extract_replay(f.dir, {});
  const std::string page = render_html(d);
  for (const char* external : {"http://", "https://", "<link", " src=", "@import", "url(", "fetch(", "XMLHttpRequest"}) {
    EXPECT_EQ(page.find(external), std::string::npos) << "page references something outside itself: " << external;
  }
  EXPECT_EQ(page.find("__FLEET_DATA__"), std::string::npos);
  const nlohmann::json j = embedded_json(page);
  EXPECT_EQ(j["mission"], "replay_fixture");
  ASSERT_EQ(j["vessels"].size(), 2u);
  EXPECT_EQ(j["vessels"][0]["name"], "ann");
  EXPECT_EQ(j["vessels"][0]["samples_read"], RunFixture::kNav);
  EXPECT_EQ(j["vessels"][0]["t"].size(), d.tracks[0].poses.size());
  EXPECT_DOUBLE_EQ(j["vessels"][0]["x"].back().get<double>(), 100);
  EXPECT_DOUBLE_EQ(j["vessels"][1]["h"].back().get<double>(), 0);
  EXPECT_EQ(j["vessels"][0]["colour"], track_colour(0));
  EXPECT_EQ(j["vessels"][1]["colour"], track_colour(1));
  ASSERT_EQ(j["encounters"].size(), 3u);
  EXPECT_EQ(j["encounters"][2]["class"], "collision");
  EXPECT_EQ(j["polygons"][0]["label"], "lane");
  EXPECT_EQ(j["class_colours"]["near_miss"], encounter_colour("near_miss"));
}

TEST(ReplayHtml, NumbersAreRoundedSoLongRunsStaySmall) {
  ReplayData d;
  d.tracks.push_back({"ann", "", "NAV", 1, {{1.23456, 10.987654, -3.14159, 359.96, 2.345678}}});
  const nlohmann::json j = to_page_json(d);
  EXPECT_DOUBLE_EQ(j["vessels"][0]["t"][0].get<double>(), 1.23);
  EXPECT_DOUBLE_EQ(j["vessels"][0]["x"][0].get<double>(), 10.99);
  EXPECT_DOUBLE_EQ(j["vessels"][0]["y"][0].get<double>(), -3.14);
  EXPECT_DOUBLE_EQ(j["vessels"][0]["h"][0].get<double>(), 360.0);
  EXPECT_DOUBLE_EQ(j["vessels"][0]["v"][0].get<double>(), 2.35);
}

TEST(ReplayHtml, NamesCannotEndTheScriptBlock) {
  ReplayData d;
  d.tracks.push_back({"</script><script>alert(1)</script>", "", "NAV", 1, {{0, 0, 0, 0, 0}}});
  d.warnings.push_back("<!-- a warning </script>");
  const std::string page = render_html(d);
  // The template's own two script blocks, nothing more.
  EXPECT_EQ(count(page, "</script"), 2u);
  EXPECT_EQ(embedded_json(page)["vessels"][0]["name"], "</script><script>alert(1)</script>");
}

TEST(ReplayHtml, InvalidUtf8FromADamagedLogDoesNotThrow) {
  ReplayData d;
  d.tracks.push_back({std::string("bad\xff\xfe", 5), "", "NAV", 1, {{0, 0, 0, 0, 0}}});
  EXPECT_NO_THROW(render_html(d));
}

TEST(ReplayHtml, TrackColoursAreDistinctFromEachOtherAndFromEncounterClasses) {
  std::set<std::string> seen;
  for (size_t i = 0; i < 10; ++i) EXPECT_TRUE(seen.insert(track_colour(i)).second) << track_colour(i);
  for (const char* c : {"encounter", "near_miss", "collision"}) EXPECT_EQ(seen.count(encounter_colour(c)), 0u);
  EXPECT_EQ(track_colour(10), track_colour(0));
}

}  // namespace
}  // namespace forehand::replay
