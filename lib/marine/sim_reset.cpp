#include "marine/sim_reset.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

namespace forehand::marine {

namespace {

double number(const std::string& field, const std::string& text) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v)) {
    throw std::invalid_argument(field + "='" + text + "' is not a finite number");
  }
  return v;
}

}  // namespace

SimState reset_state(const SimState& now, const std::vector<std::string>& fields) {
  std::map<std::string, double> given;
  for (const auto& item : fields) {
    for (size_t start = 0; start <= item.size();) {
      const size_t comma = std::min(item.find(',', start), item.size());
      std::string f = item.substr(start, comma - start);
      start = comma + 1;
      f.erase(0, f.find_first_not_of(" \t"));  // "x=0, y=-20" as MOOS writes it
      f.erase(f.find_last_not_of(" \t") + 1);
      if (f.empty()) continue;
      const size_t eq = f.find('=');
      const std::string key = f.substr(0, eq);
      if (key != "x" && key != "y" && key != "heading" && key != "speed") {
        throw std::invalid_argument("unknown reset field '" + key + "'; allowed: x, y, heading, speed");
      }
      if (eq == std::string::npos) throw std::invalid_argument(key + ": expected " + key + "=VALUE");
      if (!given.emplace(key, number(key, f.substr(eq + 1))).second) throw std::invalid_argument(key + " given twice");
    }
  }
  if (given.empty()) throw std::invalid_argument("nothing to reset: give x=, y=, heading= and/or speed=");
  SimState s = now;
  if (given.count("x")) s.x = given["x"];
  if (given.count("y")) s.y = given["y"];
  if (given.count("heading")) {
    s.heading = std::fmod(given["heading"], 360.0);
    if (s.heading < 0) s.heading += 360.0;
  }
  if (given.count("speed")) {
    if (given["speed"] < 0) throw std::invalid_argument("speed must be >= 0, got " + std::to_string(given["speed"]));
    s.speed = given["speed"];
  }
  return s;
}

std::string describe_pose(const SimState& s) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "x=%.2f y=%.2f heading=%.1f speed=%.2f", s.x, s.y, s.heading, s.speed);
  return buf;
}

}  // namespace forehand::marine
