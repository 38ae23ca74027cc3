#pragma once
// BHV_Timer: no objective; it runs until its `duration` is over and then completes, so its
// on_complete command goes out at that time (a stage of a mission, a flag after a delay).

#include "vehicles/helm/behaviors/behavior.hpp"

namespace forehand::vehicles {

struct TimerConfig {
  BehaviorCommon common;
};

template <class V>
void visit(V& v, TimerConfig& c) {
  visit(v, c.common);
}

class TimerBehavior : public Behavior {
 public:
  /// Throws std::invalid_argument without a duration > 0 (a timer that never ends is a mistake).
  explicit TimerBehavior(TimerConfig config);
  std::optional<ivp::Function> run(const HelmContext& ctx) override;
  void status(std::vector<std::string>& lines) const override;

 private:
  double left_ = 0;
};

}  // namespace forehand::vehicles
