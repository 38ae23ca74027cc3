// One helm iteration as forehand-helm runs it (HelmApp::iterate on a memq bus: behaviors, the
// weighted sum and argmax over course 360 x speed 26, and its publications), in the thesis's
// close-quarters configuration - Waypoint, DensityCount in its planned phase and four AvdColregs
// instances spawned for four contacts - against Waypoint alone, measured in the same run.
#include <benchmark/benchmark.h>
#include <fhmsg/density_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <memory>
#include <string>

#include "app/lcm_bus.hpp"
#include "app/bus.hpp"
#include "clock/clock.hpp"
#include "host/allocator.hpp"
#include "mission/mission.hpp"
#include "vehicles/helm/helm_app.hpp"

namespace {

using namespace forehand;

std::string mission_text(bool full) {
  std::string s = R"(name: helm_bench
vessels:
  - name: nelson
    port: 7601
    start: {x: -100, y: -75, heading: 90}
    helm:
      start_deployed: true
      startup_delay: 0
      behaviors:
        - {type: waypoint, name: waypt_shuttle, mode: SURVEYING, points: [[420, -75], [-250, -75]], speed: 2.3,
           capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
)";
  if (full) {
    s += R"(        - {type: density_count, name: density_count, pwt: 200, polygon: "60,90:110,90:110,-270:60,-270",
           transition_distance: 70, transition_period: 120, transit_speed: 2.3}
        - {type: avd_colregs, name: avdcol_, mode: SURVEYING, pwt: 300, completed_dist: 70, max_util_cpa_dist: 30,
           min_util_cpa_dist: 10, pwt_inner_dist: 20, pwt_outer_dist: 60}
)";
  }
  return s;
}

struct Bench {
  lcm::LCM lcm{"memq://"};
  app::LcmBus bus{lcm, "nelson"};
  mission::Mission m;
  std::unique_ptr<app::App> helm;
  double now = 10;

  explicit Bench(bool full) : m(mission::parse_mission(mission_text(full), "helm_bench.yaml")) {
    helm = vehicles::HelmApp::info().make(m, m.vessels[0]);
    helm->attach(bus);
    bus.set_clock([this] { return now; });
    feed(full);
    drain();
    helm->iterate(now);  // spawns the avoidance behaviors
    drain();
  }

  void drain() {
    while (lcm.handleTimeout(0) > 0) {
    }
  }

  void feed(bool full) {
    fhmsg::nav_t n;
    n.utime = clock::to_utime(now);
    n.name = "nelson";
    n.x = -40;  // 100 m before the lane: inside DensityCount's planned phase
    n.y = -75;
    n.heading = 90;
    n.speed = 2.3;
    bus.publish("NAV", n);
    if (!full) return;
    fhmsg::density_t d;
    d.utime = n.utime;
    d.vessel = "nelson";
    d.method = "exact";
    d.range_limit = 70;
    d.own_x = n.x;
    d.own_y = n.y;
    d.goal_x = 420;
    d.goal_y = -75;
    d.num_speeds = 50;
    for (int i = 0; i < d.num_speeds; ++i) {
      d.speeds.push_back(0.1 * (i + 1));
      d.peak.push_back(i % 3);
      d.peak_time.push_back(0);
      d.utility.push_back(100 - 20 * (i % 3));
      d.min_range.push_back(30);
      d.closest.push_back("abe");
    }
    d.num_contacts = 4;
    bus.publish("DENSITY", d);
    // Four contacts inside alert range: crossing, head-on, overtaken and on the port bow.
    const struct { const char* name; double x, y, heading, speed; } cs[] = {
        {"abe", 0, -30, 180, 1.6}, {"ben", 10, -75, 270, 1.8}, {"cal", -20, -75, 90, 1.0}, {"deb", -10, -120, 0, 4.5}};
    int idx = 0;
    for (const auto& c : cs) {
      fhmsg::node_report_t r;
      r.utime = n.utime;
      r.name = c.name;
      r.type = "kayak";
      r.group = "contacts";
      r.x = c.x;
      r.y = c.y;
      r.heading = c.heading;
      r.speed = c.speed;
      r.index = idx++;
      bus.publish("NODE_REPORT", r);
    }
  }
};

void run(benchmark::State& state, bool full) {
  Bench b(full);
  const auto names = dynamic_cast<vehicles::HelmApp&>(*b.helm).behavior_names();
  for (auto _ : state) {
    b.helm->iterate(b.now);
    state.PauseTiming();
    b.drain();
    state.ResumeTiming();
  }
  state.counters["behaviors"] = static_cast<double>(names.size());
}

void BM_HelmIterationWaypointOnly(benchmark::State& state) { run(state, false); }
void BM_HelmIterationWaypointDensityFourColregs(benchmark::State& state) { run(state, true); }
BENCHMARK(BM_HelmIterationWaypointOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HelmIterationWaypointDensityFourColregs)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  forehand::host::tune_allocator();  // as the apps run (host/allocator.hpp)
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
