#pragma once
// COLREGS evaluation of recorded tracks: for every ownship and contact that come within alert range,
// what the situation was, what ownship did about it, how close they came and a score for how well
// that followed the rules. Pure functions over plain tracks (no logs, no bus): the CLI
// (`forehand colregs`, tools/colregs/) reads the tracks from a run directory.
//
// Definitions and thresholds (all in EvalParams, with their sources):
//
// Encounter. An episode in which the range of an ordered pair (ownship, contact) drops to
//   alert_range or below. It ends when the range opens past release_factor x alert_range (10 %
//   hysteresis, like the 1.1 x completed_dist of AvdColregs's completion test, spec 5.7) or at the
//   end of either track, so a shuttle that meets the same contact again gets a new record. The
//   alert range defaults to 60 m, the thesis missions' pwt_outer_dist (the range AvdColregs asks
//   its alert for, spec 5.8).
//
// Situation at the first alert sample, from both relative bearings (the sectors of
//   lib/colregs/mode.cpp, spec 5.4), in this order:
//   safe        the vessels are not closing, or the straight-line CPA with both holding course and
//               speed is above safe_cpa (default 30 m, the thesis's max_util_cpa_dist: the CPA
//               AvdColregs counts as "all clear");
//   headon      both |relative bearings| <= headon_bearing (12 deg, V19's headon_abs_relbng_thresh,
//               spec 5.4; evaluators in the literature use values from about +/-6 to +/-15 deg;
//               Rule 14(b) "ahead or nearly ahead");
//   overtaking  ownship abaft the contact's beam (the contact sees it within 180 +/- beam_sector,
//               67.5 deg = Rule 13(b)'s "more than 22.5 degrees abaft her beam") and closing;
//   overtaken   the reverse: the contact abaft ownship's beam and closing;
//   crossing_giveway  the contact on ownship's starboard side, relative bearing [0, 180 - beam_sector]
//               (Rule 15);
//   crossing_standon  the contact on ownship's port side, [180 + beam_sector, 360) (Rule 17).
// Role: head-on (Rule 14: both give way), overtaking (Rule 13) and crossing give-way (Rule 16) are
//   give-way; crossing stand-on and being overtaken are stand-on (Rule 17); safe is none.
//
// First manoeuvre. The first ownship sample at or after the alert whose heading differs from the
//   alert-time heading by more than course_change (5 deg) or whose speed differs from the alert-time
//   speed by more than max(speed_change_frac x that speed, min_speed_change) (20 %, 0.2 m/s): the
//   noise band of a vessel that holds course. A manoeuvre already under way at the alert (the
//   heading or speed outside that band of the alert-time values somewhere in the steady_time (5 s)
//   before it; e.g. a turn for another contact) flags the encounter manoeuvring_at_alert. For the
//   stand-on role it is not this encounter's (the course the stand-on vessel keeps is the one it
//   settles on): the search starts once ownship is steady again (the first sample at or after the
//   alert whose preceding steady_time s all lie within the band of it) and measures departures,
//   and the manoeuvre's size, from there; should ownship never steady within the encounter, the
//   manoeuvre under way counts. For the give-way role it counts, from the alert-time values: the
//   give-way vessel is acting from the alert (Rule 16), and its side and size are what the contact
//   sees. Its side is the sign of the first heading departure
//   beyond course_change within the manoeuvre window (+ = starboard), or "speed" when the heading
//   stays inside it. The window runs from the start to the CPA (after it a vessel resumes its
//   course, no part of the avoidance), at most manoeuvre_window (60 s), the whole 60 s for a
//   manoeuvre after the CPA, cut at the encounter's end. Its size over the window: the signed
//   heading change of largest magnitude (deg, + starboard, unwrapped so a 200 deg turn is 200) and
//   the signed relative speed change of largest magnitude (a fraction of the alert speed, or of
//   min_speed_change for a vessel slower than that at the alert). "Readily apparent" (Rule 8(b):
//   "large enough to be readily apparent to another vessel observing visually or by radar"):
//   |course change| >= apparent_course (30 deg) or |speed change| >= apparent_speed_frac (50 %).
//   Woerner, Benjamin, Novitzky, Leonard, "Quantifying protocol evaluation for autonomous collision
//   avoidance" (Autonomous Robots 43, 2019) score this with configurable thresholds, as the NTNU
//   colav-simulator's evaluator does; 30 deg / 50 % are our defaults in that spirit (common
//   seamanship guidance for a "substantial" alteration), not figures copied from either.
//
// CPA. The true minimum range over the encounter of the piecewise-linear relative motion (both
//   tracks interpolated linearly at every sample time of either), not just the sampled ranges.
// Pass. Where ownship first crosses the contact's track line (its bow-stern line, from the
//   interpolated contact heading) after the alert: ahead when the crossing point is ahead of the
//   contact (longitudinal offset in the contact's frame > 0), astern when behind; none when it never
//   crosses (e.g. head-on passing port to port). A vessel passing astern crosses that line only as
//   the range opens again, so the search runs past the encounter's end while the range stays within
//   pass_range_factor (2) x alert_range.
//
// Flags.
//   starboard_first  set where Rules 14/15/16 want a turn to starboard: head-on and crossing
//                    give-way, with a manoeuvre that starts at or before the CPA (one after it
//                    resumes the course and avoids nothing; port_turn_for_starboard_contact
//                    likewise): true when the first manoeuvre is to starboard or
//                    speed only (Rule 15/16 allow slowing; Rule 14 wants starboard, but a speed-only
//                    move does not cross ahead). Overtaking may pass either side (Rule 13): unset.
//   port_turn_for_starboard_contact  a turn to port as first manoeuvre with the contact on
//                    ownship's starboard side at the alert (relative bearing in (0, 180)) in a
//                    head-on or crossing situation: the classic Rule 15 / 17(c) error of crossing ahead.
//   stand_on_kept    for the stand-on role: true when ownship made no manoeuvre before the range
//                    first dropped to in_extremis_range (default 30 m = max_util_cpa_dist, the range
//                    inside which V19 enters its in-extremis submode, spec 5.4; Rule 17(b)).
//   round_turn       the unwrapped heading spans >= round_turn (300 deg) within the encounter.
//   thrash           a decision reversal on the actual heading: a swing of more than thrash_swing
//                    (90 deg) one way and then more than thrash_swing back, all within thrash_time
//                    (10 s).
//
// Scores, each in [0, 1] (1 = best; the penalty is 1 - score), in the manner of Woerner et al. 2019
// (a safety term and per-rule penalties combined into one protocol score); the ramps below are ours:
//   safety     (cpa - collision_range) / (safe_cpa - collision_range), clamped: 0 at or inside the
//              collision range, 1 at or beyond safe_cpa. collision_range defaults to 3 m, the
//              shoreside collision detector's (uFldCollisionDetect, spec 10.1).
//   delay      give-way role, unsafe situation: 1 when the first manoeuvre starts within prompt_time
//              (10 s) of the alert, falling linearly to 0 at late_time (60 s); 0 without a manoeuvre
//              or when it starts inside in_extremis_range. Unset otherwise.
//   starboard  give-way role with starboard_first set: 1 when true, else 0. Unset otherwise.
//   apparent   give-way role with a manoeuvre, unsafe situation: 1 when readily apparent, else
//              max(|course change| / apparent_course, |speed change| / apparent_speed_frac).
//   stand_on   stand-on role: 1 when stand_on_kept, else 0.
//   protocol   the product of the set rule scores (delay, starboard, apparent, stand_on); 1 when
//              none is set (nothing the rules asked of ownship).
//   score      safety x protocol.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "geom/track_point.hpp"

namespace forehand::colregs {

/// One sample of a vessel's track {t, x, y, heading, speed}: mission seconds, local metres (x east,
/// y north), compass degrees, m/s (the type the replay's tracks use too).
using TrackPoint = geom::TrackPoint;
/// Per vessel, time-sorted (strictly increasing t), every value finite.
using Tracks = std::map<std::string, std::vector<TrackPoint>>;

enum class Situation { safe, headon, overtaking, overtaken, crossing_giveway, crossing_standon };
/// Every situation, in the enum's (and the reports') order.
inline constexpr Situation kSituations[] = {Situation::safe,       Situation::headon,           Situation::overtaking,
                                            Situation::overtaken,  Situation::crossing_giveway, Situation::crossing_standon};
enum class Role { none, giveway, standon };
enum class Side { none, starboard, port, speed };  // none: no manoeuvre
enum class Pass { none, ahead, astern };

std::string_view to_string(Situation s);
std::string_view to_string(Role r);
std::string_view to_string(Side s);
std::string_view to_string(Pass p);
/// The role the rules give ownship in a situation (see the header comment).
Role role_of(Situation s);

/// Thresholds of the evaluation, with the defaults and sources of the header comment. Metres,
/// degrees, seconds, fractions.
struct EvalParams {
  double alert_range = 60;
  double release_factor = 1.1;
  double pass_range_factor = 2;
  double safe_cpa = 30;
  double collision_range = 3;
  double in_extremis_range = 30;
  double headon_bearing = 12;
  double beam_sector = 67.5;
  double course_change = 5;
  double speed_change_frac = 0.2;
  double min_speed_change = 0.2;
  double manoeuvre_window = 60;
  double apparent_course = 30;
  double apparent_speed_frac = 0.5;
  double prompt_time = 10;
  double late_time = 60;
  double round_turn = 300;
  double steady_time = 5;
  double thrash_swing = 90;
  double thrash_time = 10;
  /// Evaluate only these vessels as ownship (every vessel is still a contact); empty = all.
  std::vector<std::string> encounter_ownships;
  /// Pairs never evaluated, either order (e.g. those the shoreside's ignore_groups leave out).
  std::vector<std::pair<std::string, std::string>> ignored_pairs;

  /// Throws std::invalid_argument naming the field and the allowed range: every value finite;
  /// 0 <= collision_range < safe_cpa; alert_range > 0; release_factor, pass_range_factor >= 1; in_extremis_range >= 0;
  /// headon_bearing in [0, 90]; beam_sector in [0, 90]; course_change, apparent_course > 0;
  /// speed_change_frac, min_speed_change, apparent_speed_frac >= 0; manoeuvre_window > 0;
  /// 0 <= prompt_time < late_time; round_turn > 0; steady_time > 0; thrash_swing > 0; thrash_time > 0.
  void validate() const;
};

/// The first manoeuvre after the alert (see the header comment).
struct Manoeuvre {
  double t = 0;             // s, start
  double range = 0;         // m, to the contact at the start
  Side side = Side::none;
  double course_change = 0;  // deg, signed largest heading change in the window, + starboard
  double speed_change = 0;   // signed largest relative speed change in the window (0.5 = +50 %)
  bool apparent = false;
};

/// The rule scores of one encounter; unset = the rule does not apply (header comment).
struct Scores {
  double safety = 0;
  std::optional<double> delay, starboard, apparent, stand_on;
  double protocol = 1;
  double score = 0;
};

struct Encounter {
  std::string ownship, contact;
  double t_alert = 0;        // s, first sample within alert_range
  double range_alert = 0;    // m
  double t_end = 0;          // s, last sample of the encounter
  double os_cn_rel_bng = 0;  // deg [0, 360) at the alert: the contact off ownship's bow
  double cn_os_rel_bng = 0;  // deg [0, 360): ownship off the contact's bow
  double predicted_cpa = 0;  // m, straight-line CPA at the alert (both holding course and speed)
  Situation situation = Situation::safe;
  Role role = Role::none;
  std::optional<Manoeuvre> manoeuvre;  // none: ownship held course and speed
  /// Ownship was already manoeuvring at the alert (header comment: the first manoeuvre is then
  /// searched from where it is steady again).
  bool manoeuvring_at_alert = false;
  double cpa = 0;    // m, true minimum range over the encounter
  double t_cpa = 0;  // s
  Pass pass = Pass::none;
  bool collision = false;  // cpa <= collision_range (inclusive, as the shoreside detector)
  std::optional<bool> starboard_first;  // set where the rules want starboard (header comment)
  bool port_turn_for_starboard_contact = false;
  std::optional<bool> stand_on_kept;  // set for the stand-on role
  bool round_turn = false;
  bool thrash = false;
  Scores scores;
};

/// Totals over a set of encounters.
struct EvalTotals {
  int encounters = 0;
  std::map<Situation, int> by_situation;  // every situation, 0 when absent
  int starboard_required = 0;  // encounters with starboard_first set
  int starboard_first = 0;     // ... and true
  std::optional<double> starboard_first_rate;  // starboard_first / starboard_required, unset if 0
  int collisions = 0;  // encounter records with collision (one per ownship evaluated)
  int round_turns = 0, thrashes = 0;
  int stand_on_required = 0, stand_on_kept = 0;
  double mean_safety = 0, mean_protocol = 0, mean_score = 0;  // 0 without encounters
};

struct EvalReport {
  std::vector<Encounter> encounters;  // sorted by (t_alert, ownship, contact)
  EvalTotals totals;
};

/// Evaluates every ordered pair of `tracks` (ownships filtered by p.encounter_ownships, pairs by
/// p.ignored_pairs). Throws
/// std::invalid_argument for bad parameters (EvalParams::validate) or a track that is not
/// strictly time-sorted or holds a non-finite value (naming the vessel and sample).
EvalReport evaluate(const Tracks& tracks, const EvalParams& p);

/// The totals of any set of encounters (e.g. those of several evaluate() calls with per-ownship
/// parameters).
EvalTotals tally(const std::vector<Encounter>& encounters);

}  // namespace forehand::colregs
