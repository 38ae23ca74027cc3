#pragma once
// How much a vessel was exposed to the traffic lane over a run: how often it went through the
// lane, how far it went and how long it was inside. Counts of encounters divided by these answer
// "how risky is each pass (or km, or hour in the lane)" rather than "how risky is a run", which
// mixes risk with exposure when one group is slower and crosses less often.

#include "density/lane.hpp"
#include "geom/angles.hpp"

namespace forehand::density {

/// Exposure of one vessel's sampled track (e.g. its NAV at 10 Hz) to a lane polygon.
///
/// Between two successive samples the vessel moves straight: the piece's time and length count
/// fully when both ends are inside the lane (boundary included), half when one end is, and not at
/// all otherwise (a sample every 0.1 s makes the error at the edge a few centimetres).
/// A visit starts when the vessel enters the lane (or starts inside it); leaving and coming back
/// within `rejoin_s` seconds continues the same visit, so weaving along the edge while avoiding a
/// contact is one visit. A transit is a finished visit that went through: its last exit (the
/// first sample outside) is at least half the lane's width (its narrowest extent) from its entry
/// (the first sample inside). A visit that turns back and leaves where it came in is not a
/// transit, nor is a visit still inside the lane at the end.
class LaneExposure {
 public:
  /// Throws std::invalid_argument when rejoin_s is negative or not finite.
  explicit LaneExposure(ConvexPolygon lane, double rejoin_s = 30);

  /// One sample at mission time t (s), position p (m); samples in time order (an older or equal
  /// time is ignored).
  void add(double t, const geom::Vec2& p);

  /// Finished visits that went through the lane.
  int transits() const;
  /// Visits begun (the one under way included).
  int visits() const { return visits_; }
  double time_inside_s() const { return time_inside_; }
  double distance_inside_m() const { return distance_inside_; }
  /// Length of the whole sampled track, m.
  double distance_m() const { return distance_; }

 private:
  ConvexPolygon lane_;
  double rejoin_s_;
  bool went_through() const;
  double half_width_ = 0;
  bool have_ = false, inside_ = false;
  double last_t_ = 0, last_exit_t_ = 0;
  geom::Vec2 last_p_ = geom::Vec2::Zero();
  geom::Vec2 entry_ = geom::Vec2::Zero(), exit_ = geom::Vec2::Zero();  // of the current visit
  int visits_ = 0, transits_ = 0;  // transits_: of the visits before the current one
  double time_inside_ = 0, distance_inside_ = 0, distance_ = 0;
};

}  // namespace forehand::density
