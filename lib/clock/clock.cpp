#include "clock/clock.hpp"

#include <chrono>

namespace forehand::clock {

double WarpClock::wall_now() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

}  // namespace forehand::clock
