#pragma once
// uFldNodeComms's relay decision (spec section 9): which vessels receive each vessel's new node
// report. The shoreside comms app feeds it every node report with its receipt time and posts
// what relays() returns; vessels learn of each other only through it. No bus code here.
//
// Per call of relays(now), for each vessel U with a new report since the previous call (only
// its latest report), and each other known vessel V in name order:
//   1. V is stale (its last report was received more than stale_time ago): nothing. MOOS tests
//      critical_range before staleness; we do not, because a stale V's position is old, so its
//      range is unknown, and its link is probably down. stale() lists such vessels.
//   2. range(U, V) <= critical_range: relayed, no other test applies.
//   3. groups is set and the groups differ (case-insensitive): nothing.
//   4. range(U, V) > comms_range * stealth(U) * earange(V): nothing (comms_range < 0: no limit).
//   5. min_rpt_interval > 0 and U was relayed to V less than that long ago (by `now`): nothing.
//   6. Relayed.
// Ranges are between the latest reported positions, without extrapolation (as MOOS).
// MOOS's drop_percentage (random loss) is left to the caller, so this stays deterministic.
// A vessel not heard from for 20 x stale_time is forgotten (MOOS's stale forget).
//
// Which V are looked at: with a comms_range (>= 0), only those that a uniform grid of the latest
// positions puts within reach of U - max(critical_range, comms_range x stealth(U) x the largest
// earange), padded against rounding - so a relays() call costs O(N + new reports x vessels near
// them), not O(N^2) with 1000 vessels. The tests above then run on those V exactly as on all of
// them, so the result is the same (Search::all_pairs looks at every V, for tests to compare).
// comms_range < 0 (no limit) reaches every vessel, so then every V is looked at.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "fleet/report.hpp"
#include "geom/uniform_grid.hpp"

namespace forehand::comms {

using fleet::Report;

/// uFldNodeComms parameters (spec 9.2), MOOS names and defaults.
struct CommsParams {
  double comms_range = 100;     // m; < 0 = no limit (MOOS "nolimit"); 0 = only critical_range relays
  double critical_range = 30;   // m, >= 0: relayed regardless of groups, stealth and interval
  double stale_time = 5;        // s; receivers not heard from for longer get nothing; < 0 = never stale
  double min_rpt_interval = -1; // s; > 0 = at most one relay per (sender, receiver) per interval
  bool groups = false;          // beyond critical_range, relay only within the sender's group
  std::map<std::string, double> stealth;  // per sender, in [0.1, 1]; absent = 1 (scales comms_range)
  std::map<std::string, double> earange;  // per receiver, in [1, 10]; absent = 1 (scales comms_range)
};

/// Throws std::invalid_argument naming the field: no NaN; critical_range >= 0 and finite;
/// stale_time and min_rpt_interval finite; stealth values in [0.1, 1] and earange values in
/// [1, 10] with non-empty names (MOOS clips these silently; we reject).
void validate(const CommsParams& p);

/// Steps 3 and 4 above: whether `from`'s report may reach `to` by comms_range and groups
/// (not critical_range, staleness or interval).
bool within_comms(const CommsParams& p, const Report& from, const Report& to);

/// How relays() finds the receivers of a report: a grid of the positions, or every vessel (the
/// reference the grid is tested against).
enum class Search { grid, all_pairs };

/// The relay ledger: latest report and receipt time per vessel. Not thread-safe.
class CommsRelay {
 public:
  /// Throws std::invalid_argument (see validate) for bad parameters.
  explicit CommsRelay(CommsParams params = {}, Search search = Search::grid);

  /// Records `r`, received at local time `now` (s, same clock as relays() and stale()). Returns
  /// false, changing nothing, when r.t is not newer than the vessel's latest report (a duplicate
  /// or a late arrival, which must not overwrite a newer pose). Throws std::invalid_argument for a
  /// bad report (fleet::validate) or a non-finite `now`.
  bool add(const Report& r, double now);

  /// The relays due at local time `now`: (receiver name, report) pairs ordered by sender then
  /// receiver name. Each new report is considered once; a vessel never receives its own.
  /// Forgets vessels not heard from for 20 x stale_time (when stale_time > 0).
  std::vector<std::pair<std::string, Report>> relays(double now);

  /// Names of the known vessels that are stale at `now`, sorted; forgotten vessels are not listed.
  std::vector<std::string> stale(double now) const;

  /// Replaces the parameters (runtime UNC_COMMS_RANGE and the like); throws like the constructor.
  void set_params(CommsParams params);
  const CommsParams& params() const { return params_; }

 private:
  struct Entry {
    Report report;
    double received = 0;  // local time of receipt, s
    bool fresh = false;   // not yet considered by relays()
  };
  using Vessel = std::pair<const std::string, Entry>;
  bool is_stale(const Entry& e, double now) const;
  bool is_forgotten(const Entry& e, double now) const;
  void forget_silent(double now);
  // Indices into `vessels` (name order) of the vessels that `from` may reach, ascending.
  std::vector<size_t> receivers_in_reach(const Vessel& from, const std::vector<Vessel*>& vessels,
                                         const geom::UniformGrid* grid) const;

  CommsParams params_;
  Search search_;
  std::map<std::string, Entry> vessels_;
  std::map<std::pair<std::string, std::string>, double> last_relay_;  // (from, to) -> local time
};

}  // namespace forehand::comms
