#include "vehicles/helm/behaviors/waypoint.hpp"

#include <sstream>
#include <stdexcept>

#include "waypoint/waypoint_objective.hpp"

namespace forehand::vehicles {

namespace {
waypoint::WaypointParams resolve(WaypointConfig& c, const geom::Vec2& home) {
  auto p = c.params;
  if (c.go_home) {
    p.points = {c.has_point ? c.point : home};
    p.repeat = 0;
    p.forever = false;
  } else if (c.repeat == "forever") {
    p.forever = true;
  } else {
    size_t used = 0;
    int n = -1;
    try {
      n = std::stoi(c.repeat, &used);
    } catch (const std::exception&) {
    }
    if (n < 0 || used != c.repeat.size()) throw std::invalid_argument("repeat: '" + c.repeat + "' must be a whole number >= 0 or forever");
    p.repeat = n;
  }
  waypoint::validate(p);
  if (!c.leg_speeds.empty() && c.leg_speeds.size() != p.points.size()) {
    throw std::invalid_argument("leg_speeds: " + std::to_string(c.leg_speeds.size()) + " speeds for " +
                                std::to_string(p.points.size()) + " points (give one per point, or none)");
  }
  return p;
}
}  // namespace

WaypointBehavior::WaypointBehavior(WaypointConfig config, const geom::Vec2& home)
    : Behavior(config.common), config_(config), engine_(resolve(config_, home)) {}

std::optional<ivp::Function> WaypointBehavior::run(const HelmContext& ctx) {
  running_ = true;
  const waypoint::Progress progress = engine_.update(ctx.pos);
  if (progress != waypoint::Progress::running) ++reached_total_;
  if (progress == waypoint::Progress::cycled || progress == waypoint::Progress::completed) ++laps_total_;
  last_dist_ = engine_.distance_to_next(ctx.pos);
  if (progress == waypoint::Progress::completed) {
    completed_now_ = true;
    return std::nullopt;  // MOOS: a completed waypoint behavior returns no function
  }
  last_track_ = engine_.track_point(ctx.pos);
  const double speed = std::min(leg_speed(), ctx.domain->speed.high);
  return waypoint::waypoint_parts(*ctx.domain, ctx.pos, ctx.heading, last_track_, speed);
}

bool WaypointBehavior::just_completed() {
  const bool c = completed_now_;
  completed_now_ = false;
  return c;
}

void WaypointBehavior::on_idle() { running_ = false; }

void WaypointBehavior::status(std::vector<std::string>& lines) const {
  std::ostringstream os;
  os << name() << ": index=" << engine_.index() << "/" << engine_.params().points.size() << " reached=" << reached_total_
     << " (captured " << engine_.captures() << ", slipped " << engine_.slips() << ", lines " << engine_.line_crossings()
     << ") laps=" << laps_total_ << " dist=" << static_cast<int>(last_dist_);
  lines.push_back(os.str());
}

std::vector<Visual> WaypointBehavior::visuals() const {
  std::vector<Visual> out;
  out.push_back({"route", "seglist", running_, engine_.params().points});
  out.push_back({"next_point", "point", running_, {engine_.next_point()}});
  return out;
}

std::optional<geom::Vec2> WaypointBehavior::goal() const {
  if (!running_) return std::nullopt;
  return engine_.next_point();
}

double WaypointBehavior::leg_speed() const {
  if (config_.leg_speeds.empty()) return engine_.params().speed;
  return config_.leg_speeds[static_cast<size_t>(engine_.index())];
}

int WaypointBehavior::waypoints_reached() const { return reached_total_; }
// A return leg is one trip home, not a lap of a route.
int WaypointBehavior::laps() const { return config_.go_home ? 0 : laps_total_; }

}  // namespace forehand::vehicles
