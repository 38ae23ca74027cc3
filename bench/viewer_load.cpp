// bench_viewer_load: the shoreside bus traffic of an N-vessel fleet at warp W, for measuring the
// viewer alone (scripts/bench_viewer.sh). A real 50-vessel launch is 250+ processes, more than
// this 2-core machine runs at warp 10; this publishes what such a fleet's shoreside bus carries:
// per vessel a NODE_REPORT at 2 Hz (the sim's report_rate) and five APPCASTs a wall second
// (its apps; host::appcast_period), the comms relay's NODE_REPORT_RELAY for every report heard within comms range (every
// process on a udpm bus receives every message, so the viewer pays for these too), and the
// helm's moving VISUAL vector on every tenth vessel at 4 Hz. Vessels sail straight legs across a
// square and turn back at its edge.
#include <fhmsg/appcast_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <fhmsg/relayed_report_t.hpp>
#include <fhmsg/visual_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <CLI/CLI.hpp>

#include "host/appcast.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <random>
#include <thread>
#include <vector>

namespace {

volatile std::sig_atomic_t g_stop = 0;

struct Vessel {
  std::string name;
  double x, y, heading, speed;
  int index = 0;
};

double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

int64_t utime(double t) { return static_cast<int64_t>(std::llround(t * 1e6)); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli("bench_viewer_load - the shoreside bus traffic of an N-vessel fleet, for the viewer's benchmark");
  int vessels = 50, port = 7600;
  double warp = 10, wall0 = 0, duration = 60, area = 2000, comms_range = 500;
  std::string mission_id = "viewer-bench";
  cli.add_option("--vessels", vessels, "fleet size (names v000, v001, ...)")->check(CLI::Range(1, 100000));
  cli.add_option("--port", port, "the shoreside bus's udpm port")->check(CLI::Range(1024, 65535));
  cli.add_option("--warp", warp, "time warp")->check(CLI::Range(0.01, 1000.0));
  cli.add_option("--wall0", wall0, "wall-clock epoch of mission time 0 (default: now)");
  cli.add_option("--duration", duration, "wall seconds to run")->check(CLI::Range(0.1, 1e6));
  cli.add_option("--area", area, "side of the square the vessels sail in, metres")->check(CLI::Range(10.0, 1e7));
  cli.add_option("--comms-range", comms_range, "relay range, metres")->check(CLI::Range(0.0, 1e7));
  cli.add_option("--mission-id", mission_id, "mission id on the APPCASTs");
  CLI11_PARSE(cli, argc, argv);
  if (wall0 <= 0) wall0 = wall_now();
  std::signal(SIGTERM, [](int) { g_stop = 1; });
  std::signal(SIGINT, [](int) { g_stop = 1; });

  lcm::LCM bus("udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0");
  if (!bus.good()) {
    std::cerr << "bench_viewer_load: cannot open the udpm bus on port " << port << "\n";
    return 3;
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-area / 2, area / 2), hdg(0, 360), spd(1, 4);
  std::vector<Vessel> fleet;
  for (int i = 0; i < vessels; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "v%03d", i);
    fleet.push_back({name, pos(rng), pos(rng), hdg(rng), spd(rng)});
  }
  const char* apps[] = {"sim", "pid", "helm", "density", "bridge"};
  // Lines of the length real appcasts have (forehand status shows them).
  const std::vector<std::string> lines{"pose: x=12.34 y=-56.78 hdg=123.4 spd=2.20", "state: DRIVE  mode: ACTIVE:SURVEYING  allstop: clear",
                                       "decision: heading=123 speed=2.2  domain: course 360 x speed 51",
                                       "active: waypt_survey avdcol_v001", "to shoreside: 1234  from shoreside: 5678"};
  const double cast_period = forehand::host::appcast_period(warp);
  const double start_mission = (wall_now() - wall0) * warp;
  double next_report = start_mission, next_cast = start_mission, next_visual = start_mission, last = start_mission;
  const double start_wall = wall_now();
  const double stop_wall = start_wall + duration;
  int64_t sent = 0;
  while (!g_stop && wall_now() < stop_wall) {
    const double now = (wall_now() - wall0) * warp;
    const double dt = now - last;
    last = now;
    for (auto& v : fleet) {
      const double h = v.heading * M_PI / 180;
      v.x += v.speed * std::sin(h) * dt;
      v.y += v.speed * std::cos(h) * dt;
      if (std::abs(v.x) > area / 2 || std::abs(v.y) > area / 2) v.heading = std::fmod(v.heading + 180, 360);
    }
    while (now >= next_report) {  // 2 Hz per vessel, plus the relays comms would send
      std::vector<fhmsg::node_report_t> reports;
      for (auto& v : fleet) {
        fhmsg::node_report_t r{};
        r.utime = utime(next_report);
        r.name = v.name;
        r.type = "kayak";
        r.group = "fleet";
        r.x = v.x;
        r.y = v.y;
        r.heading = v.heading;
        r.speed = v.speed;
        r.length = 4;
        r.mode = "ACTIVE:SURVEYING";
        r.allstop = "clear";
        r.index = v.index++;
        bus.publish("NODE_REPORT", &r);
        reports.push_back(r);
        ++sent;
      }
      for (const auto& from : reports) {  // one relay message per report, naming its receivers
        fhmsg::relayed_report_t rr{};
        rr.utime = from.utime;
        rr.report = from;
        for (const auto& to : fleet) {
          if (to.name != from.name && std::hypot(to.x - from.x, to.y - from.y) <= comms_range) rr.to.push_back(to.name);
        }
        if (rr.to.empty()) continue;
        rr.num_to = static_cast<int32_t>(rr.to.size());
        bus.publish("NODE_REPORT_RELAY", &rr);
        ++sent;
      }
      next_report += 0.5;
    }
    while (now >= next_cast) {  // each app's appcast once a wall second, as the process host sends them
      for (const auto& v : fleet) {
        for (const char* app : apps) {
          fhmsg::appcast_t a{};
          a.utime = utime(next_cast);
          a.app = app;
          a.node = v.name;
          a.community = v.name;
          a.mission_id = mission_id;
          a.mission_digest = "0000000000000000";
          a.source = "bench:1";
          a.rate_hz = 10;
          a.measured_hz = 10;
          a.period = cast_period;
          a.iterations = static_cast<int64_t>(next_cast * 10);
          a.lines = lines;
          a.num_lines = static_cast<int32_t>(lines.size());
          a.num_warnings = 0;
          bus.publish("APPCAST", &a);
          ++sent;
        }
      }
      next_cast += cast_period;
    }
    while (now >= next_visual) {  // a moving avoidance vector on every tenth vessel
      for (size_t i = 0; i < fleet.size(); i += 10) {
        const auto& v = fleet[i];
        const auto& other = fleet[(i + 1) % fleet.size()];
        fhmsg::visual_t m{};
        m.utime = utime(next_visual);
        m.vessel = v.name;
        m.source = "avdcol_" + other.name;
        m.label = "target";
        m.kind = "vector";
        m.active = true;
        m.n = 2;
        m.xs = {v.x, other.x};
        m.ys = {v.y, other.y};
        bus.publish("VISUAL", &m);
        ++sent;
      }
      next_visual += 0.25;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const double elapsed = wall_now() - start_wall;
  std::cout << "bench_viewer_load: " << sent << " messages in " << elapsed << " s of wall time (" << std::llround(static_cast<double>(sent) / elapsed)
            << " per s)\n";
  return 0;
}
