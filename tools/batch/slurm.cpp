#include "tools/batch/slurm.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "tools/rundir/run_dir.hpp"

namespace forehand::tools {

namespace fs = std::filesystem;

size_t task_count(size_t runs, int chunk) {
  const auto c = static_cast<size_t>(chunk);
  return (runs + c - 1) / c;
}

std::pair<size_t, size_t> task_share(size_t runs, int chunk, int task) {
  const size_t n = task_count(runs, chunk);
  if (task < 0 || static_cast<size_t>(task) >= n) {
    throw std::invalid_argument("--task " + std::to_string(task) + ": the batch has " + std::to_string(n) + " tasks of " +
                                std::to_string(chunk) + " runs (--chunk) for its " + std::to_string(runs) + " runs; valid tasks are 0-" +
                                std::to_string(n - 1));
  }
  const size_t first = static_cast<size_t>(task) * static_cast<size_t>(chunk);
  return {first, std::min(runs, first + static_cast<size_t>(chunk))};
}

std::vector<int> tasks_with_missing_rows(const std::vector<nlohmann::json>& rows, int chunk) {
  std::vector<int> tasks;
  for (size_t i = 0; i < rows.size(); ++i) {
    const int t = static_cast<int>(i / static_cast<size_t>(chunk));
    if (rows[i].is_null() && (tasks.empty() || tasks.back() != t)) tasks.push_back(t);
  }
  return tasks;
}

std::string array_list(const std::vector<int>& tasks) {
  std::string s;
  for (size_t i = 0; i < tasks.size();) {
    size_t j = i;
    while (j + 1 < tasks.size() && tasks[j + 1] == tasks[j] + 1) ++j;
    if (!s.empty()) s += ',';
    s += std::to_string(tasks[i]);
    if (j > i) s += '-' + std::to_string(tasks[j]);
    i = j + 1;
  }
  return s;
}

namespace {

std::string quoted(const std::string& s) {  // for sh: 'it'\''s'
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Captured {
  int status = -1;  // exit code, or -1 when it could not run or died of a signal
  std::string out;
};

// Runs argv (searching PATH), stdout captured, stderr passed through.
Captured run_capture(const std::vector<std::string>& argv) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("pipe: " + std::string(std::strerror(errno)));
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork: " + std::string(std::strerror(errno)));
  if (pid == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    std::fprintf(stderr, "forehand batch: cannot run %s: %s\n", argv[0].c_str(), std::strerror(errno));
    ::_exit(127);
  }
  ::close(fds[1]);
  Captured c;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    c.out.append(buf, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  c.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return c;
}

std::string sibling(const std::string& program, const std::string& name) {  // squeue next to the sbatch used
  const auto slash = program.rfind('/');
  return slash == std::string::npos ? name : program.substr(0, slash + 1) + name;
}

std::string last_job(const fs::path& log) {
  std::ifstream in(log);
  std::string line, job;
  while (std::getline(in, line))
    if (!line.empty()) job = line.substr(0, line.find(' '));
  return job;
}

}  // namespace

std::string job_script(const std::string& forehand, const std::string& experiment, const std::string& out, const BatchOptions& opt,
                       const SlurmOptions& s, const std::string& experiment_name) {
  std::ostringstream o;
  o << "#!/bin/bash\n"
    << "# Written by forehand batch --slurm: one array task runs its share of the batch into the shared folder.\n"
    << "#SBATCH --job-name=forehand-" << experiment_name << "\n"
    << "#SBATCH --output=" << out << "/slurm/%A_%a.out\n"
    << "#SBATCH --cpus-per-task=" << opt.jobs << "\n";
  if (!s.partition.empty()) o << "#SBATCH --partition=" << s.partition << "\n";
  o << "exec " << quoted(forehand) << " batch " << quoted(experiment) << " --out " << quoted(out) << " --task \"$SLURM_ARRAY_TASK_ID\" --chunk "
    << s.chunk << " --jobs " << opt.jobs << " -q";
  if (opt.runs) o << " --runs " << *opt.runs;
  if (opt.drop_logs) o << " --drop-logs";
  if (opt.bus == host::BusKind::memq) o << " --bus memq";
  o << "\n";
  return o.str();
}

int submit_slurm(const Experiment& e, const BatchOptions& opt, const SlurmOptions& s) {
  const auto plan = plan_runs(e, opt.runs);
  const fs::path out = fs::absolute(batch_out_dir(e, opt)).lexically_normal();
  check_out_dir(out, e);
  const fs::path dir = out / "slurm";
  fs::create_directories(dir);

  // Never two jobs on one folder: the tasks of both would redo the same half-written runs.
  const std::string previous = last_job(dir / "jobs.log");
  if (!previous.empty()) {
    const auto q = run_capture({sibling(s.sbatch, "squeue"), "-h", "-j", previous, "-o", "%i %T"});
    if (q.status == 0 && !q.out.empty()) {
      std::fprintf(stderr, "forehand batch: job %s of this batch is still queued or running (squeue -j %s); wait for it or scancel it, then run this again\n",
                   previous.c_str(), previous.c_str());
      return 2;
    }
  }

  BatchOptions at_out = opt;
  at_out.out = out.string();
  const auto tasks = tasks_with_missing_rows(finished_rows(out, plan), s.chunk);
  if (tasks.empty()) return collect_batch(e, at_out);

  std::ostringstream shares;
  for (size_t t = 0; t < task_count(plan.size(), s.chunk); ++t) {
    const auto [first, last] = task_share(plan.size(), s.chunk, static_cast<int>(t));
    shares << t << '\t';
    for (size_t i = first; i < last; ++i) shares << (i > first ? " " : "") << plan[i].id();
    shares << '\n';
  }
  write_file_atomically(dir / "tasks.tsv", shares.str());
  const std::string forehand = fs::read_symlink("/proc/self/exe").string();
  const fs::path script = dir / "job.sh";
  write_file_atomically(script, job_script(forehand, fs::absolute(e.file).lexically_normal().string(), out.string(), opt, s, e.name));

  std::string array = array_list(tasks);
  if (s.array_limit > 0) array += "%" + std::to_string(s.array_limit);
  std::vector<std::string> argv{s.sbatch, "--parsable", "--array=" + array};
  argv.push_back(script.string());
  size_t runs = 0;
  for (int t : tasks) {
    const auto [first, last] = task_share(plan.size(), s.chunk, t);
    runs += last - first;
  }
  std::fprintf(stderr, "forehand batch %s: submitting %zu array task%s (%s) of at most %d runs for %zu runs without a row, into %s\n", e.name.c_str(),
               tasks.size(), tasks.size() == 1 ? "" : "s", array.c_str(), s.chunk, runs, out.string().c_str());
  const auto start = std::chrono::steady_clock::now();
  const auto r = run_capture(argv);
  const std::string job = r.out.substr(0, r.out.find_first_of(";\n"));
  if (job.empty()) {
    std::fprintf(stderr, "forehand batch: %s did not submit the job (exit %d); the script is %s\n", s.sbatch.c_str(), r.status, script.c_str());
    return 1;
  }
  {
    std::ofstream log(dir / "jobs.log", std::ios::app);
    log << job << " --array=" << array << "\n";
  }
  if (!s.wait) {
    std::printf("Submitted job %s (--array=%s); task output in %s/; when it has finished: forehand batch %s --collect --out %s\n", job.c_str(),
                array.c_str(), dir.c_str(), e.file.c_str(), out.c_str());
    return 0;
  }
  // Waits by polling squeue each second rather than with sbatch --wait, whose poll interval grows
  // to half a minute: on a small batch that would be most of the wall time.
  const std::string squeue = sibling(s.sbatch, "squeue");
  for (;;) {
    const auto q = run_capture({squeue, "-h", "-j", job, "-o", "%i"});
    if (q.status != 0) {
      std::fprintf(stderr, "forehand batch: squeue -j %s failed (exit %d); collecting what is there\n", job.c_str(), q.status);
      break;
    }
    if (q.out.empty()) break;
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double sim = 0;
  for (int t : tasks) {
    const auto [first, last] = task_share(plan.size(), s.chunk, t);
    for (size_t i = first; i < last; ++i) sim += plan[i].mission.duration;
  }
  std::printf("Slurm job %s ended %.1f s wall after its submission: %.0f simulated s submitted, %.0f simulated s per wall s\n", job.c_str(),
              wall, sim, wall > 0 ? sim / wall : 0.0);
  return collect_batch(e, at_out);
}

}  // namespace forehand::tools
