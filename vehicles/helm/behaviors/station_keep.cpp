#include "vehicles/helm/behaviors/station_keep.hpp"
#include "vehicles/helm/behaviors/registry.hpp"

#include <sstream>
#include <stdexcept>

#include "ivp/zaic_peak.hpp"

namespace forehand::vehicles {

StationKeepBehavior::StationKeepBehavior(StationKeepConfig config) : Behavior(config.common), config_(config) {
  if (!(config_.outer_radius > config_.inner_radius)) {
    throw std::invalid_argument("outer_radius must be greater than inner_radius");
  }
  station_ = config_.point;
}

double StationKeepBehavior::speed_at(double d) const {
  if (d <= config_.inner_radius) return 0.0;
  if (d >= config_.outer_radius) return config_.transit_speed;
  return config_.outer_speed * (d - config_.inner_radius) / (config_.outer_radius - config_.inner_radius);
}

std::optional<ivp::Function> StationKeepBehavior::run(const HelmContext& ctx) {
  if (!active_) {
    active_ = true;
    station_ = config_.center_activate ? ctx.pos : config_.point;
  }
  range_ = geom::distance(ctx.pos, station_);
  const ivp::Domain& d = *ctx.domain;
  const double speed = std::min(speed_at(range_), d.speed.high);
  const ivp::Line spd = ivp::zaic_peak(d.speed, {speed, 0, 1.0, 0, 0, 100, false});
  if (speed == 0.0) {
    // Inside the inner radius the course does not matter: a speed-only preference for stopping.
    return ivp::speed_only(d, spd);
  }
  const double crs_summit = geom::bearing(ctx.pos, station_);
  const ivp::Line crs = ivp::zaic_peak(d.course, {crs_summit, 0, 180, 0, 0, 100, true});
  return ivp::couple_parts(crs, spd, 50);
}

void StationKeepBehavior::on_idle() { active_ = false; }

void StationKeepBehavior::status(std::vector<std::string>& lines) const {
  std::ostringstream os;
  os << name() << ": station=(" << station_.x() << "," << station_.y() << ") range=" << range_;
  lines.push_back(os.str());
}

std::vector<Visual> StationKeepBehavior::visuals() const {
  return {{"station", "point", active_, {station_}}};
}

const BehaviorKind& station_keep_kind() {
  static const BehaviorKind k{
      "station_keep", "BHV_StationKeep", "holds position near a station point",
      [](const BehaviorEntry& e, HelmBehaviors& out) {
        out.fixed.push_back(std::make_unique<StationKeepBehavior>(e.read(StationKeepConfig{})));
      },
      [](std::ostream& os, int indent) {
        StationKeepConfig s;
        s.common.type = "station_keep";
        s.common.name = "station";
        s.common.mode = "STATION-KEEPING";
        print_entry(os, indent, "keep station (BHV_StationKeep)", s);
      }};
  return k;
}

}  // namespace forehand::vehicles
