#pragma once
// forehand-density (pTrafficDensity): for every candidate speed, simulates ownship going
// straight to its goal and every known contact dead-reckoned, and publishes the predicted peak
// number of contacts within range_limit, the utilities, the closest approach and who gives it
// on DENSITY at its rate.
//
// Inputs: NAV (ownship), NODE_REPORT (other vessels, relayed by shoreside comms; its own name
// is skipped), HELM_GOAL from the helm: the point it is taking the vessel to (the running
// waypoint's next point; the thesis app took the VIEW_POINT meant for the viewer), repeated every
// second, so a density app that starts late or restarts has it within a second. An inactive
// HELM_GOAL clears it. Without NAV or a goal nothing is published, and the report says why.
//
// With sweep_period > 0 it also sweeps the whole course x speed domain (density::sweep) every
// sweep_period seconds (at the first iteration at least that long after the last) and publishes
// it on DENSITY_SWEEP; a sweep needs NAV but no goal.

#include <fhmsg/density_sweep_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <fhmsg/helm_goal_t.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/app.hpp"
#include "density/counter.hpp"
#include "density/sweep.hpp"
#include "vehicles/density/density_config.hpp"

namespace forehand::vehicles {

class DensityApp : public app::App {
 public:
  DensityApp(const mission::VesselSpec& vessel, DensityConfig config);
  static const app::AppInfo& info();

  void iterate(double now) override;
  double rate_hz() const override { return config_.rate; }
  std::string kind() const override { return "density"; }
  void report(app::Report& out) const override;

  /// The last table computed (empty before the first).
  const std::vector<density::SpeedCount>& last() const { return last_; }
  size_t contacts() const { return contacts_.size(); }
  /// The last sweep (nullopt before the first, or with the sweep off) and its domain.
  const std::optional<density::Sweep>& last_sweep() const { return sweep_; }
  const ivp::Domain& sweep_domain() const { return sweep_domain_; }
  bool sweep_on() const { return config_.sweep_period > 0; }

  /// MOOS-style strings of a table: "0.1:0,0.2:1,..." (peaks) and "0.1:100,0.2:80,..." (utilities).
  static std::string density_count_string(const std::vector<density::SpeedCount>& t);
  static std::string density_util_string(const std::vector<density::SpeedCount>& t);
  /// The DENSITY_SWEEP message of a sweep over `d` from `own` at mission time `now`.
  static fhmsg::density_sweep_t sweep_message(const std::string& vessel, double now, const geom::Vec2& own,
                                              const ivp::Domain& d, const density::SweepParams& p,
                                              const density::Sweep& s, int num_contacts);

 protected:
  void on_attach(app::Bus& bus) override;

 private:
  struct Contact {
    fhmsg::node_report_t report;
    double heard = 0;  // mission time of the report, s
  };
  void on_node_report(const fhmsg::node_report_t& r);
  void on_goal(const fhmsg::helm_goal_t& g);
  void publish_sweep(double now, const std::vector<density::ContactState>& states);

  DensityConfig config_;
  density::DensityCounter counter_;
  bool nav_ok_ = false;
  geom::Vec2 own_{0, 0};
  double own_heading_ = 0, own_speed_ = 0;
  std::optional<geom::Vec2> goal_;
  std::string goal_source_;
  std::map<std::string, Contact> contacts_;
  std::vector<std::string> names_;  // contact names of the last table, by index
  std::vector<density::SpeedCount> last_;
  double last_time_ = -1;
  int64_t published_ = 0;
  int64_t expired_ = 0;
  std::string idle_reason_ = "not iterated yet";
  ivp::Domain sweep_domain_;
  density::SweepParams sweep_params_;
  std::optional<density::Sweep> sweep_;
  double iter_time_ = -1;   // mission time of the last iteration
  double sweep_time_ = -1;  // mission time of the last sweep
  int64_t sweeps_published_ = 0;
};

}  // namespace forehand::vehicles
