#include "tools/plot/time_plot.hpp"

#include <gtest/gtest.h>

#include <fhmsg/nav_t.hpp>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <regex>
#include <sstream>

#include <unistd.h>

#include "log/log_reader.hpp"
#include "mission/mission.hpp"
#include "tools/launcher/run_inprocess.hpp"

namespace forehand::plot {
namespace {

namespace fs = std::filesystem;

TEST(PlotSeries, ParsesVesselChannelField) {
  const SeriesSpec s = parse_series("abe:NODE_REPORT_LOCAL.x");
  EXPECT_EQ(s.vessel, "abe");
  EXPECT_EQ(s.channel, "NODE_REPORT_LOCAL");
  EXPECT_EQ(s.field, "x");
  EXPECT_EQ(parse_series("shoreside:ENCOUNTER.report.x").field, "report.x");
  for (const char* bad : {"abe", "abe:NAV", ":NAV.x", "abe:.x", "abe:NAV.", "NAV.heading"}) {
    try {
      parse_series(bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("VESSEL:CHANNEL.field"), std::string::npos) << e.what();
    }
  }
}

TEST(PlotUnits, FromTheLcmComments) {
  EXPECT_EQ(unit_of_comment("compass degrees [0,360), 0 = north, 90 = east"), "deg");
  EXPECT_EQ(unit_of_comment("metres per second through the water (>= 0)"), "m/s");
  EXPECT_EQ(unit_of_comment("desired speed, metres per second"), "m/s");
  EXPECT_EQ(unit_of_comment("metres east of the mission origin"), "m");
  EXPECT_EQ(unit_of_comment("percent of full thrust applied this step, [0,100]"), "%");
  EXPECT_EQ(unit_of_comment("mission time, microseconds"), "us");
  EXPECT_EQ(unit_of_comment("seconds, the longest simulated run"), "s");
  EXPECT_EQ(unit_of_comment("report counter, starts at 0"), "");
}

TEST(PlotModes, SpansRunToTheNextChangeWithinTheWindow) {
  const std::vector<std::pair<double, std::string>> changes{{0, "PARK"}, {5.25, "ACTIVE:SURVEYING"}, {40.5, "ACTIVE:RETURNING"}};
  const auto all = mode_spans(changes, 0, 60);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_DOUBLE_EQ(all[1].from, 5.25);
  EXPECT_DOUBLE_EQ(all[1].to, 40.5);
  EXPECT_DOUBLE_EQ(all[2].to, 60);
  const auto window = mode_spans(changes, 10, 30);  // inside SURVEYING only
  ASSERT_EQ(window.size(), 1u);
  EXPECT_EQ(window[0].mode, "ACTIVE:SURVEYING");
  EXPECT_DOUBLE_EQ(window[0].from, 10);
  EXPECT_DOUBLE_EQ(window[0].to, 30);
}

// Two vessels on constant headings; the script deploys both at 5 s, turns abe at 15 s and calls it
// home at 25 s: abe's modes change three times.
const char* const kTwo = R"(name: two
id: plot-two
duration: 40
shoreside_port: 7670
script:
  - {at: 5, vessel: all, command: DEPLOY}
  - {at: 15, vessel: abe, command: POKE, args: [helm.behaviors.hdg.heading=180]}
  - {at: 25, vessel: abe, command: RETURN}
vessels:
  - name: abe
    port: 7671
    start: {x: 0, y: 0, heading: 90, speed: 0}
    apps: [sim, pid, helm, bridge]
    helm:
      behaviors:
        - {type: constant_heading, name: hdg, mode: SURVEYING, heading: 90}
        - {type: constant_speed, name: spd, mode: SURVEYING, speed: 2}
        - {type: return, name: home, mode: RETURNING, speed: 2}
  - name: henry
    port: 7672
    start: {x: 0, y: 50, heading: 270, speed: 0}
    apps: [sim, pid, helm, bridge]
    helm:
      behaviors:
        - {type: constant_heading, name: hdg, mode: SURVEYING, heading: 270}
        - {type: constant_speed, name: spd, mode: SURVEYING, speed: 1.5}
)";

class PlotRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new tools::RunDir{fs::path(::testing::TempDir()) / ("forehand_plot_" + std::to_string(::getpid()))};
    fs::remove_all(dir_->root);
    summary_ = new nlohmann::json(tools::run_inprocess(mission::parse_mission(kTwo, "two.yaml"), *dir_, {false}));
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_->root, ec);
    delete summary_;
    delete dir_;
  }
  static PlotData plot(std::vector<std::string> series, double from = 0, double to = 1e18, const fs::path& run = {}) {
    PlotRequest r;
    r.run_dir = run.empty() ? dir_->root : run;
    for (const auto& s : series) r.series.push_back(parse_series(s));
    r.from = from;
    r.to = to;
    return read_plot(r);
  }
  // NAV messages of a vessel's log with utime in [from, to], read without the plot code.
  static size_t nav_count(const fs::path& log, double from, double to) {
    logs::LogReader r(log);
    size_t n = 0;
    while (const lcm::LogEvent* ev = r.next()) {
      fhmsg::nav_t m;
      if (ev->channel != "NAV" || !logs::decode_event(*ev, m)) continue;
      const double t = static_cast<double>(m.utime) * 1e-6;
      n += t >= from && t <= to;
    }
    return n;
  }
  static tools::RunDir* dir_;
  static nlohmann::json* summary_;
};
tools::RunDir* PlotRun::dir_ = nullptr;
nlohmann::json* PlotRun::summary_ = nullptr;

// The series of an SVG: data-series -> number of points in its path ("M x,y L x,y ...").
std::map<std::string, size_t> polylines(const std::string& svg) {
  // Found by hand, not std::regex: libstdc++'s regex recurses per character of a long path.
  std::map<std::string, size_t> out;
  const std::string open = "<path class=\"series\" data-series=\"";
  for (size_t at = svg.find(open); at != std::string::npos; at = svg.find(open, at + 1)) {
    const size_t name = at + open.size();
    const size_t d = svg.find(" d=\"", name) + 4, end = svg.find('"', d);
    std::istringstream pts(svg.substr(d, end - d));
    size_t n = 0;
    for (std::string p; pts >> p;) n += p.find(',') != std::string::npos;
    out[svg.substr(name, svg.find('"', name) - name)] = n;
  }
  return out;
}

struct Band {
  std::string mode;
  double from, to;
};
std::vector<Band> bands(const std::string& svg) {
  std::vector<Band> out;
  const std::regex re("<rect class=\"mode\" data-mode=\"([^\"]+)\" data-from=\"([0-9.]+)\" data-to=\"([0-9.]+)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back({(*it)[1].str(), std::stod((*it)[2].str()), std::stod((*it)[3].str())});
  return out;
}

TEST_F(PlotRun, TwoVesselsOneChartAPointPerMessageAndTheModesShaded) {
  const PlotData d = plot({"abe:NAV.heading", "henry:NAV.heading"});
  EXPECT_TRUE(d.warnings.empty());
  const std::string svg = plot_svg(d);
  const auto lines = polylines(svg);
  ASSERT_EQ(lines.size(), 2u) << svg.substr(0, 2000);
  EXPECT_EQ(lines.at("abe:NAV.heading"), nav_count(dir_->log_of("abe"), 0, 1e18));
  EXPECT_EQ(lines.at("henry:NAV.heading"), nav_count(dir_->log_of("henry"), 0, 1e18));
  EXPECT_GT(lines.at("abe:NAV.heading"), 390u);  // 40 s at 10 Hz
  // The shading is abe's (the first series' vessel): one band per mode change summary.json lists.
  const auto& modes = (*summary_)["vessels"]["abe"]["modes"];
  const auto b = bands(svg);
  ASSERT_EQ(b.size(), modes.size()) << modes.dump();
  ASSERT_GE(b.size(), 3u);  // PARK, SURVEYING, RETURNING
  for (size_t i = 0; i < b.size(); ++i) {
    EXPECT_EQ(b[i].mode, modes[i][1].get<std::string>());
    EXPECT_NEAR(b[i].from, std::max(d.t0, modes[i][0].get<double>()), 0.011) << i;
    if (i + 1 < b.size()) {
      EXPECT_NEAR(b[i].to, modes[i + 1][0].get<double>(), 0.011) << i;
    }
  }
  EXPECT_EQ(b.back().mode, "ACTIVE:RETURNING");
  // Axes, units and the legend.
  EXPECT_NE(svg.find("mission time (s)"), std::string::npos);
  EXPECT_NE(svg.find(">heading (deg)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">abe:NAV.heading (deg)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">henry:NAV.heading (deg)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">abe mode ACTIVE:RETURNING</text>"), std::string::npos);
  const std::regex xtick("class=\"xtick\"");
  EXPECT_GE(std::distance(std::sregex_iterator(svg.begin(), svg.end(), xtick), std::sregex_iterator()), 4);
}

TEST_F(PlotRun, AWindowKeepsItsMessagesAndClipsTheBands) {
  const PlotData d = plot({"abe:NAV.heading", "abe:NAV.speed"}, 10, 20);
  const std::string svg = plot_svg(d);
  const auto lines = polylines(svg);
  EXPECT_EQ(lines.at("abe:NAV.heading"), nav_count(dir_->log_of("abe"), 10, 20));
  EXPECT_EQ(lines.at("abe:NAV.speed"), nav_count(dir_->log_of("abe"), 10, 20));
  EXPECT_EQ(lines.at("abe:NAV.heading"), 101u);  // 10.0, 10.1, ..., 20.0
  const auto b = bands(svg);
  ASSERT_EQ(b.size(), 1u);  // SURVEYING throughout
  EXPECT_EQ(b[0].mode, "ACTIVE:SURVEYING");
  EXPECT_DOUBLE_EQ(b[0].from, 10);
  EXPECT_DOUBLE_EQ(b[0].to, 20);
  // Two units: heading on the left axis, speed on the right.
  EXPECT_NE(svg.find(">heading (deg)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">speed (m/s)</text>"), std::string::npos);
  EXPECT_THROW(plot_svg(plot({"abe:NAV.heading", "abe:NAV.speed", "abe:NAV.x"})), std::invalid_argument);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

TEST_F(PlotRun, UnknownVesselChannelOrFieldNamesWhatThereIs) {
  EXPECT_NE(error_of([] { plot({"bob:NAV.heading"}); }).find("no log of 'bob' (logs/bob.lcmlog); logs in it: abe henry shoreside"),
            std::string::npos);
  EXPECT_NE(error_of([] { plot({"abe:NAVX.heading"}); }).find("abe:NAVX.heading: no channel NAVX in"), std::string::npos);
  const std::string field = error_of([] { plot({"abe:NAV.hdg"}); });
  EXPECT_NE(field.find("fhmsg.nav_t has no field hdg; numeric fields: heading rudder speed thrust utime x y"), std::string::npos) << field;
  EXPECT_NE(error_of([] { plot({"abe:NAV.name"}); }).find("name of fhmsg.nav_t is not a number"), std::string::npos);
  EXPECT_NE(error_of([] { plot({"abe:NAV.heading"}, 100, 200); }).find("no message of any series in the window 100.00 - 200.00 s"),
            std::string::npos);
  EXPECT_NE(error_of([] { plot({"abe:NAV.heading"}, 0, 1e18, "/nonexistent"); }).find("not a run directory"), std::string::npos);
}

TEST_F(PlotRun, ADamagedLogIsAWarningAndItsIntactPartIsPlotted) {
  const fs::path copy = dir_->root.string() + "_cut";
  fs::remove_all(copy);
  fs::create_directories(copy / "logs");
  const fs::path log = copy / "logs" / "abe.lcmlog";
  fs::copy_file(dir_->log_of("abe"), log);
  fs::resize_file(log, fs::file_size(log) / 2 + 7);  // cut in the middle of an event
  const PlotData d = plot({"abe:NAV.heading"}, 0, 1e18, copy);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("abe.lcmlog"), std::string::npos) << d.warnings[0];
  const size_t intact = nav_count(log, 0, 1e18);
  EXPECT_GT(intact, 50u);
  EXPECT_LT(intact, nav_count(dir_->log_of("abe"), 0, 1e18));
  EXPECT_EQ(polylines(plot_svg(d)).at("abe:NAV.heading"), intact);
  fs::remove_all(copy);
}

}  // namespace
}  // namespace forehand::plot
