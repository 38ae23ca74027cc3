#pragma once
// Encounter, near-miss and collision detection between vessel pairs: uFldCollisionDetect's
// semantics (spec section 10) with its flaws fixed (issue 3 item 3). The shoreside collisions app
// feeds it live node reports; `forehand encounters` feeds it logged ones, so both count alike.
//
// Track model. Each vessel's track is its reports joined by straight lines: between two
// successive reports k and k+1 the vessel moves at the constant velocity that carries it from
// (x_k, y_k) to (x_k+1, y_k+1). Only positions are used, never the reported heading and speed:
// heading is not course over ground when there is current (uSimMarine's drift), and the line
// through the samples passes exactly through every reported position, so the true CPA is never
// larger than the smallest sampled range. Two successive reports more than `max_gap` apart are
// not joined (the track is unknown in between).
//
// Pair timeline. A pair (a, b) is evaluated only where both tracks are known: from the later of
// the two first reports up to the horizon H = min(latest report time of a, of b). The interval is
// cut at every report time of either vessel, so on each piece [t0, t1] both move linearly and
// the relative position is r(s) = r0 + s (r1 - r0), s in [0, 1]. Its closest point is
// s* = clamp(-r0.(r1 - r0) / |r1 - r0|^2, 0, 1) (closest_approach below): the range falls on
// [0, s*] and rises on [s*, 1]. The detector walks these falls and rises in time order, so the
// CPA of a pass is the exact minimum of the continuous range - between samples, not only at them.
// Nothing is extrapolated past H: an event is known once both vessels have reported past it.
//
// Closing and opening (hysteresis). Per pair:
//   * first seen (or after a hole): closing when the range falls over the first piece (by more
//     than 1 micrometre, so rounding on parallel tracks is not a pass), else opening. A pair
//     first seen already closing is counted, even when its CPA is less than swing_range below
//     the first range - unlike MOOS, whose running maximum starts at 0 (spec 10.2 pitfall).
//   * opening -> closing once the range is more than `swing_range` below the highest range since
//     the pair started opening; the closing phase's minimum starts there.
//   * closing -> opening once the range is more than `swing_range` above the lowest range of the
//     closing phase. That lowest range, its time and the midpoint of the two vessels then are the
//     pass's CPA; an Event is emitted when cpa <= encounter_range.
// swing_range defaults to MOOS's hard-coded 1 m. The range here has no sampling jitter, but a
// vessel weaving on its heading controller, or two vessels abreast on near-parallel courses,
// still make the true range wiggle by tenths of a metre; without hysteresis one pass would
// count several times. The minimum is taken over the whole closing phase, so the hysteresis
// delays the event (until the range has opened by swing_range) but never biases the CPA (MOOS
// overwrites its minimum after every small rise). MOOS's "ignore range" reset (1.5 x
// encounter_range) is not needed: passes farther than encounter_range simply give no event.
//
// Determinism and arrival order. The events depend only on each vessel's own sequence of
// reports, not on how the vessels' reports interleave, provided no report arrives after a report
// of another vessel that is more than `max_gap` newer (each vessel keeps only max_gap seconds of
// history; a pair that finds a hole is handled as after a gap). A report not newer than its
// vessel's latest is ignored. take_events() returns events sorted by (t_cpa, a, b). Totals are
// order-independent up to the rounding of the CPA sums. Ignore groups are judged with each
// vessel's group in its latest report. A pass still closing when the input ends gives no event
// (as MOOS): its CPA is not known yet.
//
// Which pairs are advanced (PairSearch::grid, the default). Advancing every pair on every report
// is O(N^2) per report interval; with 1000 vessels most pairs are kilometres apart. So a pair is
// kept (and advanced) only while the bounding boxes of the two retained tracks are within
// F = encounter_range + swing_range + 1 m of each other; a uniform grid of those boxes finds the
// pairs to take up on each report, and a pair whose boxes part beyond F is dropped. A pair taken
// up again starts fresh at t_s = the lesser of the two vessels' latest report times before this
// report - where PairSearch::all_pairs (every pair, always: the reference) has got to - and the
// events are the same, because:
//   * At t_s the range is > F (both positions lie in the boxes, which were more than F apart), or
//     one track does not cover t_s, so the next piece is a hole and both versions are fresh.
//   * At any piece end with range r, a pair is opening with peak >= r, closing with low >= r - s
//     (s = swing_range; a larger rise would have opened it), or fresh after a hole.
//   * So at t_s all_pairs' pair is opening with peak > F or closing with low > F - s, and so is a
//     fresh pair after its first piece. From such a state, until the first fall to a range
//     <= encounter_range (D), every closing low stays > D and every opening peak > D + s; at that
//     fall both become closing with that very low. Before it, only passes with CPA > D end, which
//     give no event. From there on both see the same pieces and are the same.
//   * If all_pairs made the pair later than t_s (its first reports came late), the pieces up to
//     its start are holes for the grid's pair too (a track's front only moves on), so both start
//     fresh at the same time.
// Pairs are advanced in name order as in all_pairs, so even the rounding of the CPA sums agrees.

#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fleet/report.hpp"
#include "geom/angles.hpp"
#include "geom/uniform_grid.hpp"

namespace forehand::encounter {

using fleet::Report;

/// uFldCollisionDetect parameters (spec 10.1) with MOOS defaults, plus the two it hard-codes.
struct EncounterParams {
  double encounter_range = 20;  // m: a pass with cpa <= this is an event
  double near_miss_range = 6;   // m: cpa <= this is a near miss (unless a collision)
  double collision_range = 3;   // m: cpa <= this is a collision
  double swing_range = 1;       // m, >= 0: hysteresis between closing and opening (MOOS: fixed 1)
  double max_gap = 10;          // s, > 0: successive reports farther apart are not joined
  /// A pair is skipped when BOTH vessels' groups are in this list (case-insensitive).
  std::vector<std::string> ignore_groups;
};

/// Throws std::invalid_argument naming the field: all values finite,
/// 0 <= collision_range <= near_miss_range <= encounter_range (MOOS clamps these silently; we
/// reject), swing_range >= 0, max_gap > 0, no empty ignore group name.
void validate(const EncounterParams& p);

/// Rank of a pass, as in handleCPAEvent (spec 10.3; MOOS calls "encounter" "clear").
enum class EventClass { encounter, near_miss, collision };

/// "encounter", "near_miss" or "collision" (fhmsg::encounter_t.event_class).
const char* to_string(EventClass c);
/// The class named by to_string; false (out unchanged) for any other text.
bool parse_event_class(const std::string& text, EventClass& out);

/// collision when cpa <= collision_range, else near_miss when cpa <= near_miss_range, else
/// encounter. Inclusive, as MOOS, so thresholds mean the same as in the thesis's tallies.
EventClass classify(const EncounterParams& p, double cpa);

/// True when both groups are in p.ignore_groups, so the pair is never evaluated.
bool ignored_pair(const EncounterParams& p, std::string_view group_a, std::string_view group_b);

/// Closest point of a relative position that moves linearly from r0 to r1 (metres).
struct Approach {
  double s = 0;      // fraction of the interval at the closest point, in [0, 1]
  double range = 0;  // |r0 + s (r1 - r0)|, m
};
/// The closest point over s in [0, 1]; s = 0 when r0 == r1 (no relative motion).
Approach closest_approach(const geom::Vec2& r0, const geom::Vec2& r1);

/// One pass of a pair that came within encounter_range.
struct Event {
  std::string a, b;  // vessel names, a < b
  double cpa = 0;    // closest range of the pass, m
  double t_cpa = 0;  // mission time of the closest point, s
  EventClass event_class = EventClass::encounter;
  double x = 0, y = 0;  // midpoint of the two vessels at t_cpa, m east / north
};

/// Count and summed CPA of a set of events.
struct Tally {
  int count = 0;
  double cpa_sum = 0;  // m
  /// cpa_sum / count, m; 0 when count == 0 (alogcd prints 0.00 then).
  double mean_cpa() const;
};

/// Running totals since construction.
struct Totals {
  Tally events;       // every event of any class: alogcd's "Encounters" line (MOOS posts the
                      // encounter flag for near misses and collisions too)
  Tally encounters;   // class encounter only (cpa > near_miss_range)
  Tally near_misses;  // class near_miss
  Tally collisions;   // class collision
  std::optional<Event> worst_collision;  // the collision with the smallest cpa (earliest on a tie)
};

/// Counts `e` into `totals` (its class's tally, every event's, the worst collision).
void add_to_totals(Totals& totals, const Event& e);

/// Which pairs add() advances: those a grid of track boxes finds near (see above), or every pair
/// (the reference the grid is tested against).
enum class PairSearch { grid, all_pairs };

/// Pairwise CPA monitor over a stream of node reports. Not thread-safe.
class EncounterDetector {
 public:
  /// Throws std::invalid_argument (see validate) for bad parameters.
  explicit EncounterDetector(EncounterParams params = {}, PairSearch search = PairSearch::grid);

  /// Takes one report and advances every pair of its vessel up to the new horizon; events found
  /// are queued for take_events(). Returns false, changing nothing, when the report is not newer
  /// than its vessel's latest. Throws std::invalid_argument (fleet::validate) for a bad report.
  bool add(const Report& r);

  /// The events found since the last call, sorted by (t_cpa, a, b).
  std::vector<Event> take_events();

  const Totals& totals() const { return totals_; }
  const EncounterParams& params() const { return params_; }
  /// Counts an event found earlier (by a detector this one replaces after a restart) into the
  /// totals, without queueing it for take_events(): running totals go on where they were.
  void restore(const Event& e);

 private:
  struct Sample {
    double t = 0;
    geom::Vec2 p = geom::Vec2::Zero();
    bool after_gap = true;  // not joined to the sample before (first sample, or gap > max_gap)
  };
  struct Box {
    double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  };
  struct Vessel {
    std::string group;          // from the latest report
    std::deque<Sample> track;   // time-ordered; at most max_gap of history plus one sample
    // PairSearch::grid only:
    size_t id = 0;              // index in by_id_
    Box box;                    // of the track's samples
    geom::UniformGrid::Cells cells;  // where the box is filed in grid_ (unless oversized)
    bool filed = false;         // in grid_ or oversized_
    bool oversized = false;     // box too large for the grid: filed in oversized_ instead
    std::set<size_t> kept;      // ids of the vessels it has a kept pair with
  };
  using Node = std::pair<const std::string, Vessel>;
  enum class Phase { fresh, opening, closing };
  struct Low {
    double range = 0, t = 0;
    geom::Vec2 mid = geom::Vec2::Zero();
  };
  struct Pair {
    double done = 0;  // evaluated up to this time, s
    Phase phase = Phase::fresh;
    double peak = 0;  // highest range while opening, m
    Low low;          // lowest range while closing
  };

  // Position of v over [t0, t1] as its two endpoints, or nothing when the track has a hole there.
  static std::optional<std::pair<geom::Vec2, geom::Vec2>> piece(const Vessel& v, double t0, double t1);
  void advance_all_pairs(const std::string& name, Vessel& v);
  void advance_near_pairs(const std::string& name, Vessel& v, std::optional<double> previous_latest);
  std::vector<size_t> near_vessels(const Vessel& v, const Box& box) const;
  void refile(Vessel& v);
  void advance_pair(const std::string& name, const Vessel& v, const std::string& other_name, const Vessel& other,
                    std::optional<double> start);
  void advance(const std::string& a, const Vessel& va, const std::string& b, const Vessel& vb, Pair& pair);
  void walk_piece(const std::string& a, const std::string& b, Pair& pair, double t0, double t1,
                  const std::pair<geom::Vec2, geom::Vec2>& pa, const std::pair<geom::Vec2, geom::Vec2>& pb);
  void fall(Pair& pair, const Low& at);
  void rise(const std::string& a, const std::string& b, Pair& pair, double range);
  void emit(const std::string& a, const std::string& b, const Low& low);

  EncounterParams params_;
  PairSearch search_;
  double keep_range_;  // F above, m
  geom::UniformGrid grid_;
  std::vector<Node*> by_id_;    // every vessel, by Vessel::id (vessels are never removed)
  std::set<size_t> oversized_;  // ids of vessels whose box spans too many cells
  std::map<std::string, Vessel> vessels_;
  std::map<std::pair<std::string, std::string>, Pair> pairs_;  // key (a, b) with a < b
  std::vector<Event> pending_;
  Totals totals_;
};

}  // namespace forehand::encounter
