#include "shoreside/command_sender.hpp"

#include <fhmsg/command_t.hpp>

#include "clock/clock.hpp"

namespace forehand::shoreside {

int64_t CommandSender::send(app::Bus& bus, double now, const std::string& verb, const std::vector<std::string>& targets,
                            uint64_t tag, const std::vector<std::string>& args) {
  // Mission time in ms, then a counter: unique across restarts of the owner within a run.
  const int64_t sequence = clock::to_utime(now) / 1000 * 1000 + (counter_++ % 1000);
  auto& list = pending_[sequence];
  for (const auto& t : targets) {
    list.push_back({verb, t, tag, timing_.give_up, timing_.resend_every, args});
    publish(bus, now, sequence, list.back());
    ++sent_;
  }
  if (list.empty()) pending_.erase(sequence);
  return sequence;
}

void CommandSender::publish(app::Bus& bus, double now, int64_t sequence, const Pending& p) {
  fhmsg::command_t c{};
  c.utime = clock::to_utime(now);
  c.mission_id = mission_id_;
  c.target = p.target;
  c.verb = p.verb;
  c.sequence = sequence;
  c.sender = sender_;
  c.args = p.args;
  c.num_args = static_cast<int32_t>(c.args.size());
  bus.publish("COMMAND", c);
}

bool CommandSender::on_ack(const fhmsg::command_ack_t& a) {
  if (a.mission_id != mission_id_ || a.sender != sender_) return false;
  auto it = pending_.find(a.sequence);
  if (it == pending_.end()) return false;
  auto& list = it->second;
  for (size_t i = 0; i < list.size(); ++i) {
    if (list[i].target != a.vessel) continue;
    list.erase(list.begin() + static_cast<std::ptrdiff_t>(i));
    ++acknowledged_;
    if (list.empty()) pending_.erase(it);
    return true;
  }
  return false;
}

std::vector<CommandSender::Unanswered> CommandSender::tick(app::Bus& bus, double now) {
  std::vector<Unanswered> out;
  for (auto it = pending_.begin(); it != pending_.end();) {
    auto& list = it->second;
    for (size_t i = 0; i < list.size();) {
      Pending& p = list[i];
      if (--p.left <= 0) {
        out.push_back({it->first, p.verb, p.target, p.tag});
        ++unanswered_;
        list.erase(list.begin() + static_cast<std::ptrdiff_t>(i));
        continue;
      }
      if (--p.resend_in <= 0) {
        publish(bus, now, it->first, p);
        p.resend_in = timing_.resend_every;
      }
      ++i;
    }
    it = list.empty() ? pending_.erase(it) : std::next(it);
  }
  return out;
}

}  // namespace forehand::shoreside
