#include "waypoint/waypoint_objective.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ivp/zaic_peak.hpp"

namespace forehand::waypoint {

ivp::Separable waypoint_parts(const ivp::Domain& d, const geom::Vec2& ownship, double heading_deg,
                              const geom::Vec2& track_point, double speed) {
  if (!(speed >= 0) || !std::isfinite(speed)) {
    throw std::invalid_argument("waypoint_objective: speed must be finite and >= 0");
  }
  if (!std::isfinite(heading_deg)) throw std::invalid_argument("waypoint_objective: heading must be finite");

  // MOOS clips the cruise speed before building the peak, so the peak width shrinks with it.
  const double cruise = std::min(speed, d.speed.high);
  const ivp::Line speed_values =
      ivp::zaic_peak(d.speed, ivp::ZaicPeak{cruise, cruise / 2, 1.6, 20, 0, 100, false});

  const double to_track = geom::bearing(ownship, track_point);
  const ivp::Line toward_track = ivp::zaic_peak(d.course, ivp::ZaicPeak{to_track, 0, 180, 0, 0, 100, true});
  const ivp::Line keep_heading =
      ivp::zaic_peak(d.course, ivp::ZaicPeak{geom::angle360(heading_deg), 30, 180, 5, 0, 20, true});

  return ivp::couple_parts(toward_track + keep_heading, speed_values, 50);
}

ivp::Grid waypoint_objective(const ivp::Domain& d, const geom::Vec2& ownship, double heading_deg,
                             const geom::Vec2& track_point, double speed) {
  return ivp::Function(waypoint_parts(d, ownship, heading_deg, track_point, speed)).grid();
}

}  // namespace forehand::waypoint
