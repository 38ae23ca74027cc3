// forehand log on a real in-process run: `csv` of NAV is, row for row, what the simulator
// published (captured as it went out); `info` counts every channel; `clip` writes a valid log of
// exactly its window; `grep` finds decoded text; a cut log is a warning, not an error.
#include "tools/log/log_tools.hpp"

#include <fhmsg/nav_t.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "host/inprocess_host.hpp"
#include "mission/mission.hpp"
#include "tools/launcher/run_inprocess.hpp"

namespace forehand::logtools {
namespace {

namespace fs = std::filesystem;

const char* kMission = R"(name: logt
vessels:
  - name: henry
    port: 7701
    start: {x: 0, y: 0, heading: 90, speed: 1}
    helm:
      start_deployed: true
      behaviors:
        - {type: waypoint, name: go, mode: SURVEYING, points: [[100, 0]], speed: 2}
)";

struct LoggedRun {
  fs::path dir = fs::temp_directory_path() / ("fh_logtools_" + std::to_string(getpid()));
  std::vector<fhmsg::nav_t> published;  // NAV as it went out on henry's bus
  std::map<std::string, int64_t> counts;
  LoggedRun() {
    fs::create_directories(dir);
    const auto m = mission::parse_mission(kMission, "logt.yaml");
    host::InProcessHost h;
    tools::add_mission_apps(h, m);
    h.record_logs(dir);
    h.tap_events([this](const std::string& community, const lcm::LogEvent& ev) {
      if (community != "henry") return;
      ++counts[ev.channel];
      fhmsg::nav_t n;
      if (ev.channel == "NAV" && n.decode(ev.data, 0, ev.datalen) == ev.datalen) published.push_back(n);
    });
    h.run(30);
    h.finish();
  }
  ~LoggedRun() { fs::remove_all(dir); }
  fs::path log() const { return dir / "henry.lcmlog"; }
};

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

TEST(LogTools, CsvOfNavIsWhatTheSimulatorPublishedRowForRow) {
  LoggedRun run;
  std::ostringstream out;
  std::string warning;
  const int64_t rows = write_channel(run.log(), "NAV", {}, false, out, warning);
  EXPECT_TRUE(warning.empty()) << warning;
  const auto csv = parse_csv(out.str());
  ASSERT_EQ(rows, static_cast<int64_t>(run.published.size()));
  ASSERT_EQ(csv.size(), run.published.size() + 1);
  EXPECT_EQ(csv[0], (std::vector<std::string>{"t", "utime", "name", "x", "y", "heading", "speed", "rudder", "thrust"}));
  for (size_t i = 0; i < run.published.size(); ++i) {
    const auto& n = run.published[i];
    const auto& r = csv[i + 1];
    ASSERT_EQ(r.size(), 9u) << i;
    EXPECT_EQ(std::stoll(r[1]), n.utime) << i;
    EXPECT_EQ(r[2], n.name);
    // The shortest text that reads back as the same double: exact, not approximately.
    EXPECT_EQ(std::stod(r[3]), n.x) << i;
    EXPECT_EQ(std::stod(r[4]), n.y) << i;
    EXPECT_EQ(std::stod(r[5]), n.heading) << i;
    EXPECT_EQ(std::stod(r[6]), n.speed) << i;
    EXPECT_EQ(std::stod(r[7]), n.rudder) << i;
    EXPECT_EQ(std::stod(r[8]), n.thrust) << i;
  }
  EXPECT_GT(run.published.back().x, 40);  // it did drive

  std::ostringstream picked;
  write_channel(run.log(), "NAV", {"speed", "x"}, false, picked, warning);
  EXPECT_EQ(parse_csv(picked.str())[0], (std::vector<std::string>{"t", "speed", "x"}));
  std::ostringstream sink;
  EXPECT_THROW(write_channel(run.log(), "NAV", {"bogus"}, false, sink, warning), std::runtime_error);
  EXPECT_THROW(write_channel(run.log(), "NOPE", {}, false, sink, warning), std::runtime_error);
}

TEST(LogTools, InfoCountsEveryChannelAndClipKeepsExactlyItsWindow) {
  LoggedRun run;
  const LogScan s = scan_log(run.log());
  ASSERT_EQ(s.channels.size(), run.counts.size());
  for (const auto& [channel, n] : run.counts) {
    EXPECT_EQ(s.channels.at(channel).count, n) << channel;
    EXPECT_EQ(s.channels.at(channel).undecodable, 0) << channel;
    EXPECT_FALSE(s.channels.at(channel).type.empty()) << channel;
  }
  EXPECT_EQ(s.channels.at("NAV").type, "fhmsg.nav_t");
  EXPECT_DOUBLE_EQ(s.last_t, 30.0);

  const fs::path clipped = run.dir / "clip.lcmlog";
  std::string warning;
  const int64_t n = clip_log(run.log(), 10, 20, clipped, warning);
  const LogScan c = scan_log(clipped);
  EXPECT_EQ(c.events, n);
  EXPECT_TRUE(c.warning.empty()) << c.warning;
  EXPECT_GE(c.first_t, 10.0);
  EXPECT_LE(c.last_t, 20.0);
  int64_t nav_in_window = 0;
  for (const auto& nav : run.published) nav_in_window += nav.utime >= 10'000'000 && nav.utime <= 20'000'000;
  EXPECT_EQ(c.channels.at("NAV").count, nav_in_window);
}

TEST(LogTools, GrepFindsDecodedTextAndACutLogIsAWarning) {
  LoggedRun run;
  std::ostringstream out;
  std::string warning;
  EXPECT_GT(grep_log(run.log(), "ACTIVE:SURVEYING", out, warning), 0);
  EXPECT_NE(out.str().find("HELM_STATE {\"utime\""), std::string::npos);
  EXPECT_EQ(grep_log(run.log(), "no such text anywhere", out, warning), 0);
  EXPECT_THROW(grep_log(run.log(), "([", out, warning), std::runtime_error);

  const fs::path cut = run.dir / "cut.lcmlog";
  {
    std::ifstream in(run.log(), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2 + 7);
  }
  const LogScan s = scan_log(cut);
  EXPECT_GT(s.events, 0);
  EXPECT_NE(s.warning.find("event cut short"), std::string::npos) << s.warning;
  std::ofstream(run.dir / "text.lcmlog") << "not a log at all";
  EXPECT_THROW(scan_log(run.dir / "text.lcmlog"), std::runtime_error);
  EXPECT_THROW(scan_log(run.dir / "missing.lcmlog"), std::runtime_error);
}

}  // namespace
}  // namespace forehand::logtools
