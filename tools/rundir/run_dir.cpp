#include "tools/rundir/run_dir.hpp"

#include <chrono>
#include <ctime>
#include <fstream>
#include <stdexcept>

namespace forehand::tools {

namespace fs = std::filesystem;

RunDir create_run_dir(const std::string& out, const mission::Mission& m, const std::string& host) {
  fs::path root = out;
  if (root.empty()) {
    const std::time_t t = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::gmtime(&t));
    root = fs::path("runs") / (m.name + "-" + host + "-" + stamp);
  }
  if (fs::exists(root / "summary.json")) {
    throw std::runtime_error(root.string() + " already holds a finished run; choose another --out or remove it");
  }
  RunDir d{root};
  std::error_code ec;
  fs::create_directories(d.logs(), ec);
  if (ec) throw std::runtime_error("cannot create " + d.logs().string() + ": " + ec.message());
  for (const auto& e : fs::directory_iterator(d.logs())) fs::remove(e.path());  // stale logs of a crashed run
  fs::create_directories(d.apps());
  return d;
}

void write_file_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

void write_mission_as_run(const RunDir& dir, const mission::Mission& m) {
  YAML::Node doc = YAML::Clone(m.root);
  doc["name"] = m.name;
  doc["id"] = m.id;
  doc["seed"] = m.seed;
  doc["duration"] = m.duration;
  doc["warp"] = m.warp;
  YAML::Emitter e;
  e << doc;
  write_file_atomically(dir.root / "mission.yaml", std::string("# mission as run, from ") + m.file + "\n" + e.c_str() + "\n");
}

}  // namespace forehand::tools
