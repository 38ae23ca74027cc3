#pragma once
// Commands to vessels the way the CLI sends them: one COMMAND per target on the shoreside bus,
// resent until that vessel acknowledges, given up after a while. The viewer's buttons and the
// mission script both send through it. Counted in its owner's iterations, so the owner decides
// what a resend period means (the viewer: wall-time frames; the script: mission time).

#include <fhmsg/command_ack_t.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/bus.hpp"

namespace forehand::shoreside {

class CommandSender {
 public:
  struct Timing {
    int resend_every = 5;  // iterations between resends
    int give_up = 30;      // iterations after which an unanswered command is dropped
  };
  /// A command that got no acknowledgement in time.
  struct Unanswered {
    int64_t sequence;
    std::string verb, target;
    uint64_t tag;
  };

  CommandSender(std::string mission_id, std::string sender, Timing timing)
      : mission_id_(std::move(mission_id)), sender_(std::move(sender)), timing_(timing) {}

  /// Publishes `verb` (with `args`: POKE's updates, RESET's fields) to each target at mission time
  /// `now`; `tag` is the owner's (who asked). Returns the command's sequence number, unique across
  /// restarts of the owner within a run.
  int64_t send(app::Bus& bus, double now, const std::string& verb, const std::vector<std::string>& targets, uint64_t tag = 0,
               const std::vector<std::string>& args = {});
  /// An acknowledgement on the bus: true when it answers one of ours (which is then done).
  bool on_ack(const fhmsg::command_ack_t& a);
  /// One iteration of the owner: resends what is due; returns the commands given up.
  std::vector<Unanswered> tick(app::Bus& bus, double now);

  int64_t sent() const { return sent_; }
  int64_t acknowledged() const { return acknowledged_; }
  int64_t unanswered() const { return unanswered_; }
  const std::string& sender() const { return sender_; }

 private:
  struct Pending {
    std::string verb, target;
    uint64_t tag;
    int left, resend_in;
    std::vector<std::string> args;
  };
  void publish(app::Bus& bus, double now, int64_t sequence, const Pending& p);

  std::string mission_id_, sender_;
  Timing timing_;
  int64_t counter_ = 0;
  std::map<int64_t, std::vector<Pending>> pending_;
  int64_t sent_ = 0, acknowledged_ = 0, unanswered_ = 0;
};

}  // namespace forehand::shoreside
