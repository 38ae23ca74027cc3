#pragma once
// BHV_Waypoint: follows a list of points (capture radius, slip radius, capture line, lead,
// repeat). The "return" behavior type is the same with one point, the vessel's home by default.

#include "vehicles/helm/behaviors/behavior.hpp"
#include "waypoint/waypoint_engine.hpp"

namespace forehand::vehicles {

struct WaypointConfig {
  BehaviorCommon common;
  waypoint::WaypointParams params;
  std::string repeat = "0";  // N >= 0 (N+1 traversals) or "forever"
  std::vector<double> leg_speeds;  // m/s while seeking point i; empty = `speed` on every leg
  bool go_home = false;      // return type: the single point defaults to the vessel's start position
  geom::Vec2 point{0, 0};
  bool has_point = false;
};

template <class V>
void visit(V& v, WaypointConfig& c) {
  using mission::Limits;
  visit(v, c.common);
  auto& p = c.params;
  if (c.go_home) {
    v("point", c.point, "where to return to (default: the vessel's start position)");
  } else {
    v("points", p.points, "waypoints, [[x, y], ...] or \"x1,y1:x2,y2\"");
    v("repeat", c.repeat, "extra traversals: N >= 0 or forever");
  }
  v("speed", p.speed, "transit speed, m/s (clipped to the domain maximum)", Limits::at_least(0));
  if (!c.go_home) {
    v("leg_speeds", c.leg_speeds, "speed while heading for each point, one per point, m/s (empty: speed on every leg)",
      Limits::at_least(0));
  }
  v("capture_radius", p.capture_radius, "a point is reached inside this range, metres", Limits::above(0));
  v("slip_radius", p.slip_radius, "reached when the range starts to grow inside this range, metres", Limits::at_least(0));
  v("capture_line", p.capture_line, "also reached on crossing the line through the point normal to the leg");
  v("lead", p.lead, "track-line lead distance, metres (<= 0 off)");
  v("lead_damper", p.lead_damper, "distance from the track line inside which the lead grows, metres (<= 0 off)");
}

class WaypointBehavior : public Behavior {
 public:
  /// Throws std::invalid_argument naming the bad parameter.
  WaypointBehavior(WaypointConfig config, const geom::Vec2& home);

  std::optional<ivp::Function> run(const HelmContext& ctx) override;
  bool just_completed() override;
  void on_idle() override;
  void status(std::vector<std::string>& lines) const override;
  std::vector<Visual> visuals() const override;
  std::optional<geom::Vec2> goal() const override;
  int waypoints_reached() const override;
  /// The speed for the point being sought: leg_speeds[index] or speed.
  double leg_speed() const;
  int laps() const override;

 protected:
  /// Progress along the points is kept when they are the same; new points start again at the
  /// first (MOOS: setting points resets the index and the cycle count).
  void carry_state(const Behavior& old) override;

 private:
  WaypointConfig config_;
  waypoint::WaypointEngine engine_;
  bool completed_now_ = false;
  bool running_ = false;
  int reached_total_ = 0;
  int laps_total_ = 0;
  geom::Vec2 last_track_{0, 0};
  double last_dist_ = 0;
};

}  // namespace forehand::vehicles
