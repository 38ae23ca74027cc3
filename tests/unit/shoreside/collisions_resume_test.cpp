// A collision detector restarted into a running mission (--run-dir) goes on with the totals the
// run's shoreside log holds: its predecessor's ENCOUNTER events, counted by class, with a
// garbled event skipped and counted, and a missing log resuming nothing.
#include "shoreside/collisions/collisions_app.hpp"

#include <fhmsg/encounter_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "host/process_host.hpp"
#include "unit/log/log_writer.hpp"

namespace forehand::shoreside {
namespace {

namespace fs = std::filesystem;

fhmsg::encounter_t event(double t, const std::string& cls, double cpa) {
  fhmsg::encounter_t e{};
  e.utime = static_cast<int64_t>(t * 1e6);
  e.a = "alder";
  e.b = "birch";
  e.cpa = cpa;
  e.event_class = cls;
  return e;
}

std::string first_line(const app::App& a) {
  app::Report r;
  a.report(r);
  return r.lines.empty() ? "" : r.lines.front();
}

TEST(CollisionsResume, TotalsGoOnFromTheRunLog) {
  const fs::path dir = fs::temp_directory_path() / ("fh_resume_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path log = dir / "shoreside.lcmlog";
  {
    logs::test_logs::LogWriter w(log);
    w.write("ENCOUNTER", event(10, "encounter", 30));
    fhmsg::node_report_t r{};
    r.name = "alder";
    w.write("NODE_REPORT", int64_t{11'000'000}, r);  // not a resume channel: not read
    w.write("ENCOUNTER", event(20, "near_miss", 8));
    w.write_raw("ENCOUNTER", 25'000'000, {1, 2, 3});  // garbled
    w.write("ENCOUNTER", event(30, "collision", 2));
  }
  CollisionsConfig c;
  c.params.encounter_range = 50;
  c.params.near_miss_range = 10;
  c.params.collision_range = 5;
  CollisionsApp app(c);
  const host::ResumeResult got = host::resume_from_run_log(app, log.string());
  EXPECT_EQ(got.resumed, 3);
  EXPECT_EQ(got.undecodable, 1);
  // alogcd's lines: every event is an encounter; near misses include collisions.
  EXPECT_EQ(first_line(app), "Encounters: 3 (avg 13.3 m)  Near Misses: 2  Collisions: 1");
  app::Report r;
  app.report(r);
  EXPECT_NE(std::find(r.warnings.begin(), r.warnings.end(), "collision alder/birch"), r.warnings.end());

  CollisionsApp fresh(c);
  EXPECT_EQ(host::resume_from_run_log(fresh, (dir / "missing.lcmlog").string()).resumed, 0);
  EXPECT_EQ(first_line(fresh), "Encounters: 0 (avg 0.0 m)  Near Misses: 0  Collisions: 0");
  fs::remove_all(dir);
}

TEST(CollisionsResume, AnUnknownClassIsNotCounted) {
  CollisionsApp app(CollisionsConfig{});
  fhmsg::encounter_t e = event(1, "brush", 3);
  std::vector<uint8_t> buf(static_cast<size_t>(e.getEncodedSize()));
  e.encode(buf.data(), 0, static_cast<int>(buf.size()));
  EXPECT_FALSE(app.resume("ENCOUNTER", buf.data(), static_cast<int>(buf.size())));
  EXPECT_EQ(first_line(app), "Encounters: 0 (avg 0.0 m)  Near Misses: 0  Collisions: 0");
}

}  // namespace
}  // namespace forehand::shoreside
