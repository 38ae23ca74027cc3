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
  /// A sender not heard for `window_s` seconds is gone (APPCASTs come every second).
  explicit SenderTracker(double window_s = 5.0) : window_s_(window_s) {}

  /// `key` heard from `source` at `t`, on the receiver's own clock, seconds (the message's
  /// mission time does not do: two missions have two epochs). An empty source is ignored.
  void note(const std::string& key, const std::string& source, double t);

  /// Every key with two senders heard within the window before `now` whose spans of hearing
  /// overlap (one was heard after the other's first message): never a plain restart.
  std::vector<SenderConflict> conflicts(double now) const;

 private:
  struct Span {
    double first = 0, last = 0;
  };
  double window_s_;
  std::map<std::string, std::map<std::string, Span>> seen_;  // key -> source -> span
};

/// "alder/sim: two senders at once (h:12, h:34) - another launch of this vessel name in this
/// mission's DDS partition or on its bus? Its node reports mix two tracks."
std::string describe(const SenderConflict& c);

}  // namespace forehand::fleet
