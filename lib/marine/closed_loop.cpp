#include "marine/closed_loop.hpp"

#include <cmath>
#include <stdexcept>

namespace forehand::marine {

StepInput step_input(double heading_before, double speed_before, double heading_after, double speed_after, double t_step,
                     double duration) {
  StepInput in;
  in.start = {0, 0, heading_before, speed_before};
  in.heading_before = heading_before;
  in.speed_before = speed_before;
  in.heading_after = heading_after;
  in.speed_after = speed_after;
  in.t_step = t_step;
  in.duration = duration;
  return in;
}

std::vector<Sample> headings(const std::vector<StepSample>& run) {
  std::vector<Sample> out;
  for (const auto& s : run) out.push_back({s.t, s.state.heading});
  return out;
}

std::vector<Sample> speeds(const std::vector<StepSample>& run) {
  std::vector<Sample> out;
  for (const auto& s : run) out.push_back({s.t, s.state.speed});
  return out;
}

std::vector<StepSample> run_step(const StepInput& in) {
  if (!(in.dt > 0)) throw std::invalid_argument("dt must be > 0");
  MarinePid pid(in.pid);
  SimState state = in.start, previous = in.start;
  Actuation act;
  std::vector<StepSample> out;
  const int steps = static_cast<int>(std::floor(in.duration / in.dt + 1e-9));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * in.dt;
    if (k > 0) state = propagate(in.sim, state, act, in.dt);
    out.push_back({t, state});
    const bool after = t >= in.t_step - 1e-9;
    pid.set_desired(after ? in.heading_after : in.heading_before, after ? in.speed_after : in.speed_before, t);
    if (in.same_step_nav) {
      pid.set_nav(state.heading, state.speed, t);
    } else if (k > 0) {
      pid.set_nav(previous.heading, previous.speed, t - in.dt);
    }
    const MarinePid::Output o = pid.update(t);
    act = {o.rudder, o.thrust};
    previous = state;
  }
  return out;
}

}  // namespace forehand::marine
