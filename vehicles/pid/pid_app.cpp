#include "vehicles/pid/pid_app.hpp"

#include <fhmsg/actuation_t.hpp>
#include <fhmsg/desired_t.hpp>
#include <fhmsg/nav_t.hpp>

#include <sstream>

#include "clock/clock.hpp"
#include "mission/yaml_fields.hpp"

namespace forehand::vehicles {

namespace {
PidConfig read_config(const mission::Mission& m, const mission::VesselSpec& v) {
  return mission::read_checked_block(
      v.pid, m.file, v.path + ".pid", PidConfig{}, [](const PidConfig& c) { marine::validate(c.params); },
      "see forehand-pid --example");
}
}  // namespace

PidApp::PidApp(const mission::VesselSpec& vessel, PidConfig config)
    : App(vessel.name), config_(config), pid_(config.params) {}

void PidApp::on_attach(app::Bus& bus) {
  bus.subscribe<fhmsg::nav_t>("NAV", [this](const fhmsg::nav_t& m) { pid_.set_nav(m.heading, m.speed, this->bus().now()); });
  bus.subscribe<fhmsg::desired_t>("DESIRED", [this](const fhmsg::desired_t& m) {
    helm_allstop_ = m.allstop;
    desired_heading_ = m.heading;
    desired_speed_ = m.allstop ? 0.0 : m.speed;
    pid_.set_desired(desired_heading_, desired_speed_, this->bus().now());
  });
}

void PidApp::iterate(double now) {
  last_ = pid_.update(now);
  if (last_.stale) ++stale_iterations_;
  fhmsg::actuation_t a;
  a.utime = clock::to_utime(now);
  a.rudder = last_.rudder;
  a.thrust = last_.thrust;
  bus().publish("ACTUATION", a);
}

void PidApp::report(app::Report& out) const {
  std::ostringstream os;
  os << "desired: heading=" << desired_heading_ << " speed=" << desired_speed_ << (helm_allstop_ ? " (helm all-stop)" : "");
  out.lines.push_back(os.str());
  std::ostringstream os2;
  os2 << "output: rudder=" << last_.rudder << " thrust=" << last_.thrust;
  out.lines.push_back(os2.str());
  if (!last_.ready) out.warnings.push_back("waiting for DESIRED and NAV");
  if (last_.stale) out.warnings.push_back("stale DESIRED or NAV: all-stop");
}

const app::AppInfo& PidApp::info() {
  static const app::AppInfo i{
      "pid",
      "pMarinePID",
      "heading and speed controller; all-stop on stale inputs",
      {{"NAV", "fhmsg.nav_t", "current heading and speed", "heading=181.5 speed=2"},
       {"DESIRED", "fhmsg.desired_t", "the helm's decision", "heading=90 speed=2 allstop=false"}},
      {{"ACTUATION", "fhmsg.actuation_t", "rudder and thrust every iteration", "rudder=-12.5 thrust=40"}},
      [](std::ostream& os) {
        os << "vessels:\n  - name: henry\n    pid:\n";
        mission::print_example(os, 6, PidConfig{});
      },
      [](const mission::Mission& m, const mission::VesselSpec& v) -> std::unique_ptr<app::App> {
        return std::make_unique<PidApp>(v, read_config(m, v));
      }};
  return i;
}

}  // namespace forehand::vehicles
