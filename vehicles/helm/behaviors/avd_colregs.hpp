#pragma once
// BHV_AvdColregs as a spawned helm behavior: one instance per contact, made from a template in the
// mission when the contact's alert fires (spec 3.7, 5.8, 7.3) and removed when it completes. The
// COLREGS logic (modes, objectives, relevance, completion) is lib/colregs; this wrapper feeds it
// ownship and the dead-reckoned contact each iteration and turns its outcome into the helm's terms:
// an objective with priority relevance x pwt, nothing, completion, or an error that stops the vessel.

#include "colregs/avd_colregs.hpp"
#include "contacts/contact_ledger.hpp"
#include "vehicles/helm/behaviors/behavior.hpp"

namespace forehand::vehicles {

/// The template: `name` is the prefix of every spawned instance (MOOS "avdcol_" + contact).
struct AvdColregsConfig {
  BehaviorCommon common;
  colregs::ColregsParams params;
  std::string pwt_grade = "linear";
  double alert_range = -1;   // m; -1 = pwt_outer_dist (the V19 alert request)
  double cpa_range = -1;     // m; -1 = completed_dist
  std::string match_group;   // comma-separated: only contacts of these groups (empty = all)
  std::string ignore_group;  // comma-separated: never contacts of these groups

  /// The alert this template asks the contact tracker for (spec 5.8).
  contacts::AlertSpec alert() const;
  /// Copies pwt and pwt_grade into params and validates. Throws std::invalid_argument naming the
  /// field (e.g. "pwt_inner_dist must be <= pwt_outer_dist").
  void finish();
};

template <class V>
void visit(V& v, AvdColregsConfig& c) {
  using mission::Limits;
  visit(v, c.common);
  auto& p = c.params;
  v("pwt_outer_dist", p.pwt_outer_dist, "relevance 0 at or beyond this range, metres", Limits::at_least(0));
  v("pwt_inner_dist", p.pwt_inner_dist, "relevance 1 at or within this range, metres", Limits::at_least(0));
  v("pwt_grade", c.pwt_grade, "how relevance grows from pwt_outer_dist to pwt_inner_dist",
    mission::Choices{{"linear", "quadratic", "quasi"}});
  v("min_util_cpa_dist", p.min_util_cpa_dist, "a CPA below this has utility 0, metres", Limits::at_least(0));
  v("max_util_cpa_dist", p.max_util_cpa_dist, "a CPA above this has utility 100, metres", Limits::above(0));
  v("completed_dist", p.completed_dist, "done when the range reaches 1.1 x this, metres", Limits::above(0));
  v("giveway_bow_dist", p.giveway_bow_dist, "give-way keeps crossing ahead beyond this bow distance, metres (-1 off)",
    Limits::at_least(-1));
  v("turn_radius", p.turn_radius, "ownship's hard-turn radius for the give-way turn gap, metres", Limits::at_least(0));
  v("time_on_leg", p.time_on_leg, "CPA horizon of the head-on and overtaking objectives, seconds", Limits::above(0));
  v("inextremis_range", p.inextremis_range,
    "the stand-on vessel may act within this range of a contact still on a collision course, metres "
    "(-1: halfway between max_util_cpa_dist and pwt_outer_dist)",
    Limits::at_least(-1));
  v("port_turn_tolerance", p.port_turn_tolerance,
    "degrees to port of the encounter's reference course that do not count as a port alteration",
    Limits::between(0, 45));
  v("max_alteration", p.max_alteration,
    "no course that takes the total turn since the encounter's reference course beyond this either way, "
    "degrees (360, the default: off; 180: no round turns, but a late give-way loses options)",
    Limits::between(90, 360));
  v("alert_range", c.alert_range, "spawn when a contact comes this close, metres (-1: pwt_outer_dist)",
    Limits::at_least(-1));
  v("cpa_range", c.cpa_range, "... or this close with a CPA inside alert_range, metres (-1: completed_dist)",
    Limits::at_least(-1));
  v("match_group", c.match_group, "only contacts of these groups, comma-separated (empty: all)");
  v("ignore_group", c.ignore_group, "never contacts of these groups, comma-separated");
}

class AvdColregsBehavior : public Behavior {
 public:
  /// An instance for `contact`, named template name + contact. The config must be finish()ed.
  AvdColregsBehavior(const AvdColregsConfig& config, std::string contact);

  std::optional<ivp::Function> run(const HelmContext& ctx) override;
  bool just_completed() override;
  double priority() const override { return last_.pwt; }
  std::vector<ivp::Constraint> take_constraints() override { return std::move(last_.constraints); }
  void status(std::vector<std::string>& lines) const override;
  /// While it has a mode: a vector from ownship to the contact it avoids ("target").
  std::vector<Visual> visuals() const override;

  bool retired() const override { return completed_; }
  const std::string& contact() const { return contact_; }
  bool completed() const { return completed_; }
  const colregs::StepResult& last() const { return last_; }

 private:
  std::string contact_;
  colregs::AvdColregs avd_;
  colregs::StepResult last_;
  bool completed_ = false;
  bool completed_now_ = false;
  std::string why_;
  geom::Vec2 own_{0, 0}, target_{0, 0};
};

}  // namespace forehand::vehicles
