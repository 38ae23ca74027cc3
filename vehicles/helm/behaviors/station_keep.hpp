#pragma once
// BHV_StationKeep: holds position near a station point. Inside inner_radius it asks for zero
// speed; between the radii the speed ramps up to outer_speed; beyond outer_radius it transits
// back at transit_speed. The course always points at the station.

#include "vehicles/helm/behaviors/behavior.hpp"

namespace forehand::vehicles {

struct StationKeepConfig {
  BehaviorCommon common;
  bool center_activate = true;  // the station is where the vessel is when the behavior starts
  geom::Vec2 point{0, 0};       // the station when center_activate is false
  double inner_radius = 4;      // m
  double outer_radius = 15;     // m
  double outer_speed = 1.2;     // m/s at the outer radius
  double transit_speed = 2.5;   // m/s beyond the outer radius
};

template <class V>
void visit(V& v, StationKeepConfig& c) {
  using mission::Limits;
  visit(v, c.common);
  v("center_activate", c.center_activate, "keep station where the behavior becomes active");
  v("point", c.point, "station point when center_activate is false, [x, y]");
  v("inner_radius", c.inner_radius, "no thrust inside this range, metres", Limits::above(0));
  v("outer_radius", c.outer_radius, "full outer_speed at this range, metres", Limits::above(0));
  v("outer_speed", c.outer_speed, "speed at the outer radius, m/s", Limits::above(0));
  v("transit_speed", c.transit_speed, "speed beyond the outer radius, m/s", Limits::above(0));
}

class StationKeepBehavior : public Behavior {
 public:
  explicit StationKeepBehavior(StationKeepConfig config);

  std::optional<ivp::Function> run(const HelmContext& ctx) override;
  void on_idle() override;
  void status(std::vector<std::string>& lines) const override;
  std::vector<Visual> visuals() const override;

  /// Desired speed at range d from the station (the ramp described above).
  double speed_at(double d) const;

 private:
  StationKeepConfig config_;
  geom::Vec2 station_{0, 0};
  bool active_ = false;
  double range_ = 0;
};

}  // namespace forehand::vehicles
