// Density counter speed on the thesis geometry (MISSION.md): nelson at (-250,-75) heading for
// (420,-75), range_limit 70, contacts shuttling north-south in the lane x 60..110, y -270..90.
// Exact versus stepped (step 1 s) for the 50 candidate speeds 0.1..5.0 with 4, 100 and 1000
// contacts, the full 360 x 26 course x speed sweep with 100 contacts, and the density app's peak
// memory with 1000 contacts. The ratios (of CPU time, so a busy machine disturbs them less) are printed after the runs.
#include <benchmark/benchmark.h>
#include <fhmsg/density_sweep_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <sys/resource.h>

#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "density/counter.hpp"
#include "density/sweep.hpp"
#include "host/inprocess_host.hpp"
#include "mission/mission.hpp"
#include "vehicles/density/density_app.hpp"

namespace {

using namespace forehand;

const geom::Vec2 kOwn{-250, -75};
const geom::Vec2 kGoal{420, -75};
constexpr double kRange = 70;

// Contacts in the lane, heading north or south at U(1,5) m/s rounded to 0.1, from a fixed seed.
std::vector<density::ContactState> lane_contacts(int n) {
  std::mt19937 rng(20200806);
  std::uniform_real_distribution<double> x(60, 110), y(-270, 90), v(1, 5);
  std::vector<density::ContactState> out;
  for (int i = 0; i < n; ++i) {
    const double px = x(rng), py = y(rng);
    out.push_back({{px, py}, (i % 2) ? 0.0 : 180.0, std::round(v(rng) * 10) / 10});
  }
  return out;
}

void count_all(benchmark::State& state, density::Method method) {
  const auto contacts = lane_contacts(static_cast<int>(state.range(0)));
  density::CounterParams p;
  p.method = method;
  p.range_limit = kRange;
  const density::DensityCounter counter(p);
  for (auto _ : state) benchmark::DoNotOptimize(counter.count(kOwn, kGoal, contacts));
  state.counters["speeds"] = static_cast<double>(counter.speeds().size());
}

void BM_DensityExact(benchmark::State& state) { count_all(state, density::Method::exact); }
void BM_DensityStepped(benchmark::State& state) { count_all(state, density::Method::stepped); }
BENCHMARK(BM_DensityExact)->Arg(4)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DensityStepped)->Arg(4)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

void BM_DensitySweep(benchmark::State& state) {
  const auto contacts = lane_contacts(static_cast<int>(state.range(0)));
  const ivp::Domain d;  // 360 x 26
  density::SweepParams p;
  p.range_limit = kRange;
  p.distance = (kGoal - kOwn).norm();
  for (auto _ : state) benchmark::DoNotOptimize(density::sweep(d, kOwn, contacts, p));
  state.counters["cells"] = d.size();
}
BENCHMARK(BM_DensitySweep)->Arg(100)->Unit(benchmark::kMillisecond);

// What the density app adds to a sweep when its sweep is on: packing DENSITY_SWEEP and encoding it.
void BM_DensitySweepMessage(benchmark::State& state) {
  const auto contacts = lane_contacts(100);
  const ivp::Domain d;
  density::SweepParams p;
  p.range_limit = kRange;
  const density::Sweep s = density::sweep(d, kOwn, contacts, p);
  std::vector<uint8_t> buf;
  for (auto _ : state) {
    const fhmsg::density_sweep_t m = vehicles::DensityApp::sweep_message("nelson", 1, kOwn, d, p, s, 100);
    buf.resize(static_cast<size_t>(m.getEncodedSize()));
    benchmark::DoNotOptimize(m.encode(buf.data(), 0, static_cast<int>(buf.size())));
  }
  state.counters["bytes"] = static_cast<double>(buf.size());
}
BENCHMARK(BM_DensitySweepMessage)->Unit(benchmark::kMicrosecond);

// Keeps each run's mean wall time per iteration for the ratio table.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs)
      if (r.run_type == Run::RT_Iteration && r.iterations > 0)
        seconds[r.benchmark_name()] = r.cpu_accumulated_time / static_cast<double>(r.iterations);
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> seconds;
};

long peak_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// The density app on an in-process host with 1000 contacts reporting, iterated for 10 s.
void density_app_memory() {
  const long before = peak_rss_kib();
  {
    const mission::Mission m = mission::parse_mission(R"(name: mem
vessels:
  - name: nelson
    port: 7601
    start: {x: -250, y: -75, heading: 90}
    density: {range_limit: 70, method: exact}
)", "mem.yaml");
    host::InProcessHost h;
    h.add_community("nelson");
    h.add_app("nelson", vehicles::DensityApp::info().make(m, m.vessels[0]));
    const auto contacts = lane_contacts(1000);
    for (int k = 0; k < 20; ++k) {  // 10 s of reports at 2 Hz
      for (size_t i = 0; i < contacts.size(); ++i) {
        fhmsg::node_report_t r{};
        r.utime = static_cast<int64_t>(k) * 500000;
        char name[24];  // not "c" + std::to_string(i): GCC 12's -Wrestrict misfires on that here
        std::snprintf(name, sizeof name, "c%zu", i);
        r.name = name;
        r.type = "kayak";
        r.x = contacts[i].pos.x();
        r.y = contacts[i].pos.y();
        r.heading = contacts[i].heading;
        r.speed = contacts[i].speed;
        h.bus("nelson").publish("NODE_REPORT", r);
      }
      h.run(k * 0.5);
    }
    h.finish();
  }
  const long after = peak_rss_kib();
  std::printf("density app, 1000 contacts, 10 s: process peak RSS %.1f MiB (+%.1f MiB over the %.1f MiB before it)\n",
              static_cast<double>(after) / 1024, static_cast<double>(after - before) / 1024,
              static_cast<double>(before) / 1024);
}

}  // namespace

int main(int argc, char** argv) {
  density_app_memory();
  benchmark::Initialize(&argc, argv);
  RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  benchmark::Shutdown();
  std::printf("\nexact vs stepped, 50 speeds, thesis geometry (stepped CPU time / exact CPU time):\n");
  for (const char* n : {"4", "100", "1000"}) {
    const auto e = rep.seconds.find(std::string("BM_DensityExact/") + n);
    const auto s = rep.seconds.find(std::string("BM_DensityStepped/") + n);
    if (e == rep.seconds.end() || s == rep.seconds.end()) continue;
    std::printf("  %4s contacts: exact %9.1f us, stepped %9.1f us, exact is %6.0f x faster\n", n, e->second * 1e6,
                s->second * 1e6, s->second / e->second);
  }
  const auto sw = rep.seconds.find("BM_DensitySweep/100");
  if (sw != rep.seconds.end()) std::printf("  sweep 360 x 26, 100 contacts: %.2f ms (target < 5 ms)\n", sw->second * 1e3);
  return 0;
}
