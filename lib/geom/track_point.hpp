#pragma once
// A vessel's track as every track tool holds it (the replay, the COLREGS evaluation): timed poses.

#include <algorithm>
#include <vector>

namespace forehand::geom {

/// One sample of a vessel's track: mission seconds, local metres (x east, y north), compass
/// degrees, m/s.
struct TrackPoint {
  double t = 0, x = 0, y = 0, heading = 0, speed = 0;
};

/// Time order, one sample per time (the first of equal times): relayed reports repeat a pose and
/// logs can interleave.
inline void sort_unique_by_time(std::vector<TrackPoint>& track) {
  std::stable_sort(track.begin(), track.end(), [](const TrackPoint& a, const TrackPoint& b) { return a.t < b.t; });
  track.erase(std::unique(track.begin(), track.end(), [](const TrackPoint& a, const TrackPoint& b) { return a.t == b.t; }),
              track.end());
}

}  // namespace forehand::geom
