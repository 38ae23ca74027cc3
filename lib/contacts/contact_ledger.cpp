#include "contacts/contact_ledger.hpp"

#include <algorithm>

namespace forehand::contacts {

namespace {

// MOOS uses 36000 s for the alert's CPA test: in effect "ever, on the current courses".
constexpr double kAlertCpaHorizon = 36000;

bool listed(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

geom::Vec2 extrapolate(const ContactReport& r, double now, const Decay& decay) {
  const double dt = now - r.t;
  if (!(dt > 0)) return r.track.pos;
  const double v = std::max(0.0, r.track.speed);
  double dist = 0;
  if (dt <= decay.start) {
    dist = v * dt;
  } else {
    const double span = decay.end - decay.start;
    const double in_decay = std::min(dt, decay.end) - decay.start;
    // Speed falls from v at decay.start to 0 at decay.end: integrate the linear ramp.
    const double decayed = span > 0 ? v * (in_decay - in_decay * in_decay / (2 * span)) : 0;
    dist = v * decay.start + decayed;
  }
  return r.track.pos + geom::heading_vector(r.track.heading) * dist;
}

bool ContactLedger::update(const ContactReport& r) {
  auto it = reports_.find(r.name);
  if (it != reports_.end() && r.t < it->second.t) return false;
  reports_[r.name] = r;
  return true;
}

std::vector<std::string> ContactLedger::drop_stale(double now) {
  std::vector<std::string> dropped;
  for (auto it = reports_.begin(); it != reports_.end();) {
    if (now - it->second.t > p_.contact_max_age) {
      dropped.push_back(it->first);
      it = reports_.erase(it);
    } else {
      ++it;
    }
  }
  return dropped;
}

std::optional<ContactView> ContactLedger::view(const std::string& name, double now) const {
  auto it = reports_.find(name);
  if (it == reports_.end()) return std::nullopt;
  ContactView v;
  v.report = &it->second;
  v.age = now - it->second.t;
  v.now = it->second.track;
  v.now.pos = extrapolate(it->second, now, p_.decay);
  return v;
}

bool passes_filters(const AlertSpec& a, const ContactReport& r) {
  if (!a.match_groups.empty() && !listed(a.match_groups, r.group)) return false;
  return !listed(a.ignore_groups, r.group);
}

bool alert_applies(const AlertSpec& a, const cpa::Track& own, const ContactView& c) {
  if (!passes_filters(a, *c.report)) return false;
  const double range_actual = (c.report->track.pos - own.pos).norm();
  if (range_actual > a.cpa_range) return false;
  if (range_actual <= a.alert_range) return true;
  return cpa::current_approach(own, c.now, kAlertCpaHorizon).distance <= a.alert_range;
}

AlertTracker::Transitions AlertTracker::update(const std::vector<AlertSpec>& alerts, const cpa::Track& own,
                                               const ContactLedger& ledger, double now) {
  Transitions out;
  for (const auto& [name, report] : ledger.reports()) {
    const auto view = ledger.view(name, now);
    for (const AlertSpec& a : alerts) {
      const Key k{name, a.id};
      const bool applies = alert_applies(a, own, *view);
      const bool was = alerted_.count(k) > 0;
      if (applies && !was) {
        alerted_.insert(k);
        out.on.push_back(k);
      } else if (!applies && was) {
        alerted_.erase(k);
        out.off.push_back(k);
      }
    }
  }
  // A pair whose contact left the ledger is no longer alerted.
  for (auto it = alerted_.begin(); it != alerted_.end();) {
    if (!ledger.reports().count(it->first)) {
      out.off.push_back(*it);
      it = alerted_.erase(it);
    } else {
      ++it;
    }
  }
  return out;
}

}  // namespace forehand::contacts
