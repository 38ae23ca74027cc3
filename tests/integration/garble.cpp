// forehand-garble MISSION [--count N] [--seed S]: publishes random bytes on every channel of
// every community of a mission, to prove that garbage crashes no app (test tool, not installed).
#include <lcm/lcm-cpp.hpp>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "mission/mission.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: forehand-garble MISSION [COUNT] [SEED]\n");
    return 2;
  }
  const auto m = forehand::mission::load_mission(argv[1]);
  const int count = argc > 2 ? std::atoi(argv[2]) : 20;
  std::mt19937 rng(argc > 3 ? static_cast<unsigned>(std::atoi(argv[3])) : 1u);
  const std::vector<std::string> channels{"NAV", "DESIRED", "ACTUATION", "NODE_REPORT_LOCAL", "NODE_REPORT",
                                          "NODE_REPORT_RELAY", "HELM_STATE", "COMMAND", "COMMAND_ACK", "DENSITY",
                                          "VISUAL", "ENCOUNTER", "APPCAST"};
  std::vector<int> ports{m.shoreside_port};
  for (const auto& v : m.vessels) ports.push_back(v.port);
  long sent = 0;
  for (int port : ports) {
    lcm::LCM bus(forehand::mission::udpm_url(m, port));
    if (!bus.good()) return 3;
    for (int i = 0; i < count; ++i) {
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
