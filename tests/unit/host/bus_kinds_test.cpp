// The in-process host on LocalBus writes the same logs, byte for byte, as on LCM's memq (the bus
// before issue 18), for a real mission with every app kind: the bus changed, the run did not.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "host/inprocess_host.hpp"
#include "mission/mission.hpp"
#include "tools/launcher/run_inprocess.hpp"

namespace forehand::host {
namespace {

namespace fs = std::filesystem;

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(BusKinds, LocalBusAndMemqWriteIdenticalLogs) {
  const fs::path root = fs::temp_directory_path() / ("fh_bus_kinds_" + std::to_string(getpid()));
  const auto m = mission::load_mission(std::string(FOREHAND_SOURCE_DIR) + "/missions/thesis/batch6_density.yaml");
  for (const auto& [kind, name] : {std::pair{BusKind::local, "local"}, std::pair{BusKind::memq, "memq"}}) {
    InProcessHost h(kind);
    tools::add_mission_apps(h, m);
    h.record_logs(root / name);
    h.run(300);
    h.finish();
  }
  int logs = 0;
  for (const auto& e : fs::directory_iterator(root / "local")) {
    const std::string a = bytes_of(e.path()), b = bytes_of(root / "memq" / e.path().filename());
    EXPECT_GT(a.size(), 10000u) << e.path();
    EXPECT_TRUE(a == b) << e.path().filename() << ": " << a.size() << " vs " << b.size() << " bytes";
    ++logs;
  }
  EXPECT_EQ(logs, 1 + static_cast<int>(m.vessels.size()));  // the shoreside's and every vessel's
  fs::remove_all(root);
}

TEST(BusKinds, NamesParse) {
  BusKind k = BusKind::memq;
  EXPECT_TRUE(parse_bus_kind("local", k));
  EXPECT_EQ(k, BusKind::local);
  EXPECT_TRUE(parse_bus_kind("memq", k));
  EXPECT_EQ(k, BusKind::memq);
  EXPECT_FALSE(parse_bus_kind("udpm", k));
}

}  // namespace
}  // namespace forehand::host
