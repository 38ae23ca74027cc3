// A seeded fuzz test of the mission loader: mutations of the shipped missions go through
// everything `forehand run` does to a mission before it starts (parse_mission, validate_vessels,
// validate_shoreside). The only acceptable failure is a ConfigError; any other exception, or a
// crash, is a bug. Runs for FOREHAND_FUZZ_SECONDS (default 5) of wall time with seed
// FOREHAND_FUZZ_SEED (default 1); every input that ever failed is kept in fuzz_cases/ and
// replayed by MissionFuzz.RegressionCases.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "mission/config_error.hpp"
#include "mission/mission.hpp"
#include "shoreside/shoreside_apps.hpp"
#include "vehicles/vessel_apps.hpp"

namespace forehand::mission {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = FOREHAND_SOURCE_DIR;
const fs::path kCases = kSource / "tests/unit/mission/fuzz_cases";

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// "" when the loader accepts the text or rejects it with a ConfigError; else what went wrong.
std::string load_problem(const std::string& text) {
  try {
    const Mission m = parse_mission(text, "fuzz.yaml");
    vehicles::validate_vessels(m);
    shoreside::validate_shoreside(m);
  } catch (const ConfigError&) {
  } catch (const std::exception& e) {
    return std::string("uncaught ") + typeid(e).name() + ": " + e.what();
  } catch (...) {
    return "uncaught non-std exception";
  }
  return "";
}

// A crash cannot be caught: the signal handler writes the input being loaded to a file first.
const std::string* g_current = nullptr;
char g_crash_path[512];
void on_crash(int sig) {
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

// Mutations that reach the loader's checks rather than only YAML's syntax errors.
class Mutator {
 public:
  explicit Mutator(uint64_t seed) : rng_(seed) {}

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
      "seed: 2147483648\n", "port: 65536\n", "name: shoreside\n", "points: \"nan,1:2,3\"\n", "%YAML 1.2\n---\n"};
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

double env_number(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atof(v) : fallback;
}

TEST(MissionFuzz, MutatedMissionsGiveConfigErrorsOnly) {
  std::vector<std::string> seeds;
  for (const char* m : {"missions/alpha.yaml", "missions/fleet/two.yaml", "missions/fleet/five.yaml",
                        "missions/thesis/batch6_density.yaml", "missions/thesis/batch6_sweep.yaml"}) {
    seeds.push_back(read(kSource / m));
    ASSERT_FALSE(seeds.back().empty()) << m;
    ASSERT_EQ(load_problem(seeds.back()), "") << m;
  }
  const double seconds = env_number("FOREHAND_FUZZ_SECONDS", 5);
  const auto seed = static_cast<uint64_t>(env_number("FOREHAND_FUZZ_SEED", 1));
  const fs::path crash = fs::temp_directory_path() / ("forehand_fuzz_crash_" + std::to_string(getpid()) + ".yaml");
  std::snprintf(g_crash_path, sizeof g_crash_path, "%s", crash.c_str());
  for (int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE}) signal(sig, on_crash);

  Mutator mutator(seed);
  long runs = 0;
  std::vector<std::string> failures;
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline && failures.size() < 5) {
    const std::string text = mutator.mutate(seeds[static_cast<size_t>(runs) % seeds.size()]);
    g_current = &text;
    const std::string problem = load_problem(text);
    g_current = nullptr;
    ++runs;
    if (problem.empty()) continue;
    const fs::path keep = fs::temp_directory_path() / ("forehand_fuzz_case_" + std::to_string(failures.size()) + ".yaml");
    std::ofstream(keep, std::ios::binary) << text;
    failures.push_back(problem + " (input kept in " + keep.string() + "; add it to " + kCases.string() + ")");
  }
  for (int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE}) signal(sig, SIG_DFL);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double per_second = static_cast<double>(runs) / wall;
  std::printf("mission fuzz: %ld inputs in %.1f s (%.0f per second), seed %llu\n", runs, wall, per_second,
              static_cast<unsigned long long>(seed));
  RecordProperty("inputs", static_cast<int>(runs));
  RecordProperty("inputs_per_second", static_cast<int>(per_second));
  EXPECT_GT(runs, 100);
  for (const auto& f : failures) ADD_FAILURE() << f;
}

// Every input the fuzzer ever broke the loader with stays a test.
TEST(MissionFuzz, RegressionCases) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kCases)) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    EXPECT_EQ(load_problem(read(e.path())), "") << e.path();
  }
  EXPECT_GT(n, 0) << "no cases in " << kCases;
}

}  // namespace
}  // namespace forehand::mission
