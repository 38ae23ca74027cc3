#pragma once
// forehand-collisions (uFldCollisionDetect): pairwise encounter, near-miss and collision events
// from every vessel's node reports, with the true CPA between successive reports (semantics: cpa,
// the default) or as uFldCollisionDetect counts them (semantics: moos: sampled ranges of the
// latest reports once per iteration, its pairing and thresholds; lib/encounter/moos_collision_detect).

#include <optional>
#include <set>

#include "app/app.hpp"
#include "encounter/encounter_detector.hpp"
#include "encounter/moos_collision_detect.hpp"
#include "fleet/sender_tracker.hpp"
#include "mission/fields.hpp"

namespace forehand::shoreside {

struct CollisionsConfig {
  encounter::EncounterParams params;
  std::string ignore_groups;  // comma-separated; a pair is skipped only when both groups are listed
  double rate = 4;            // Hz
  std::string semantics = "cpa";  // "cpa" | "moos"
};

template <class V>
void visit(V& v, CollisionsConfig& c) {
  using mission::Limits;
  v("rate", c.rate, "iterations per mission second", Limits{0, 100, true, false});
  v("encounter_range", c.params.encounter_range, "a pass with CPA within this is an encounter, metres", Limits::at_least(0));
  v("near_miss_range", c.params.near_miss_range, "... a near miss, metres", Limits::at_least(0));
  v("collision_range", c.params.collision_range, "... a collision, metres", Limits::at_least(0));
  v("swing_range", c.params.swing_range, "hysteresis between closing and opening, metres", Limits::at_least(0));
  v("max_gap", c.params.max_gap, "reports farther apart than this are not joined, seconds", Limits::above(0));
  v("ignore_groups", c.ignore_groups, "comma-separated groups; pairs with both groups listed are not checked");
  v("semantics", c.semantics,
    "cpa: the true CPA between successive reports; moos: as uFldCollisionDetect, the sampled range of the latest reports each iteration",
    mission::Choices{{"cpa", "moos"}});
}

/// shoreside.collisions of `m`, checked (mission::ConfigError naming the key), with ignore_groups
/// split into params.ignore_groups: what the app runs with. `forehand encounters` recomputes a
/// run's events with it, so both use the same groups and hysteresis.
CollisionsConfig collisions_config(const mission::Mission& m);

class CollisionsApp : public app::App {
 public:
  explicit CollisionsApp(CollisionsConfig config);
  static const app::AppInfo& info();

  void iterate(double now) override;
  /// Publishes the events found since the last iteration, so none is lost at the end of a run.
  void finish(double now) override { iterate(now); }
  double rate_hz() const override { return config_.rate; }
  std::string kind() const override { return "collisions"; }
  void report(app::Report& out) const override;
  /// After a restart (`--run-dir`): the totals go on from the run's ENCOUNTER events. A pass in
  /// progress at the restart is counted once, when it ends (its track before the restart is lost,
  /// so its CPA is the closest seen after it).
  std::vector<std::string> resume_channels() const override { return {"ENCOUNTER"}; }
  bool resume(const std::string& channel, const uint8_t* data, int size) override;

 protected:
  void on_attach(app::Bus& bus) override;

 private:
  const encounter::Totals& totals() const { return moos_ ? moos_->totals() : detector_.totals(); }

  CollisionsConfig config_;
  encounter::EncounterDetector detector_;         // semantics: cpa
  std::optional<encounter::MoosCollisionDetect> moos_;  // semantics: moos
  std::string last_report_;                       // moos: the last UCD_REPORT, as MOOS posts it
  int64_t rejected_ = 0;
  int64_t resumed_ = 0;
  // Two processes sending as one vessel's app at once: that vessel's reports mix two tracks.
  fleet::SenderTracker senders_;
  std::vector<fleet::SenderConflict> conflicts_;
  std::set<std::string> told_;  // conflicts already written to stderr
  double now_ = 0;
};

}  // namespace forehand::shoreside
