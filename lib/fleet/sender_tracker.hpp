#pragma once
// Who sends as each app of the fleet. Every APPCAST names its sending process ("host:pid"); a
// restarted app is a new sender that starts after the old one stopped, while two launches of one
// vessel name (two missions with one id sharing a DDS partition) are two senders heard at once.
// Only the second is a problem: the vessel's node reports then mix two tracks.

#include <map>
#include <string>
#include <vector>

namespace forehand::fleet {

/// Two or more processes sending as one app at the same time.
struct SenderConflict {
  std::string key;                   // "node/app", e.g. "alder/sim"
  std::vector<std::string> sources;  // their "host:pid", sorted
};

class SenderTracker {
 public:
  /// A sender not heard for `periods` of its APPCAST period is gone.
  explicit SenderTracker(double periods = 5.0) : periods_(periods) {}

  /// `key` heard from `source` at `t`, on the receiver's own clock, seconds (the message's
  /// mission time does not do: two missions have two epochs). An empty source is ignored.
  /// `period`: seconds on that clock to the sender's next APPCAST (appcast_t.period, 1 at warp 1).
  void note(const std::string& key, const std::string& source, double t, double period = 1.0);

  /// Every key with two senders heard within the window before `now` whose spans of hearing
  /// overlap (one was heard after the other's first message): never a plain restart.
  std::vector<SenderConflict> conflicts(double now) const;

 private:
  struct Span {
    double first = 0, last = 0;
    double window = 0;  // periods x the sender's latest period
  };
  double periods_;
  std::map<std::string, std::map<std::string, Span>> seen_;  // key -> source -> span
};

/// "alder/sim: two senders at once (h:12, h:34) - another launch of this vessel name in this
/// mission's DDS partition or on its bus? Its node reports mix two tracks."
std::string describe(const SenderConflict& c);

}  // namespace forehand::fleet
