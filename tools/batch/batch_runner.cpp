#include "tools/batch/batch_runner.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "tools/batch/batch_summary.hpp"
#include "tools/batch/run_row.hpp"
#include "tools/batch/svg_plot.hpp"
#include "tools/launcher/run_inprocess.hpp"

namespace forehand::tools {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The finished row of a run, or null when the run is not finished (no row, or an unreadable one).
nlohmann::json finished_row(const fs::path& row_file, const PlannedRun& r) {
  if (!fs::exists(row_file)) return nullptr;
  try {
    auto j = nlohmann::json::parse(read_file(row_file));
    if (j.at("group") == r.group && j.at("index") == r.index && j.at("seed") == r.seed) return j;
  } catch (const std::exception&) {
  }
  return nullptr;
}

// In the child: one run, start to row. Never returns.
[[noreturn]] void run_child(const PlannedRun& r, const fs::path& dir, const std::string& ownship, const std::vector<geom::Vec2>& lane,
                            pid_t parent, bool drop_logs, host::BusKind bus, double* sim_time) {
  // A run dies with the batch, so a resumed batch never races an orphan for the same directory.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);
  int rc = 1;
  try {
    fs::remove_all(dir);  // whatever a killed attempt left behind
    RunDir d = create_run_dir(dir.string(), r.mission, "inprocess");
    const int fd = ::open((dir / "run.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
    InProcessOptions o;
    o.progress = false;
    o.bus = bus;
    o.lane_vessel = ownship;
    o.lane = lane;
    std::map<std::string, std::vector<geom::TrackPoint>> nav;
    o.nav_tracks = &nav;  // the COLREGS evaluation's tracks, without reading the logs back
    o.appcast_period = 30;  // app status every 30 mission s: nobody watches a batch run; the rates in summary.json stay
    const auto s = run_inprocess(r.mission, d, o, [sim_time](double t) {
      std::atomic_ref<double>(*sim_time).store(t, std::memory_order_relaxed);
    });
    nlohmann::json row = make_row(r, s, ownship);
    add_colregs_metrics(row, dir, ownship, r.mission, std::move(nav));  // before the logs may be dropped
    write_file_atomically(dir / "row.json", row.dump(1) + "\n");
    if (drop_logs) fs::remove_all(d.logs());  // after the row: a kill in between only leaves logs behind
    rc = 0;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "forehand batch: run %s: %s\n", r.id().c_str(), ex.what());
  }
  std::fflush(nullptr);
  ::_exit(rc);
}

std::string hms(double s) {
  char b[32];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) std::snprintf(b, sizeof b, "%ldh%02ldm%02lds", t / 3600, t / 60 % 60, t % 60);
  else if (t >= 60) std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(b, sizeof b, "%lds", t);
  return b;
}

struct Perf {
  double wall = 0, cpu = 0, sim = 0;
  long max_rss_kib = 0;
};

// The progress bar and ETA, by simulated seconds: runs report their mission time through a
// shared page, so the estimate moves during long runs instead of only when one ends.
class Progress {
 public:
  Progress(bool on, size_t total_runs, size_t done_runs, double total_sim, double done_sim)
      : on_(on), tty_(isatty(STDERR_FILENO)), total_(total_runs), done_(done_runs), total_sim_(total_sim), done0_sim_(done_sim) {}
  void update(size_t done_runs, size_t running, double done_sim, bool event) {
    done_ = done_runs;
    running_ = running;
    if (!on_ || (!tty_ && !event)) return;
    const double el = std::chrono::duration<double>(Clock::now() - t0_).count();
    const double fresh = done_sim - done0_sim_;  // simulated this session
    std::string eta = "--";
    if (fresh > 0 && el > 0) eta = hms((total_sim_ - done_sim) / (fresh / el));
    constexpr int kWidth = 30;
    const int filled = total_sim_ > 0 ? static_cast<int>(kWidth * std::min(1.0, done_sim / total_sim_)) : kWidth;
    std::fprintf(stderr, "%s  [%s%s] %zu/%zu runs, %zu running, elapsed %s, ETA %s   %s", tty_ ? "\r" : "",
                 std::string(static_cast<size_t>(filled), '#').c_str(), std::string(static_cast<size_t>(kWidth - filled), '.').c_str(),
                 done_, total_, running_, hms(el).c_str(), eta.c_str(), tty_ ? "" : "\n");
    std::fflush(stderr);
  }
  void end() {
    if (on_ && tty_) std::fprintf(stderr, "\n");
  }

 private:
  bool on_, tty_;
  size_t total_, done_, running_ = 0;
  double total_sim_, done0_sim_;
  Clock::time_point t0_ = Clock::now();
};

}  // namespace

void check_out_dir(const fs::path& out, const Experiment& e) {
  std::error_code ec;
  fs::create_directories(out / "runs", ec);
  if (ec) throw std::runtime_error("cannot create " + (out / "runs").string() + ": " + ec.message());
  const std::string text = read_file(e.file);
  const fs::path copy = out / "experiment.yaml";
  if (fs::exists(copy)) {
    if (read_file(copy) != text) {
      throw std::runtime_error(out.string() + " holds the results of a different experiment file (" + copy.string() +
                               " differs from " + e.file + "); choose another --out or remove it");
    }
  } else {
    write_file_atomically(copy, text);
  }
}

namespace {

void write_outputs(const fs::path& out, const Experiment& e, const std::vector<nlohmann::json>& rows, const nlohmann::json& summary,
                   const std::string& header) {
  write_file_atomically(out / "runs.csv", rows_csv(rows, e));
  write_file_atomically(out / "runs.json", nlohmann::json(rows).dump(1) + "\n");
  write_file_atomically(out / "summary.json", summary.dump(1) + "\n");
  write_file_atomically(out / "summary.md", summary_markdown(summary, header));
  std::vector<PlotGroup> enc, cpa, per_transit, moos;
  for (const auto& g : e.groups) {
    enc.push_back({g.name, metric_values(rows, g.name, "encounters")});
    per_transit.push_back({g.name, metric_values(rows, g.name, "encounters_per_transit")});
    moos.push_back({g.name, metric_values(rows, g.name, "moos_encounters")});
    PlotGroup c{g.name, {}};
    for (const auto& r : rows)
      if (r["group"] == g.name)
        for (const auto& v : r["encounter_cpas_m"]) c.values.push_back(v.get<double>());
    cpa.push_back(std::move(c));
  }
  write_file_atomically(out / "encounters.svg", box_strip_svg(e.name + ": encounters per run", "encounters", enc));
  write_file_atomically(out / "encounter_cpa.svg", box_strip_svg(e.name + ": CPA of every encounter", "CPA (m)", cpa));
  write_file_atomically(out / "encounters_per_transit.svg",
                        box_strip_svg(e.name + ": encounters per lane transit", "encounters / transit", per_transit));
  write_file_atomically(out / "encounters_moos.svg",
                        box_strip_svg(e.name + ": encounters per run, MOOS counting", "encounters", moos));
}

// The summary table and every output file, from the finished rows (in plan order).
void summarize(const fs::path& out, const Experiment& e, const std::vector<nlohmann::json>& rows) {
  std::vector<nlohmann::json> done;
  for (const auto& r : rows)
    if (!r.is_null()) done.push_back(r);
  const auto summary = summarize_batch(done, e);
  std::ostringstream header;
  header << "# " << e.name << ": " << done.size() << " runs of " << e.file;
  write_outputs(out, e, done, summary, header.str());
  std::cout << summary_table(summary);
}

}  // namespace

fs::path batch_out_dir(const Experiment& e, const BatchOptions& opt) {
  return opt.out.empty() ? fs::path("batches") / e.name : fs::path(opt.out);
}

std::vector<nlohmann::json> finished_rows(const fs::path& out, const std::vector<PlannedRun>& plan) {
  std::vector<nlohmann::json> rows(plan.size());
  for (size_t i = 0; i < plan.size(); ++i) rows[i] = finished_row(out / "runs" / plan[i].id() / "row.json", plan[i]);
  return rows;
}

int collect_batch(const Experiment& e, const BatchOptions& opt) {
  const auto plan = plan_runs(e, opt.runs);
  const fs::path out = batch_out_dir(e, opt);
  check_out_dir(out, e);
  const auto rows = finished_rows(out, plan);
  std::vector<std::string> missing;
  for (size_t i = 0; i < plan.size(); ++i)
    if (rows[i].is_null()) missing.push_back(plan[i].id());
  if (!missing.empty()) {
    std::string list;
    for (size_t i = 0; i < missing.size() && i < 20; ++i) list += (i ? ", " : "") + missing[i];
    if (missing.size() > 20) list += ", ... (" + std::to_string(missing.size() - 20) + " more)";
    std::fprintf(stderr, "forehand batch %s: %zu of %zu runs have no row yet in %s: %s\n"
                 "  no summary written; resubmit (the same --slurm command does only these) or wait for the running job\n",
                 e.name.c_str(), missing.size(), plan.size(), out.string().c_str(), list.c_str());
    return 1;
  }
  std::fprintf(stderr, "forehand batch %s: all %zu runs finished, summary written to %s\n", e.name.c_str(), plan.size(), out.string().c_str());
  summarize(out, e, rows);
  if (opt.share) std::printf("Rows: %s/runs/ (runs.csv and the summary: forehand batch --collect)\n", out.string().c_str());
  else std::printf("Results: %s (runs.csv, runs.json, summary.md, encounters.svg, encounter_cpa.svg, encounters_per_transit.svg, encounters_moos.svg)\n", out.string().c_str());
  return 0;
}

int run_batch(const Experiment& e, const BatchOptions& opt) {
  const auto plan = plan_runs(e, opt.runs);
  const std::string ownship = ownship_of(e, plan.front().mission);
  const std::vector<geom::Vec2> lane = lane_of(e, ownship);
  const fs::path out = batch_out_dir(e, opt);
  check_out_dir(out, e);

  std::vector<nlohmann::json> rows = finished_rows(out, plan);
  const size_t first = opt.share ? std::min(opt.share->first, plan.size()) : 0;
  const size_t last = opt.share ? std::min(opt.share->second, plan.size()) : plan.size();
  std::vector<size_t> todo;
  for (size_t i = first; i < last; ++i)
    if (rows[i].is_null()) todo.push_back(i);
  const size_t already = (last - first) - todo.size();
  std::string share;
  if (opt.share) share = " (runs " + std::to_string(first + 1) + "-" + std::to_string(last) + " of " + std::to_string(plan.size()) + ")";
  std::fprintf(stderr, "forehand batch %s%s: %zu runs (%zu already finished), %d job%s, into %s\n", e.name.c_str(), share.c_str(), last - first,
               already, opt.jobs, opt.jobs == 1 ? "" : "s", out.string().c_str());

  // One mission-time slot per run, shared with the children (written by them, read here).
  void* page = ::mmap(nullptr, sizeof(double) * plan.size(), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (page == MAP_FAILED) throw std::runtime_error("cannot map the progress page: " + std::string(std::strerror(errno)));
  double* sim_time = static_cast<double*>(page);
  double total_sim = 0, done_sim = 0;
  for (size_t i = 0; i < plan.size(); ++i) {  // the runs of this share only
    const bool mine = i >= first && i < last;
    total_sim += mine ? plan[i].mission.duration : 0.0;
    sim_time[i] = mine && !rows[i].is_null() ? plan[i].mission.duration : 0.0;
    done_sim += sim_time[i];
  }
  auto simulated = [&] {
    double sum = 0;
    for (size_t i = 0; i < plan.size(); ++i) sum += std::atomic_ref<double>(sim_time[i]).load(std::memory_order_relaxed);
    return sum;
  };
  size_t done_runs = already;

  std::fflush(nullptr);  // children must not inherit unflushed output
  Progress progress(opt.progress, last - first, already, total_sim, done_sim);
  std::map<pid_t, std::pair<size_t, Clock::time_point>> running;
  std::vector<Perf> perfs;
  std::vector<std::string> failures;
  size_t next = 0;
  const auto t0 = Clock::now();
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && running.size() < static_cast<size_t>(opt.jobs)) {
      const size_t i = todo[next++];
      const fs::path dir = out / "runs" / plan[i].id();
      const pid_t parent = ::getpid();
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error("cannot fork a run: " + std::string(std::strerror(errno)));
      if (pid == 0) run_child(plan[i], dir, ownship, lane, parent, opt.drop_logs, opt.bus, &sim_time[i]);
      running[pid] = {i, Clock::now()};
    }
    int status = 0;
    rusage ru{};
    const pid_t pid = ::wait4(-1, &status, WNOHANG, &ru);
    if (pid <= 0) {
      progress.update(done_runs, running.size(), simulated(), false);
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const size_t i = it->second.first;
    Perf p;
    p.wall = std::chrono::duration<double>(Clock::now() - it->second.second).count();
    running.erase(it);
    p.cpu = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
    p.max_rss_kib = ru.ru_maxrss;
    p.sim = plan[i].mission.duration;
    const fs::path dir = out / "runs" / plan[i].id();
    rows[i] = finished_row(dir / "row.json", plan[i]);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !rows[i].is_null()) {
      perfs.push_back(p);
      ++done_runs;
      sim_time[i] = plan[i].mission.duration;
      write_file_atomically(dir / "perf.json", nlohmann::json{{"wall_s", p.wall}, {"cpu_s", p.cpu}, {"max_rss_kib", p.max_rss_kib}}.dump() + "\n");
    } else {
      const std::string how = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                                  : "exit code " + std::to_string(WEXITSTATUS(status));
      failures.push_back(plan[i].id() + " failed (" + how + "); see " + (dir / "run.log").string());
      rows[i] = nullptr;
      sim_time[i] = 0;  // not done: the estimate must not count it
    }
    progress.update(done_runs, running.size(), simulated(), true);
  }
  progress.end();
  ::munmap(page, sizeof(double) * plan.size());
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();

  if (!opt.share) summarize(out, e, rows);

  if (!perfs.empty()) {
    double sim = 0, cpu = 0;
    long peak = 0, sum_rss = 0;
    for (const auto& p : perfs) {
      sim += p.sim;
      cpu += p.cpu;
      peak = std::max(peak, p.max_rss_kib);
      sum_rss += p.max_rss_kib;
    }
    std::printf("Throughput: %zu runs, %.0f simulated s in %.1f s wall with %d job%s: %.0f simulated s per wall s, "
                "%.0f per CPU s (%.1f CPU s per run); peak RSS per job %.1f MiB (mean %.1f MiB)\n",
                perfs.size(), sim, wall, opt.jobs, opt.jobs == 1 ? "" : "s", wall > 0 ? sim / wall : 0.0, cpu > 0 ? sim / cpu : 0.0,
                cpu / static_cast<double>(perfs.size()), static_cast<double>(peak) / 1024,
                static_cast<double>(sum_rss) / 1024 / static_cast<double>(perfs.size()));
  }
  if (opt.share) std::printf("Rows: %s/runs/ (runs.csv and the summary: forehand batch --collect)\n", out.string().c_str());
  else std::printf("Results: %s (runs.csv, runs.json, summary.md, encounters.svg, encounter_cpa.svg, encounters_per_transit.svg, encounters_moos.svg)\n", out.string().c_str());
  for (const auto& f : failures) std::fprintf(stderr, "forehand batch: %s\n", f.c_str());
  if (!failures.empty()) std::fprintf(stderr, "forehand batch: %zu run(s) failed; run the same command again to retry them\n", failures.size());
  return failures.empty() ? 0 : 1;
}

}  // namespace forehand::tools
