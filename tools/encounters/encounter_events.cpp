#include "tools/encounters/encounter_events.hpp"

#include <fhmsg/encounter_t.hpp>
#include <fhmsg/node_report_t.hpp>

#include <algorithm>
#include <stdexcept>
#include <tuple>

#include "clock/clock.hpp"
#include "shoreside/fleet_report.hpp"
#include "log/log_reader.hpp"

namespace forehand::tools::encounters {

namespace {
// Event times as the log carries them (microseconds), so logged and recomputed times are equal.
double seconds(int64_t utime) { return static_cast<double>(utime) * 1e-6; }
}  // namespace

std::vector<EventRow> EventCollector::events() const {
  std::vector<EventRow> out;
  for (const auto& r : rows_)
    if (ownship_.empty() || r.a == ownship_ || r.b == ownship_) out.push_back(r);
  // The app publishes each iteration's events sorted, the detector each report's: one order
  // for both, so a logged and a recomputed list compare line by line.
  std::stable_sort(out.begin(), out.end(),
                   [](const EventRow& l, const EventRow& r) { return std::tie(l.t, l.a, l.b) < std::tie(r.t, r.a, r.b); });
  return out;
}

void EventCollector::keep(EventRow row) {
  vessels_.insert(row.a);
  vessels_.insert(row.b);
  rows_.push_back(std::move(row));
}

void LoggedEvents::add(const lcm::LogEvent& ev) {
  if (ev.channel == "NODE_REPORT") {
    fhmsg::node_report_t r;
    if (logs::decode_event(ev, r)) vessels_.insert(r.name);
    return;
  }
  if (ev.channel != "ENCOUNTER") return;
  fhmsg::encounter_t e;
  if (!logs::decode_event(ev, e)) {
    ++bad_;
    return;
  }
  keep({seconds(e.utime), e.a, e.b, e.cpa, e.event_class, e.x, e.y});
}

RecomputedEvents::RecomputedEvents(encounter::EncounterParams params) : detector_(std::move(params)) {}

void RecomputedEvents::add(const lcm::LogEvent& ev) {
  if (ev.channel != "NODE_REPORT") return;
  fhmsg::node_report_t r;
  if (!logs::decode_event(ev, r)) {
    ++bad_;
    return;
  }
  ++reports_;
  try {
    // Exactly what the collisions app does with a report from its bus.
    detector_.add(shoreside::to_fleet_report(r));
  } catch (const std::invalid_argument&) {
    ++bad_;
    return;
  }
  vessels_.insert(r.name);
  for (const auto& e : detector_.take_events()) {
    keep({seconds(clock::to_utime(e.t_cpa)), e.a, e.b, e.cpa, encounter::to_string(e.event_class), e.x, e.y});
  }
}

MoosRecomputedEvents::MoosRecomputedEvents(encounter::EncounterParams params, double round_period)
    : detector_(std::move(params)), period_us_(clock::to_utime(round_period)) {
  if (!(round_period > 0) || period_us_ <= 0) {
    throw std::invalid_argument("round_period must be > 0 s (the collisions app's 1 / rate), got " + std::to_string(round_period));
  }
}

void MoosRecomputedEvents::close_round() {
  if (round_ < 0) return;
  const int64_t now = round_ * period_us_;
  detector_.examine(seconds(now));
  for (const auto& e : detector_.take_events()) {
    keep({seconds(now), e.a, e.b, e.cpa, encounter::to_string(e.event_class), e.x, e.y});
  }
  round_ = -1;
}

void MoosRecomputedEvents::add(const lcm::LogEvent& ev) {
  if (ev.channel != "NODE_REPORT") return;
  fhmsg::node_report_t r;
  if (!logs::decode_event(ev, r)) {
    ++bad_;
    return;
  }
  const int64_t round = r.utime >= 0 ? r.utime / period_us_ + 1 : 0;
  if (round_ >= 0 && round != round_) close_round();
  try {
    detector_.add(shoreside::to_fleet_report(r));
  } catch (const std::invalid_argument&) {
    ++bad_;
    return;
  }
  ++reports_;
  vessels_.insert(r.name);
  round_ = round;
}

void MoosRecomputedEvents::finish() { close_round(); }

Figures tally(const std::vector<EventRow>& events) {
  Figures f;
  double enc_sum = 0, near_sum = 0, coll_sum = 0;
  for (const auto& e : events) {
    ++f.encounters;
    enc_sum += e.cpa_m;
    if (e.event_class == "near_miss" || e.event_class == "collision") {
      ++f.near_misses;
      near_sum += e.cpa_m;
    }
    if (e.event_class == "collision") {
      ++f.collisions;
      coll_sum += e.cpa_m;
      f.collision_worst_m = f.collision_worst_m ? std::min(*f.collision_worst_m, e.cpa_m) : e.cpa_m;
    }
  }
  f.encounter_avg_m = f.encounters ? enc_sum / f.encounters : 0.0;
  f.near_miss_avg_m = f.near_misses ? near_sum / f.near_misses : 0.0;
  f.collision_avg_m = f.collisions ? coll_sum / f.collisions : 0.0;
  return f;
}

}  // namespace forehand::tools::encounters
