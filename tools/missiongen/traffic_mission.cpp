#include "tools/missiongen/traffic_mission.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "mission/number_text.hpp"
#include "tools/text/format.hpp"

namespace forehand::missiongen {
namespace {

using tools::text::fixed;

constexpr double kDefaultCellSide = 400;  // m: one vessel per cell of this side by default
constexpr double kEdgeMargin = 20;        // m: routes end this far inside the area
constexpr double kMinStartSeparation = 40;  // m: no two vessels start closer (encounter range is 70)
constexpr int kPlacementTries = 200;
constexpr double kOwnSpeed = 2.3;         // m/s, the thesis's nelson
constexpr double kOwnRunUp = 350;         // m west of the traffic zone: the planned phase starts before it
constexpr double kMinContactSpeed = 1.0, kMaxContactSpeed = 4.0;  // m/s

struct Point {
  double x = 0, y = 0;
};

struct Route {
  std::string name;
  Point start;
  double heading = 0;      // compass degrees, towards `to`
  Point to, back;          // the shuttle's two ends, `to` first
  double speed = 0;        // m/s
};

// Uniform in [0, 1) from the top 53 bits, so the layout does not depend on how a standard
// library implements its distributions.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * unit(rng); }

double compass_heading(Point from, Point to) {
  const double deg = std::atan2(to.x - from.x, to.y - from.y) * 180 / M_PI;
  return deg < 0 ? deg + 360 : deg;
}

// The part of the line p + t (ux, uy) inside the square |x|, |y| <= half, as its two ends.
std::pair<Point, Point> clip_to_square(Point p, double ux, double uy, double half) {
  double t_lo = -1e300, t_hi = 1e300;
  const auto clip = [&](double pk, double uk) {
    if (std::abs(uk) < 1e-12) return;
    double a = (-half - pk) / uk, b = (half - pk) / uk;
    if (a > b) std::swap(a, b);
    t_lo = std::max(t_lo, a);
    t_hi = std::min(t_hi, b);
  };
  clip(p.x, ux);
  clip(p.y, uy);
  return {{p.x + t_lo * ux, p.y + t_lo * uy}, {p.x + t_hi * ux, p.y + t_hi * uy}};
}

bool far_from_all(Point p, const std::vector<Route>& placed) {
  return std::none_of(placed.begin(), placed.end(), [&](const Route& r) {
    return std::hypot(r.start.x - p.x, r.start.y - p.y) < kMinStartSeparation;
  });
}

std::string contact_name(int i, int count) {
  const int width = std::max(3, static_cast<int>(std::to_string(count).size()));
  std::string digits = std::to_string(i);
  return "v" + std::string(static_cast<size_t>(width) - std::min<size_t>(width, digits.size()), '0') + digits;
}

// Rounded to 0.1 m (and 0.1 deg, 0.1 m/s) so the file reads well; the layout is drawn unrounded.
std::string num(double v) { return fixed(std::round(v * 10) / 10 + 0.0, 1); }
std::string point(Point p) { return "[" + num(p.x) + ", " + num(p.y) + "]"; }

Route contact_route(std::mt19937_64& rng, const std::string& name, double side, const std::vector<Route>& placed) {
  const double zone = side / 4;  // the central traffic zone is |x|, |y| <= side / 4
  for (int attempt = 0; attempt < kPlacementTries; ++attempt) {
    const Point through{uniform(rng, -zone, zone), uniform(rng, -zone, zone)};
    const double angle = uniform(rng, 0, M_PI);
    const auto [a, b] = clip_to_square(through, std::sin(angle), std::cos(angle), side / 2 - kEdgeMargin);
    const double along = unit(rng);
    const bool towards_b = unit(rng) < 0.5;
    const double speed = std::round(uniform(rng, kMinContactSpeed, kMaxContactSpeed) * 10) / 10;
    const Point start{a.x + along * (b.x - a.x), a.y + along * (b.y - a.y)};
    if (!far_from_all(start, placed)) continue;
    Route r{name, start, 0, towards_b ? b : a, towards_b ? a : b, speed};
    r.heading = compass_heading(start, r.to);
    return r;
  }
  std::ostringstream msg;
  msg << "--area " << side << " is too small for --vessels " << placed.size() + 1
      << ": cannot start every vessel " << kMinStartSeparation << " m from the others (allowed: a larger --area, or 0 for "
      << kDefaultCellSide << " m x sqrt(vessels))";
  throw std::invalid_argument(msg.str());
}

// sim, pid and AvdColregs as in the thesis missions (missions/thesis/batch6_*.yaml), written once
// on the ownship as YAML anchors and referred to by every other vessel: a 1000-vessel file stays
// well under the mission reader's 1 MiB limit.
void write_vessel_head(std::ostream& out, const Route& r, bool ownship, int port) {
  out << "  - name: " << r.name << "\n    type: " << (ownship ? "ship" : "kayak") << "\n    group: "
      << (ownship ? "own" : "contacts") << "\n";
  if (!ownship) out << "    apps: [sim, pid, helm, bridge]\n";
  out << "    port: " << port << "\n    start: {x: " << num(r.start.x) << ", y: " << num(r.start.y)
      << ", heading: " << num(r.heading) << ", speed: 0}\n";
  if (ownship) {
    out << "    sim: &sim {rate: 10, report_rate: 2, turn_rate: 70, thrust_factor: 20, max_deceleration: 0.5}\n"
           "    pid: &pid {rate: 10, yaw_pid_kp: 0.4, yaw_pid_kd: 0.1, yaw_pid_ki: 0, yaw_pid_integral_limit: 0.07,\n"
           "               maxrudder: 100, maxthrust: 100, speed_factor: 20}\n";
  } else {
    out << "    sim: *sim\n    pid: *pid\n";
  }
}

void write_helm(std::ostream& out, const Route& r, const std::string& density_behavior, bool ownship) {
  out << "    helm:\n      rate: 4\n      start_deployed: true\n      contacts: {contact_max_age: 60}\n"
         "      behaviors:\n"
      << "        - {type: waypoint, name: waypt_shuttle, mode: SURVEYING, points: [" << point(r.to) << ", "
      << point(r.back) << "], speed: " << num(r.speed) << ",\n           capture_radius: 10, slip_radius: 20, lead: 8, "
      << "capture_line: true, repeat: forever}\n"
      << density_behavior;
  if (ownship) {
    out << "        - &avoid {type: avd_colregs, name: avdcol_, mode: SURVEYING, pwt: 300, completed_dist: 70,\n"
           "           max_util_cpa_dist: 30, min_util_cpa_dist: 10, pwt_inner_dist: 20, pwt_outer_dist: 60}\n";
  } else {
    out << "        - *avoid\n";
  }
}

}  // namespace

double area_side(const TrafficParams& p) {
  return p.area > 0 ? p.area : std::max(kMinArea, std::round(kDefaultCellSide * std::sqrt(p.vessels)));
}

void validate(const TrafficParams& p) {
  const auto fail = [](const std::string& option, const std::string& value, const std::string& allowed) {
    throw std::invalid_argument(option + " " + value + " is invalid: allowed " + allowed);
  };
  if (p.vessels < kMinVessels || p.vessels > kMaxVessels) {
    fail("--vessels", std::to_string(p.vessels),
         "a whole number in [" + std::to_string(kMinVessels) + ", " + std::to_string(kMaxVessels) + "] (the ownship included)");
  }
  if (p.seed < 0) fail("--seed", std::to_string(p.seed), "a whole number >= 0");
  if (!(p.area == 0 || (p.area >= kMinArea && p.area <= kMaxArea))) {
    fail("--area", fixed(p.area, 1), "0 (400 m x sqrt(vessels)) or metres in [" + fixed(kMinArea, 0) + ", " + fixed(kMaxArea, 0) + "]");
  }
  if (!(p.duration > 0 && std::isfinite(p.duration))) fail("--duration", fixed(p.duration, 1), "seconds > 0");
  if (p.base_port < 1024 || p.base_port + p.vessels > 65535) {
    fail("--base-port", std::to_string(p.base_port),
         "a port in [1024, " + std::to_string(65535 - p.vessels) + "] (vessel i gets base-port + i, up to 65535)");
  }
}

std::string traffic_mission_yaml(const TrafficParams& p) {
  validate(p);
  const double side = area_side(p);
  std::mt19937_64 rng(static_cast<uint64_t>(p.seed));

  // The ownship runs up to the zone from the west, then shuttles across the whole area.
  const double half = side / 2 - kEdgeMargin;
  const Point own_start{std::max(-half, -side / 4 - kOwnRunUp), 0};
  std::vector<Route> routes{{"own", own_start, 90, {half, 0}, {-half, 0}, kOwnSpeed}};
  for (int i = 1; i < p.vessels; ++i) routes.push_back(contact_route(rng, contact_name(i, p.vessels - 1), side, routes));

  const std::string name = "traffic_n" + std::to_string(p.vessels) + "_s" + std::to_string(p.seed);
  const double z = side / 4;
  std::ostringstream out;
  out << "# Generated by: forehand mission traffic --vessels " << p.vessels << " --seed " << p.seed << " --area "
      << fixed(side, 0) << " --duration " << mission::format_number(p.duration) << " --base-port " << p.base_port << "\n"
      << "# " << p.vessels << " vessels in a " << fixed(side, 0) << " m square area centred on (0, 0). The ownship 'own'\n"
      << "# (DensityCount, pTrafficDensity, AvdColregs) crosses west -> east along y = 0; the others shuttle on\n"
      << "# straight routes through random points of the traffic zone |x|, |y| <= " << fixed(z, 0)
      << " m at 1-4 m/s\n# and avoid every vessel with AvdColregs. Every pair is counted for collisions. The\n"
      << "# others have no pTrafficDensity (apps:) and share the ownship's sim, pid and AvdColregs (*anchors).\n"
      << "name: " << name << "\nid: " << name << "\nduration: " << mission::format_number(p.duration) << "\nseed: " << p.seed
      << "\nwarp: 1\nshoreside_port: " << p.base_port << "\n"
      << "shoreside:\n  comms: {comms_range: 500, critical_range: 30, stale_time: 5}\n"
      << "  collisions: {encounter_range: 70, near_miss_range: 15, collision_range: 5}\n\nvessels:\n";

  write_vessel_head(out, routes[0], true, p.base_port + 1);
  out << "    density: {rate: 2, method: exact, step_size: 1, max_speed: 5, range_limit: 70, contact_max_age: 30}\n";
  const std::string zone = num(-z) + "," + num(z) + ":" + num(z) + "," + num(z) + ":" + num(z) + "," + num(-z) + ":" +
                           num(-z) + "," + num(-z);
  write_helm(out, routes[0],
             "        - {type: density_count, name: density_count, pwt: 200, polygon: \"" + zone +
                 "\",\n           transition_distance: 70, transition_period: 120, transit_speed: " + num(kOwnSpeed) + "}\n",
             true);
  for (size_t i = 1; i < routes.size(); ++i) {
    write_vessel_head(out, routes[i], false, p.base_port + static_cast<int>(i) + 1);
    write_helm(out, routes[i], "", false);
  }
  return out.str();
}

}  // namespace forehand::missiongen
