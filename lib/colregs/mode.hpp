#pragma once
// AvdColregs mode classification (spec 5.4, BHV_AvdColregsV19::updateAvoidMode): which COLREGS
// situation ownship is in with one contact, as a small sticky state machine.

#include <optional>
#include <string_view>

#include "colregs/contact_state.hpp"
#include "colregs/params.hpp"

namespace forehand::colregs {

enum class Mode {
  none,        // not engaged (out of range)
  cpa,         // catch-all: just keep the CPA large
  headon,      // Rule 14: both alter to starboard
  giveway,     // Rules 15/16: crossing with the contact on ownship's starboard side
  standon,     // Rule 17: crossing with the contact on ownship's port side
  overtaking,  // Rule 13: ownship overtakes the contact
  standon_ot,  // Rules 13/17: ownship is being overtaken
};

enum class Submode {
  none,
  port,          // overtaking: pass on the contact's port side; standon_ot: the contact is to port
  starboard,     // overtaking: pass on the contact's starboard side; standon_ot: contact to starboard
  stern,         // giveway: pass astern of the contact; standon: the contact will pass astern
  bow,           // giveway: keep crossing ahead; standon: the contact will cross ahead
  inextremis,    // standon / standon_ot: the give-way vessel is not acting; avoid by CPA (17(a)(ii))
  neither,       // standon: ownship has come to the contact's port side
  unsure,        // standon: not yet clear where the contact will cross
  unsure_bow,
  unsure_stern,
};

/// The course (deg) and speed (m/s) ownship is steering: the helm's last decision. While ownship
/// turns or changes speed, its heading and speed are on the way to these.
struct Steering {
  double heading = 0;
  double speed = 0;
};

std::string_view to_string(Mode m);
std::string_view to_string(Submode s);

/// The V19 mode logic for one contact. Call update() once per behavior iteration.
///
/// Checks run in the fixed order Overtaking, HeadOn, StandOnOT, GiveWay, StandOn, CPA; each runs
/// only while the mode is none, cpa or its own mode, so a mode once entered is kept until its own
/// release test fires ("sticky"). A failed entry test resets the mode to none, except StandOn's,
/// which leaves it alone. Sector tests use 180 +/- overtaking_bng_range (112.5 / 247.5 by default).
///
/// Where V19's code and its evident intent differ we follow the intent (spec 5.4 text):
/// * StandOn bow / stern submodes are sticky and neither is terminal. (V19 resets the submode to
///   "unsure" just before these checks, so in the code they are recomputed every iteration.)
/// * inextremis is sticky ("once in extremis, retain authority to manoeuvre", V19's comment; its
///   code recomputes it each iteration) until ownship's CPA on its current course reaches
///   max_util_cpa_dist: then the mode is cpa, never stand-on again, since resuming the old course
///   would lead back into the danger.
/// * Overtaking (Rule 13(d)) lasts until ownship is forward of the contact's beam (then cpa), not
///   until the range opens: a vessel that slowed behind the contact is still the overtaking one.
///   From dead astern it passes on the contact's starboard side.
/// * Overtaking released to cpa gets submode none (V19 writes "cpa" into the submode).
/// * Crossings and passings in ContactState count only within kCpaHorizon.
class ModeClassifier {
 public:
  /// Throws std::invalid_argument (ColregsParams::validate) for bad parameters.
  explicit ModeClassifier(const ColregsParams& p);

  /// Advances one iteration with the current geometry. cn_turn_rate (deg/s, + = to starboard) is
  /// the contact's recent turn rate (HeadingHistory) used only by the stand-on submode table;
  /// nullopt when not yet known. `steering`: the course and speed ownship is steering, when known;
  /// entering stand-on keeps those (see standon_heading()).
  void update(const ContactState& s, std::optional<double> cn_turn_rate = std::nullopt,
              std::optional<Steering> steering = std::nullopt);

  Mode mode() const { return mode_; }
  Submode submode() const { return submode_; }
  /// True when the contact changed from ownship's port side to starboard or back since the
  /// previous update (false on the first).
  bool cn_crossed_os_port_star() const { return crossed_; }
  /// The course (deg) and speed (m/s) ownship keeps as the stand-on vessel (Rule 17(a)(i)), recorded
  /// on entering standon or standon_ot: the course and speed it was steering (update()'s
  /// `steering`), else its heading and speed. A vessel entering stand-on while it swings back
  /// from a manoeuvre for another contact keeps the course it had been ordered, not the heading
  /// it happened to be passing through.
  double standon_heading() const { return standon_heading_; }
  double standon_speed() const { return standon_speed_; }
  /// The encounter's reference course (deg) and speed (m/s): ownship's at the first update whose
  /// mode was not none. Side rules measure alterations from it. 0 before then (has_ref() false).
  bool has_ref() const { return have_ref_; }
  double ref_heading() const { return ref_heading_; }
  double ref_speed() const { return ref_speed_; }
  /// Ownship's heading change since the reference (deg, + starboard), unwrapped update by update
  /// (a full circle is 360): how far round it has turned in this encounter. 0 before the reference.
  double turned() const { return turned_; }
  const ColregsParams& params() const { return p_; }

  /// Forces the mode and submode (MOOS's avoid_mode / avoid_submode parameters).
  void set(Mode m, Submode s = Submode::none);

 private:
  void reset(Mode m = Mode::none, Submode s = Submode::none) { set(m, s); }
  bool in(Mode own) const { return mode_ == Mode::none || mode_ == Mode::cpa || mode_ == own; }
  void check_overtaking(const ContactState& s);
  void check_headon(const ContactState& s);
  void check_standon_ot(const ContactState& s);
  void check_giveway(const ContactState& s);
  void check_standon(const ContactState& s, std::optional<double> cn_turn_rate);
  void check_cpa(const ContactState& s);
  Submode standon_table(const ContactState& s, std::optional<double> cn_turn_rate) const;

  ColregsParams p_;
  Mode mode_ = Mode::none;
  Submode submode_ = Submode::none;
  bool have_prev_ = false;
  bool prev_cn_port_of_os_ = false;
  bool crossed_ = false;
  double standon_heading_ = 0;
  double standon_speed_ = 0;
  bool have_ref_ = false;
  double ref_heading_ = 0;
  double ref_speed_ = 0;
  double turned_ = 0;
  double last_heading_ = 0;
};

}  // namespace forehand::colregs
