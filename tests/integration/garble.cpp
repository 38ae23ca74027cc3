// forehand-garble MISSION [COUNT] [SEED]: publishes random bytes on every channel of every
// community of a mission, to prove that garbage crashes no app (test tool, not installed).
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "mission/mission.hpp"
#include "mission/number_text.hpp"

namespace {

constexpr const char* kUsage =
    "usage: forehand-garble MISSION [COUNT] [SEED]\n"
    "  publishes COUNT (default 20, 1-100000) rounds of random bytes on every channel of every\n"
    "  community of MISSION, seeded with SEED (default 1). Exit codes: 0 sent, 2 bad arguments or\n"
    "  mission, 3 a bus could not be opened.\n"
    "  example: forehand-garble missions/fleet/two.yaml 50 7\n";

// A whole-number argument in [lo, hi], or a message on stderr and nullopt.
std::optional<long> whole_arg(const char* name, const char* text, long lo, long hi) {
  const auto v = forehand::mission::parse_number(text);
  if (!v || !std::isfinite(*v) || *v != std::floor(*v) || *v < static_cast<double>(lo) || *v > static_cast<double>(hi)) {
    std::fprintf(stderr, "forehand-garble: %s '%s': want a whole number in [%ld, %ld]\n", name, text, lo, hi);
    return std::nullopt;
  }
  return static_cast<long>(*v);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  if (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  forehand::mission::Mission m;
  try {
    m = forehand::mission::load_mission(argv[1]);
  } catch (const forehand::mission::ConfigError& e) {
    std::fprintf(stderr, "forehand-garble: %s\n", e.what());
    return 2;
  }
  const auto count = argc > 2 ? whole_arg("COUNT", argv[2], 1, 100000) : std::optional<long>(20);
  const auto seed = argc > 3 ? whole_arg("SEED", argv[3], 0, 4294967295) : std::optional<long>(1);
  if (!count || !seed) return 2;
  std::mt19937 rng(static_cast<unsigned>(*seed));
  const std::vector<std::string> channels{"NAV", "DESIRED", "ACTUATION", "NODE_REPORT_LOCAL", "NODE_REPORT",
                                          "NODE_REPORT_RELAY", "HELM_STATE", "COMMAND", "COMMAND_ACK", "DENSITY",
                                          "VISUAL", "ENCOUNTER", "APPCAST"};
  std::vector<int> ports{m.shoreside_port};
  for (const auto& v : m.vessels) ports.push_back(v.port);
  long sent = 0;
  for (int port : ports) {
    lcm::LCM bus(forehand::mission::udpm_url(m, port));
    if (!bus.good()) return 3;
    for (long i = 0; i < *count; ++i) {
      for (const auto& ch : channels) {
        std::vector<uint8_t> junk(std::uniform_int_distribution<size_t>(0, 300)(rng));
        for (auto& b : junk) b = static_cast<uint8_t>(rng());
        bus.publish(ch, junk.data(), static_cast<unsigned>(junk.size()));
        ++sent;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  std::printf("published %ld garbled messages\n", sent);
  return 0;
}
