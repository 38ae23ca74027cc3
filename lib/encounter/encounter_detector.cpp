#include "encounter/encounter_detector.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace forehand::encounter {
namespace {

using geom::Vec2;

// A first piece must shorten the range by more than this to count as "first seen closing", so
// that rounding on exactly parallel tracks (r1 - r0 of order 1e-13 m) is not a closing pass.
constexpr double kFirstSightFall = 1e-6;  // m

[[noreturn]] void reject(const std::string& field, double value, const std::string& allowed) {
  std::ostringstream msg;
  msg << "EncounterParams." << field << " = " << value << " is invalid: allowed " << allowed;
  throw std::invalid_argument(msg.str());
}

bool event_before(const Event& l, const Event& r) {
  return std::tie(l.t_cpa, l.a, l.b) < std::tie(r.t_cpa, r.a, r.b);
}

}  // namespace

void validate(const EncounterParams& p) {
  const std::pair<const char*, double> fields[] = {{"encounter_range", p.encounter_range},
                                                   {"near_miss_range", p.near_miss_range},
                                                   {"collision_range", p.collision_range},
                                                   {"swing_range", p.swing_range},
                                                   {"max_gap", p.max_gap}};
  for (const auto& [name, value] : fields) {
    if (!std::isfinite(value)) reject(name, value, "a finite number");
  }
  if (p.collision_range < 0) reject("collision_range", p.collision_range, ">= 0");
  if (p.near_miss_range < p.collision_range) {
    reject("near_miss_range", p.near_miss_range, ">= collision_range (" + std::to_string(p.collision_range) + ")");
  }
  if (p.encounter_range < p.near_miss_range) {
    reject("encounter_range", p.encounter_range, ">= near_miss_range (" + std::to_string(p.near_miss_range) + ")");
  }
  if (p.swing_range < 0) reject("swing_range", p.swing_range, ">= 0");
  if (p.max_gap <= 0) reject("max_gap", p.max_gap, "> 0");
  for (const auto& g : p.ignore_groups) {
    if (g.empty()) throw std::invalid_argument("EncounterParams.ignore_groups has an empty group name");
  }
}

const char* to_string(EventClass c) {
  switch (c) {
    case EventClass::encounter:
      return "encounter";
    case EventClass::near_miss:
      return "near_miss";
    case EventClass::collision:
      return "collision";
  }
  return "encounter";
}

bool parse_event_class(const std::string& text, EventClass& out) {
  for (const EventClass c : {EventClass::encounter, EventClass::near_miss, EventClass::collision}) {
    if (text == to_string(c)) {
      out = c;
      return true;
    }
  }
  return false;
}

EventClass classify(const EncounterParams& p, double cpa) {
  if (cpa <= p.collision_range) return EventClass::collision;
  if (cpa <= p.near_miss_range) return EventClass::near_miss;
  return EventClass::encounter;
}

bool ignored_pair(const EncounterParams& p, std::string_view group_a, std::string_view group_b) {
  return fleet::group_in(group_a, p.ignore_groups) && fleet::group_in(group_b, p.ignore_groups);
}

Approach closest_approach(const Vec2& r0, const Vec2& r1) {
  const Vec2 d = r1 - r0;
  const double dd = d.squaredNorm();
  if (dd == 0) return {0, r0.norm()};
  const double s = -r0.dot(d) / dd;
  if (s <= 0) return {0, r0.norm()};
  if (s >= 1) return {1, r1.norm()};  // the endpoint itself, so sampled minima stay exact
  return {s, (r0 + s * d).norm()};
}

double Tally::mean_cpa() const { return count == 0 ? 0.0 : cpa_sum / count; }

EncounterDetector::EncounterDetector(EncounterParams params) : params_(std::move(params)) { validate(params_); }

bool EncounterDetector::add(const Report& r) {
  fleet::validate(r);
  Vessel& v = vessels_[r.name];
  if (!v.track.empty() && r.t <= v.track.back().t) return false;
  const bool after_gap = v.track.empty() || r.t - v.track.back().t > params_.max_gap;
  v.track.push_back(Sample{r.t, fleet::position(r), after_gap});
  v.group = r.group;

  for (const auto& [other_name, other] : vessels_) {
    if (other_name == r.name || other.track.empty()) continue;
    const bool first = r.name < other_name;
    const std::string& a = first ? r.name : other_name;
    const std::string& b = first ? other_name : r.name;
    const Vessel& va = first ? v : other;
    const Vessel& vb = first ? other : v;
    auto [it, created] = pairs_.try_emplace({a, b});
    if (created) it->second.done = std::max(va.track.front().t, vb.track.front().t);
    advance(a, va, b, vb, it->second);
  }

  // Keep max_gap seconds of history plus the sample just before it, which brackets them.
  const double keep_from = r.t - params_.max_gap;
  while (v.track.size() >= 2 && v.track[1].t <= keep_from) v.track.pop_front();
  return true;
}

std::vector<Event> EncounterDetector::take_events() {
  std::vector<Event> out;
  out.swap(pending_);
  std::sort(out.begin(), out.end(), event_before);
  return out;
}

std::optional<std::pair<Vec2, Vec2>> EncounterDetector::piece(const Vessel& v, double t0, double t1) {
  // The caller cuts pieces at every report time, so no sample lies strictly inside (t0, t1).
  const auto next = std::upper_bound(v.track.begin(), v.track.end(), t0,
                                     [](double t, const Sample& s) { return t < s.t; });
  if (next == v.track.begin() || next == v.track.end()) return std::nullopt;  // before or after the track
  const Sample& k0 = *(next - 1);
  const Sample& k1 = *next;
  if (k1.after_gap || k1.t < t1) return std::nullopt;
  const auto at = [&](double t) -> Vec2 {
    if (t == k0.t) return k0.p;
    if (t == k1.t) return k1.p;
    return k0.p + (k1.p - k0.p) * ((t - k0.t) / (k1.t - k0.t));
  };
  return std::make_pair(at(t0), at(t1));
}

void EncounterDetector::advance(const std::string& a, const Vessel& va, const std::string& b, const Vessel& vb,
                                Pair& pair) {
  const double horizon = std::min(va.track.back().t, vb.track.back().t);
  if (horizon <= pair.done) return;
  if (ignored_pair(params_, va.group, vb.group)) {
    pair = Pair{horizon, Phase::fresh, 0, {}};
    return;
  }
  std::vector<double> cuts;
  for (const auto* track : {&va.track, &vb.track}) {
    for (const Sample& s : *track) {
      if (s.t > pair.done && s.t <= horizon) cuts.push_back(s.t);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());

  double t0 = pair.done;
  for (double t1 : cuts) {
    const auto pa = piece(va, t0, t1);
    const auto pb = piece(vb, t0, t1);
    if (pa && pb) {
      walk_piece(a, b, pair, t0, t1, *pa, *pb);
    } else {
      pair.phase = Phase::fresh;  // a hole: a pass in progress is dropped, its CPA is unknown
    }
    t0 = t1;
  }
  pair.done = horizon;
}

void EncounterDetector::walk_piece(const std::string& a, const std::string& b, Pair& pair, double t0, double t1,
                                   const std::pair<Vec2, Vec2>& pa, const std::pair<Vec2, Vec2>& pb) {
  const Vec2 r0 = pb.first - pa.first;
  const Vec2 r1 = pb.second - pa.second;
  const Vec2 mid0 = (pa.first + pb.first) / 2;
  const Vec2 mid1 = (pa.second + pb.second) / 2;
  const Approach ap = closest_approach(r0, r1);
  const double range0 = r0.norm();

  if (pair.phase == Phase::fresh) {
    if (range0 - ap.range > kFirstSightFall) {
      pair.phase = Phase::closing;
      pair.low = Low{range0, t0, mid0};
    } else {
      pair.phase = Phase::opening;
      pair.peak = range0;
    }
  }
  if (ap.s > 0) {  // the range falls from t0 to the closest point
    const Low at = ap.s == 1 ? Low{ap.range, t1, mid1}
                             : Low{ap.range, t0 + ap.s * (t1 - t0), mid0 + ap.s * (mid1 - mid0)};
    fall(pair, at);
  }
  if (ap.s < 1 && r1 != r0) rise(a, b, pair, r1.norm());  // and rises from there to t1
}

void EncounterDetector::fall(Pair& pair, const Low& at) {
  if (pair.phase == Phase::closing) {
    if (at.range < pair.low.range) pair.low = at;
  } else if (pair.peak - at.range > params_.swing_range) {
    // The range fell monotonically to `at` on this stretch, so it is the lowest since the peak.
    pair.phase = Phase::closing;
    pair.low = at;
  }
}

void EncounterDetector::rise(const std::string& a, const std::string& b, Pair& pair, double range) {
  if (pair.phase == Phase::closing) {
    if (range - pair.low.range > params_.swing_range) {
      pair.phase = Phase::opening;
      pair.peak = range;
      emit(a, b, pair.low);
    }
  } else {
    pair.peak = std::max(pair.peak, range);
  }
}

void add_to_totals(Totals& totals, const Event& e) {
  const auto count = [&](Tally& tally) {
    ++tally.count;
    tally.cpa_sum += e.cpa;
  };
  count(totals.events);
  switch (e.event_class) {
    case EventClass::encounter:
      count(totals.encounters);
      break;
    case EventClass::near_miss:
      count(totals.near_misses);
      break;
    case EventClass::collision:
      count(totals.collisions);
      if (!totals.worst_collision || std::tie(e.cpa, e.t_cpa, e.a, e.b) < std::tie(totals.worst_collision->cpa,
                                                                                   totals.worst_collision->t_cpa,
                                                                                   totals.worst_collision->a,
                                                                                   totals.worst_collision->b)) {
        totals.worst_collision = e;
      }
      break;
  }
}

void EncounterDetector::emit(const std::string& a, const std::string& b, const Low& low) {
  if (low.range > params_.encounter_range) return;
  const Event e{a, b, low.range, low.t, classify(params_, low.range), low.mid.x(), low.mid.y()};
  add_to_totals(totals_, e);
  pending_.push_back(e);
}

void EncounterDetector::restore(const Event& e) { add_to_totals(totals_, e); }

}  // namespace forehand::encounter
