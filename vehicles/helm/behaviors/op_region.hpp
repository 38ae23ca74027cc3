#pragma once
// BHV_OpRegion: a safety net, not a steering behavior. Once the vessel has been inside the
// operating polygon, leaving it (by more than `margin`), or running past `max_time` mission
// seconds, is an all-stop with the reason in the helm's status (BehaviorError: ...); it holds,
// as MOOS's OpRegion does, until the vessel is all-stopped and deployed again.

#include "density/lane.hpp"
#include "vehicles/helm/behaviors/behavior.hpp"

namespace forehand::vehicles {

struct OpRegionConfig {
  BehaviorCommon common;
  std::vector<geom::Vec2> polygon;
  double max_time = -1;  // mission seconds from its first run; < 0 = no limit
  double margin = 0;     // metres outside the polygon tolerated
  bool trigger_on_entry = true;  // enforce only once the vessel has been inside
};

template <class V>
void visit(V& v, OpRegionConfig& c) {
  using mission::Limits;
  visit(v, c.common);
  v("polygon", c.polygon, "the operating region, a convex polygon [[x, y], ...]");
  v("max_time", c.max_time, "all-stop after this many mission seconds of running (-1: no limit)", Limits::at_least(-1));
  v("margin", c.margin, "metres outside the polygon tolerated", Limits::at_least(0));
  v("trigger_on_entry", c.trigger_on_entry, "enforce the region only after the vessel has been inside it");
}

class OpRegionBehavior : public Behavior {
 public:
  /// Throws std::invalid_argument when the polygon is not convex.
  explicit OpRegionBehavior(OpRegionConfig config);

  std::optional<ivp::Function> run(const HelmContext& ctx) override;
  void on_idle() override;
  void status(std::vector<std::string>& lines) const override;
  std::vector<Visual> visuals() const override;

 private:
  OpRegionConfig config_;
  density::ConvexPolygon region_;
  double started_ = -1;
  bool entered_ = false;
  double outside_ = 0;
};

}  // namespace forehand::vehicles
