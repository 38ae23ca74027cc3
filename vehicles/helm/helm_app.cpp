#include "vehicles/helm/helm_app.hpp"

#include <fhmsg/command_ack_t.hpp>
#include <fhmsg/desired_t.hpp>
#include <fhmsg/helm_goal_t.hpp>
#include <fhmsg/helm_state_t.hpp>
#include <fhmsg/nav_t.hpp>
#include <fhmsg/visual_t.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "clock/clock.hpp"
#include "ivp/domain_limits.hpp"
#include "mission/yaml_fields.hpp"
#include "vehicles/command_ack.hpp"
#include "vehicles/helm/behaviors/factory.hpp"

namespace forehand::vehicles {

namespace {

ivp::Domain make_domain(const DomainConfig& d, const mission::YamlReader& r, const YAML::Node& at) {
  try {
    return ivp::domain_of(ivp::Axis::from_step("course", d.course_min, d.course_max, d.course_step),
                          ivp::Axis::from_step("speed", d.speed_min, d.speed_max, d.speed_step));
  } catch (const std::invalid_argument& e) {
    r.fail(at, "domain", e.what(),
           "min <= max, a step that divides max - min, at most " + std::to_string(ivp::kMaxAxisPoints) + " points per axis and " +
               std::to_string(ivp::kMaxDomainCells) + " cells");
  }
}

struct ParsedHelm {
  HelmConfig config;
  HelmBehaviors behaviors;
  BehaviorEntries entries;
};

contacts::LedgerParams ledger_params(const ContactsConfig& c) {
  contacts::LedgerParams p;
  p.contact_max_age = c.contact_max_age;
  p.decay = {c.decay_start, c.decay_end};
  return p;
}

ParsedHelm read_helm(const mission::Mission& m, const mission::VesselSpec& v) {
  ParsedHelm out;
  const std::string path = v.path + ".helm";
  const YAML::Node node = v.helm ? v.helm : YAML::Node(YAML::NodeType::Map);
  mission::YamlReader r(node, m.file, path);
  if (!node.IsMap()) r.fail(node, "", "expected a mapping", "rate, start_deployed, domain, behaviors");
  visit(r, out.config);
  mission::read_block(r.child("domain"), m.file, path + ".domain", out.config.domain);
  make_domain(out.config.domain, r, node["domain"]);
  out.config.contacts = mission::read_checked_block(
      r.child("contacts"), m.file, path + ".contacts", ContactsConfig{},
      [](const ContactsConfig& c) {
        if (c.decay_end < c.decay_start) throw std::invalid_argument("decay_end must be >= decay_start");
      },
      "decay_start <= decay_end");
  out.behaviors = make_behaviors(r.child("behaviors"), m, v, path + ".behaviors");
  out.entries = BehaviorEntries(m, v, node["behaviors"], path + ".behaviors");
  r.finish();
  return out;
}

}  // namespace

HelmApp::HelmApp(const mission::Mission& m, const mission::VesselSpec& vessel, HelmConfig config,
                 std::vector<std::unique_ptr<Behavior>> behaviors, std::vector<AvdColregsConfig> templates)
    : App(vessel.name), mission_id_(m.id), config_(config), behaviors_(std::move(behaviors)),
      was_running_(behaviors_.size(), false), templates_(std::move(templates)),
      ledger_(ledger_params(config_.contacts)), home_(vessel.start.x, vessel.start.y) {
  for (const auto& t : templates_) alerts_.push_back(t.alert());
  ctx_.contacts = &ledger_;
  domain_ = ivp::domain_of(
      ivp::Axis::from_step("course", config_.domain.course_min, config_.domain.course_max, config_.domain.course_step),
      ivp::Axis::from_step("speed", config_.domain.speed_min, config_.domain.speed_max, config_.domain.speed_step));
  ctx_.domain = &domain_;
  ctx_.home = home_;
  if (config_.start_deployed) apply("DEPLOY");
}

void HelmApp::on_attach(app::Bus& bus) {
  bus.subscribe<fhmsg::nav_t>("NAV", [this](const fhmsg::nav_t& n) {
    ctx_.pos = {n.x, n.y};
    ctx_.heading = n.heading;
    ctx_.speed = n.speed;
    nav_ok_ = true;
  });
  bus.subscribe<fhmsg::command_t>("COMMAND", [this](const fhmsg::command_t& c) { on_command(c); });
  bus.subscribe<fhmsg::node_report_t>("NODE_REPORT", [this](const fhmsg::node_report_t& r) { on_node_report(r); });
  bus.subscribe<fhmsg::density_t>("DENSITY", [this](const fhmsg::density_t& d) {
    if (d.vessel == node()) density_ = d;
  });
  bus.subscribe<fhmsg::density_sweep_t>("DENSITY_SWEEP", [this](const fhmsg::density_sweep_t& d) {
    if (d.vessel == node()) density_sweep_ = d;
  });
}

bool HelmApp::apply(const std::string& verb) {
  if (verb == "DEPLOY") {
    drive_ = deployed_ = true;
    returning_ = station_ = false;
  } else if (verb == "RETURN") {
    if (!deployed_) drive_ = deployed_ = true;
    returning_ = true;
    station_ = false;
  } else if (verb == "STATION") {
    if (!deployed_) drive_ = deployed_ = true;
    station_ = true;
  } else if (verb == "ALLSTOP") {
    drive_ = deployed_ = returning_ = station_ = false;
  } else {
    return false;
  }
  return true;
}

BehaviorUpdate HelmApp::poke(const std::vector<std::string>& args) {
  BehaviorUpdate u = entries_.prepare(args);
  std::string missing;  // cannot happen for a fixed behavior (only spawned ones retire), but never UB
  for (const auto& [name, built] : u.rebuilt) {
    const auto running = [&](const auto& b) { return b->name() == name; };
    if (!built.fixed.empty() && std::none_of(behaviors_.begin(), behaviors_.end(), running)) missing = name;
  }
  if (!missing.empty()) {
    u = {};
    u.detail = "behavior '" + missing + "' is not running";
  }
  if (u.ok) {
    for (auto& [name, built] : u.rebuilt) {
      if (!built.fixed.empty()) {
        auto it = std::find_if(behaviors_.begin(), behaviors_.end(), [&](const auto& b) { return b->name() == name; });
        built.fixed.front()->continue_from(**it);
        *it = std::move(built.fixed.front());
      } else {
        // A template: contacts alerted from now on get the new parameters; running instances keep theirs.
        for (size_t i = 0; i < templates_.size(); ++i) {
          if (templates_[i].common.name != name) continue;
          templates_[i] = built.templates.front();
          alerts_[i] = templates_[i].alert();
        }
      }
    }
    entries_.commit(u);
    ++pokes_;
  } else {
    ++pokes_refused_;
  }
  last_poke_ = (u.ok ? "poked: " : "poke refused: ") + u.detail;
  return u;
}

void HelmApp::on_command(const fhmsg::command_t& c) {
  if (c.mission_id != mission_id_) return;  // another mission's command: not ours to answer
  if (c.target != "all" && c.target != node()) return;
  if (c.verb == "RESET") return;  // the simulator's to answer
  ++commands_;
  fhmsg::command_ack_t ack = ack_of(c, node(), kind(), bus().now());
  if (c.verb == "POKE") {
    const BehaviorUpdate u = poke(c.args);
    ack.accepted = u.ok;
    ack.detail = u.detail;
  } else {
    ack.accepted = apply(c.verb);
    if (!ack.accepted) ack.detail = "unknown verb '" + c.verb + "'; allowed: DEPLOY, RETURN, STATION, ALLSTOP, POKE, RESET";
  }
  ack.mode = mode();
  bus().publish("COMMAND_ACK", ack);
}

void HelmApp::on_node_report(const fhmsg::node_report_t& r) {
  if (r.name == node() || r.name.empty()) return;
  if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.heading) || !std::isfinite(r.speed)) return;
  contacts::ContactReport c;
  c.name = r.name;
  c.group = r.group;
  c.type = r.type;
  c.t = static_cast<double>(r.utime) * 1e-6;
  c.track = {{r.x, r.y}, r.heading, r.speed};
  ledger_.update(c);
}

void HelmApp::track_contacts(double now) {
  ledger_.drop_stale(now);
  if (alerts_.empty()) return;
  const cpa::Track own{ctx_.pos, ctx_.heading, ctx_.speed};
  const auto t = alert_tracker_.update(alerts_, own, ledger_, now);
  for (const auto& [contact, id] : t.on) {
    for (const auto& tmpl : templates_) {
      if (tmpl.common.name != id) continue;
      const std::string name = tmpl.common.name + contact;
      bool exists = false;
      for (const auto& b : behaviors_) exists = exists || b->name() == name;
      if (exists) continue;  // MOOS: a spawn request for an existing behavior is only an update
      behaviors_.push_back(std::make_unique<AvdColregsBehavior>(tmpl, contact));
      was_running_.push_back(false);
      ++spawned_;
    }
  }
}

void HelmApp::retire_completed() {
  for (size_t i = 0; i < behaviors_.size();) {
    if (behaviors_[i]->retired()) {
      behaviors_.erase(behaviors_.begin() + static_cast<std::ptrdiff_t>(i));
      was_running_.erase(was_running_.begin() + static_cast<std::ptrdiff_t>(i));
      ++retired_;
    } else {
      ++i;
    }
  }
}

std::vector<std::string> HelmApp::behavior_names() const {
  std::vector<std::string> out;
  for (const auto& b : behaviors_) out.push_back(b->name());
  return out;
}

std::string HelmApp::mode() const {
  if (!deployed_) return "INACTIVE";
  if (station_) return "ACTIVE:STATION-KEEPING";
  if (returning_) return "ACTIVE:RETURNING";
  return "ACTIVE:SURVEYING";
}

bool HelmApp::mode_matches(const std::string& mode, const std::string& condition) {
  if (condition.empty() || condition == mode) return true;
  // MOOS "==" field match: the condition is a run of ':'-separated fields of the mode.
  const std::string padded = ":" + mode + ":";
  return padded.find(":" + condition + ":") != std::string::npos;
}

void HelmApp::iterate(double now) {
  if (start_time_ < 0) start_time_ = now;
  ctx_.now = now;
  ctx_.density = density_ ? &*density_ : nullptr;
  if (density_) ctx_.density_age = now - static_cast<double>(density_->utime) * 1e-6;
  ctx_.density_sweep = density_sweep_ ? &*density_sweep_ : nullptr;
  if (density_sweep_) ctx_.density_sweep_age = now - static_cast<double>(density_sweep_->utime) * 1e-6;
  active_.clear();
  if (nav_ok_) track_contacts(now);
  std::string reason = "clear";
  if (!drive_) {
    reason = "ManualOverride";
  } else if (!nav_ok_) {
    reason = "NoNav";
  } else if (now - start_time_ < config_.startup_delay) {
    reason = "Starting";
  }
  if (reason != "clear") {
    allstop_ = reason;
    publish_desired(now, 0, 0, true);
    publish_state(now);
    publish_goal(now, false);  // the last goal, repeated: the behaviors did not run
    return;
  }

  const std::string m = mode();
  std::vector<ivp::Objective> objectives;
  std::vector<std::string> completions;
  std::string error;
  for (size_t i = 0; i < behaviors_.size(); ++i) {
    Behavior& b = *behaviors_[i];
    const bool runs = mode_matches(m, b.common().mode);
    if (!runs) {
      if (was_running_[i]) b.on_idle();
      was_running_[i] = false;
      continue;
    }
    was_running_[i] = true;
    if (b.out_of_time(now)) {  // its duration is over: completed, and it runs no more
      if (b.take_timeout() && !b.common().on_complete.empty()) completions.push_back(b.common().on_complete);
      continue;
    }
    auto grid = b.run(ctx_);
    if (!b.error().empty()) error = b.name() + ": " + b.error();
    if (b.just_completed() && !b.common().on_complete.empty()) completions.push_back(b.common().on_complete);
    if (grid && b.priority() > 0) {
      objectives.push_back({b.name(), b.priority(), std::move(*grid), b.take_constraints()});
      active_.push_back(b.name());
    }
  }

  const ivp::Decision d = error.empty() ? ivp::solve(domain_, objectives) : ivp::Decision{};
  relaxed_ = d.relaxed;  // empty when there was no decision: nothing was relaxed this iteration
  if (!error.empty()) {
    allstop_ = "BehaviorError: " + error;
    publish_desired(now, 0, 0, true);
  } else if (!d.ok) {
    // pHelmIvP tolerates one empty iteration (e.g. between two behaviors) before stopping.
    allstop_ = ++empty_iterations_ > 1 ? "NothingToDo" : "IncompleteOrEmptyDecision";
    if (empty_iterations_ > 1) publish_desired(now, 0, 0, true);
  } else {
    empty_iterations_ = 0;
    allstop_ = "clear";
    publish_desired(now, d.course, d.speed, false);
  }
  for (const auto& verb : completions) apply(verb);
  retire_completed();
  publish_state(now);
  publish_visuals(now);
  publish_goal(now, true);
}

void HelmApp::publish_goal(double now, bool behaviors_ran) {
  // The first behavior that is taking the vessel somewhere (MOOS: the waypoint's next point).
  GoalState g;
  if (!behaviors_ran) {
    g = goal_;
  } else {
    for (const auto& b : behaviors_) {
      if (const auto p = b->goal()) {
        g = {true, b->name(), *p};
        break;
      }
    }
  }
  const bool changed = !(g == goal_);
  if (!changed && goal_time_ >= 0 && now - goal_time_ < kGoalPeriod - 1e-9) return;
  if (!behaviors_ran && goal_time_ < 0) return;  // nothing to repeat yet
  goal_ = g;
  goal_time_ = now;
  fhmsg::helm_goal_t msg;
  msg.utime = clock::to_utime(now);
  msg.vessel = node();
  msg.source = g.source;
  msg.active = g.active;
  msg.x = g.point.x();
  msg.y = g.point.y();
  bus().publish("HELM_GOAL", msg);
}

void HelmApp::publish_desired(double now, double heading, double speed, bool allstop) {
  desired_heading_ = heading;
  desired_speed_ = speed;
  // What the behaviors see next iteration as the course being steered (none while stopped).
  ctx_.desired_heading = allstop ? std::numeric_limits<double>::quiet_NaN() : heading;
  ctx_.desired_speed = allstop ? std::numeric_limits<double>::quiet_NaN() : speed;
  fhmsg::desired_t d;
  d.utime = clock::to_utime(now);
  d.heading = heading;
  d.speed = speed;
  d.allstop = allstop;
  bus().publish("DESIRED", d);
}

void HelmApp::publish_state(double now) {
  fhmsg::helm_state_t s;
  s.utime = clock::to_utime(now);
  s.state = drive_ ? "DRIVE" : "PARK";
  s.mode = mode();
  s.allstop = allstop_;
  s.active = active_;
  s.num_active = static_cast<int32_t>(active_.size());
  s.waypoints_captured = 0;
  s.laps = 0;
  for (const auto& b : behaviors_) {
    s.waypoints_captured += b->waypoints_reached();
    s.laps += b->laps();
  }
  s.desired_heading = desired_heading_;
  s.desired_speed = desired_speed_;
  bus().publish("HELM_STATE", s);
}

void HelmApp::publish_visual(double now, const std::string& source, const Visual& v) {
  fhmsg::visual_t m;
  m.utime = clock::to_utime(now);
  m.vessel = node();
  m.source = source;
  m.label = v.label;
  m.kind = v.kind;
  m.active = v.active;
  m.n = static_cast<int32_t>(v.points.size());
  for (const auto& p : v.points) {
    m.xs.push_back(p.x());
    m.ys.push_back(p.y());
  }
  bus().publish("VISUAL", m);
}

void HelmApp::publish_visuals(double now) {
  // Only changes go out: viewers keep the last shape per (behavior, label).
  std::set<std::pair<std::string, std::string>> current;
  for (const auto& b : behaviors_) {
    for (const Visual& v : b->visuals()) {
      const auto key = std::make_pair(b->name(), v.label);
      current.insert(key);
      auto it = posted_visuals_.find(key);
      if (it != posted_visuals_.end() && it->second == v) continue;
      if (it == posted_visuals_.end() && !v.active) continue;
      posted_visuals_[key] = v;
      publish_visual(now, b->name(), v);
    }
  }
  // A retired behavior (a completed avoidance) takes its shapes with it.
  for (auto it = posted_visuals_.begin(); it != posted_visuals_.end();) {
    if (current.count(it->first)) {
      ++it;
      continue;
    }
    if (it->second.active) publish_visual(now, it->first.first, Visual{it->second.label, it->second.kind, false, {}});
    it = posted_visuals_.erase(it);
  }
}

void HelmApp::report(app::Report& out) const {
  out.lines.push_back(std::string("state: ") + (drive_ ? "DRIVE" : "PARK") + "  mode: " + mode() + "  allstop: " + allstop_);
  std::ostringstream os;
  os << "decision: heading=" << desired_heading_ << " speed=" << desired_speed_ << "  domain: course "
     << domain_.course.n << " x speed " << domain_.speed.n;
  out.lines.push_back(os.str());
  std::string act = "active:";
  for (const auto& a : active_) act += " " + a;
  out.lines.push_back(act);
  // Constraints the last decision had to drop: obligations that could not all be met at once.
  for (const auto& r : relaxed_) out.lines.push_back("relaxed: " + r);
  if (pokes_ || pokes_refused_) {
    out.lines.push_back("pokes: " + std::to_string(pokes_) + " applied, " + std::to_string(pokes_refused_) + " refused; last " + last_poke_);
  }
  for (const auto& b : behaviors_) b->status(out.lines);
  if (!templates_.empty() || !ledger_.reports().empty()) {
    std::ostringstream cs;
    cs.setf(std::ios::fixed);
    cs.precision(1);
    cs << "contacts: " << ledger_.reports().size() << " tracked, " << alert_tracker_.count() << " alerted, "
       << spawned_ << " spawned, " << retired_ << " retired (contact_max_age " << config_.contacts.contact_max_age << " s)";
    out.lines.push_back(cs.str());
    for (const auto& [name, r] : ledger_.reports()) {
      std::ostringstream row;
      row.setf(std::ios::fixed);
      row.precision(1);
      row << "  " << name << " group=" << r.group << " range=" << (r.track.pos - ctx_.pos).norm()
          << " heading=" << r.track.heading << " speed=" << r.track.speed << " age=" << ctx_.now - r.t;
      out.lines.push_back(row.str());
    }
  }
  if (!nav_ok_) out.warnings.push_back("no NAV received yet");
  if (allstop_.rfind("BehaviorError", 0) == 0) out.warnings.push_back(allstop_);
}

const app::AppInfo& HelmApp::info() {
  static const app::AppInfo i{
      "helm",
      "pHelmIvP",
      "behavior-based multi-objective helm over course x speed",
      {{"NAV", "fhmsg.nav_t", "ownship pose", "x=12.3 y=-40 heading=181.5 speed=2"},
       {"COMMAND", "fhmsg.command_t", "DEPLOY / RETURN / STATION / ALLSTOP, and POKE (behavior parameters), for this vessel or all",
        "mission_id=alpha target=all verb=DEPLOY sequence=1"},
       {"DENSITY", "fhmsg.density_t", "predicted density per speed, for density_count behaviors",
        "vessel=nelson speeds=[0.1..5] utility=[100,..,60]"},
       {"DENSITY_SWEEP", "fhmsg.density_sweep_t", "predicted density per course x speed, for density_count use_sweep",
        "vessel=nelson n_course=360 n_speed=26 utility=[100,..,40]"},
       {"NODE_REPORT", "fhmsg.node_report_t", "other vessels relayed by shoreside comms: the contacts avd_colregs templates spawn for",
        "name=abe group=contacts x=80 y=20 heading=180 speed=1.6"}},
      {{"DESIRED", "fhmsg.desired_t", "decision every iteration (allstop=true when not driving)", "heading=90 speed=2 allstop=false"},
       {"HELM_STATE", "fhmsg.helm_state_t", "state, mode, all-stop reason, active behaviors, waypoint totals",
        "state=DRIVE mode=ACTIVE:SURVEYING allstop=clear active=[waypt_survey]"},
       {"COMMAND_ACK", "fhmsg.command_ack_t", "acknowledgement of each command addressed to this vessel",
        "vessel=henry verb=DEPLOY sequence=1 accepted=true mode=ACTIVE:SURVEYING"},
       {"HELM_GOAL", "fhmsg.helm_goal_t", "where the helm is taking the vessel (the running waypoint's next point), on change and every second",
        "vessel=nelson source=waypt_shuttle active=true x=420 y=-75"},
       {"VISUAL", "fhmsg.visual_t", "behavior shapes when they change", "source=waypt_survey label=route kind=seglist"}},
      [](std::ostream& os) {
        os << "vessels:\n  - name: henry\n    helm:\n";
        mission::print_example(os, 6, HelmConfig{});
        os << "      domain:\n";
        mission::print_example(os, 8, DomainConfig{});
        os << "      contacts:\n";
        mission::print_example(os, 8, ContactsConfig{});
        os << "      behaviors:\n";
        print_behavior_examples(os, 8);
      },
      [](const mission::Mission& m, const mission::VesselSpec& v) -> std::unique_ptr<app::App> {
        ParsedHelm h = read_helm(m, v);
        auto helm = std::make_unique<HelmApp>(m, v, h.config, std::move(h.behaviors.fixed), std::move(h.behaviors.templates));
        helm->set_behavior_entries(std::move(h.entries));
        return helm;
      }};
  return i;
}

}  // namespace forehand::vehicles
