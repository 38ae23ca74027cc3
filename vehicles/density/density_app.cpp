#include "vehicles/density/density_app.hpp"

#include <fhmsg/density_sweep_t.hpp>
#include <fhmsg/density_t.hpp>
#include <fhmsg/nav_t.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "clock/clock.hpp"
#include "ivp/domain_limits.hpp"
#include "mission/yaml_fields.hpp"
#include "vehicles/density/sweep_report.hpp"

namespace forehand::vehicles {

namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// Shortest text: "0.1", "1", "5" (MOOS doubleToStringX).
std::string trimmed(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

DensityConfig read_config(const mission::Mission& m, const mission::VesselSpec& v) {
  return mission::read_checked_block(
      v.density, m.file, v.path + ".density", DensityConfig{}, [](DensityConfig& c) {
        counter_params(c);
        sweep_params(c);
        sweep_domain(c);
      },
      "see forehand-density --example");
}

}  // namespace

density::CounterParams counter_params(const DensityConfig& c) {
  density::CounterParams p;
  p.method = density::method_from_string(c.method);
  p.range_limit = c.range_limit;
  p.step = c.step_size;
  p.max_speed = c.max_speed;
  p.speed_step = c.speed_step;
  p.utility = c.utility;
  density::validate(p);
  return p;
}

ivp::Domain sweep_domain(const DensityConfig& c) {
  const auto axis = [](const char* prefix, double lo, double hi, double step) {
    try {
      return ivp::Axis::from_step(prefix, lo, hi, step);
    } catch (const ivp::AxisError& e) {
      // Named by this app's own key, e.g. "sweep_course_step: step must divide high - low exactly".
      const std::string key = std::string(prefix) + (e.part == ivp::AxisError::Part::high ? "_max" : "_step");
      throw std::invalid_argument(key + ": " + e.detail);
    }
  };
  return ivp::domain_of(axis("sweep_course", c.sweep_course_min, c.sweep_course_max, c.sweep_course_step),
                        axis("sweep_speed", c.sweep_speed_min, c.sweep_speed_max, c.sweep_speed_step));
}

density::SweepParams sweep_params(const DensityConfig& c) {
  density::SweepParams p;
  p.range_limit = c.range_limit;
  p.distance = c.sweep_distance;
  p.max_time = c.sweep_max_time;
  p.utility = c.utility;
  try {
    density::validate(p);
  } catch (const density::SweepParamError& e) {
    // distance and max_time are this app's sweep_distance and sweep_max_time; range_limit is its own.
    throw std::invalid_argument((e.field == "range_limit" ? e.field : "sweep_" + e.field) + " " + e.detail);
  }
  return p;
}

DensityApp::DensityApp(const mission::VesselSpec& vessel, DensityConfig config)
    : App(vessel.name), config_(std::move(config)), counter_(counter_params(config_)),
      sweep_domain_(vehicles::sweep_domain(config_)), sweep_params_(vehicles::sweep_params(config_)) {}

void DensityApp::on_attach(app::Bus& bus) {
  bus.subscribe<fhmsg::nav_t>("NAV", [this](const fhmsg::nav_t& n) {
    own_ = {n.x, n.y};
    own_heading_ = n.heading;
    own_speed_ = n.speed;
    nav_ok_ = true;
  });
  bus.subscribe<fhmsg::node_report_t>("NODE_REPORT", [this](const fhmsg::node_report_t& r) { on_node_report(r); });
  bus.subscribe<fhmsg::helm_goal_t>("HELM_GOAL", [this](const fhmsg::helm_goal_t& g) { on_goal(g); });
}

void DensityApp::on_node_report(const fhmsg::node_report_t& r) {
  if (r.name == node() || r.name.empty()) return;
  if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.heading) || !std::isfinite(r.speed)) return;
  Contact& c = contacts_[r.name];
  c.report = r;
  c.heard = static_cast<double>(r.utime) * 1e-6;
}

void DensityApp::on_goal(const fhmsg::helm_goal_t& g) {
  if (!g.vessel.empty() && g.vessel != node()) return;
  if (g.active && std::isfinite(g.x) && std::isfinite(g.y)) {
    goal_ = geom::Vec2{g.x, g.y};
    goal_source_ = g.source;
  } else {
    goal_.reset();
  }
}

void DensityApp::iterate(double now) {
  iter_time_ = now;
  for (auto it = contacts_.begin(); it != contacts_.end();) {
    if (now - it->second.heard > config_.contact_max_age) {
      it = contacts_.erase(it);
      ++expired_;
    } else {
      ++it;
    }
  }
  if (!nav_ok_) {
    idle_reason_ = "no NAV yet";
    return;
  }
  // Each contact dead-reckoned from its report to now: the transit starts now for everyone.
  std::vector<density::ContactState> states;
  states.reserve(contacts_.size());
  std::vector<std::string> names;
  names.reserve(contacts_.size());
  for (const auto& [name, c] : contacts_) {
    const double dt = std::max(0.0, now - c.heard);
    const geom::Vec2 p = geom::Vec2{c.report.x, c.report.y} + geom::velocity(c.report.heading, c.report.speed) * dt;
    states.push_back({p, c.report.heading, std::max(0.0, c.report.speed)});
    names.push_back(name);
  }
  // 1e-9: a period that is a multiple of the iteration interval is not skipped by rounding.
  if (sweep_on() && (sweep_time_ < 0 || now - sweep_time_ >= config_.sweep_period - 1e-9)) publish_sweep(now, states);
  if (!goal_) {
    idle_reason_ = "no goal: no active HELM_GOAL from the helm";
    return;
  }
  idle_reason_.clear();
  names_ = std::move(names);
  last_ = counter_.count(own_, *goal_, states);
  last_time_ = now;

  fhmsg::density_t d;
  d.utime = clock::to_utime(now);
  d.vessel = node();
  d.method = config_.method;
  d.range_limit = config_.range_limit;
  d.own_x = own_.x();
  d.own_y = own_.y();
  d.goal_x = goal_->x();
  d.goal_y = goal_->y();
  d.num_speeds = static_cast<int32_t>(last_.size());
  for (const auto& s : last_) {
    d.speeds.push_back(s.speed);
    d.peak.push_back(s.peak);
    d.peak_time.push_back(s.peak_time);
    d.utility.push_back(s.utility);
    const bool any = s.closest >= 0;
    d.min_range.push_back(any ? s.min_range : -1.0);
    d.closest.push_back(any ? names_[static_cast<size_t>(s.closest)] : "");
  }
  d.num_contacts = static_cast<int32_t>(states.size());
  bus().publish("DENSITY", d);
  ++published_;
}

void DensityApp::publish_sweep(double now, const std::vector<density::ContactState>& states) {
  sweep_ = density::sweep(sweep_domain_, own_, states, sweep_params_);
  sweep_time_ = now;
  bus().publish("DENSITY_SWEEP", sweep_message(node(), now, own_, sweep_domain_, sweep_params_, *sweep_,
                                               static_cast<int>(states.size())));
  ++sweeps_published_;
}

fhmsg::density_sweep_t DensityApp::sweep_message(const std::string& vessel, double now, const geom::Vec2& own,
                                                 const ivp::Domain& d, const density::SweepParams& p,
                                                 const density::Sweep& s, int num_contacts) {
  fhmsg::density_sweep_t m;
  m.utime = clock::to_utime(now);
  m.vessel = vessel;
  m.range_limit = p.range_limit;
  m.distance = p.distance;
  m.max_time = p.max_time;
  m.own_x = own.x();
  m.own_y = own.y();
  m.course_min = d.course.low;
  m.course_step = d.course.delta();
  m.n_course = d.course.n;
  m.speed_min = d.speed.low;
  m.speed_step = d.speed.delta();
  m.n_speed = d.speed.n;
  m.num_cells = d.size();
  m.peak.reserve(static_cast<size_t>(m.num_cells));
  m.utility.reserve(static_cast<size_t>(m.num_cells));
  m.min_range.reserve(static_cast<size_t>(m.num_cells));
  for (int i = 0; i < d.course.n; ++i) {  // course-major, as documented in density_sweep_t.lcm
    for (int j = 0; j < d.speed.n; ++j) {
      m.peak.push_back(static_cast<int16_t>(std::min(s.peak(i, j), 32767)));
      m.utility.push_back(static_cast<float>(s.utility(i, j)));
      m.min_range.push_back(s.closest(i, j) >= 0 ? static_cast<float>(s.min_range(i, j)) : -1.0f);
    }
  }
  m.num_contacts = num_contacts;
  return m;
}

std::string DensityApp::density_count_string(const std::vector<density::SpeedCount>& t) {
  std::string out;
  for (const auto& s : t) out += (out.empty() ? "" : ",") + trimmed(s.speed) + ":" + std::to_string(s.peak);
  return out;
}

std::string DensityApp::density_util_string(const std::vector<density::SpeedCount>& t) {
  std::string out;
  for (const auto& s : t) out += (out.empty() ? "" : ",") + trimmed(s.speed) + ":" + trimmed(s.utility);
  return out;
}

void DensityApp::report(app::Report& out) const {
  auto& L = out.lines;
  L.push_back("method " + config_.method + ", range_limit " + trimmed(config_.range_limit) + " m" +
              (config_.method == "stepped" ? ", step " + trimmed(config_.step_size) + " s" : "") + ", " +
              std::to_string(counter_.speeds().size()) + " speeds " + trimmed(counter_.speeds().front()) + ".." +
              trimmed(counter_.speeds().back()) + " m/s, contacts expire after " + trimmed(config_.contact_max_age) + " s");
  L.push_back(nav_ok_ ? "ownship: x=" + fixed(own_.x(), 1) + " y=" + fixed(own_.y(), 1) + " hdg=" + fixed(own_heading_, 1) +
                            " spd=" + fixed(own_speed_, 2)
                      : "ownship: no NAV yet");
  L.push_back(goal_ ? "goal: x=" + fixed(goal_->x(), 1) + " y=" + fixed(goal_->y(), 1) + " (from " + goal_source_ +
                          ", " + fixed(nav_ok_ ? (*goal_ - own_).norm() : 0.0, 1) + " m away)"
                    : "goal: none");
  L.push_back("contacts: " + std::to_string(contacts_.size()) + " (" + std::to_string(expired_) + " expired so far)");
  if (!contacts_.empty()) {
    L.push_back("  name         x        y      hdg    spd   heard");
    for (const auto& [name, c] : contacts_) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "  %-10s %8.1f %8.1f %6.1f %6.2f %7.1f", name.c_str(), c.report.x, c.report.y,
                    c.report.heading, c.report.speed, c.heard);
      L.push_back(buf);
    }
  }
  if (sweep_on()) {
    SweepReportInput in{sweep_domain_, sweep_ ? &*sweep_ : nullptr, config_.sweep_period, sweep_params_.distance,
                        sweep_params_.max_time, sweep_time_, iter_time_, own_heading_, own_speed_, sweeps_published_};
    append_sweep_report(in, L);
  }
  if (!idle_reason_.empty()) {
    L.push_back("idle: " + idle_reason_);
    return;
  }
  L.push_back("last table at t=" + fixed(last_time_, 1) + ", " + std::to_string(published_) + " published");
  L.push_back("  speed  peak  closest      min range  utility");
  for (const auto& s : last_) {
    const bool any = s.closest >= 0;
    char buf[160];
    std::snprintf(buf, sizeof buf, "  %5.2f  %4d  %-10s  %9s  %7s", s.speed, s.peak,
                  any ? names_[static_cast<size_t>(s.closest)].c_str() : "-", any ? fixed(s.min_range, 1).c_str() : "-",
                  trimmed(s.utility).c_str());
    L.push_back(buf);
  }
  L.push_back("DENSITY_COUNT = \"" + density_count_string(last_) + "\"");
  L.push_back("DENSITY_UTIL = \"" + density_util_string(last_) + "\"");
}

const app::AppInfo& DensityApp::info() {
  static const app::AppInfo i{
      "density",
      "pTrafficDensity",
      "predicted peak traffic density per candidate speed on the straight run to the goal; publishes DENSITY",
      {{"NAV", "fhmsg.nav_t", "ownship pose", "x=-250 y=-75 heading=90 speed=2.3"},
       {"NODE_REPORT", "fhmsg.node_report_t", "other vessels relayed by shoreside comms (own name skipped)",
        "name=abe x=67 y=80 heading=180 speed=1.6"},
       {"HELM_GOAL", "fhmsg.helm_goal_t", "the helm's goal: where it is taking the vessel, every second",
        "vessel=nelson source=waypt_transit active=true x=420 y=-75"}},
      {{"DENSITY", "fhmsg.density_t", "per speed: peak, utility, min range, closest contact, at rate",
        "method=exact range_limit=70 speeds=[0.1..5] peak=[0,..,2] utility=[100,..,60]"},
       {"DENSITY_SWEEP", "fhmsg.density_sweep_t",
        "per course x speed cell: peak, utility, min range; every sweep_period s when sweep_period > 0 (off by default)",
        "n_course=360 n_speed=26 peak=[0,..,3] utility=[100,..,40]"}},
      [](std::ostream& os) {
        os << "vessels:\n  - name: nelson\n    port: 7601\n    density:\n";
        mission::print_example(os, 6, DensityConfig{});
      },
      [](const mission::Mission& m, const mission::VesselSpec& v) -> std::unique_ptr<app::App> {
        return std::make_unique<DensityApp>(v, read_config(m, v));
      }};
  return i;
}

}  // namespace forehand::vehicles
