// forehand-ais: the traffic: block read and checked, the replay published as node reports
// (interpolated, dead-reckoned, dropped when silent), and the recorded contacts reaching ownship
// through the comms relay and the collision detector on the in-process host.
#include "shoreside/ais/ais_app.hpp"

#include <fhmsg/encounter_t.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>

#include "host/inprocess_host.hpp"
#include "mission/config_error.hpp"
#include "mission/mission.hpp"
#include "tools/launcher/run_inprocess.hpp"
#include "unit/support/bus_watch.hpp"
#include "unit/support/mock_bus.hpp"

namespace forehand::shoreside {
namespace {

namespace fs = std::filesystem;

const char* const kVessel = R"(
vessels:
  - name: henry
    port: 7601
    start: {x: 0, y: -20, heading: 180, speed: 0}
    helm:
      behaviors:
        - {type: waypoint, name: survey, mode: SURVEYING, points: [[0, -300]], speed: 2}
)";

// One ship going east from the origin at 10 knots, reports at 0, 10, 20 s, then silent.
fs::path write_csv() {
  const fs::path dir = fs::temp_directory_path() / ("ais_app_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream f(dir / "t.csv");
  f << "MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading,VesselName,IMO,CallSign,VesselType,Status,Length,Width,Draft,Cargo,TransceiverClass\n"
       "219000001,2024-05-01T10:00:00,55.700000,12.600000,10.0,90.0,90,EAST,,,70,0,33,,,,A\n"
       "219000001,2024-05-01T10:00:10,55.700000,12.600812,10.0,90.0,90,EAST,,,70,0,33,,,,A\n"
       "219000001,2024-05-01T10:00:20,55.700000,12.601624,10.0,90.0,90,EAST,,,70,0,33,,,,A\n"
       "bad row\n";
  return dir;
}

mission::Mission mission_with(const std::string& top) {
  const fs::path dir = write_csv();
  return mission::parse_mission("name: t\n" + top + kVessel, (dir / "m.yaml").string());
}

std::string error_of(const std::string& top) {
  try {
    const auto m = mission_with(top);
    AisApp::info().make(m, mission::shoreside_spec(m));
  } catch (const mission::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(AisTrafficBlock, BadBlocksNameTheKey) {
  EXPECT_NE(error_of("traffic: {file: t.csv, speed: 2}\n").find("traffic.speed: unknown key"), std::string::npos);
  EXPECT_NE(error_of("traffic: {file: none.csv}\n").find("traffic.file: no file"), std::string::npos);
  EXPECT_NE(error_of("traffic: {file: t.csv, start: noon}\n").find("traffic.start: 'noon' is not a UTC time"), std::string::npos);
  EXPECT_NE(error_of("traffic: {file: t.csv, prefix: he}\n").find("vessel 'henry' starts with the contacts' prefix"), std::string::npos);
  EXPECT_NE(error_of("traffic: {file: t.csv, rate: 0}\n").find("traffic.rate"), std::string::npos);
  EXPECT_NE(error_of("origin: {lat: 95, lon: 0}\ntraffic: {file: t.csv}\n").find("origin.lat"), std::string::npos);
  EXPECT_NE(error_of("origin: {lat: 55}\ntraffic: {file: t.csv}\n").find("an origin needs both lat and lon"), std::string::npos);
  EXPECT_EQ(error_of("origin: {lat: 55.7, lon: 12.6}\ntraffic: {file: t.csv}\n"), "");
  EXPECT_FALSE(read_traffic_config(mission_with("")).present);
}

TEST(AisApp, PublishesInterpolatedDeadReckonedThenDrops) {
  const auto m = mission_with("origin: {lat: 55.70, lon: 12.60}\ntraffic: {file: t.csv, dead_reckon_limit: 30}\n");
  auto app = AisApp::info().make(m, mission::shoreside_spec(m));
  test_support::MockBus bus("shoreside");
  app->attach(bus);
  auto at = [&](double t) {
    bus.clear_sent();
    bus.set_time(t);
    app->iterate(t);
    return bus.sent_on<fhmsg::node_report_t>("NODE_REPORT");
  };
  auto r = at(5);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].name, "ais_219000001");
  EXPECT_EQ(r[0].group, "contacts");
  EXPECT_EQ(r[0].length, 33);
  double x10 = 0, y10 = 0;
  ais::LocalFrame({55.70, 12.60}).forward({55.70, 12.600812}, x10, y10);
  EXPECT_NEAR(r[0].x, x10 / 2, 1e-6);  // halfway to the 10 s report
  EXPECT_NEAR(r[0].y, y10 / 2, 1e-6);  // the tangent plane: a parallel curves below y = 0, by millimetres here
  EXPECT_NEAR(r[0].speed, 10 * ais::kKnot, 1e-9);
  EXPECT_EQ(r[0].mode, "AIS");
  r = at(40);  // 20 s past the last report: dead-reckoned at 10 knots east
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].mode, "AIS:DEAD-RECKONED");
  double x20 = 0, y20 = 0;
  ais::LocalFrame({55.70, 12.60}).forward({55.70, 12.601624}, x20, y20);  // the 20 s report
  EXPECT_NEAR(r[0].x, x20 + 20 * 10 * ais::kKnot, 1e-6);
  EXPECT_TRUE(at(51).empty());  // silent for 31 s: dropped
  app::Report rep;
  app->report(rep);
  ASSERT_EQ(rep.lines.size(), 2u);
  EXPECT_NE(rep.lines[1].find("1 appeared, 1 dropped silent"), std::string::npos) << rep.lines[1];
  ASSERT_FALSE(rep.warnings.empty());
  EXPECT_NE(rep.warnings[0].find("1 bad line(s) in the recording (first at line 5)"), std::string::npos) << rep.warnings[0];
}

struct Heard {
  std::set<std::string> names;
  void on(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::node_report_t* m) { names.insert(m->name); }
};
struct Encounters {
  std::set<std::string> with;
  void on(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::encounter_t* m) { with.insert(m->a == "nelson" ? m->b : m->a); }
};

// missions/ais/lane.yaml for 600 s on the in-process host: the recorded ships reach nelson's bus
// through the comms relay, and the collision detector reports encounters between nelson and them.
TEST(AisApp, RecordedShipsReachOwnshipAndCountAsEncounters) {
  const auto m = mission::load_mission(std::string(FOREHAND_SOURCE_DIR) + "/missions/ais/lane.yaml");
  host::InProcessHost h;
  tools::add_mission_apps(h, m);
  Heard heard;
  Encounters enc;
  test_support::watch(h.bus("nelson"), "NODE_REPORT", &Heard::on, &heard);
  test_support::watch(h.bus("shoreside"), "ENCOUNTER", &Encounters::on, &enc);
  h.run(600);
  size_t ais = 0;
  for (const auto& n : heard.names) ais += n.rfind("ais_", 0) == 0 ? 1 : 0;
  EXPECT_GE(ais, 5u) << "recorded ships relayed to nelson";
  EXPECT_FALSE(enc.with.empty()) << "no encounter between nelson and a recorded ship in 600 s";
  for (const auto& w : enc.with) EXPECT_EQ(w.rfind("ais_", 0), 0u) << w;
}

}  // namespace
}  // namespace forehand::shoreside
