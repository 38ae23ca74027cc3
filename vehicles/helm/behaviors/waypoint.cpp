#include "vehicles/helm/behaviors/waypoint.hpp"
#include "vehicles/helm/behaviors/registry.hpp"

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

void WaypointBehavior::carry_state(const Behavior& old) {
  const auto& before = static_cast<const WaypointBehavior&>(old);
  running_ = before.running_;
  reached_total_ = before.reached_total_;
  laps_total_ = before.laps_total_;
  engine_.keep_progress_of(before.engine_);
}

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

namespace {

// repeat is a string ("forever" or N); checked here so the error names its own line and key.
bool valid_repeat(const std::string& s) {
  if (s == "forever") return true;
  if (s.empty()) return false;
  for (char ch : s)
    if (ch < '0' || ch > '9') return false;
  return s.size() <= 9;
}

}  // namespace

const BehaviorKind& waypoint_kind() {
  static const BehaviorKind k{
      "waypoint", "BHV_Waypoint", "follows a list of points",
      [](const BehaviorEntry& e, HelmBehaviors& out) {
        WaypointConfig c = e.read(WaypointConfig{});
        if (!valid_repeat(c.repeat)) {
          e.fail("repeat", "'" + c.repeat + "' is not a whole number >= 0 or forever", "a whole number >= 0 | forever");
        }
        out.fixed.push_back(std::make_unique<WaypointBehavior>(c, geom::Vec2{e.vessel.start.x, e.vessel.start.y}));
      },
      [](std::ostream& os, int indent) {
        WaypointConfig w;
        w.common.type = "waypoint";
        w.common.name = "waypt_survey";
        w.common.mode = "SURVEYING";
        w.common.on_complete = "RETURN";
        w.params.points = {{60, -40}, {60, -160}, {150, -160}, {180, -100}, {150, -40}};
        w.params.speed = 2;
        w.repeat = "2";
        print_entry(os, indent, "follow points (BHV_Waypoint)", w);
      }};
  return k;
}

const BehaviorKind& return_kind() {
  static const BehaviorKind k{
      "return", "BHV_Waypoint", "a waypoint leg home (the start position unless point is given)",
      [](const BehaviorEntry& e, HelmBehaviors& out) {
        WaypointConfig c;
        c.go_home = true;
        c.has_point = static_cast<bool>(e.node["point"]);
        c.common.on_complete = "STATION";
        c = e.read(c);
        out.fixed.push_back(std::make_unique<WaypointBehavior>(c, geom::Vec2{e.vessel.start.x, e.vessel.start.y}));
      },
      [](std::ostream& os, int indent) {
        WaypointConfig r;
        r.go_home = true;
        r.common.type = "return";
        r.common.name = "waypt_return";
        r.common.mode = "RETURNING";
        r.common.on_complete = "STATION";
        r.params.speed = 2;
        print_entry(os, indent, "a return leg: a waypoint to home (the start position unless point is given)", r);
      }};
  return k;
}

}  // namespace forehand::vehicles
