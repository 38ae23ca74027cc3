#pragma once

#include "ivp/domain.hpp"
#include "mission/fields.hpp"

namespace forehand::vehicles {

/// helm.domain: the decision grid (MOOS "domain = course:0:359:360", "speed:0:5:26").
struct DomainConfig {
  double course_min = 0, course_max = 359, course_step = 1;
  double speed_min = 0, speed_max = 5, speed_step = 0.2;
};

template <class V>
void visit(V& v, DomainConfig& d) {
  using mission::Limits;
  v("course_min", d.course_min, "lowest course, degrees", Limits::between(0, 359));
  v("course_max", d.course_max, "highest course, degrees", Limits::between(0, 359));
  v("course_step", d.course_step, "course step, degrees", Limits{0, 90, true, false});
  v("speed_min", d.speed_min, "lowest speed, m/s", Limits::at_least(0));
  v("speed_max", d.speed_max, "highest speed, m/s", Limits{0, 50, true, false});
  v("speed_step", d.speed_step, "speed step, m/s", Limits{0, 10, true, false});
}

/// helm.contacts: how the helm tracks other vessels (pContactMgrV20's ledger, spec 7).
struct ContactsConfig {
  double contact_max_age = 60;  // s
  double decay_start = 15;      // s: dead reckoning at full reported speed up to here
  double decay_end = 30;        // s: ... then slowing linearly to a stop here
};

template <class V>
void visit(V& v, ContactsConfig& c) {
  using mission::Limits;
  v("contact_max_age", c.contact_max_age, "a contact not heard from for this long is dropped, seconds", Limits::above(0));
  v("decay_start", c.decay_start, "dead reckoning at the reported speed for this long after a report, seconds",
    Limits::at_least(0));
  v("decay_end", c.decay_end, "... then slowing linearly to a stop at this age, seconds (>= decay_start)",
    Limits::at_least(0));
}

/// helm: block apart from its behaviors list.
struct HelmConfig {
  double rate = 4;              // Hz
  bool start_deployed = false;  // true: DEPLOY at start (MOOS: a DEPLOY button press at t=0)
  double startup_delay = 1;     // s: no decision in the first second (pHelmIvP)
  DomainConfig domain;
  ContactsConfig contacts;
};

template <class V>
void visit(V& v, HelmConfig& c) {
  using mission::Limits;
  v("rate", c.rate, "iterations per mission second", Limits{0, 100, true, false});
  v("start_deployed", c.start_deployed, "deploy at mission start instead of waiting for DEPLOY");
  v("startup_delay", c.startup_delay, "seconds after start before the first decision", Limits::at_least(0));
}

}  // namespace forehand::vehicles
