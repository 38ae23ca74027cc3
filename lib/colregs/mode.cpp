#include "colregs/mode.hpp"

#include <cmath>

namespace forehand::colregs {

std::string_view to_string(Mode m) {
  switch (m) {
    case Mode::none: return "none";
    case Mode::cpa: return "cpa";
    case Mode::headon: return "headon";
    case Mode::giveway: return "giveway";
    case Mode::standon: return "standon";
    case Mode::overtaking: return "overtaking";
    case Mode::standon_ot: return "standon_ot";
  }
  return "?";
}

std::string_view to_string(Submode s) {
  switch (s) {
    case Submode::none: return "none";
    case Submode::port: return "port";
    case Submode::starboard: return "starboard";
    case Submode::stern: return "stern";
    case Submode::bow: return "bow";
    case Submode::inextremis: return "inextremis";
    case Submode::neither: return "neither";
    case Submode::unsure: return "unsure";
    case Submode::unsure_bow: return "unsure_bow";
    case Submode::unsure_stern: return "unsure_stern";
  }
  return "?";
}

ModeClassifier::ModeClassifier(const ColregsParams& p) : p_(p) { p_.validate(); }

void ModeClassifier::set(Mode m, Submode s) {
  mode_ = m;
  submode_ = s;
}

void ModeClassifier::update(const ContactState& s, std::optional<double> cn_turn_rate,
                            std::optional<Steering> steering) {
  crossed_ = have_prev_ && s.cn_port_of_os != prev_cn_port_of_os_;
  have_prev_ = true;
  prev_cn_port_of_os_ = s.cn_port_of_os;

  const bool was_standing_on = mode_ == Mode::standon || mode_ == Mode::standon_ot;
  if (in(Mode::overtaking)) check_overtaking(s);
  if (in(Mode::headon)) check_headon(s);
  if (in(Mode::standon_ot)) check_standon_ot(s);
  if (in(Mode::giveway)) check_giveway(s);
  if (in(Mode::standon)) check_standon(s, cn_turn_rate);
  if (mode_ == Mode::none || mode_ == Mode::cpa) check_cpa(s);

  if (!was_standing_on && (mode_ == Mode::standon || mode_ == Mode::standon_ot)) {
    standon_heading_ = steering ? steering->heading : s.os.heading;
    standon_speed_ = steering ? steering->speed : s.os.speed;
  }
  // The encounter's reference: ownship's course and speed when it first engaged. Side tests
  // ("no alteration to port") measure from it, so the allowed set does not turn with ownship.
  if (have_ref_) {
    turned_ += geom::angle180(s.os.heading - last_heading_);
    last_heading_ = s.os.heading;
  }
  if (!have_ref_ && mode_ != Mode::none) {
    have_ref_ = true;
    ref_heading_ = s.os.heading;
    ref_speed_ = s.os.speed;
    turned_ = 0;
    last_heading_ = s.os.heading;
  }
}

// Rule 13, ownship overtaking: ownship abaft the contact's beam and on a track that passes it.
void ModeClassifier::check_overtaking(const ContactState& s) {
  if (s.range >= p_.pwt_outer_dist) return reset();
  const double abaft_min = 180 - p_.overtaking_bng_range;
  const double abaft_max = 180 + p_.overtaking_bng_range;
  if (mode_ == Mode::overtaking) {
    // Rule 13(d): ownship stays the overtaking vessel until it is past and clear. Past the
    // contact's beam it only has to keep the CPA (cpa). A range opening because ownship slowed
    // does not end the duty: the objective then asks for a passing track, so ownship cannot
    // settle astern and follow.
    if (s.cn_os_rel_bng < 90 || s.cn_os_rel_bng > 270) return reset(Mode::cpa);
    constexpr double kThrash = 5;  // deg of hysteresis before switching the passing side
    if (submode_ == Submode::port) {
      if (s.os_cn_rel_bng > 180 && s.os_cn_rel_bng < 360 - kThrash) submode_ = Submode::starboard;
    } else if (s.os_cn_rel_bng < kThrash) {
      submode_ = Submode::port;
    }
    return;
  }
  if (s.opening() || s.cn_os_rel_bng < abaft_min || s.cn_os_rel_bng > abaft_max || !s.os_passes_cn.passes) {
    return reset();
  }
  // Pass on the side ownship is already on; from dead astern (within kDeadAstern deg of the bow
  // line) on the contact's starboard side, keeping to starboard as a later give-way would.
  constexpr double kDeadAstern = 10;
  const double off = geom::angle180(s.os_cn_rel_bng);
  set(Mode::overtaking, std::fabs(off) <= kDeadAstern || off < 0 ? Submode::starboard : Submode::port);
}

// Rule 14: nearly reciprocal courses, each within the other's bow sector.
void ModeClassifier::check_headon(const ContactState& s) {
  const double thresh = p_.headon_abs_relbng_thresh;
  if (mode_ == Mode::headon) {
    if (s.range > p_.min_util_cpa_dist && s.opening()) reset();
    if (s.os_aft_of_cn) reset();
    // Already passing starboard to starboard, too far round for a port-to-port pass.
    if (s.os_star_of_cn && s.cn_star_of_os) {
      const double os_extra = s.os_cn_rel_bng - thresh;
      const double cn_extra = s.cn_os_rel_bng - thresh;
      if (os_extra > 5 || cn_extra > 5 || os_extra + cn_extra > 7.5) reset();
    }
    return;
  }
  if (s.range >= 2 * p_.pwt_outer_dist) return reset();
  if (std::fabs(geom::angle180(s.os_cn_rel_bng)) > thresh || std::fabs(geom::angle180(s.cn_os_rel_bng)) > thresh) {
    return reset();
  }
  set(Mode::headon, Submode::none);
}

// Being overtaken: the contact is abaft our beam, on a track that passes us, with a CPA of concern.
void ModeClassifier::check_standon_ot(const ContactState& s) {
  if (s.range >= p_.pwt_outer_dist) return reset();
  const bool already = mode_ == Mode::standon_ot;
  if (already) {
    if (crossed_ || s.opening()) return reset();
    // In extremis ends when the danger is past: ownship's own CPA is clear again.
    if (submode_ == Submode::inextremis && s.os_cpa_dist >= p_.max_util_cpa_dist) return reset(Mode::cpa);
  } else {
    const double abaft_min = 180 - p_.overtaking_bng_range;
    const double abaft_max = 180 + p_.overtaking_bng_range;
    if (s.os_cn_rel_bng < abaft_min || s.os_cn_rel_bng > abaft_max) return reset();
    if (!s.cn_passes_os.passes) return reset();
    if (s.os_cpa_dist > p_.max_util_cpa_dist) return reset();
  }
  mode_ = Mode::standon_ot;
  if (already && submode_ == Submode::inextremis) return;
  if (s.range <= p_.standon_act_range() && s.os_cpa_dist <= p_.min_util_cpa_dist) {
    submode_ = Submode::inextremis;
  } else {
    submode_ = s.cn_port_of_os ? Submode::port : Submode::starboard;
  }
}

// Rules 15/16: the contact is on our starboard bow or beam and we are on its port side.
void ModeClassifier::check_giveway(const ContactState& s) {
  if (s.range >= p_.pwt_outer_dist) return reset();
  if (mode_ == Mode::giveway) {
    if (s.range > p_.min_util_cpa_dist && s.opening()) reset(Mode::cpa);
    if (s.os_star_of_cn) reset(Mode::cpa);
    return;
  }
  if (s.cn_os_rel_bng < 180 + p_.overtaking_bng_range || s.os_cn_rel_bng > 180 - p_.overtaking_bng_range) {
    return reset();
  }
  set(Mode::giveway, Submode::stern);
  if (s.os_crosses_cn.bow()) {
    const double acceptable = p_.giveway_bow_dist > 0
                                  ? p_.giveway_bow_dist
                                  : (2 * p_.max_util_cpa_dist + p_.min_util_cpa_dist) / 3;
    // Already crossing well ahead, or too close to the contact's track to turn behind it.
    if (s.os_crosses_cn.along > acceptable) submode_ = Submode::bow;
    if (turn_gap(s.os, s.cn, p_.turn_radius) < acceptable) submode_ = Submode::bow;
  }
  // Running alongside in the contact's general direction: crossing astern would mean turning back.
  if (!s.os_crosses_cn.crosses && cpa::speed_in_heading(s.os.heading, s.os.speed, s.cn.heading) > 0) {
    submode_ = Submode::bow;
  }
}

// Rule 17: the contact is on our port bow or beam, we are on its starboard side, it will cross our
// bow-stern line and is not opening.
void ModeClassifier::check_standon(const ContactState& s, std::optional<double> cn_turn_rate) {
  if (s.range >= p_.pwt_outer_dist) return reset();
  const bool already = mode_ == Mode::standon;
  if (already) {
    if (crossed_) return reset();
    if (s.range > p_.min_util_cpa_dist && s.opening()) return reset();
    // Having acted in extremis, ownship no longer stands on; once its CPA is clear it only keeps
    // clear (cpa) instead of resuming a course that led into the danger.
    if (submode_ == Submode::inextremis && s.os_cpa_dist >= p_.max_util_cpa_dist) return reset(Mode::cpa);
  }
  // Entry (and, once in, the condition for re-assessing the submode); failing it changes nothing.
  if (s.os_cn_rel_bng < 180 + p_.overtaking_bng_range || s.cn_os_rel_bng > 180 - p_.overtaking_bng_range) return;
  if (!s.cn_crosses_os.crosses || s.opening()) return;
  mode_ = Mode::standon;
  if (!already) submode_ = Submode::unsure;

  if (already && submode_ == Submode::inextremis) return;
  if (s.range <= p_.standon_act_range() && s.os_cpa_dist <= p_.min_util_cpa_dist) {
    submode_ = Submode::inextremis;
    return;
  }
  if (s.os_port_of_cn) submode_ = Submode::neither;
  if (submode_ == Submode::neither || submode_ == Submode::bow || submode_ == Submode::stern) return;
  submode_ = standon_table(s, cn_turn_rate);
}

// Evidence for where the contact will cross: how far round it is on our port bow, its bow-crossing
// distance, and whether it is turning (negative turn rate = to port, i.e. towards passing ahead).
Submode ModeClassifier::standon_table(const ContactState& s, std::optional<double> cn_turn_rate) const {
  const double bow = s.cn_crosses_os.bow_dist();  // -1 when it crosses astern
  const double lo = p_.min_util_cpa_dist;
  const double hi = p_.max_util_cpa_dist;
  const double mid = (lo + hi) / 2;
  const auto turning_below = [&](double limit) { return cn_turn_rate.has_value() && *cn_turn_rate < limit; };
  const double rb = s.os_cn_rel_bng;
  if (rb > 350) {
    if (bow >= lo) return turning_below(0) ? Submode::bow : Submode::unsure_bow;
    if (bow > 0) return turning_below(0) ? Submode::unsure_bow : Submode::unsure;
    return Submode::unsure_stern;
  }
  if (rb > 315) {
    if (bow >= mid) return turning_below(3) ? Submode::bow : Submode::unsure_bow;
    if (bow >= lo) return turning_below(0.1) ? Submode::bow : Submode::unsure_bow;
    if (bow > 0) return turning_below(0) ? Submode::unsure_bow : Submode::unsure;
    return Submode::stern;
  }
  if (rb >= 270) {
    if (bow >= hi) return Submode::bow;
    if (bow >= mid) return turning_below(0.1) ? Submode::bow : Submode::unsure_bow;
    if (bow > 0) return turning_below(0) ? Submode::unsure_bow : Submode::unsure;
    return Submode::stern;
  }
  if (bow >= mid) return turning_below(0.1) ? Submode::unsure_bow : Submode::unsure;
  if (bow > 0) return Submode::unsure;
  return Submode::stern;
}

void ModeClassifier::check_cpa(const ContactState& s) {
  if (s.range > p_.pwt_outer_dist) return reset();
  set(Mode::cpa, Submode::none);
}

}  // namespace forehand::colregs
