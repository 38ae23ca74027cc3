#include "encounter/moos_collision_detect.hpp"

#include <algorithm>
#include <cctype>
#include <set>

namespace forehand::encounter {

MoosCollisionDetect::MoosCollisionDetect(EncounterParams params) : params_(std::move(params)) { validate(params_); }

void MoosCollisionDetect::add(const Report& r) {
  fleet::validate(r);
  Vessel& v = vessels_[r.name];
  v.p = geom::Vec2(r.x, r.y);
  v.group = r.group;
  v.updated = true;
}

bool MoosCollisionDetect::ignored(const std::string& group_a, const std::string& group_b) const {
  const auto listed = [this](const std::string& group) {
    for (const auto& entry : params_.ignore_groups) {
      std::string lower = entry;
      std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (lower == group) return true;  // against the raw group: "Contacts" never matches
    }
    return false;
  };
  return listed(group_a) && listed(group_b);
}

void MoosCollisionDetect::examine(double now) {
  std::set<std::pair<std::string, std::string>> examined;
  for (const auto& [name, v] : vessels_) {
    if (!v.updated) continue;
    for (const auto& [other, unused] : vessels_) {
      if (other == name) continue;
      auto key = name < other ? std::make_pair(name, other) : std::make_pair(other, name);
      if (!examined.insert(key).second) continue;
      examine_pair(key.first, key.second, now);
    }
  }
  for (auto& [name, v] : vessels_) v.updated = false;
}

void MoosCollisionDetect::update(Pair& pair, double range, const geom::Vec2& mid) const {
  if (range > ignore_range()) {
    pair.have_range = false;
    pair.closing = false;
    pair.valid = false;
    pair.mid = geom::Vec2::Zero();
    return;
  }
  if (!pair.have_range) {
    pair.have_range = true;
    pair.range = range;
    pair.closing = false;
    pair.valid = false;
    return;
  }
  if (range == pair.range) return;
  if (range < pair.range) {
    if (!pair.closing && pair.running_max - range > params_.swing_range) pair.closing = true;
    pair.running_min = range;
  } else {
    if (pair.closing && range - pair.running_min > params_.swing_range) pair.closing = false;
    pair.running_max = range;
  }
  pair.range = range;
  pair.valid = true;
  pair.mid = mid;
}

void MoosCollisionDetect::examine_pair(const std::string& a, const std::string& b, double now) {
  const Vessel& va = vessels_.at(a);
  const Vessel& vb = vessels_.at(b);
  if (ignored(va.group, vb.group)) return;
  Pair& pair = pairs_[{a, b}];
  const bool was_valid = pair.valid, was_closing = pair.closing;
  update(pair, (vb.p - va.p).norm(), 0.5 * (va.p + vb.p));
  if (!(was_valid && pair.valid && was_closing && !pair.closing)) return;
  if (pair.running_min > params_.encounter_range) return;
  Event e;
  e.a = a;
  e.b = b;
  e.cpa = pair.running_min;
  e.t_cpa = now;
  e.event_class = classify(params_, e.cpa);
  e.x = pair.mid.x();
  e.y = pair.mid.y();
  add_to_totals(totals_, e);
  pending_.push_back(std::move(e));
}

void MoosCollisionDetect::restore(const Event& e) { add_to_totals(totals_, e); }

std::vector<Event> MoosCollisionDetect::take_events() {
  std::vector<Event> out;
  out.swap(pending_);
  return out;
}

}  // namespace forehand::encounter
