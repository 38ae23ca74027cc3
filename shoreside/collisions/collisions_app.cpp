#include "shoreside/collisions/collisions_app.hpp"

#include <fhmsg/appcast_t.hpp>
#include <fhmsg/encounter_t.hpp>
#include <fhmsg/node_report_t.hpp>

#include <cmath>
#include <iostream>
#include <sstream>

#include "clock/clock.hpp"
#include "mission/yaml_fields.hpp"
#include "shoreside/fleet_report.hpp"

namespace forehand::shoreside {

namespace {
// Idempotent (the list is rebuilt from the string), so a resolved config can be resolved again.
CollisionsConfig resolve(CollisionsConfig c) {
  c.params.ignore_groups.clear();
  std::stringstream ss(c.ignore_groups);
  std::string g;
  while (std::getline(ss, g, ','))
    if (!g.empty()) c.params.ignore_groups.push_back(g);
  encounter::validate(c.params);
  if (c.semantics != "cpa" && c.semantics != "moos") {
    throw std::invalid_argument("semantics '" + c.semantics + "': allowed cpa (the true CPA between reports) or moos (uFldCollisionDetect's sampled ranges)");
  }
  return c;
}
}  // namespace

CollisionsConfig collisions_config(const mission::Mission& m) {
  const YAML::Node block = mission::shoreside_block(m, "collisions");
  return resolve(mission::read_checked_block(block, m.file, "shoreside.collisions", CollisionsConfig{},
                                             [](const CollisionsConfig& c) { resolve(c); },
                                             "0 <= collision_range <= near_miss_range <= encounter_range"));
}

CollisionsApp::CollisionsApp(CollisionsConfig config) : App("shoreside"), config_(resolve(config)), detector_(config_.params) {
  if (config_.semantics == "moos") moos_.emplace(config_.params);
}

void CollisionsApp::on_attach(app::Bus& bus) {
  bus.subscribe<fhmsg::node_report_t>("NODE_REPORT", [this](const fhmsg::node_report_t& r) {
    try {
      if (moos_) moos_->add(to_fleet_report(r));
      else detector_.add(to_fleet_report(r));
    } catch (const std::invalid_argument&) {
      ++rejected_;
    }
  });
  bus.subscribe<fhmsg::appcast_t>("APPCAST", [this](const fhmsg::appcast_t& a) {
    if (a.node != "shoreside") senders_.note(a.node + "/" + a.app, a.source, now_, a.period);
  });
}

bool CollisionsApp::resume(const std::string&, const uint8_t* data, int size) {
  fhmsg::encounter_t m;
  if (m.decode(data, 0, size) != size || !std::isfinite(m.cpa)) return false;
  encounter::Event e{m.a, m.b, m.cpa, static_cast<double>(m.utime) * 1e-6, encounter::EventClass::encounter, m.x, m.y};
  if (!encounter::parse_event_class(m.event_class, e.event_class)) return false;
  if (moos_) moos_->restore(e);
  else detector_.restore(e);
  ++resumed_;
  return true;
}

void CollisionsApp::iterate(double now) {
  now_ = now;
  conflicts_ = senders_.conflicts(now);
  for (const auto& c : conflicts_) {
    if (told_.insert(c.key).second) std::cerr << "forehand-collisions: WARNING: " << fleet::describe(c) << "\n";
  }
  // MOOS: one round of sampled ranges per iteration (Iterate), events at the round's time.
  if (moos_) moos_->examine(now);
  for (const auto& e : moos_ ? moos_->take_events() : detector_.take_events()) {
    const auto& t = totals();
    fhmsg::encounter_t m;
    m.utime = clock::to_utime(e.t_cpa);
    m.a = e.a;
    m.b = e.b;
    m.cpa = e.cpa;
    m.event_class = encounter::to_string(e.event_class);
    m.x = e.x;
    m.y = e.y;
    // alogcd's "Encounters" counts every event, near misses and collisions included.
    m.encounters = t.events.count;
    m.near_misses = t.near_misses.count + t.collisions.count;
    m.collisions = t.collisions.count;
    bus().publish("ENCOUNTER", m);
    if (moos_ && e.event_class != encounter::EventClass::encounter) {
      std::ostringstream os;  // UCD_REPORT: posted for near misses and collisions (rank "clear" otherwise)
      os.setf(std::ios::fixed);
      os.precision(2);
      os << "cpa=" << e.cpa << ",vname1=" << e.a << ",vname2=" << e.b << ",rank=" << m.event_class;
      last_report_ = os.str();
    }
  }
}

void CollisionsApp::report(app::Report& out) const {
  const auto& t = totals();
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << "Encounters: " << t.events.count << " (avg " << t.events.mean_cpa() << " m)  Near Misses: "
     << t.near_misses.count + t.collisions.count << "  Collisions: " << t.collisions.count;
  out.lines.push_back(os.str());
  if (moos_) {
    // The names uFldCollisionDetect posts, for users who read its appcast.
    out.lines.push_back("semantics: moos (uFldCollisionDetect: sampled ranges of the latest reports, one round per iteration)");
    out.lines.push_back("ENCOUNTER_TOTAL = " + std::to_string(t.events.count) + "  NEAR_MISS_TOTAL = " +
                        std::to_string(t.near_misses.count + t.collisions.count) + "  COLLISION_TOTAL = " + std::to_string(t.collisions.count));
    if (!last_report_.empty()) out.lines.push_back("UCD_REPORT = " + last_report_);
  }
  if (t.worst_collision) out.warnings.push_back("collision " + t.worst_collision->a + "/" + t.worst_collision->b);
  if (rejected_) out.warnings.push_back(std::to_string(rejected_) + " invalid node report(s) rejected");
  if (resumed_) out.lines.push_back("totals resumed from the run's log: " + std::to_string(resumed_) + " earlier event(s)");
  for (const auto& c : conflicts_) out.warnings.push_back(fleet::describe(c));
}

const app::AppInfo& CollisionsApp::info() {
  static const app::AppInfo i{
      "collisions",
      "uFldCollisionDetect",
      "encounter, near-miss and collision events between vessels",
      {{"NODE_REPORT", "fhmsg.node_report_t", "every vessel's node report", "name=abe x=80 y=20"},
       {"APPCAST", "fhmsg.appcast_t", "every app's status: two senders of one vessel's app at once is a warning",
        "app=sim node=abe source=host:4242"}},
      {{"ENCOUNTER", "fhmsg.encounter_t", "one event per pass with CPA inside encounter_range, with running totals",
        "a=abe b=nelson cpa=12.4 event_class=encounter encounters=3"}},
      [](std::ostream& os) {
        os << "shoreside:\n  collisions:\n";
        mission::print_example(os, 4, CollisionsConfig{});
      },
      [](const mission::Mission& m, const mission::VesselSpec&) -> std::unique_ptr<app::App> {
        return std::make_unique<CollisionsApp>(collisions_config(m));
      },
      true};
  return i;
}

}  // namespace forehand::shoreside
