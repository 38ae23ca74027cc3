#pragma once

#include <string>

#include "density/counter.hpp"
#include "density/sweep.hpp"
#include "ivp/domain.hpp"
#include "mission/fields.hpp"

namespace forehand::vehicles {

/// The density: block of a vessel (pTrafficDensity names where it had them).
struct DensityConfig {
  double rate = 2;                   // Hz
  std::string method = "exact";      // exact | stepped
  double range_limit = 100;          // m (pTrafficDensity's default; the thesis's final runs used 70)
  double step_size = 1;              // s, stepped only
  double max_speed = 5;              // m/s
  double speed_step = 0.1;           // m/s
  double contact_max_age = 30;       // s: a contact not heard from for longer is dropped
  density::UtilityParams utility;
  // The optional course x speed sweep (DENSITY_SWEEP), off by default: batch runs need not pay
  // for it. The domain defaults to the helm's (helm.domain), so the helm can use it as is.
  double sweep_period = 0;           // s between sweeps, 0 = off
  double sweep_distance = 500;       // m each simulated run goes
  double sweep_max_time = 600;       // s, the longest simulated run
  double sweep_course_min = 0, sweep_course_max = 359, sweep_course_step = 1;  // degrees
  double sweep_speed_min = 0, sweep_speed_max = 5, sweep_speed_step = 0.2;     // m/s
};

template <class V>
void visit(V& v, DensityConfig& c) {
  using mission::Limits;
  v("rate", c.rate, "iterations per mission second", Limits{0, 100, true, false});
  v("method", c.method, "exact: continuous time; stepped: thesis Algorithm 2", mission::Choices{{"exact", "stepped"}});
  v("range_limit", c.range_limit, "a contact closer than this counts, metres", Limits::above(0));
  v("step_size", c.step_size, "time step of the stepped method, seconds", Limits::above(0));
  v("max_speed", c.max_speed, "highest candidate speed, m/s", Limits::above(0));
  v("speed_step", c.speed_step, "candidate speeds speed_step, 2 speed_step, ... max_speed, m/s", Limits::above(0));
  v("contact_max_age", c.contact_max_age, "seconds after its last report a contact is dropped", Limits::above(0));
  v("max_utility", c.utility.max_utility, "utility of a speed that meets nobody");
  v("penalty", c.utility.penalty, "utility lost per contact in range at the peak", Limits::at_least(0));
  v("floor", c.utility.floor, "lowest utility");
  v("scale_with_contacts", c.utility.scale_with_contacts,
    "shrink the penalty to (max_utility - floor) / contacts when contacts x penalty would pass the floor");
  v("sweep_period", c.sweep_period, "seconds between course x speed sweeps published on DENSITY_SWEEP, 0 = off",
    Limits::at_least(0));
  v("sweep_distance", c.sweep_distance, "each swept run goes this far along its course, metres", Limits::above(0));
  v("sweep_max_time", c.sweep_max_time, "... but never longer than this (speed 0 waits this long), seconds",
    Limits::above(0));
  v("sweep_course_min", c.sweep_course_min, "lowest swept course, degrees (as helm.domain)", Limits::between(0, 359));
  v("sweep_course_max", c.sweep_course_max, "highest swept course, degrees", Limits::between(0, 359));
  v("sweep_course_step", c.sweep_course_step, "swept course step, degrees", Limits{0, 90, true, false});
  v("sweep_speed_min", c.sweep_speed_min, "lowest swept speed, m/s", Limits::at_least(0));
  v("sweep_speed_max", c.sweep_speed_max, "highest swept speed, m/s", Limits{0, 50, true, false});
  v("sweep_speed_step", c.sweep_speed_step, "swept speed step, m/s", Limits{0, 10, true, false});
}

/// The counter parameters of a density block; throws std::invalid_argument naming the field.
density::CounterParams counter_params(const DensityConfig& c);

/// The swept domain and run parameters; throws std::invalid_argument naming the key.
ivp::Domain sweep_domain(const DensityConfig& c);
density::SweepParams sweep_params(const DensityConfig& c);

}  // namespace forehand::vehicles
