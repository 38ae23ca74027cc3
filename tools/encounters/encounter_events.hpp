#pragma once
// The encounter events of one shoreside log, event by event: either the ENCOUNTER events the
// shoreside collisions app logged, or the same events recomputed from the logged NODE_REPORTs
// by the same EncounterDetector (lib/encounter), so a run can be re-analysed with new ranges.

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "encounter/encounter_detector.hpp"
#include "encounter/moos_collision_detect.hpp"

namespace forehand::tools::encounters {

/// One pass of a pair inside encounter range (ARCHITECTURE.md section 8 names in JSON).
struct EventRow {
  double t = 0;             // mission time of the CPA, s
  std::string a, b;         // vessel names, a < b
  double cpa_m = 0;         // closest range, m
  std::string event_class;  // "encounter" | "near_miss" | "collision"
  double x = 0, y = 0;      // midpoint of the pair at the CPA, m east / north
};

/// Collects events from the log events of one shoreside log, fed in file order.
class EventCollector {
 public:
  virtual ~EventCollector() = default;
  /// Takes one log event; channels other than the ones the collector reads are ignored.
  virtual void add(const lcm::LogEvent& ev) = 0;
  /// After the last event: anything still held back (the MOOS semantics' last round).
  virtual void finish() {}
  /// The events collected, sorted by (t, a, b); only pairs with `ownship` when one is set.
  std::vector<EventRow> events() const;

  /// Messages on the channel read that did not decode (garbled) or were rejected.
  int64_t bad_messages() const { return bad_; }
  /// NODE_REPORTs taken by a recomputation (0 for the logged events).
  int64_t reports() const { return reports_; }
  /// Every vessel named by a NODE_REPORT or an event, to check an --ownship name against.
  const std::set<std::string>& vessels() const { return vessels_; }
  void set_ownship(std::string name) { ownship_ = std::move(name); }

 protected:
  void keep(EventRow row);
  int64_t bad_ = 0;
  int64_t reports_ = 0;
  std::set<std::string> vessels_;

 private:
  std::vector<EventRow> rows_;
  std::string ownship_;
};

/// The logged ENCOUNTER events (fhmsg::encounter_t), as the collisions app published them.
class LoggedEvents : public EventCollector {
 public:
  void add(const lcm::LogEvent& ev) override;
};

/// The events recomputed from the logged NODE_REPORTs, in log order, by an EncounterDetector
/// with `params`: the collisions app's own pairing, hysteresis and ignore groups.
class RecomputedEvents : public EventCollector {
 public:
  /// Throws std::invalid_argument (encounter::validate) for bad parameters.
  explicit RecomputedEvents(encounter::EncounterParams params);
  void add(const lcm::LogEvent& ev) override;
  const encounter::EncounterParams& params() const { return detector_.params(); }

 private:
  encounter::EncounterDetector detector_;
};

/// The events recomputed from the logged NODE_REPORTs with uFldCollisionDetect's semantics
/// (encounter::MoosCollisionDetect): sampled ranges, once per round of `round_period` seconds.
/// A report with time t is examined in the first round strictly after t (rounds at k x period),
/// as the in-process host runs the collisions app before the vessels in a step; the grouping of
/// reports into rounds is what decides the counts, the round label only the event times.
class MoosRecomputedEvents : public EventCollector {
 public:
  /// Throws std::invalid_argument for bad parameters or a round_period not > 0.
  MoosRecomputedEvents(encounter::EncounterParams params, double round_period);
  void add(const lcm::LogEvent& ev) override;
  void finish() override;
  const encounter::EncounterParams& params() const { return detector_.params(); }
  double round_period() const { return static_cast<double>(period_us_) * 1e-6; }

 private:
  void close_round();
  encounter::MoosCollisionDetect detector_;
  int64_t period_us_ = 0;
  int64_t round_ = -1;  // index of the round the pending reports go to; -1: none pending
};

/// alogcd's figures over a set of events. "Encounters" counts every event and "Near Misses"
/// counts near misses and collisions, as uFldCollisionDetect posts its flags.
struct Figures {
  int encounters = 0;
  double encounter_avg_m = 0;  // 0 when there are none (alogcd prints 0.00)
  int near_misses = 0;
  double near_miss_avg_m = 0;
  int collisions = 0;
  double collision_avg_m = 0;
  std::optional<double> collision_worst_m;  // smallest collision CPA
};

Figures tally(const std::vector<EventRow>& events);

}  // namespace forehand::tools::encounters
