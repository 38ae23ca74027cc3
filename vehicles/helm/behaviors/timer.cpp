#include "vehicles/helm/behaviors/timer.hpp"

#include <cstdio>
#include <stdexcept>

#include "vehicles/helm/behaviors/registry.hpp"

namespace forehand::vehicles {

TimerBehavior::TimerBehavior(TimerConfig config) : Behavior(config.common) {
  if (!(config.common.duration > 0)) throw std::invalid_argument("a timer needs a duration > 0 (mission seconds)");
}

std::optional<ivp::Function> TimerBehavior::run(const HelmContext& ctx) {
  left_ = time_left(ctx.now);
  return std::nullopt;  // nothing to steer: the helm completes it when its duration is over
}

void TimerBehavior::status(std::vector<std::string>& lines) const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s [timer] %.1f s left of %.1f", name().c_str(), left_, common().duration);
  lines.push_back(buf);
}

const BehaviorKind& timer_kind() {
  static const BehaviorKind k{
      "timer", "BHV_Timer", "completes after its duration (for on_complete)",
      [](const BehaviorEntry& e, HelmBehaviors& out) { out.fixed.push_back(std::make_unique<TimerBehavior>(e.read(TimerConfig{}))); },
      [](std::ostream& os, int indent) {
        TimerConfig c;
        c.common.type = "timer";
        c.common.name = "mission_clock";
        c.common.mode = "SURVEYING";
        c.common.duration = 600;
        c.common.on_complete = "RETURN";
        print_entry(os, indent, "return after 600 s of surveying (BHV_Timer)", c);
      }};
  return k;
}

}  // namespace forehand::vehicles
