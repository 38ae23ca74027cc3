#include "vehicles/helm/behaviors/loiter.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "density/lane.hpp"
#include "vehicles/helm/behaviors/registry.hpp"
#include "waypoint/waypoint_objective.hpp"

namespace forehand::vehicles {

namespace {

// Twice the signed area: > 0 counter-clockwise with x east and y north.
double signed_area2(const std::vector<geom::Vec2>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return a;
}

}  // namespace

LoiterBehavior::LoiterBehavior(LoiterConfig config)
    : Behavior(config.common), config_(std::move(config)), region_(config_.polygon) /* throws when not convex */ {
  ring_ = config_.polygon;
  const bool ccw = signed_area2(ring_) > 0;
  if (ccw == config_.clockwise) std::reverse(ring_.begin(), ring_.end());
}

double LoiterBehavior::distance_outside(const geom::Vec2& p) const { return region_.distance_outside(p); }

void LoiterBehavior::acquire(const geom::Vec2& pos) {
  entry_ = 0;
  for (size_t i = 1; i < ring_.size(); ++i)
    if (geom::distance(pos, ring_[i]) < geom::distance(pos, ring_[entry_])) entry_ = i;
  waypoint::WaypointParams p;
  for (size_t k = 0; k < ring_.size(); ++k) p.points.push_back(ring_[(entry_ + k) % ring_.size()]);
  p.speed = config_.speed;
  p.capture_radius = config_.capture_radius;
  p.slip_radius = config_.slip_radius;
  p.forever = true;
  engine_ = std::make_unique<waypoint::WaypointEngine>(p);
  ++acquisitions_;
}

std::optional<ivp::Function> LoiterBehavior::run(const HelmContext& ctx) {
  const bool far = distance_outside(ctx.pos) > config_.acquire_distance;
  if (!engine_ || (far && !acquiring_)) acquire(ctx.pos);
  acquiring_ = far;
  if (engine_->update(ctx.pos) == waypoint::Progress::cycled) ++laps_;
  next_ = engine_->params().points[static_cast<size_t>(engine_->index())];
  const double speed = std::min(config_.speed, ctx.domain->speed.high);
  return waypoint::waypoint_parts(*ctx.domain, ctx.pos, ctx.heading, engine_->track_point(ctx.pos), speed);
}

void LoiterBehavior::status(std::vector<std::string>& lines) const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s [loiter] %s, %s, next (%.1f, %.1f), laps %d, acquired %d time(s)", name().c_str(),
                acquiring_ ? "acquiring" : "loitering", config_.clockwise ? "clockwise" : "counter-clockwise", next_.x(), next_.y(),
                laps_, acquisitions_);
  lines.push_back(buf);
}

std::vector<Visual> LoiterBehavior::visuals() const {
  return {{"loiter", "polygon", true, ring_}, {"next_point", "point", static_cast<bool>(engine_), engine_ ? std::vector<geom::Vec2>{next_} : std::vector<geom::Vec2>{}}};
}

std::optional<geom::Vec2> LoiterBehavior::goal() const {
  if (!engine_) return std::nullopt;
  return next_;
}

const BehaviorKind& loiter_kind() {
  static const BehaviorKind k{
      "loiter", "BHV_Loiter", "circles a convex polygon's vertices",
      [](const BehaviorEntry& e, HelmBehaviors& out) { out.fixed.push_back(std::make_unique<LoiterBehavior>(e.read(LoiterConfig{}))); },
      [](std::ostream& os, int indent) {
        LoiterConfig c;
        c.common.type = "loiter";
        c.common.name = "loiter";
        c.common.mode = "SURVEYING";
        c.polygon = {{40, -40}, {80, -40}, {80, -80}, {40, -80}};
        print_entry(os, indent, "loiter around a polygon (BHV_Loiter)", c);
      }};
  return k;
}

}  // namespace forehand::vehicles
