#pragma once
// Thinning a track for the replay page without changing what the page shows: the page moves a
// vessel linearly in time between the poses it has, so the poses kept are the ones whose loss
// would move the drawn vessel the most (a Douglas-Peucker split on position-at-time).

#include <cstddef>
#include <vector>

#include "geom/track_point.hpp"

namespace forehand::replay {

/// One pose of a vessel. Mission time, metres east/north, compass degrees, m/s.
using Pose = geom::TrackPoint;

/// At most `max_points` (>= 2) of `poses` (in time order), always the first and the last. Starting
/// from those two, it keeps adding the pose farthest from where linear interpolation in time
/// between its kept neighbours would put the vessel, until the budget is spent or no pose is
/// more than `tolerance_m` off. A straight run at constant speed needs two poses; turns, speed
/// changes and stops keep theirs. Throws std::invalid_argument when max_points < 2.
std::vector<Pose> decimate(const std::vector<Pose>& poses, size_t max_points, double tolerance_m = 0.01);

/// The largest distance between a pose of `original` and where the linear-in-time interpolation of
/// `kept` puts the vessel at that pose's time: what decimation costs, in metres.
double interpolation_error(const std::vector<Pose>& original, const std::vector<Pose>& kept);

}  // namespace forehand::replay
