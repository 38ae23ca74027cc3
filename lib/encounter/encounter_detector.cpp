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

// F's margin over encounter_range + swing_range: the ranges the proof in the header compares
// are rounded interpolations; a metre covers their error at any sensible coordinate.
constexpr double kKeepMargin = 1;  // m
// A track box spanning more cells than this (a vessel that jumped kilometres within max_gap) is
// checked against every report instead of being filed in the grid.
constexpr double kMaxCellsPerBox = 64;

// Distance between two axis-aligned boxes (0 when they overlap).
template <class Box>
double box_gap(const Box& a, const Box& b) {
  const double gx = std::max({0.0, a.xmin - b.xmax, b.xmin - a.xmax});
  const double gy = std::max({0.0, a.ymin - b.ymax, b.ymin - a.ymax});
  return std::hypot(gx, gy);
}

template <class Box, class Track>
Box box_of(const Track& track) {
  Box b{track.front().p.x(), track.front().p.y(), track.front().p.x(), track.front().p.y()};
  for (const auto& s : track) {
    b.xmin = std::min(b.xmin, s.p.x());
    b.ymin = std::min(b.ymin, s.p.y());
    b.xmax = std::max(b.xmax, s.p.x());
    b.ymax = std::max(b.ymax, s.p.y());
  }
  return b;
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

EncounterDetector::EncounterDetector(EncounterParams params, PairSearch search)
    : params_(std::move(params)), search_(search), keep_range_(0), grid_(1) {
  validate(params_);
  keep_range_ = params_.encounter_range + params_.swing_range + kKeepMargin;
  grid_ = geom::UniformGrid(2 * keep_range_);  // a box of max_gap's motion spans a cell or few
}

bool EncounterDetector::add(const Report& r) {
  fleet::validate(r);
  const auto [it, created] = vessels_.try_emplace(r.name);
  Vessel& v = it->second;
  if (created) {
    v.id = by_id_.size();
    by_id_.push_back(&*it);
  }
  if (!v.track.empty() && r.t <= v.track.back().t) return false;
  const std::optional<double> previous_latest =
      v.track.empty() ? std::nullopt : std::optional<double>(v.track.back().t);
  const bool after_gap = v.track.empty() || r.t - v.track.back().t > params_.max_gap;
  v.track.push_back(Sample{r.t, fleet::position(r), after_gap});
  v.group = r.group;

  if (search_ == PairSearch::all_pairs) {
    advance_all_pairs(r.name, v);
  } else {
    advance_near_pairs(r.name, v, previous_latest);
  }

  // Keep max_gap seconds of history plus the sample just before it, which brackets them.
  const double keep_from = r.t - params_.max_gap;
  while (v.track.size() >= 2 && v.track[1].t <= keep_from) v.track.pop_front();
  if (search_ == PairSearch::grid) refile(v);
  return true;
}

void EncounterDetector::advance_pair(const std::string& name, const Vessel& v, const std::string& other_name,
                                     const Vessel& other, std::optional<double> start) {
  const bool first = name < other_name;
  const std::string& a = first ? name : other_name;
  const std::string& b = first ? other_name : name;
  const Vessel& va = first ? v : other;
  const Vessel& vb = first ? other : v;
  auto [it, created] = pairs_.try_emplace({a, b});
  if (created) it->second.done = start ? *start : std::max(va.track.front().t, vb.track.front().t);
  advance(a, va, b, vb, it->second);
}

void EncounterDetector::advance_all_pairs(const std::string& name, Vessel& v) {
  for (const auto& [other_name, other] : vessels_) {
    if (other_name == name || other.track.empty()) continue;
    advance_pair(name, v, other_name, other, std::nullopt);
  }
}

void EncounterDetector::advance_near_pairs(const std::string& name, Vessel& v, std::optional<double> previous_latest) {
  const Box box = box_of<Box>(v.track);
  std::vector<size_t> ids = near_vessels(v, box);
  ids.insert(ids.end(), v.kept.begin(), v.kept.end());
  std::sort(ids.begin(), ids.end(), [&](size_t l, size_t r) { return by_id_[l]->first < by_id_[r]->first; });
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  for (const size_t id : ids) {
    auto& [other_name, other] = *by_id_[id];
    // A pair taken up (again) starts where all_pairs has got to (t_s in the header); a vessel's
    // very first report makes its pairs as all_pairs does.
    const std::optional<double> start =
        previous_latest ? std::optional<double>(std::min(*previous_latest, other.track.back().t)) : std::nullopt;
    advance_pair(name, v, other_name, other, start);
    if (box_gap(box, other.box) > keep_range_) {
      pairs_.erase(name < other_name ? std::make_pair(name, other_name) : std::make_pair(other_name, name));
      v.kept.erase(id);
      other.kept.erase(v.id);
    } else {
      v.kept.insert(id);
      other.kept.insert(v.id);
    }
  }
}

std::vector<size_t> EncounterDetector::near_vessels(const Vessel& v, const Box& box) const {
  std::vector<size_t> out;
  const auto near = [&](size_t id) {
    const Vessel& other = by_id_[id]->second;
    if (id != v.id && !other.track.empty() && box_gap(box, other.box) <= keep_range_) out.push_back(id);
  };
  const double f = keep_range_;
  const auto cells = grid_.cells(box.xmin - f, box.ymin - f, box.xmax + f, box.ymax + f);
  if (cells.count() > static_cast<double>(by_id_.size())) {
    for (size_t id = 0; id < by_id_.size(); ++id) near(id);  // fewer vessels than cells to look in
    return out;
  }
  grid_.for_each(cells, near);
  for (const size_t id : oversized_) near(id);
  return out;  // may repeat an id filed under several cells; the caller removes repeats
}

void EncounterDetector::refile(Vessel& v) {
  v.box = box_of<Box>(v.track);
  const auto cells = grid_.cells(v.box.xmin, v.box.ymin, v.box.xmax, v.box.ymax);
  const bool oversized = cells.count() > kMaxCellsPerBox;
  if (v.filed && oversized == v.oversized && (oversized || cells == v.cells)) return;
  if (v.filed && v.oversized) oversized_.erase(v.id);
  if (v.filed && !v.oversized) grid_.erase(v.id, v.cells);
  v.filed = true;
  v.oversized = oversized;
  v.cells = cells;
  if (oversized) {
    oversized_.insert(v.id);
  } else {
    grid_.insert(v.id, cells);
  }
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
