#pragma once
// uFldCollisionDetect's own counting (spec section 10.2, CPAMonitor), kept apart from Forehand's
// EncounterDetector so that results can be compared with those published from MOOS runs. Only
// the semantics are reproduced; nothing here talks to a bus.
//
// What differs from EncounterDetector (the "cpa" semantics):
//   * Sampled ranges. Each round the range of a pair is the distance between the two vessels'
//     LATEST reported positions; nothing is interpolated, so a pass between two reports is seen
//     only at the samples and the CPA is the smallest sampled range (never smaller than the true
//     one, and a fast pass can be missed altogether).
//   * Rounds. Ranges are taken once per round (the app's Iterate), and only for pairs in which a
//     vessel has a new report since the last round; every pair at most once per round.
//   * Ignore range. Beyond 1.5 x encounter_range the pair's state is reset (not closing, not
//     valid, its previous range forgotten); the running minimum and maximum are kept.
//   * Running maximum starts at 0 (MOOS's std::map default), so a pair first seen inside the
//     ignore range already closing never turns "closing" and gives no event for that pass.
//   * The running minimum is overwritten by every falling sample and the running maximum by every
//     rising one, so after a small rise the minimum restarts: a range that dips twice below the
//     threshold with a rise of more than swing_range between gives two events.
//   * Ignore groups: both groups listed; the lower-cased list entry is compared with the group as
//     reported, so a group with upper-case letters never matches (MOOS does the same).
//   * An event's time and midpoint are those of the round that detects it (the first opening
//     sample), not of the closest point.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "encounter/encounter_detector.hpp"

namespace forehand::encounter {

/// Pairwise sampled-range monitor with uFldCollisionDetect's semantics. Uses the ranges,
/// swing_range and ignore_groups of EncounterParams (max_gap has no meaning here). Not thread-safe.
class MoosCollisionDetect {
 public:
  /// Throws std::invalid_argument (see validate) for bad parameters.
  explicit MoosCollisionDetect(EncounterParams params = {});

  /// Takes one report into the ledger (latest position and group of its vessel) and marks the
  /// vessel as updated for the next round. Throws std::invalid_argument (fleet::validate).
  void add(const Report& r);

  /// One round (Iterate) at mission time `now`: every vessel updated since the last round is
  /// paired with every other known vessel, each pair once; events are queued for take_events().
  void examine(double now);

  /// The events found since the last call, in the order they were found.
  std::vector<Event> take_events();

  const Totals& totals() const { return totals_; }
  /// Adds an event found before a restart to the totals (it is not queued again).
  void restore(const Event& e);
  const EncounterParams& params() const { return params_; }
  /// 1.5 x encounter_range: beyond it a pair is reset.
  double ignore_range() const { return 1.5 * params_.encounter_range; }

 private:
  struct Vessel {
    geom::Vec2 p = geom::Vec2::Zero();
    std::string group;
    bool updated = false;
  };
  struct Pair {
    bool have_range = false;  // a previous range is stored (cleared beyond the ignore range)
    double range = 0;         // previous sampled range, m
    double running_min = 0;   // last falling sample, m
    double running_max = 0;   // last rising sample, m; starts at 0 as in MOOS
    bool closing = false;
    bool valid = false;
    geom::Vec2 mid = geom::Vec2::Zero();
  };

  bool ignored(const std::string& group_a, const std::string& group_b) const;
  void examine_pair(const std::string& a, const std::string& b, double now);
  void update(Pair& pair, double range, const geom::Vec2& mid) const;

  EncounterParams params_;
  std::map<std::string, Vessel> vessels_;
  std::map<std::pair<std::string, std::string>, Pair> pairs_;  // key (a, b) with a < b
  std::vector<Event> pending_;
  Totals totals_;
};

}  // namespace forehand::encounter
