#pragma once
// forehand-sim (uSimMarine + pNodeReporter): integrates the vessel's kinematics from ACTUATION
// and publishes NAV every iteration and NODE_REPORT_LOCAL at report_rate.

#include <fhmsg/actuation_t.hpp>
#include <fhmsg/command_t.hpp>
#include <fhmsg/helm_state_t.hpp>

#include "app/app.hpp"
#include "vehicles/sim/sim_config.hpp"

namespace forehand::vehicles {

class SimApp : public app::App {
 public:
  /// `mission_id`: RESET commands of this mission only (empty: none is answered).
  SimApp(const mission::VesselSpec& vessel, SimConfig config, std::string mission_id = "");
  static const app::AppInfo& info();

  void iterate(double now) override;
  double rate_hz() const override { return config_.rate; }
  std::string kind() const override { return "sim"; }
  void report(app::Report& out) const override;

  const marine::SimState& state() const { return state_; }

 protected:
  void on_attach(app::Bus& bus) override;

 private:
  void publish_node_report(double now);
  void on_command(const fhmsg::command_t& c);

  mission::VesselSpec vessel_;
  std::string mission_id_;
  int64_t resets_ = 0;
  SimConfig config_;
  marine::SimState state_;
  marine::Actuation act_;
  double last_time_ = -1;
  double next_report_ = 0;
  int32_t report_index_ = 0;
  std::string helm_mode_ = "NOHELM-EVER";
  std::string helm_allstop_ = "clear";
  int64_t actuations_ = 0;
};

}  // namespace forehand::vehicles
