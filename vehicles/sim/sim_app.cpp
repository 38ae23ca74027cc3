#include "vehicles/sim/sim_app.hpp"

#include <fhmsg/command_ack_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <fhmsg/node_report_t.hpp>

#include <iostream>
#include <sstream>

#include "clock/clock.hpp"
#include "marine/sim_reset.hpp"
#include "vehicles/command_ack.hpp"
#include "vehicles/helm/shown_mode.hpp"
#include "mission/yaml_fields.hpp"

namespace forehand::vehicles {

namespace {
std::string fixed(double v, int decimals) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(decimals);
  os << v;
  return os.str();
}

SimConfig read_config(const mission::Mission& m, const mission::VesselSpec& v) {
  return mission::read_checked_block(
      v.sim, m.file, v.path + ".sim", SimConfig{},
      [](SimConfig& c) {
        for (const auto& p : c.thrust_map) c.model.thrust_map.emplace_back(p.x(), p.y());
        marine::validate(c.model);
      },
      "see forehand-sim --example");
}
}  // namespace

SimApp::SimApp(const mission::VesselSpec& vessel, SimConfig config, std::string mission_id)
    : App(vessel.name), vessel_(vessel), mission_id_(std::move(mission_id)), config_(std::move(config)) {
  state_.x = vessel.start.x;
  state_.y = vessel.start.y;
  state_.heading = vessel.start.heading;
  state_.speed = vessel.start.speed;
}

void SimApp::on_attach(app::Bus& bus) {
  bus.subscribe<fhmsg::actuation_t>("ACTUATION", [this](const fhmsg::actuation_t& m) {
    act_.rudder = m.rudder;
    act_.thrust = m.thrust;
    ++actuations_;
  });
  bus.subscribe<fhmsg::helm_state_t>("HELM_STATE", [this](const fhmsg::helm_state_t& m) {
    helm_mode_ = shown_mode(m.state, m.mode);
    helm_allstop_ = m.allstop;
  });
  bus.subscribe<fhmsg::command_t>("COMMAND", [this](const fhmsg::command_t& c) { on_command(c); });
}

void SimApp::on_command(const fhmsg::command_t& c) {
  // RESET (uSimMarine's USM_RESET) is the sim's; the helm answers every other verb.
  if (c.verb != "RESET" || mission_id_.empty() || c.mission_id != mission_id_) return;
  if (c.target != "all" && c.target != node()) return;
  fhmsg::command_ack_t ack = ack_of(c, node(), kind(), bus().now());
  try {
    const marine::SimState before = state_;
    state_ = marine::reset_state(state_, c.args);
    ack.accepted = true;
    ack.detail = "reset from " + marine::describe_pose(before) + " to " + marine::describe_pose(state_);
    ++resets_;
  } catch (const std::invalid_argument& e) {
    ack.accepted = false;
    ack.detail = e.what();
  }
  ack.mode = helm_mode_;
  bus().publish("COMMAND_ACK", ack);
}

void SimApp::iterate(double now) {
  if (last_time_ >= 0 && now > last_time_) state_ = marine::propagate(config_.model, state_, act_, now - last_time_);
  last_time_ = now;

  fhmsg::nav_t nav;
  nav.utime = clock::to_utime(now);
  nav.name = vessel_.name;
  nav.x = state_.x;
  nav.y = state_.y;
  nav.heading = state_.heading;
  nav.speed = state_.speed;
  nav.rudder = act_.rudder;
  nav.thrust = act_.thrust;
  bus().publish("NAV", nav);

  if (now + 1e-9 >= next_report_) {
    publish_node_report(now);
    next_report_ += 1.0 / config_.report_rate;
    if (next_report_ <= now) next_report_ = now + 1.0 / config_.report_rate;
  }
}

void SimApp::publish_node_report(double now) {
  fhmsg::node_report_t r;
  r.utime = clock::to_utime(now);
  r.name = vessel_.name;
  r.type = vessel_.type;
  r.group = vessel_.group;
  r.x = state_.x;
  r.y = state_.y;
  r.heading = state_.heading;
  r.speed = state_.speed;
  r.length = vessel_.length;
  r.mode = helm_mode_;
  r.allstop = helm_allstop_;
  r.index = report_index_++;
  bus().publish("NODE_REPORT_LOCAL", r);
}

void SimApp::report(app::Report& out) const {
  out.lines.push_back("pose: x=" + fixed(state_.x, 2) + " y=" + fixed(state_.y, 2) + " hdg=" + fixed(state_.heading, 1) +
                      " spd=" + fixed(state_.speed, 2));
  out.lines.push_back("actuation: rudder=" + fixed(act_.rudder, 1) + " thrust=" + fixed(act_.thrust, 1) +
                      " (" + std::to_string(actuations_) + " received)");
  out.lines.push_back("node reports: " + std::to_string(report_index_) + ", helm mode " + helm_mode_ +
                      (resets_ ? ", resets: " + std::to_string(resets_) : ""));
  if (actuations_ == 0 && last_time_ > 5) out.warnings.push_back("no ACTUATION received yet");
}

const app::AppInfo& SimApp::info() {
  static const app::AppInfo i{
      "sim",
      "uSimMarine + pNodeReporter",
      "vessel kinematics from rudder and thrust; publishes NAV and node reports",
      {{"ACTUATION", "fhmsg.actuation_t", "rudder and thrust from the controller", "rudder=12.5 thrust=40"},
       {"HELM_STATE", "fhmsg.helm_state_t", "helm mode for the node report", "state=DRIVE mode=ACTIVE:SURVEYING"},
       {"COMMAND", "fhmsg.command_t", "RESET (USM_RESET): put the vessel at a pose and speed", "target=henry verb=RESET args=[x=0,y=-20,heading=180,speed=0]"}},
      {{"NAV", "fhmsg.nav_t", "pose every iteration", "name=henry x=12.3 y=-40 heading=181.5 speed=2"},
       {"COMMAND_ACK", "fhmsg.command_ack_t", "acknowledgement of each RESET", "vessel=henry verb=RESET accepted=true app=sim"},
       {"NODE_REPORT_LOCAL", "fhmsg.node_report_t", "node report at report_rate",
        "name=henry type=kayak x=12.3 y=-40 heading=181.5 speed=2 mode=ACTIVE:SURVEYING"}},
      [](std::ostream& os) {
        os << "vessels:\n  - name: henry\n    port: 7601\n    start: {x: 0, y: -20, heading: 180, speed: 0}\n    sim:\n";
        mission::print_example(os, 6, SimConfig{});
      },
      [](const mission::Mission& m, const mission::VesselSpec& v) -> std::unique_ptr<app::App> {
        return std::make_unique<SimApp>(v, read_config(m, v), m.id);
      }};
  return i;
}

}  // namespace forehand::vehicles
