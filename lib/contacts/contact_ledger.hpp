#pragma once
// The helm's contact ledger and alerts (MOOS pBasicContactMgr, spec section 7, folded into the
// helm as in the issue): what each contact last reported, how old that is, where it is now by
// dead reckoning, and which alerts apply to it. Pure: the helm feeds reports and ownship states.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "cpa/cpa.hpp"

namespace forehand::contacts {

/// One contact's report as received (a relayed NODE_REPORT).
struct ContactReport {
  std::string name;
  std::string group;
  std::string type;
  double t = 0;  // mission seconds of the pose
  cpa::Track track;
};

/// Linear extrapolation with decay (MOOS LinearExtrapolator, spec 5.7): the contact keeps its
/// reported course; its speed holds for decay_start s after the report and then falls linearly to
/// 0 at decay_end, so an old report does not send the contact sailing on forever.
struct Decay {
  double start = 15;  // s
  double end = 30;    // s, >= start
};

/// The dead-reckoned position of `r` at `now` (s). A report from the future (clock skew up to
/// 0.1 s, or more) is not extrapolated backwards: the reported position is returned.
geom::Vec2 extrapolate(const ContactReport& r, double now, const Decay& decay);

/// A contact as the helm sees it at one instant.
struct ContactView {
  const ContactReport* report = nullptr;  // the last report (its position is "range_actual")
  double age = 0;                         // s since the report
  cpa::Track now;                         // dead-reckoned to now, reported heading and speed
};

struct LedgerParams {
  double contact_max_age = 60;  // s: a contact whose last report is older is dropped (V20 default)
  Decay decay;
};

class ContactLedger {
 public:
  explicit ContactLedger(LedgerParams p = {}) : p_(p) {}

  /// Records a report; an older report than the one held for that name is ignored (reports can
  /// arrive out of order through the fleet link). Returns true when it was recorded.
  bool update(const ContactReport& r);
  /// Drops the contacts older than contact_max_age at `now` and returns their names.
  std::vector<std::string> drop_stale(double now);

  /// The contact at `now`, nullopt when unknown (never reported or dropped).
  std::optional<ContactView> view(const std::string& name, double now) const;
  const std::map<std::string, ContactReport>& reports() const { return reports_; }
  const LedgerParams& params() const { return p_; }

 private:
  LedgerParams p_;
  std::map<std::string, ContactReport> reports_;
};

/// An alert (spec 7.2): fires for a contact inside alert_range, or inside cpa_range with a
/// predicted CPA (ownship holding course and speed) inside alert_range.
struct AlertSpec {
  std::string id;
  double alert_range = 0;                // m, > 0
  double cpa_range = 0;                  // m, >= alert_range
  std::vector<std::string> match_groups;  // empty = every group
  std::vector<std::string> ignore_groups;
};

/// The contact passes the alert's group filters.
bool passes_filters(const AlertSpec& a, const ContactReport& r);

/// Spec 7.3 checkAlertApplies for a contact known to the ledger (so not older than
/// contact_max_age): the filters, then range to the last reported position <= cpa_range and
/// (that range <= alert_range or the CPA from the dead-reckoned position within 36000 s <= alert_range).
bool alert_applies(const AlertSpec& a, const cpa::Track& own, const ContactView& c);

/// Alerted (contact, alert id) pairs, with flags raised only on transitions (spec 7.3).
class AlertTracker {
 public:
  using Key = std::pair<std::string, std::string>;  // (contact, alert id)

  struct Transitions {
    std::vector<Key> on;   // newly applying: spawn
    std::vector<Key> off;  // no longer applying
  };

  /// Evaluates every alert against every contact of the ledger at `now`.
  Transitions update(const std::vector<AlertSpec>& alerts, const cpa::Track& own, const ContactLedger& ledger,
                     double now);
  /// The behavior for this pair is done (CONTACT_RESOLVED): the alert may fire again.
  void resolve(const Key& k) { alerted_.erase(k); }
  bool alerted(const Key& k) const { return alerted_.count(k) > 0; }
  size_t count() const { return alerted_.size(); }

 private:
  std::set<Key> alerted_;
};

}  // namespace forehand::contacts
