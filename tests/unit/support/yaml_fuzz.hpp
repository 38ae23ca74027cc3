#pragma once
// A seeded fuzzer for the YAML loaders' tests (missions, experiments): text mutations that reach
// the loaders' checks, not only YAML's syntax errors, and a time-bounded loop that keeps every
// failing input (a crash's too, written from the signal handler) for a regression case.
// FOREHAND_FUZZ_SECONDS (default: the test's own) and FOREHAND_FUZZ_SEED (default 1) steer it.

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace forehand::testing_support {

namespace fuzz_detail {
// A crash cannot be caught: the signal handler writes the input being loaded to a file first.
inline const std::string* g_current = nullptr;
inline char g_crash_path[512];
inline void on_crash(int sig) {
  if (g_current) {
    const int fd = ::open(g_crash_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      [[maybe_unused]] const auto n = ::write(fd, g_current->data(), g_current->size());
      ::close(fd);
    }
  }
  signal(sig, SIG_DFL);
  raise(sig);
}

}  // namespace fuzz_detail

// Mutations that reach the loader's checks rather than only YAML's syntax errors.
class YamlMutator {
 public:
  explicit YamlMutator(uint64_t seed) : rng_(seed) {}

  std::string mutate(std::string s) {
    const int rounds = 1 + pick(4);
    for (int i = 0; i < rounds && !s.empty(); ++i) {
      switch (pick(9)) {
        case 0: s[pos(s)] = static_cast<char>(pick(256)); break;                 // any byte
        case 1: s.insert(pos(s), 1, kYamlChars[pick(sizeof kYamlChars - 1)]); break;  // YAML punctuation
        case 2: s.erase(pos(s), 1 + pick(20)); break;
        case 3: s = replace_number(s); break;
        case 4: s = duplicate_line(s); break;
        case 5: s.resize(pos(s)); break;                                           // truncated
        case 6: s.insert(line_start(s), kSnippets[pick(std::size(kSnippets))]); break;
        case 7: s.insert(pos(s), std::string(1 + pick(200), "[{"[pick(2)])); break;  // deep nesting
        default: s = swap_lines(s); break;
      }
    }
    return s;
  }

 private:
  static constexpr char kYamlChars[] = ":-[]{},#&*!|>'\"%@` \n\t0123456789.e+?";
  static constexpr const char* kSnippets[] = {
      "duration: 5\n", "? [a, b]\n: 1\n", "{x: 1}: 2\n", "&a x: *a\n", "<<: {seed: 2}\n", "vessels: []\n",
      "  - name: z\n", "multicast_group: 300.1.1.1\n", "helm: {domain: {speed_step: 1e-9}}\n",
      "polygon: \"1,2:3\"\n", "!!binary x: 1\n", "apps: [sim, sim]\n", "behaviors: {type: waypoint}\n",
      "seed: 2147483648\n", "port: 65536\n", "name: shoreside\n", "points: \"nan,1:2,3\"\n", "%YAML 1.2\n---\n",
      // experiment files
      "  z: {uniform: [5, 1], at: vessels.nelson.start.x}\n", "  z: {integer: [3, -1], at: vessels.0.start.y}\n",
      "runs: 99999999999\n", "  set: {vessels.nelson.helm: ~}\n", "  unset: [vessels.9.helm.behaviors.x]\n",
      "  z: {choice: [], at: seed}\n", "mission: /dev/zero\n"};
  static constexpr const char* kNumbers[] = {"nan", ".nan", ".inf", "-.inf", "1e308", "1e400", "-1", "0", "1e-300",
                                             "99999999999", "2147483648", "-0", "0x10", "1_000", "~", "\"\"", "[]"};

  int pick(size_t n) { return static_cast<int>(std::uniform_int_distribution<size_t>(0, n - 1)(rng_)); }
  size_t pos(const std::string& s) { return std::uniform_int_distribution<size_t>(0, s.size() - 1)(rng_); }
  size_t line_start(const std::string& s) {
    const size_t p = pos(s);
    const size_t nl = s.rfind('\n', p);
    return nl == std::string::npos ? 0 : nl + 1;
  }
  std::string replace_number(const std::string& s) {
    for (int tries = 0; tries < 20; ++tries) {
      const size_t p = pos(s);
      if (!std::isdigit(static_cast<unsigned char>(s[p]))) continue;
      size_t a = p, b = p;
      while (a > 0 && (std::isdigit(static_cast<unsigned char>(s[a - 1])) || s[a - 1] == '.' || s[a - 1] == '-')) --a;
      while (b < s.size() && (std::isdigit(static_cast<unsigned char>(s[b])) || s[b] == '.')) ++b;
      return s.substr(0, a) + kNumbers[pick(std::size(kNumbers))] + s.substr(b);
    }
    return s;
  }
  std::vector<std::string> lines(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    for (std::string l; std::getline(ss, l);) out.push_back(l);
    return out;
  }
  static std::string join(const std::vector<std::string>& ls) {
    std::string out;
    for (const auto& l : ls) out += l + "\n";
    return out;
  }
  std::string duplicate_line(const std::string& s) {
    auto ls = lines(s);
    if (ls.empty()) return s;
    const size_t i = static_cast<size_t>(pick(ls.size()));
    ls.insert(ls.begin() + static_cast<long>(pick(ls.size())), ls[i]);
    return join(ls);
  }
  std::string swap_lines(const std::string& s) {
    auto ls = lines(s);
    if (ls.size() < 2) return s;
    std::swap(ls[static_cast<size_t>(pick(ls.size()))], ls[static_cast<size_t>(pick(ls.size()))]);
    return join(ls);
  }

  std::mt19937_64 rng_;
};

/// A whole file's bytes ("" when unreadable): the fuzzers' seeds and regression cases.
inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

struct FuzzReport {
  long inputs = 0;
  double seconds = 0;
  uint64_t seed = 1;
  std::vector<std::string> failures;  // what went wrong, and where the input was kept
};

/// Mutates `seeds` in turn for `default_seconds` (or FOREHAND_FUZZ_SECONDS) and calls
/// `problem(text)` on each: "" is fine, anything else is a failure whose input is kept in the
/// temp directory as `<name>_case_<k>.yaml`. Stops early after 5 failures.
inline FuzzReport fuzz_yaml(const std::string& name, const std::vector<std::string>& seeds,
                            const std::function<std::string(const std::string&)>& problem, double default_seconds) {
  const auto env = [](const char* var, double fallback) {
    const char* v = std::getenv(var);
    return v && *v ? std::atof(v) : fallback;
  };
  FuzzReport report;
  report.seed = static_cast<uint64_t>(env("FOREHAND_FUZZ_SEED", 1));
  const double seconds = env("FOREHAND_FUZZ_SECONDS", default_seconds);
  const auto tmp = std::filesystem::temp_directory_path();
  const auto crash = tmp / (name + "_crash_" + std::to_string(getpid()) + ".yaml");
  std::snprintf(fuzz_detail::g_crash_path, sizeof fuzz_detail::g_crash_path, "%s", crash.c_str());
  for (int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE}) signal(sig, fuzz_detail::on_crash);
  YamlMutator mutator(report.seed);
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline && report.failures.size() < 5) {
    const std::string text = mutator.mutate(seeds[static_cast<size_t>(report.inputs) % seeds.size()]);
    fuzz_detail::g_current = &text;
    const std::string what = problem(text);
    fuzz_detail::g_current = nullptr;
    ++report.inputs;
    if (what.empty()) continue;
    const auto keep = tmp / (name + "_case_" + std::to_string(report.failures.size()) + ".yaml");
    std::ofstream(keep, std::ios::binary) << text;
    report.failures.push_back(what + " (input kept in " + keep.string() + ")");
  }
  for (int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE}) signal(sig, SIG_DFL);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %ld inputs in %.1f s (%.0f per second), seed %llu\n", name.c_str(), report.inputs, report.seconds,
              static_cast<double>(report.inputs) / report.seconds, static_cast<unsigned long long>(report.seed));
  return report;
}

}  // namespace forehand::testing_support
