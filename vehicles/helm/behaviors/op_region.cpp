#include "vehicles/helm/behaviors/op_region.hpp"

#include <cstdio>

#include "density/lane.hpp"
#include "vehicles/helm/behaviors/registry.hpp"

namespace forehand::vehicles {

OpRegionBehavior::OpRegionBehavior(OpRegionConfig config)
    : Behavior(config.common), config_(std::move(config)), region_(config_.polygon) /* throws when not convex */ {
  entered_ = !config_.trigger_on_entry;
}

std::optional<ivp::Function> OpRegionBehavior::run(const HelmContext& ctx) {
  if (!error_.empty()) return std::nullopt;  // breached: the all-stop holds
  if (started_ < 0) started_ = ctx.now;
  outside_ = region_.distance_outside(ctx.pos);
  if (outside_ == 0) entered_ = true;
  char buf[200];
  if (entered_ && outside_ > config_.margin) {
    std::snprintf(buf, sizeof buf, "left the operating region at (%.1f, %.1f), %.1f m outside", ctx.pos.x(), ctx.pos.y(), outside_);
    error_ = buf;
  } else if (config_.max_time >= 0 && ctx.now - started_ > config_.max_time) {
    std::snprintf(buf, sizeof buf, "max_time of %.0f s exceeded", config_.max_time);
    error_ = buf;
  }
  return std::nullopt;  // no preference: it only guards
}

void OpRegionBehavior::on_idle() {
  // A new deployment (the mode changes away and back) starts the guard afresh.
  error_.clear();
  started_ = -1;
  entered_ = !config_.trigger_on_entry;
}

void OpRegionBehavior::status(std::vector<std::string>& lines) const {
  char buf[240];
  std::snprintf(buf, sizeof buf, "%s [op_region] %s%s", name().c_str(),
                !error_.empty() ? "BREACHED: " : (entered_ ? "inside, enforcing" : "not entered yet"), error_.c_str());
  lines.push_back(buf);
}

std::vector<Visual> OpRegionBehavior::visuals() const { return {{"op_region", "polygon", true, config_.polygon}}; }

const BehaviorKind& op_region_kind() {
  static const BehaviorKind k{
      "op_region", "BHV_OpRegion", "all-stop on leaving a polygon or after a time limit",
      [](const BehaviorEntry& e, HelmBehaviors& out) { out.fixed.push_back(std::make_unique<OpRegionBehavior>(e.read(OpRegionConfig{}))); },
      [](std::ostream& os, int indent) {
        OpRegionConfig c;
        c.common.type = "op_region";
        c.common.name = "op_region";
        c.polygon = {{-300, 150}, {500, 150}, {500, -350}, {-300, -350}};
        c.max_time = 3600;
        print_entry(os, indent, "the operating region: all-stop outside it or after max_time (BHV_OpRegion)", c);
      }};
  return k;
}

}  // namespace forehand::vehicles
