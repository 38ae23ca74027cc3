#include "colregs/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "colregs/contact_state.hpp"
#include "encounter/encounter_detector.hpp"
#include "geom/angles.hpp"

namespace forehand::colregs {

namespace {

using geom::Vec2;

Vec2 pos(const TrackPoint& p) { return {p.x, p.y}; }
cpa::Track kinematics(const TrackPoint& p) { return {pos(p), p.heading, p.speed}; }

// The track at time t, linear between samples (the heading the short way round); nullopt outside
// the track's time span.
std::optional<TrackPoint> at(const std::vector<TrackPoint>& track, double t) {
  if (track.empty() || t < track.front().t || t > track.back().t) return std::nullopt;
  const auto hi = std::lower_bound(track.begin(), track.end(), t, [](const TrackPoint& p, double v) { return p.t < v; });
  if (hi->t == t || hi == track.begin()) return *hi;
  const TrackPoint& a = *(hi - 1);
  const TrackPoint& b = *hi;
  const double f = (t - a.t) / (b.t - a.t);
  return TrackPoint{t, a.x + f * (b.x - a.x), a.y + f * (b.y - a.y),
                    geom::angle360(a.heading + f * geom::angle180(b.heading - a.heading)), a.speed + f * (b.speed - a.speed)};
}

void check_track(const std::string& name, const std::vector<TrackPoint>& track) {
  // The message is formatted only for a bad sample: tracks hold every report of a run.
  const auto bad = [&](size_t i, const char* what) {
    std::ostringstream os;
    os << "track of " << name << ", sample " << i << " (t " << track[i].t << "): " << what;
    return std::invalid_argument(os.str());
  };
  for (size_t i = 0; i < track.size(); ++i) {
    const TrackPoint& p = track[i];
    if (!std::isfinite(p.t) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.heading) ||
        !std::isfinite(p.speed)) {
      throw bad(i, "a value is not finite");
    }
    if (i > 0 && !(p.t > track[i - 1].t)) throw bad(i, "time not after the previous sample's");
  }
}

// Lateral offsets below this count as on the contact's track line (m).
constexpr double kOnLine = 1e-6;

bool in_sector(double rel, double lo, double hi) { return rel >= lo && rel <= hi; }

struct Geometry {
  Situation situation = Situation::safe;
  double os_cn = 0, cn_os = 0, predicted_cpa = 0;
};

Geometry classify(const TrackPoint& os, const TrackPoint& cn, const EvalParams& p) {
  const ContactState s = contact_state(kinematics(os), kinematics(cn));
  Geometry g;
  g.os_cn = s.os_cn_rel_bng;
  g.cn_os = s.cn_os_rel_bng;
  g.predicted_cpa = cpa::CpaEngine(pos(os), kinematics(cn))
                        .approach(os.heading, os.speed, std::numeric_limits<double>::infinity())
                        .distance;
  const double abaft_lo = 180 - p.beam_sector, abaft_hi = 180 + p.beam_sector;
  if (!s.closing() || g.predicted_cpa > p.safe_cpa) {
    g.situation = Situation::safe;
  } else if (std::fabs(geom::angle180(g.os_cn)) <= p.headon_bearing && std::fabs(geom::angle180(g.cn_os)) <= p.headon_bearing) {
    g.situation = Situation::headon;
  } else if (in_sector(g.cn_os, abaft_lo, abaft_hi)) {
    g.situation = Situation::overtaking;
  } else if (in_sector(g.os_cn, abaft_lo, abaft_hi)) {
    g.situation = Situation::overtaken;
  } else {
    // Outside the stern sector the contact is on the starboard [0, 112.5) or port (247.5, 360) bow.
    g.situation = g.os_cn < 180 ? Situation::crossing_giveway : Situation::crossing_standon;
  }
  return g;
}

// Ownship's samples of one encounter with the contact interpolated at each.
struct Window {
  std::vector<TrackPoint> os, cn;
  std::vector<double> range;
  std::vector<double> turned;  // unwrapped heading change since the first sample, deg, + starboard
};

Window window_of(const std::vector<TrackPoint>& own, size_t i0, size_t i1, const std::vector<TrackPoint>& contact) {
  Window w;
  for (size_t i = i0; i <= i1; ++i) {
    w.os.push_back(own[i]);
    w.cn.push_back(*at(contact, own[i].t));
    w.range.push_back(geom::distance(pos(w.os.back()), pos(w.cn.back())));
    w.turned.push_back(i == i0 ? 0.0 : w.turned.back() + geom::angle180(own[i].heading - own[i - 1].heading));
  }
  return w;
}

// Calls f(t) for every sample time of either track inside [t0, t1], in increasing order and once
// each, until f returns false: the relative motion is linear between successive times. Lazy, so a
// search that stops early does not walk the rest of a long run.
template <class F>
void for_each_joint_time(const std::vector<TrackPoint>& a, const std::vector<TrackPoint>& b, double t0, double t1, F f) {
  const auto from = [t0](const std::vector<TrackPoint>& v) {
    return std::lower_bound(v.begin(), v.end(), t0, [](const TrackPoint& p, double t) { return p.t < t; });
  };
  constexpr double kNever = std::numeric_limits<double>::infinity();
  for (auto i = from(a), j = from(b);;) {
    const double ta = i != a.end() ? i->t : kNever, tb = j != b.end() ? j->t : kNever;
    const double t = std::min(ta, tb);
    if (!(t <= t1)) return;
    if (ta == t) ++i;
    if (tb == t) ++j;
    if (!f(t)) return;
  }
}

// Ownship's position relative to the contact at t (both interpolated), and the contact there.
std::pair<Vec2, TrackPoint> relative(const std::vector<TrackPoint>& own, const std::vector<TrackPoint>& contact, double t) {
  const TrackPoint cn = *at(contact, t);
  return {pos(*at(own, t)) - pos(cn), cn};
}

void find_cpa(const std::vector<TrackPoint>& own, const std::vector<TrackPoint>& contact, Encounter& e) {
  e.cpa = std::numeric_limits<double>::infinity();
  std::optional<std::pair<double, Vec2>> prev;
  for_each_joint_time(own, contact, e.t_alert, e.t_end, [&](double t) {
    const Vec2 r = relative(own, contact, t).first;
    const auto ap = encounter::closest_approach(prev ? prev->second : r, r);
    if (ap.range < e.cpa) {
      e.cpa = ap.range;
      e.t_cpa = prev ? prev->first + ap.s * (t - prev->first) : t;
    }
    prev = {t, r};
    return true;
  });
}

// Where ownship first crosses the contact's bow-stern line after the alert: the sign change of its
// lateral offset in the contact's frame, interpolated, and the longitudinal offset there. A give-way
// vessel passing astern crosses that line only after the range has opened again, so the search goes
// on past the encounter while the range stays within pass_range_factor x alert_range.
Pass find_pass(const std::vector<TrackPoint>& own, const std::vector<TrackPoint>& contact, double t_alert,
               const EvalParams& p) {
  Pass pass = Pass::none;
  double lat_prev = 0, lon_prev = 0;
  for_each_joint_time(own, contact, t_alert, std::min(own.back().t, contact.back().t), [&](double t) {
    const auto [r, cn] = relative(own, contact, t);
    if (r.norm() > p.pass_range_factor * p.alert_range) return false;
    const Vec2 u = geom::heading_vector(cn.heading);
    const double lon = u.dot(r);
    double lat = u.x() * r.y() - u.y() * r.x();
    if (std::fabs(lat) < kOnLine) lat = 0;  // rounding must not make a vessel on the line "cross" it
    if (lat_prev != 0 && (lat == 0 || (lat > 0) != (lat_prev > 0))) {
      const double f = lat_prev / (lat_prev - lat);
      pass = lon_prev + f * (lon - lon_prev) > 0 ? Pass::ahead : Pass::astern;
      return false;
    }
    lat_prev = lat;
    lon_prev = lon;
    return true;
  });
  return pass;
}

// Whether ownship's heading and speed stay within the manoeuvre noise band of sample `at` over
// the steady_time before it (samples of the whole track).
bool steady_before(const std::vector<TrackPoint>& own, size_t at, const EvalParams& p) {
  const TrackPoint& ref = own[at];
  const double band = std::max(p.speed_change_frac * ref.speed, p.min_speed_change);
  for (size_t j = at; j-- > 0 && own[j].t >= ref.t - p.steady_time;) {
    if (std::fabs(geom::angle180(own[j].heading - ref.heading)) > p.course_change) return false;
    if (std::fabs(own[j].speed - ref.speed) > band) return false;
  }
  return true;
}

// The first departure from the state at w.os[from] (heading w.turned[from], its speed). The window
// of the manoeuvre's size: from its start to the CPA (after it ownship resumes its course, which is
// no part of the avoidance), at most manoeuvre_window; a manoeuvre starting after the CPA gets the
// whole manoeuvre_window.
std::optional<Manoeuvre> find_manoeuvre(const Window& w, size_t from, double t_cpa, const EvalParams& p) {
  const double v0 = w.os[from].speed;
  const double h0 = w.turned[from];
  const double speed_band = std::max(p.speed_change_frac * v0, p.min_speed_change);
  // Relative to the starting speed; from (nearly) rest, relative to min_speed_change instead.
  const double speed_base = std::max(v0, p.min_speed_change);
  size_t k = from;
  while (k < w.os.size() && std::fabs(w.turned[k] - h0) <= p.course_change && std::fabs(w.os[k].speed - v0) <= speed_band) ++k;
  if (k == w.os.size()) return std::nullopt;
  Manoeuvre m;
  m.t = w.os[k].t;
  m.range = w.range[k];
  m.side = Side::speed;
  const double until = t_cpa > m.t ? std::min(t_cpa, m.t + p.manoeuvre_window) : m.t + p.manoeuvre_window;
  for (size_t j = k; j < w.os.size() && w.os[j].t <= until; ++j) {
    const double turned = w.turned[j] - h0;
    const double dv = (w.os[j].speed - v0) / speed_base;
    if (std::fabs(turned) > std::fabs(m.course_change)) m.course_change = turned;
    if (std::fabs(dv) > std::fabs(m.speed_change)) m.speed_change = dv;
    if (m.side == Side::speed && std::fabs(turned) > p.course_change) m.side = turned > 0 ? Side::starboard : Side::port;
  }
  m.apparent = std::fabs(m.course_change) >= p.apparent_course || std::fabs(m.speed_change) >= p.apparent_speed_frac;
  return m;
}

// A swing of more than thrash_swing one way and then back by more than thrash_swing, within thrash_time.
bool find_thrash(const Window& w, const EvalParams& p) {
  for (size_t i = 0; i < w.os.size(); ++i) {
    double extreme = 0;  // the largest swing from sample i so far
    for (size_t j = i + 1; j < w.os.size() && w.os[j].t - w.os[i].t <= p.thrash_time; ++j) {
      const double d = w.turned[j] - w.turned[i];
      if (std::fabs(d) > std::fabs(extreme)) extreme = d;
      if (std::fabs(extreme) > p.thrash_swing && (extreme > 0 ? extreme - d : d - extreme) > p.thrash_swing) return true;
    }
  }
  return false;
}

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

void score(Encounter& e, const Window& w, const EvalParams& p) {
  Scores& s = e.scores;
  s.safety = clamp01((e.cpa - p.collision_range) / (p.safe_cpa - p.collision_range));
  if (e.role == Role::giveway) {
    if (!e.manoeuvre || e.manoeuvre->range <= p.in_extremis_range) {
      s.delay = 0.0;
    } else {
      s.delay = 1 - clamp01((e.manoeuvre->t - e.t_alert - p.prompt_time) / (p.late_time - p.prompt_time));
    }
    if (e.starboard_first) s.starboard = *e.starboard_first ? 1.0 : 0.0;
    if (e.manoeuvre) {
      s.apparent = e.manoeuvre->apparent ? 1.0
                                         : clamp01(std::max(std::fabs(e.manoeuvre->course_change) / p.apparent_course,
                                                            p.apparent_speed_frac > 0
                                                                ? std::fabs(e.manoeuvre->speed_change) / p.apparent_speed_frac
                                                                : 0.0));
    }
  }
  if (e.role == Role::standon) {
    const auto close = std::find_if(w.range.begin(), w.range.end(), [&](double r) { return r <= p.in_extremis_range; });
    const bool kept = !e.manoeuvre || (close != w.range.end() && e.manoeuvre->t >= w.os[static_cast<size_t>(close - w.range.begin())].t);
    e.stand_on_kept = kept;
    s.stand_on = kept ? 1.0 : 0.0;
  }
  s.protocol = 1;
  for (const auto& part : {s.delay, s.starboard, s.apparent, s.stand_on})
    if (part) s.protocol *= *part;
  s.score = s.safety * s.protocol;
}

Encounter evaluate_one(const std::string& own_name, const std::vector<TrackPoint>& own, const std::string& cn_name,
                       const std::vector<TrackPoint>& contact, size_t i0, size_t i1, const EvalParams& p) {
  Encounter e;
  e.ownship = own_name;
  e.contact = cn_name;
  const Window w = window_of(own, i0, i1, contact);
  e.t_alert = w.os.front().t;
  e.t_end = w.os.back().t;
  e.range_alert = w.range.front();
  const Geometry g = classify(w.os.front(), w.cn.front(), p);
  e.situation = g.situation;
  e.role = role_of(g.situation);
  e.os_cn_rel_bng = g.os_cn;
  e.cn_os_rel_bng = g.cn_os;
  e.predicted_cpa = g.predicted_cpa;

  find_cpa(own, contact, e);
  e.pass = find_pass(own, contact, e.t_alert, p);
  e.collision = e.cpa <= p.collision_range;

  // A manoeuvre under way at the alert: for the stand-on role not this encounter's, so search from
  // where ownship is steady again (header comment), else, never steady, from the alert; for the
  // other roles it counts, from the alert.
  e.manoeuvring_at_alert = !steady_before(own, i0, p);
  size_t from = 0;
  if (e.manoeuvring_at_alert && e.role == Role::standon) {
    while (from < w.os.size() && !steady_before(own, i0 + from, p)) ++from;
    if (from == w.os.size()) from = 0;
  }
  e.manoeuvre = find_manoeuvre(w, from, e.t_cpa, p);
  // The side rules judge an avoiding manoeuvre: one that starts after the CPA resumes the course.
  const bool avoiding = e.manoeuvre && e.manoeuvre->t <= e.t_cpa;
  if (avoiding && (e.situation == Situation::headon || e.situation == Situation::crossing_giveway)) {
    e.starboard_first = e.manoeuvre->side != Side::port;
  }
  const bool rules_side = e.situation == Situation::headon || e.situation == Situation::crossing_giveway ||
                          e.situation == Situation::crossing_standon;
  e.port_turn_for_starboard_contact =
      rules_side && avoiding && e.manoeuvre->side == Side::port && e.os_cn_rel_bng > 0 && e.os_cn_rel_bng < 180;
  const auto [lo, hi] = std::minmax_element(w.turned.begin(), w.turned.end());
  e.round_turn = *hi - *lo >= p.round_turn;
  e.thrash = find_thrash(w, p);
  score(e, w, p);
  return e;
}

// The encounters of one ordered pair: episodes of ownship samples within alert range, each ending
// when the range opens past release_factor x alert_range or the contact's track ends.
void evaluate_pair(const std::string& own_name, const std::vector<TrackPoint>& own, const std::string& cn_name,
                   const std::vector<TrackPoint>& contact, const EvalParams& p, std::vector<Encounter>& out) {
  std::optional<size_t> start;
  size_t last = 0;
  for (size_t i = 0; i < own.size(); ++i) {
    const auto cn = at(contact, own[i].t);
    const double range = cn ? geom::distance(pos(own[i]), pos(*cn)) : std::numeric_limits<double>::infinity();
    if (start && range > p.release_factor * p.alert_range) {
      out.push_back(evaluate_one(own_name, own, cn_name, contact, *start, last, p));
      start.reset();
    }
    if (!start && range <= p.alert_range) start = i;
    if (cn) last = i;
  }
  if (start) out.push_back(evaluate_one(own_name, own, cn_name, contact, *start, last, p));
}

}  // namespace

std::string_view to_string(Situation s) {
  switch (s) {
    case Situation::safe: return "safe";
    case Situation::headon: return "headon";
    case Situation::overtaking: return "overtaking";
    case Situation::overtaken: return "overtaken";
    case Situation::crossing_giveway: return "crossing_giveway";
    case Situation::crossing_standon: return "crossing_standon";
  }
  return "?";
}

std::string_view to_string(Role r) {
  switch (r) {
    case Role::none: return "none";
    case Role::giveway: return "giveway";
    case Role::standon: return "standon";
  }
  return "?";
}

std::string_view to_string(Side s) {
  switch (s) {
    case Side::none: return "none";
    case Side::starboard: return "starboard";
    case Side::port: return "port";
    case Side::speed: return "speed";
  }
  return "?";
}

std::string_view to_string(Pass p) {
  switch (p) {
    case Pass::none: return "none";
    case Pass::ahead: return "ahead";
    case Pass::astern: return "astern";
  }
  return "?";
}

Role role_of(Situation s) {
  switch (s) {
    case Situation::headon:
    case Situation::overtaking:
    case Situation::crossing_giveway: return Role::giveway;
    case Situation::overtaken:
    case Situation::crossing_standon: return Role::standon;
    case Situation::safe: return Role::none;
  }
  return Role::none;
}

void EvalParams::validate() const {
  const std::pair<const char*, double> all[] = {
      {"alert_range", alert_range},         {"release_factor", release_factor},
      {"pass_range_factor", pass_range_factor},
      {"safe_cpa", safe_cpa},               {"collision_range", collision_range},
      {"in_extremis_range", in_extremis_range}, {"headon_bearing", headon_bearing},
      {"beam_sector", beam_sector},         {"course_change", course_change},
      {"speed_change_frac", speed_change_frac}, {"min_speed_change", min_speed_change},
      {"manoeuvre_window", manoeuvre_window}, {"apparent_course", apparent_course},
      {"apparent_speed_frac", apparent_speed_frac}, {"prompt_time", prompt_time},
      {"late_time", late_time},             {"round_turn", round_turn},
      {"steady_time", steady_time},
      {"thrash_swing", thrash_swing},       {"thrash_time", thrash_time}};
  for (const auto& [name, v] : all)
    if (!std::isfinite(v)) throw std::invalid_argument(std::string(name) + " must be a finite number");
  const auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(what);
  };
  need(collision_range >= 0 && collision_range < safe_cpa, "need 0 <= collision_range < safe_cpa");
  need(alert_range > 0, "alert_range must be > 0");
  need(release_factor >= 1 && pass_range_factor >= 1, "release_factor and pass_range_factor must be >= 1");
  need(in_extremis_range >= 0, "in_extremis_range must be >= 0");
  need(headon_bearing >= 0 && headon_bearing <= 90, "headon_bearing must be in [0, 90] degrees");
  need(beam_sector >= 0 && beam_sector <= 90, "beam_sector must be in [0, 90] degrees");
  need(course_change > 0 && apparent_course > 0, "course_change and apparent_course must be > 0");
  need(speed_change_frac >= 0 && min_speed_change >= 0 && apparent_speed_frac >= 0,
       "speed_change_frac, min_speed_change and apparent_speed_frac must be >= 0");
  need(manoeuvre_window > 0, "manoeuvre_window must be > 0");
  need(prompt_time >= 0 && prompt_time < late_time, "need 0 <= prompt_time < late_time");
  need(round_turn > 0 && thrash_swing > 0 && thrash_time > 0, "round_turn, thrash_swing and thrash_time must be > 0");
  need(steady_time > 0, "steady_time must be > 0");
}

EvalReport evaluate(const Tracks& tracks, const EvalParams& p) {
  p.validate();
  for (const auto& [name, track] : tracks) check_track(name, track);
  const auto wanted = [&](const std::string& name) {
    return p.encounter_ownships.empty() ||
           std::find(p.encounter_ownships.begin(), p.encounter_ownships.end(), name) != p.encounter_ownships.end();
  };
  const auto ignored = [&](const std::string& a, const std::string& b) {
    return std::any_of(p.ignored_pairs.begin(), p.ignored_pairs.end(), [&](const auto& q) {
      return (q.first == a && q.second == b) || (q.first == b && q.second == a);
    });
  };
  EvalReport r;
  for (const auto& [own_name, own] : tracks) {
    if (!wanted(own_name)) continue;
    for (const auto& [cn_name, contact] : tracks)
      if (cn_name != own_name && !ignored(own_name, cn_name)) evaluate_pair(own_name, own, cn_name, contact, p, r.encounters);
  }
  std::sort(r.encounters.begin(), r.encounters.end(), [](const Encounter& a, const Encounter& b) {
    return std::tie(a.t_alert, a.ownship, a.contact) < std::tie(b.t_alert, b.ownship, b.contact);
  });
  r.totals = tally(r.encounters);
  return r;
}

EvalTotals tally(const std::vector<Encounter>& encounters) {
  EvalTotals t;
  for (auto s : kSituations) t.by_situation[s] = 0;
  for (const auto& e : encounters) {
    ++t.encounters;
    ++t.by_situation[e.situation];
    if (e.starboard_first) {
      ++t.starboard_required;
      if (*e.starboard_first) ++t.starboard_first;
    }
    if (e.stand_on_kept) {
      ++t.stand_on_required;
      if (*e.stand_on_kept) ++t.stand_on_kept;
    }
    t.collisions += e.collision;
    t.round_turns += e.round_turn;
    t.thrashes += e.thrash;
    t.mean_safety += e.scores.safety;
    t.mean_protocol += e.scores.protocol;
    t.mean_score += e.scores.score;
  }
  if (t.encounters) {
    t.mean_safety /= t.encounters;
    t.mean_protocol /= t.encounters;
    t.mean_score /= t.encounters;
  }
  if (t.starboard_required) t.starboard_first_rate = static_cast<double>(t.starboard_first) / t.starboard_required;
  return t;
}

}  // namespace forehand::colregs
