#pragma once
// The waypoint-sequencing half of MOOS's BHV_Waypoint (WaypointEngine, spec 4.2 and 4.3): which
// point is next, when it counts as reached, and where to steer. Positions are local metres
// (x east, y north); no helm or bus code here.

#include <optional>
#include <vector>

#include "geom/angles.hpp"

namespace forehand::waypoint {

/// BHV_Waypoint parameters this engine and the objective need (spec 4.1), with MOOS defaults.
struct WaypointParams {
  std::vector<geom::Vec2> points;  // the route, local metres; at least one point
  double speed = 0;                // cruise speed, m/s, >= 0 (the objective clips it to the domain)
  double capture_radius = 3;       // m, > 0: reached when strictly closer than this
  double slip_radius = 15;         // m, >= 0: reached when moving away after coming this close
  bool capture_line = false;       // also reached on crossing the perpendicular at the waypoint
  double lead = -1;                // m; <= 0 turns track-line lead steering off
  double lead_damper = -1;         // m; -1 = off, otherwise > 0: lead grows to 3x near the line
  int repeat = 0;                  // extra traversals, >= 0: repeat = N gives N + 1 traversals
  bool forever = false;            // traverse without end (overrides repeat)
};

/// Throws std::invalid_argument naming the offending field: points non-empty and finite,
/// speed >= 0, capture_radius > 0, slip_radius >= 0, repeat >= 0, lead finite, lead_damper
/// either -1 (off) or > 0.
void validate(const WaypointParams& p);

/// How the current point was reached on this iteration.
enum class Arrival {
  none,          // not reached
  captured,      // distance < capture_radius
  slipped,       // came within slip_radius and is now moving away
  crossed_line,  // crossed the perpendicular to the leg at the waypoint (capture_line)
};

/// Outcome of one update.
enum class Progress {
  running,    // still seeking the same point
  advanced,   // reached a point; the next one is now sought
  cycled,     // reached the last point; starting the route again (repeat / forever)
  completed,  // reached the last point of the final traversal; the engine has reset to point 0
};

/// Waypoint sequencing for one route. Not thread-safe; call update once per helm iteration.
class WaypointEngine {
 public:
  /// Throws std::invalid_argument (see validate) for bad parameters.
  explicit WaypointEngine(WaypointParams p);

  /// Called once per helm iteration with ownship position (m). Applies spec 4.2: capture
  /// (dist < capture_radius), else slip (slip_radius > capture_radius, the closest approach to this
  /// point so far is <= slip_radius and dist now exceeds it), else the capture line. At most one
  /// point is advanced per call. The first call records ownship as the "previous point" of the
  /// capture line; afterwards it is the last point reached. Passing the last point counts a cycle;
  /// the result is `cycled` while traversals remain (repeat = N gives N + 1; forever never
  /// completes), else `completed`, after which the engine resets for a new traversal (index 0,
  /// repeats so far 0; cycle and hit counts are kept).
  Progress update(const geom::Vec2& ownship);

  /// Index of the point being sought, in [0, points.size()).
  int index() const { return index_; }
  /// Times the last point has been passed (kept across the reset on completion).
  int cycles() const { return cycles_; }
  /// Points reached by the capture radius.
  int captures() const { return captures_; }
  /// Points reached by the slip radius.
  int slips() const { return slips_; }
  /// Points reached by crossing the capture line (counted apart from captures, which MOOS's
  /// WPT_STAT hits= field does not include).
  int line_crossings() const { return line_crossings_; }
  /// How a point was reached by the latest update; none when it reached none.
  Arrival last_arrival() const { return last_arrival_; }

  /// The point being sought (m).
  geom::Vec2 next_point() const;

  /// Steering point (spec 4.3), m. The next waypoint, unless lead > 0 and a track anchor exists
  /// (the previous waypoint when index > 0, the last point when cycles > 0). Then, with P the foot
  /// of the perpendicular from ownship on the segment anchor->next clamped to the segment, and
  /// factor = 1 + 2 (1 - |ownship P| / lead_damper) when the damper is on and |ownship P| is below
  /// it (else 1), the result is P moved toward the next waypoint by min(|P next|, lead * factor).
  geom::Vec2 track_point(const geom::Vec2& ownship) const;

  /// Distance from ownship to the point being sought, m.
  double distance_to_next(const geom::Vec2& ownship) const;

  const WaypointParams& params() const { return params_; }

  /// After a parameter update: continues where `old` was (point index, cycles, counts) when its
  /// points are these; with other points, starts again at the first.
  void keep_progress_of(const WaypointEngine& old);

 private:
  // Which arrival test, if any, fires for the current point at this distance.
  Arrival arrival_at(const geom::Vec2& ownship, double dist) const;
  void reset_for_new_traversal();

  WaypointParams params_;
  int index_ = 0;
  int cycles_ = 0;
  int repeats_so_far_ = 0;
  int captures_ = 0;
  int slips_ = 0;
  int line_crossings_ = 0;
  double min_dist_ = -1;  // closest approach to the current point so far, m; -1 = none yet
  std::optional<geom::Vec2> previous_point_;  // start of the current leg for the capture line
  Arrival last_arrival_ = Arrival::none;
};

}  // namespace forehand::waypoint
