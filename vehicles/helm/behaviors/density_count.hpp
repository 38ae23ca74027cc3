#pragma once
// BHV_DensityCount: the planned phase of the thesis. Along the straight line from ownship to its
// goal (the goal DENSITY was computed for), the activation point lies transit_speed x
// transition_period metres and the transition point transition_distance metres before the edge of
// the traffic lane. Between the two the behavior turns DENSITY's speed -> utility table into a
// speed-only piecewise-linear objective (like MOOS's ZAIC_Vector) with priority pwt; before the
// activation point, past the transition point, inside the lane, or when the lane is not between
// ownship and its goal it has nothing to say. A new goal (the next leg) starts over.
// Without DENSITY, or with DENSITY older than max_density_age, it is idle and says so in its
// status (the thesis's behavior silently produced a flat zero function).
//
// With use_sweep, the planned phase's objective is instead DENSITY_SWEEP's utility over the
// whole course x speed grid (the thesis's future-work "continuous density analysis"), so the
// helm may also turn away from a crowd. The sweep must be fresh (max_sweep_age) and cover the
// helm's own domain cell for cell; otherwise the behavior says why in its status and falls back
// to the speed-only function. The phases still follow DENSITY (its goal and freshness).

#include <optional>
#include <string>

#include "density/lane.hpp"
#include "vehicles/helm/behaviors/behavior.hpp"

namespace forehand::vehicles {

struct DensityCountConfig {
  BehaviorCommon common;
  std::vector<geom::Vec2> polygon;  // the traffic lane, convex
  double transition_distance = 0;   // m before the lane edge where the planned phase ends
  double transition_period = 60;    // s: the phase starts transit_speed x this before the lane edge
  double transit_speed = 2;         // m/s, the planned transit speed (the thesis's TRANSIT_SPEED)
  double max_density_age = 5;       // s: older DENSITY is stale
  bool use_sweep = false;           // planned phase from DENSITY_SWEEP (course x speed)
  double max_sweep_age = 10;        // s: an older DENSITY_SWEEP is stale
};

template <class V>
void visit(V& v, DensityCountConfig& c) {
  using mission::Limits;
  visit(v, c.common);
  v("polygon", c.polygon, "the traffic lane, a convex polygon: [[x, y], ...] or \"x1,y1:x2,y2:...\"");
  v("transition_distance", c.transition_distance, "the planned phase ends this far before the lane, metres",
    Limits::at_least(0));
  v("transition_period", c.transition_period, "the planned phase starts transit_speed x this before the lane, seconds",
    Limits::at_least(0));
  v("transit_speed", c.transit_speed, "planned transit speed for the activation distance, m/s (set it to the waypoint speed)",
    Limits::above(0));
  v("max_density_age", c.max_density_age, "DENSITY older than this is stale, seconds", Limits::above(0));
  v("use_sweep", c.use_sweep,
    "planned phase: course x speed objective from DENSITY_SWEEP (density sweep_period > 0, same domain as the helm)");
  v("max_sweep_age", c.max_sweep_age, "with use_sweep: a DENSITY_SWEEP older than this is stale, seconds",
    Limits::above(0));
}

/// The utility grid of a sweep when it is fresh and covers `d` cell for cell; otherwise nullopt
/// and `why` says what is wrong.
std::optional<ivp::Grid> sweep_objective(const fhmsg::density_sweep_t* s, double age, double max_age,
                                         const ivp::Domain& d, std::string& why);

class DensityCountBehavior : public Behavior {
 public:
  enum class Phase { idle, no_lane_ahead, preplanned, planned, past_transition, in_lane };

  /// Throws std::invalid_argument when the polygon is not a convex polygon.
  explicit DensityCountBehavior(DensityCountConfig config);

  std::optional<ivp::Function> run(const HelmContext& ctx) override;
  void status(std::vector<std::string>& lines) const override;
  std::vector<Visual> visuals() const override;

  Phase phase() const { return phase_; }
  double activation_distance() const { return config_.transit_speed * config_.transition_period; }
  /// Distance along the goal ray to the lane edge at the last run (nullopt when not computed).
  std::optional<double> distance_to_lane() const { return dist_; }

 private:
  DensityCountConfig config_;
  density::ConvexPolygon lane_;
  Phase phase_ = Phase::idle;
  std::string why_ = "not run yet";
  std::optional<geom::Vec2> goal_;
  bool past_activation_ = false;
  bool past_transition_ = false;
  std::optional<double> dist_;
  geom::Vec2 pos_{0, 0}, apoint_{0, 0}, tpoint_{0, 0};
  bool have_points_ = false;
  double best_speed_ = 0, best_utility_ = 0;
  double best_course_ = 0;
  bool from_sweep_ = false;  // the last planned objective came from DENSITY_SWEEP
  std::string sweep_note_;   // with use_sweep: why the sweep was not used
};

const char* to_string(DensityCountBehavior::Phase p);

}  // namespace forehand::vehicles
