#pragma once
// The Bus over an lcm::LCM: udpm:// for the process host, memq:// when the in-process host is
// asked for it (to measure the LocalBus against, scripts/bench_batch.sh).

#include <lcm/lcm-cpp.hpp>

#include "app/bus.hpp"

namespace forehand::app {

class LcmBus : public Bus {
 public:
  /// `lcm` must outlive the LcmBus. `community` names the bus in reports and errors.
  LcmBus(lcm::LCM& lcm, std::string community);
  ~LcmBus() override;

  /// Counts every publish into `*counter` (nullptr: none). The in-process host's memq mode knows
  /// from it how many messages wait on its bus, so it delivers exactly those without a select()
  /// system call each time.
  void count_publishes(int64_t* counter) { published_ = counter; }

 protected:
  void publish_bytes(const std::string& channel, const uint8_t* data, int size) override;
  void open_channel(Channel& ch) override;

 private:
  struct Hook;
  lcm::LCM& lcm_;
  int64_t* published_ = nullptr;
  std::vector<std::unique_ptr<Hook>> hooks_;
};

}  // namespace forehand::app
