#include "vehicles/helm/behaviors/constant_heading.hpp"

#include <cstdio>

#include "ivp/zaic_peak.hpp"
#include "vehicles/helm/behaviors/registry.hpp"

namespace forehand::vehicles {

std::optional<ivp::Function> ConstantHeadingBehavior::run(const HelmContext& ctx) {
  heading_now_ = ctx.heading;
  const auto& s = config_.shape;
  const ivp::Line course = ivp::zaic_peak(ctx.domain->course, {config_.heading, s.peakwidth, s.basewidth, s.summitdelta, 0, 100, true});
  return ivp::Separable{course, ivp::Line::Zero(ctx.domain->speed.n)};
}

void ConstantHeadingBehavior::status(std::vector<std::string>& lines) const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s [constant_heading] heading=%.1f (now %.1f)", name().c_str(), config_.heading, heading_now_);
  lines.push_back(buf);
}

std::optional<ivp::Function> ConstantSpeedBehavior::run(const HelmContext& ctx) {
  speed_now_ = ctx.speed;
  const auto& s = config_.shape;
  const ivp::Line speed = ivp::zaic_peak(ctx.domain->speed, {config_.speed, s.peakwidth, s.basewidth, s.summitdelta, 0, 100, false});
  return ivp::speed_only(*ctx.domain, speed);
}

void ConstantSpeedBehavior::status(std::vector<std::string>& lines) const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s [constant_speed] speed=%.2f (now %.2f)", name().c_str(), config_.speed, speed_now_);
  lines.push_back(buf);
}

const BehaviorKind& constant_heading_kind() {
  static const BehaviorKind k{
      "constant_heading", "BHV_ConstantHeading", "a preference for one heading (course only)",
      [](const BehaviorEntry& e, HelmBehaviors& out) {
        out.fixed.push_back(std::make_unique<ConstantHeadingBehavior>(e.read(ConstantHeadingConfig{})));
      },
      [](std::ostream& os, int indent) {
        ConstantHeadingConfig c;
        c.common.type = "constant_heading";
        c.common.name = "const_hdg";
        c.common.mode = "SURVEYING";
        c.common.duration = 60;
        c.common.on_complete = "RETURN";
        c.heading = 180;
        print_entry(os, indent, "hold a heading (BHV_ConstantHeading); pair it with constant_speed", c);
      }};
  return k;
}

const BehaviorKind& constant_speed_kind() {
  static const BehaviorKind k{
      "constant_speed", "BHV_ConstantSpeed", "a preference for one speed (speed only)",
      [](const BehaviorEntry& e, HelmBehaviors& out) {
        out.fixed.push_back(std::make_unique<ConstantSpeedBehavior>(e.read(ConstantSpeedConfig{})));
      },
      [](std::ostream& os, int indent) {
        ConstantSpeedConfig c;
        c.common.type = "constant_speed";
        c.common.name = "const_spd";
        c.common.mode = "SURVEYING";
        c.common.duration = 60;
        c.speed = 2;
        print_entry(os, indent, "hold a speed (BHV_ConstantSpeed)", c);
      }};
  return k;
}

}  // namespace forehand::vehicles
