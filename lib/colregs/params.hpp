#pragma once
// Parameters of the AvdColregs behavior (MOOS-IvP BHV_AvdColregsV19, spec 5.1).

#include <string>
#include <string_view>

namespace forehand::colregs {

/// How relevance grows from pwt_outer_dist in to pwt_inner_dist (spec 5.6).
enum class PwtGrade { linear, quadratic, quasi };

/// "linear", "quadratic" or "quasi".
std::string_view to_string(PwtGrade g);
/// Parses a pwt_grade value, case-sensitive as written in mission files (lower case). Throws
/// std::invalid_argument naming pwt_grade and the allowed values.
PwtGrade parse_pwt_grade(std::string_view s);

/// BHV_AvdColregsV19 parameters with MOOS defaults. Distances in metres, times in seconds.
///
/// MOOS reconciles inconsistent values as they are set, in file order (setting pwt_inner_dist raises
/// pwt_outer_dist, completed_dist lowers both, and so on, spec 5.1), which makes the outcome depend
/// on line order and can leave completed_dist < pwt_outer_dist. We keep the values as given and
/// validate() rejects inconsistent ones instead.
///
/// The last three fields are constants in V19's code; they are exposed here with those values so
/// tests and studies can name them.
struct ColregsParams {
  double pwt = 100;                // priority weight at full relevance, >= 0
  double pwt_outer_dist = 100;     // relevance 0 at or beyond this range, m
  double pwt_inner_dist = 90;      // relevance 1 at or within this range, m
  double min_util_cpa_dist = 10;   // a CPA below this has utility 0 (a "collision"), m
  double max_util_cpa_dist = 75;   // a CPA above this has utility 100 ("all clear"), m
  double completed_dist = 100;     // the behavior completes at range >= 1.1 * completed_dist, m
  PwtGrade pwt_grade = PwtGrade::linear;
  double giveway_bow_dist = -1;    // m; -1 = off, else the bow-crossing distance that makes the
                                   // give-way vessel keep crossing ahead (spec 5.4 GiveWay)
  double turn_radius = 0;          // ownship's hard-turn radius for the give-way turn gap, m
  double time_on_leg = 120;        // CPA horizon of the head-on and overtaking objectives, s
                                   // (the V19 constructor's value)
  double headon_abs_relbng_thresh = 12;  // deg; head-on when both |relative bearings| <= this
  double overtaking_bng_range = 67.5;    // deg; "abaft the beam" is 180 +/- this (Rule 13: 22.5
                                         // abaft), which also gives the crossing tests' 112.5 / 247.5
  double inextremis_range = -1;          // m; Forehand's: the stand-on vessel may act (Rule 17(a)(ii))
                                         // once within this range of a contact whose CPA is still
                                         // below min_util_cpa_dist. -1: halfway between
                                         // max_util_cpa_dist and pwt_outer_dist (V19 acts at
                                         // max_util_cpa_dist, too late to act well at thesis speeds)
  double port_turn_tolerance = 5;        // deg; Forehand's: a course up to this far to port of the
                                         // encounter's reference course is not an "alteration to
                                         // port" (grid step, PID overshoot); beyond it, forbidden
                                         // where the rules forbid turning to port
  double max_alteration = 360;           // deg; Forehand's: no course that would take ownship's
                                         // total turn since the encounter's reference course
                                         // (unwrapped, the way the shortest turn goes) beyond this
                                         // either way, while manoeuvring for the contact (every
                                         // mode but stand-on). Past it ownship unwinds instead of
                                         // going on round: no round turns. 360: off, the default:
                                         // at 180 a late give-way (thesis batch 4, pwt_outer_dist
                                         // 35 m) lost the options that kept it clear - a 2.2 m CPA

  /// Throws std::invalid_argument naming the field and its allowed range when a value is out of
  /// range: every value finite; pwt >= 0; 0 <= pwt_inner_dist <= pwt_outer_dist <= completed_dist;
  /// 0 <= min_util_cpa_dist < max_util_cpa_dist; giveway_bow_dist == -1 or in
  /// [min_util_cpa_dist, max_util_cpa_dist] (MOOS clips it there; we refuse); turn_radius >= 0;
  /// time_on_leg > 0; headon_abs_relbng_thresh in [0, 90]; overtaking_bng_range in [0, 90];
  /// port_turn_tolerance in [0, 45]; inextremis_range -1 or >= min_util_cpa_dist;
  /// max_alteration in [90, 360].
  /// The range within which the stand-on vessel may act (inextremis_range resolved).
  double standon_act_range() const {
    return inextremis_range < 0 ? (max_util_cpa_dist + pwt_outer_dist) / 2 : inextremis_range;
  }
  void validate() const;
};

}  // namespace forehand::colregs
