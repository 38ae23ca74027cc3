#include "fleet/sender_tracker.hpp"

#include <algorithm>

namespace forehand::fleet {

void SenderTracker::note(const std::string& key, const std::string& source, double t, double period) {
  if (source.empty()) return;
  auto& sources = seen_[key];
  auto [it, fresh] = sources.try_emplace(source, Span{t, t, 0});
  if (!fresh) it->second.last = std::max(it->second.last, t);
  it->second.window = periods_ * (period > 0 ? period : 1.0);
  // Forget senders long gone, so a key restarted many times stays small.
  for (auto s = sources.begin(); s != sources.end();) {
    s = s->second.last < t - 10 * s->second.window ? sources.erase(s) : std::next(s);
  }
}

std::vector<SenderConflict> SenderTracker::conflicts(double now) const {
  std::vector<SenderConflict> out;
  for (const auto& [key, sources] : seen_) {
    std::vector<std::pair<std::string, Span>> live;
    for (const auto& [source, span] : sources)
      if (span.last >= now - span.window) live.emplace_back(source, span);
    std::vector<std::string> clashing;
    for (size_t i = 0; i < live.size(); ++i) {
      for (size_t j = 0; j < live.size(); ++j) {
        // Overlapping spans: each heard at or after the other's first message.
        if (i != j && live[i].second.last >= live[j].second.first && live[j].second.last >= live[i].second.first) {
          clashing.push_back(live[i].first);
          break;
        }
      }
    }
    if (clashing.size() >= 2) out.push_back({key, clashing});  // map order: already sorted
  }
  return out;
}

std::string describe(const SenderConflict& c) {
  std::string list;
  for (const auto& s : c.sources) list += (list.empty() ? "" : ", ") + s;
  return c.key + ": " + std::to_string(c.sources.size()) + " senders at once (" + list +
         ") - another launch of this vessel name in the mission's DDS partition or on its bus? Its node reports mix two tracks";
}

}  // namespace forehand::fleet
