#pragma once
// BHV_Loiter: circles a convex polygon's vertices, clockwise or not, forever. Farther than
// acquire_distance from the polygon it is acquiring: it heads for the nearest vertex and goes
// round from there, and it acquires again whenever it is pushed that far out (by an avoidance,
// say) instead of going back to a vertex it had passed.

#include <memory>

#include "density/lane.hpp"
#include "vehicles/helm/behaviors/behavior.hpp"
#include "waypoint/waypoint_engine.hpp"

namespace forehand::vehicles {

struct LoiterConfig {
  BehaviorCommon common;
  std::vector<geom::Vec2> polygon;
  bool clockwise = true;
  double speed = 2;               // m/s
  double capture_radius = 3;      // m
  double slip_radius = 15;        // m
  double acquire_distance = 10;   // m outside the polygon beyond which it (re)acquires
};

template <class V>
void visit(V& v, LoiterConfig& c) {
  using mission::Limits;
  visit(v, c.common);
  v("polygon", c.polygon, "the convex polygon to loiter around, [[x, y], ...] or \"x1,y1:x2,y2:...\"");
  v("clockwise", c.clockwise, "go round clockwise (false: counter-clockwise)");
  v("speed", c.speed, "transit speed, m/s", Limits::at_least(0));
  v("capture_radius", c.capture_radius, "a vertex is reached inside this range, metres", Limits::above(0));
  v("slip_radius", c.slip_radius, "reached when the range starts to grow inside this range, metres", Limits::at_least(0));
  v("acquire_distance", c.acquire_distance, "outside the polygon by more than this, head for the nearest vertex, metres",
    Limits::at_least(0));
}

class LoiterBehavior : public Behavior {
 public:
  /// Throws std::invalid_argument when the polygon is not convex (density::ConvexPolygon's checks).
  explicit LoiterBehavior(LoiterConfig config);

  std::optional<ivp::Function> run(const HelmContext& ctx) override;
  void on_idle() override { engine_.reset(); }
  void status(std::vector<std::string>& lines) const override;
  std::vector<Visual> visuals() const override;
  std::optional<geom::Vec2> goal() const override;
  int laps() const override { return laps_; }

  /// The vertices in the order they are visited (clockwise or not, as configured).
  const std::vector<geom::Vec2>& ring() const { return ring_; }
  /// Distance from p to the polygon: 0 inside or on it.
  double distance_outside(const geom::Vec2& p) const;

 private:
  void acquire(const geom::Vec2& pos);

  LoiterConfig config_;
  density::ConvexPolygon region_;
  std::vector<geom::Vec2> ring_;
  std::unique_ptr<waypoint::WaypointEngine> engine_;
  size_t entry_ = 0;  // ring index the engine's route starts at
  bool acquiring_ = true;
  int laps_ = 0, acquisitions_ = 0;
  geom::Vec2 next_{0, 0};
};

}  // namespace forehand::vehicles
