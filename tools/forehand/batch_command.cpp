#include <iostream>

#include "host/cli_checks.hpp"
#include "tools/batch/batch_runner.hpp"
#include "tools/batch/power_plan.hpp"
#include "tools/batch/slurm.hpp"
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
  bool plan = false;
  std::string pilot;
  std::optional<double> effect, sd;
  double power = 0.8;
  bool slurm = false, collect = false;
  std::optional<int> task;
  tools::SlurmOptions s;
};

// --plan: runs nothing; prints the runs per group each comparison needs.
int plan(const BatchArgs& a, const tools::Experiment& e) {
  tools::PlanTarget t;
  t.power = a.power;
  if (a.effect.has_value() != a.sd.has_value()) {
    std::cerr << "forehand batch --plan: --effect and --sd come together\n";
    return kUsage;
  }
  nlohmann::json p;
  if (a.effect) {
    p = tools::plan_from_effect(*a.effect, *a.sd, e, t);
  } else {
    const std::string dir = !a.pilot.empty() ? a.pilot : !a.out.empty() ? a.out : "batches/" + e.name;
    try {
      p = tools::plan_from_pilot(tools::load_rows(dir), e, t);
    } catch (const std::exception& ex) {
      std::cerr << "forehand batch --plan: " << ex.what() << "\n  give --pilot DIR (a finished batch) or --effect and --sd\n";
      return kUsage;
    }
  }
  std::cout << tools::plan_table(p);
  return kOk;
}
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
  sub->add_flag("--plan", a->plan,
                "run nothing: print the runs per group for 80% power (alpha 0.05, Welch) per metric, from --pilot, "
                "--effect/--sd, or the finished batch in --out (its achieved power)");
  sub->add_option("--pilot", a->pilot, "with --plan: a finished batch's --out folder (its runs.json) to take differences and sds from")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--effect", a->effect, "with --plan: the difference of means to detect (metric units)");
  sub->add_option("--sd", a->sd, "with --plan: the sd of the metric in each group")->check(host::number_in(mission::Limits::above(0)));
  sub->add_option("--power", a->power, "with --plan: the power to reach")->check(host::number_in(mission::Limits{0, 1, true, true}))->capture_default_str();
  auto* slurm = sub->add_flag("--slurm", a->slurm,
                               "submit the batch as a Slurm job array (sbatch) whose tasks write their rows into --out (a folder "
                               "every node sees); again: submits only the tasks with missing runs, or collects when none");
  sub->add_option("--partition", a->s.partition, "with --slurm: the partition (sbatch --partition; default: the cluster's)")->needs(slurm);
  sub->add_option("--array-limit", a->s.array_limit, "with --slurm: at most K tasks at once (sbatch --array=...%K)")
      ->check(host::whole_number_in(mission::Limits::between(1, 100000)))
      ->needs(slurm);
  sub->add_option("--chunk", a->s.chunk, "runs per array task (with --slurm and --task)")
      ->check(host::whole_number_in(mission::Limits::between(1, 1000000)))
      ->capture_default_str();
  sub->add_flag("--wait", a->s.wait, "with --slurm: wait for the job to end (squeue each second), then collect")->needs(slurm);
  auto* task = sub->add_option("--task", a->task,
                               "run only array task I's share (runs I*chunk .. I*chunk+chunk-1, finished ones skipped) and no summary; "
                               "the job script runs this")
                   ->check(host::whole_number_in(mission::Limits::between(0, 1000000)))
                   ->excludes(slurm);
  sub->add_flag("--collect", a->collect, "run nothing: write runs.csv and the summary when every run has its row, else name the missing runs (exit 1)")
      ->excludes(slurm)
      ->excludes(task);
  sub->footer(
      "Writes <out>/runs/<group>-<i>/ per run, runs.csv and runs.json (group, index, seed, every drawn value,\n"
      "every metric), summary.md (per metric and group: n, mean, sd, % change vs control, 95% CI of the\n"
      "difference, Welch and Mann-Whitney p, for counts the exact Poisson rate test, the power at the observed\n"
      "difference, runs per group for 80% power, flags for few events and over-dispersion), encounters.svg,\n"
      "encounter_cpa.svg, encounters_per_transit.svg and encounters_moos.svg. Prints the summary table\n"
      "and the throughput. The same command after a kill goes on where it stopped; results never depend on --jobs.\n"
      "Example:\n  forehand batch missions/experiments/batch6.yaml --jobs 2 --out batches/batch6\n"
      "  forehand batch missions/experiments/batch6.yaml --runs 4 --jobs 2   # a quick look\n"
      "  forehand batch missions/experiments/batch6.yaml --plan --pilot batches/batch6-pilot\n"
      "  forehand batch missions/experiments/batch6.yaml --plan --effect 0.2 --sd 0.4   # stated effect and sd\n"
      "On a Slurm cluster (README.md, \"Batches on a Slurm cluster\"), --out on the shared filesystem:\n"
      "  forehand batch missions/experiments/batch6.yaml --slurm --chunk 10 --array-limit 50 --out /shared/batch6\n"
      "  forehand batch missions/experiments/batch6.yaml --collect --out /shared/batch6\n"
      "Exit codes: 0 ok, 1 some runs failed or are missing (rerun to retry them), 2 bad experiment or arguments,\n"
      "or (--slurm) this batch's previous job is still queued or running.");
  sub->callback([a, &exit_code] {
    tools::Experiment e;
    try {
      e = tools::load_experiment(a->experiment);
    } catch (const mission::ConfigError& ex) {
      std::cerr << "forehand: " << ex.what() << "\n";
      exit_code = kUsage;
      return;
    }
    if (a->plan) {
      exit_code = plan(*a, e);
      return;
    }
    if (!a->pilot.empty() || a->effect || a->sd) {
      std::cerr << "forehand batch: --pilot, --effect and --sd are options of --plan\n";
      exit_code = kUsage;
      return;
    }
    if (a->collect && a->jobs != 1) {
      std::cerr << "forehand batch: --collect runs nothing; --jobs is not an option of it\n";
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
      if (a->task) {
        const auto plan = tools::plan_runs(e, o.runs);
        o.share = tools::task_share(plan.size(), a->s.chunk, *a->task);
      }
      if (a->slurm) exit_code = tools::submit_slurm(e, o, a->s);
      else if (a->collect) exit_code = tools::collect_batch(e, o);
      else exit_code = tools::run_batch(e, o);
    } catch (const std::invalid_argument& ex) {
      std::cerr << "forehand batch: " << ex.what() << "\n";
      exit_code = kUsage;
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
