// In-process host speed on the alpha mission, as simulated seconds per wall second, next to
// the cost of its parts measured in the same run: the bare sim model step (the floor) and one
// helm decision (Waypoint objective + solve over 360 x 26).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "host/allocator.hpp"
#include "ivp/objective.hpp"
#include "marine/sim_model.hpp"
#include "tools/launcher/run_inprocess.hpp"
#include "waypoint/waypoint_objective.hpp"

namespace {

using namespace forehand;

void BM_SimModelStep(benchmark::State& state) {
  marine::SimParams p;
  marine::SimState s;
  const marine::Actuation a{20, 40};
  for (auto _ : state) {
    s = marine::propagate(p, s, a, 0.1);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_SimModelStep);

void BM_HelmWaypointDecision(benchmark::State& state) {
  const ivp::Domain d;
  for (auto _ : state) {
    std::vector<ivp::Objective> ofs{{"waypt", 100, waypoint::waypoint_objective(d, {0, 0}, 10, {50, 80}, 2)}};
    benchmark::DoNotOptimize(ivp::solve(d, ofs));
  }
}
BENCHMARK(BM_HelmWaypointDecision)->Unit(benchmark::kMicrosecond);

// The whole alpha mission (sim, pid, helm, logging) on the in-process host.
void BM_AlphaInProcess(benchmark::State& state) {
  mission::Mission m = mission::load_mission(std::string(FOREHAND_SOURCE_DIR) + "/missions/alpha.yaml");
  m.duration = static_cast<double>(state.range(0));
  const auto dir = std::filesystem::temp_directory_path() / "forehand_bench_alpha";
  double simulated = 0;
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    tools::RunDir rd = tools::create_run_dir(dir.string(), m, "inprocess");
    tools::InProcessOptions opt;
    opt.progress = false;
    benchmark::DoNotOptimize(tools::run_inprocess(m, rd, opt));
    simulated += m.duration;
  }
  std::filesystem::remove_all(dir);
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AlphaInProcess)->Arg(1500)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  // Measure the helm as the apps run it: with the allocator tuned (host/allocator.hpp). Pass
  // --untuned to see the cost without it.
  bool untuned = false;
  for (int i = 1; i < argc; ++i) untuned = untuned || std::string(argv[i]) == "--untuned";
  if (!untuned) forehand::host::tune_allocator();
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) != "--untuned") args.push_back(argv[i]);
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
