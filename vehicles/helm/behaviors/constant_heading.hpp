#pragma once
// BHV_ConstantHeading and BHV_ConstantSpeed: a preference for one heading, or one speed, as a
// ZAIC peak over that axis alone (the other axis is left to other behaviors). With `duration`
// they complete after so many seconds, which makes a heading or speed step one mission entry.

#include "vehicles/helm/behaviors/behavior.hpp"

namespace forehand::vehicles {

/// The peak shape both share (ivp::ZaicPeak's names).
struct PeakShape {
  double peakwidth = 0;
  double basewidth = 0;
  double summitdelta = 0;
};

struct ConstantHeadingConfig {
  BehaviorCommon common;
  double heading = 0;  // degrees, compass
  PeakShape shape{10, 170, 25};
};

template <class V>
void visit(V& v, ConstantHeadingConfig& c) {
  using mission::Limits;
  visit(v, c.common);
  v("heading", c.heading, "the heading to hold, compass degrees", Limits{0, 360, false, true});
  v("peakwidth", c.shape.peakwidth, "degrees either side of the heading over which utility falls by summitdelta", Limits::between(0, 180));
  v("basewidth", c.shape.basewidth, "degrees beyond the peak over which utility falls to 0", Limits::between(0, 360));
  v("summitdelta", c.shape.summitdelta, "utility lost across the peak (of 100)", Limits::between(0, 100));
}

struct ConstantSpeedConfig {
  BehaviorCommon common;
  double speed = 0;  // m/s
  PeakShape shape{0.1, 2, 0};
};

template <class V>
void visit(V& v, ConstantSpeedConfig& c) {
  using mission::Limits;
  visit(v, c.common);
  v("speed", c.speed, "the speed to hold, m/s", Limits::at_least(0));
  v("peakwidth", c.shape.peakwidth, "m/s either side of the speed over which utility falls by summitdelta", Limits::at_least(0));
  v("basewidth", c.shape.basewidth, "m/s beyond the peak over which utility falls to 0", Limits::at_least(0));
  v("summitdelta", c.shape.summitdelta, "utility lost across the peak (of 100)", Limits::between(0, 100));
}

class ConstantHeadingBehavior : public Behavior {
 public:
  explicit ConstantHeadingBehavior(ConstantHeadingConfig config) : Behavior(config.common), config_(config) {}
  std::optional<ivp::Function> run(const HelmContext& ctx) override;
  void status(std::vector<std::string>& lines) const override;

 private:
  ConstantHeadingConfig config_;
  double heading_now_ = 0;
};

class ConstantSpeedBehavior : public Behavior {
 public:
  explicit ConstantSpeedBehavior(ConstantSpeedConfig config) : Behavior(config.common), config_(config) {}
  std::optional<ivp::Function> run(const HelmContext& ctx) override;
  void status(std::vector<std::string>& lines) const override;

 private:
  ConstantSpeedConfig config_;
  double speed_now_ = 0;
};

}  // namespace forehand::vehicles
