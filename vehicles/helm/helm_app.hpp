#pragma once
// forehand-helm (pHelmIvP): behavior-based multi-objective helm. Each iteration every behavior
// whose mode matches returns an objective over course x speed with its priority weight; the
// helm takes the exact argmax of the weighted sum and publishes it on DESIRED.
// Modes follow the MOOS convention: INACTIVE until DEPLOY, then ACTIVE:SURVEYING,
// ACTIVE:RETURNING (RETURN) or ACTIVE:STATION-KEEPING (STATION); ALLSTOP parks the helm.

#include <fhmsg/command_t.hpp>
#include <fhmsg/density_sweep_t.hpp>
#include <fhmsg/density_t.hpp>
#include <fhmsg/node_report_t.hpp>

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "app/app.hpp"
#include "contacts/contact_ledger.hpp"
#include "vehicles/helm/behaviors/avd_colregs.hpp"
#include "vehicles/helm/behavior_updates.hpp"
#include "vehicles/helm/behaviors/behavior.hpp"
#include "vehicles/helm/helm_config.hpp"

namespace forehand::vehicles {

class HelmApp : public app::App {
 public:
  HelmApp(const mission::Mission& m, const mission::VesselSpec& vessel, HelmConfig config,
          std::vector<std::unique_ptr<Behavior>> behaviors, std::vector<AvdColregsConfig> templates = {});
  static const app::AppInfo& info();

  void iterate(double now) override;
  double rate_hz() const override { return config_.rate; }
  std::string kind() const override { return "helm"; }
  void report(app::Report& out) const override;

  /// Applies a command verb (DEPLOY, RETURN, STATION, ALLSTOP); false when the verb is unknown.
  bool apply(const std::string& verb);
  /// The mission entries its behaviors were built from: what POKE updates (none: POKE is refused).
  void set_behavior_entries(BehaviorEntries entries) { entries_ = std::move(entries); }
  /// A POKE's updates ("helm.behaviors.NAME.KEY=VALUE"), all or none; the detail says what
  /// changed or why nothing did.
  BehaviorUpdate poke(const std::vector<std::string>& args);
  std::string mode() const;
  bool driving() const { return drive_; }
  const contacts::ContactLedger& contacts() const { return ledger_; }
  /// Names of the behaviors that exist now, fixed and spawned, in iteration order.
  std::vector<std::string> behavior_names() const;

 protected:
  void on_attach(app::Bus& bus) override;

 private:
  void on_command(const fhmsg::command_t& c);
  void on_node_report(const fhmsg::node_report_t& r);
  void track_contacts(double now);
  void retire_completed();
  void publish_desired(double now, double heading, double speed, bool allstop);
  void publish_state(double now);
  void publish_visuals(double now);
  void publish_visual(double now, const std::string& source, const Visual& v);
  /// HELM_GOAL when the goal changed, else at most every kGoalPeriod: a late or restarted
  /// subscriber has it within a period. Without behaviors_ran the last goal is only repeated.
  void publish_goal(double now, bool behaviors_ran);
  static bool mode_matches(const std::string& mode, const std::string& condition);

  std::string mission_id_;
  HelmConfig config_;
  ivp::Domain domain_;
  std::vector<std::unique_ptr<Behavior>> behaviors_;
  std::vector<bool> was_running_;
  std::vector<AvdColregsConfig> templates_;
  BehaviorEntries entries_;
  int64_t pokes_ = 0, pokes_refused_ = 0;
  std::string last_poke_;  // its detail, for the appcast
  std::vector<contacts::AlertSpec> alerts_;  // one per template, same order
  contacts::ContactLedger ledger_;
  contacts::AlertTracker alert_tracker_;
  int64_t spawned_ = 0, retired_ = 0;
  geom::Vec2 home_;

  bool drive_ = false;        // DRIVE vs PARK
  bool deployed_ = false;
  bool returning_ = false;
  bool station_ = false;
  bool nav_ok_ = false;
  double start_time_ = -1;
  HelmContext ctx_;
  std::optional<fhmsg::density_t> density_;  // the latest DENSITY for this vessel
  std::optional<fhmsg::density_sweep_t> density_sweep_;  // the latest DENSITY_SWEEP for this vessel
  std::string allstop_ = "clear";
  int empty_iterations_ = 0;
  std::vector<std::string> active_;
  struct GoalState {
    bool active = false;
    std::string source;
    geom::Vec2 point{0, 0};
    bool operator==(const GoalState& o) const {
      return active == o.active && source == o.source && point.x() == o.point.x() && point.y() == o.point.y();
    }
  };
  static constexpr double kGoalPeriod = 1.0;  // mission seconds between repeats of an unchanged goal
  GoalState goal_;
  double goal_time_ = -1;  // when HELM_GOAL last went out; -1 never
  std::vector<std::string> relaxed_;  // constraints the last decision dropped (ivp::Decision::relaxed)
  double desired_heading_ = 0, desired_speed_ = 0;
  std::map<std::pair<std::string, std::string>, Visual> posted_visuals_;  // by behavior, label
  int64_t commands_ = 0;
};

}  // namespace forehand::vehicles
