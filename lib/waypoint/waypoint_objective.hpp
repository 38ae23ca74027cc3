#pragma once
// The objective function BHV_Waypoint hands the helm (spec 4.4, ipf_type = zaic).

#include "geom/angles.hpp"
#include "ivp/domain.hpp"
#include "ivp/objective.hpp"

namespace forehand::waypoint {

/// The Waypoint behavior's utilities over the course x speed domain, in [0, 100] (spec 4.4).
///   speed:  ZAIC_PEAK with summit v = min(speed, domain speed high) (m/s), peakwidth v/2,
///           basewidth 1.6, summitdelta 20, utilities 0..100;
///   course: the sum of component A (summit = bearing ownship -> track_point, peakwidth 0,
///           basewidth 180, utilities 0..100) and component B (summit = heading_deg, peakwidth 30,
///           basewidth 180, summitdelta 5, utilities 0..20), both with circular distance;
/// coupled as ivp::couple(d, course, speed, 50). Component B rewards holding the current heading,
/// so among course points equally close to the track bearing it favours the one nearer the heading.
/// Positions are local metres, heading_deg compass degrees. Throws std::invalid_argument when speed
/// is negative or not finite, or heading_deg is not finite.
ivp::Grid waypoint_objective(const ivp::Domain& d, const geom::Vec2& ownship, double heading_deg,
                             const geom::Vec2& track_point, double speed);
/// The same function kept separable (ivp::couple_parts), as the Waypoint behavior hands it over.
ivp::Separable waypoint_parts(const ivp::Domain& d, const geom::Vec2& ownship, double heading_deg,
                              const geom::Vec2& track_point, double speed);

}  // namespace forehand::waypoint
