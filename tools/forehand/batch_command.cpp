#include <iostream>

#include "host/cli_checks.hpp"
#include "tools/batch/batch_runner.hpp"
#include "tools/forehand/commands.hpp"

namespace forehand::cli {

namespace {
struct BatchArgs {
  std::string experiment;
  std::optional<int> runs;
  int jobs = 1;
  std::string out;
  bool quiet = false;
  bool drop_logs = false;
  std::string bus = "local";
};
}  // namespace

void add_batch(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<BatchArgs>();
  CLI::App* sub = app.add_subcommand("batch", "run every run of an experiment on the in-process host, with statistics");
  sub->add_option("experiment", a->experiment, "experiment file (YAML; see missions/experiments/README.md)")->required();
  sub->add_option("--runs", a->runs, "at most this many runs per group (default: the experiment's)")->check(host::whole_number_in(mission::Limits::between(1, 1000000)));
  sub->add_option("-j,--jobs", a->jobs, "runs in parallel, each in its own process")->check(host::whole_number_in(mission::Limits::between(1, 256)));
  sub->add_option("--out", a->out, "output folder (default: batches/<experiment>); rerun with the same one to resume");
  sub->add_flag("-q,--quiet", a->quiet, "no progress bar");
  sub->add_option("--bus", a->bus, "the in-process bus: local (default) or memq (LCM's, slower; scripts/bench_batch.sh compares them)")
      ->check(CLI::IsMember({"local", "memq"}))
      ->capture_default_str();
  sub->add_flag("--drop-logs", a->drop_logs,
                "delete each run's LCM logs once its result row is written (a thesis batch 6 run logs ~1.1 GB)");
  sub->footer(
      "Writes <out>/runs/<group>-<i>/ per run, runs.csv and runs.json (group, index, seed, every drawn value,\n"
      "every metric), summary.md (per metric and group: n, mean, sd, % change vs control, 95% CI of the\n"
      "difference, Welch and Mann-Whitney p), encounters.svg and encounter_cpa.svg. Prints the summary table\n"
      "and the throughput. The same command after a kill goes on where it stopped; results never depend on --jobs.\n"
      "Example:\n  forehand batch missions/experiments/batch6.yaml --jobs 2 --out batches/batch6\n"
      "  forehand batch missions/experiments/batch6.yaml --runs 4 --jobs 2   # a quick look\n"
      "Exit codes: 0 ok, 1 some runs failed (rerun to retry them), 2 bad experiment or arguments.");
  sub->callback([a, &exit_code] {
    tools::Experiment e;
    try {
      e = tools::load_experiment(a->experiment);
    } catch (const mission::ConfigError& ex) {
      std::cerr << "forehand: " << ex.what() << "\n";
      exit_code = kUsage;
      return;
    }
    tools::BatchOptions o;
    o.runs = a->runs;
    o.jobs = a->jobs;
    o.out = a->out;
    o.progress = !a->quiet;
    o.drop_logs = a->drop_logs;
    host::parse_bus_kind(a->bus, o.bus);
    try {
      exit_code = tools::run_batch(e, o);
    } catch (const mission::ConfigError& ex) {
      std::cerr << "forehand: " << ex.what() << "\n";
      exit_code = kUsage;
    } catch (const std::exception& ex) {
      std::cerr << "forehand batch: " << ex.what() << "\n";
      exit_code = kFailed;
    }
  });
}

}  // namespace forehand::cli
