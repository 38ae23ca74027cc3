#pragma once
// forehand-pid (pMarinePID): turns DESIRED heading and speed into ACTUATION rudder and thrust,
// and stops the vessel when the helm or the navigation goes quiet.

#include "app/app.hpp"
#include "vehicles/pid/pid_config.hpp"

namespace forehand::vehicles {

class PidApp : public app::App {
 public:
  PidApp(const mission::VesselSpec& vessel, PidConfig config);
  static const app::AppInfo& info();

  void iterate(double now) override;
  double rate_hz() const override { return config_.rate; }
  std::string kind() const override { return "pid"; }
  void report(app::Report& out) const override;

 protected:
  void on_attach(app::Bus& bus) override;

 private:
  PidConfig config_;
  marine::MarinePid pid_;
  marine::MarinePid::Output last_;
  double desired_heading_ = 0, desired_speed_ = 0;
  bool helm_allstop_ = false;
  int64_t stale_iterations_ = 0;
};

}  // namespace forehand::vehicles
