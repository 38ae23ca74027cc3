#pragma once

#include <string>

#include "density/counter.hpp"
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
  std::string goal_label = "next_point";  // VISUAL label whose point is the goal
  density::UtilityParams utility;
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
  v("goal_label", c.goal_label, "label of the helm's VISUAL point taken as the goal");
  v("max_utility", c.utility.max_utility, "utility of a speed that meets nobody");
  v("penalty", c.utility.penalty, "utility lost per contact in range at the peak", Limits::at_least(0));
  v("floor", c.utility.floor, "lowest utility");
  v("scale_with_contacts", c.utility.scale_with_contacts,
    "shrink the penalty to (max_utility - floor) / contacts when contacts x penalty would pass the floor");
}

/// The counter parameters of a density block; throws std::invalid_argument naming the field.
density::CounterParams counter_params(const DensityConfig& c);

}  // namespace forehand::vehicles
