#include "tools/launcher/isolation.hpp"

#include <algorithm>
#include <tuple>

namespace forehand::tools {

bool HeardApp::operator<(const HeardApp& o) const {
  return std::tie(node, app, source, mission_id, mission_digest) < std::tie(o.node, o.app, o.source, o.mission_id, o.mission_digest);
}

namespace {

bool contains(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

// "alder/sim, alder/helm (host:12, host:13)": who was heard, for the message.
std::string who(const std::set<HeardApp>& apps) {
  std::string names, sources;
  std::set<std::string> seen_sources;
  size_t shown = 0;
  for (const auto& a : apps) {
    if (shown < 4) names += (names.empty() ? "" : ", ") + a.node + "/" + a.app;
    ++shown;
    if (!a.source.empty() && seen_sources.insert(a.source).second && seen_sources.size() <= 3)
      sources += (sources.empty() ? "" : ", ") + a.source;
  }
  if (shown > 4) names += " and " + std::to_string(shown - 4) + " more";
  return names + (sources.empty() ? "" : " from " + sources);
}

std::string channel_list(const std::map<std::string, int64_t>& channels) {
  std::string out;
  int64_t total = 0;
  for (const auto& [c, n] : channels) {
    total += n;
    if (out.size() < 60) out += (out.empty() ? "" : ", ") + c;
  }
  return std::to_string(total) + " message(s) on " + out;
}

// Which mission the apps heard on a bus belong to, against ours.
enum class Whose { ours, other_file, other_id, unknown };

Whose whose(const LaunchPlan& plan, const HeardApp& a) {
  if (a.mission_id.empty()) return Whose::unknown;
  if (a.mission_id != plan.mission_id) return Whose::other_id;
  if (!a.mission_digest.empty() && a.mission_digest != plan.mission_digest) return Whose::other_file;
  return Whose::ours;
}

std::string bus_problem(const LaunchPlan& plan, const HeardBus& b) {
  const std::string bus = "LCM bus of " + b.community + " (" + b.url + ")";
  if (b.apps.empty()) {
    return bus + " already carries traffic not from Forehand apps (" + channel_list(b.channels) +
           "): another program uses this port; give the mission other ports";
  }
  std::set<std::string> other_ids;
  bool other_file = false, ours = false;
  for (const auto& a : b.apps) {
    switch (whose(plan, a)) {
      case Whose::other_id: other_ids.insert(a.mission_id); break;
      case Whose::other_file: other_file = true; break;
      case Whose::ours: ours = true; break;
      case Whose::unknown: break;
    }
  }
  if (!other_ids.empty()) {
    const std::string id = *other_ids.begin();
    return bus + " already carries mission '" + id + "' (" + who(b.apps) +
           "): two missions on one bus mix their vessels; stop it (forehand stop " + id +
           ") or give this mission other ports";
  }
  if (other_file) {
    return bus + " already carries another mission file with the id '" + plan.mission_id + "' (" + who(b.apps) +
           "): stop it (forehand stop " + plan.mission_id + ") or give this mission other ports and another id";
  }
  if (ours) {
    return bus + " already carries this mission (" + who(b.apps) + "): it is launched already; stop it first (forehand stop " +
           plan.mission_id + ")";
  }
  return bus + " already carries Forehand apps of an unknown mission (" + who(b.apps) + "); give this mission other ports";
}

}  // namespace

std::vector<std::string> isolation_problems(const LaunchPlan& plan, const std::vector<HeardBus>& buses,
                                            const HeardPartition& partition) {
  std::vector<std::string> out;
  for (HeardBus b : buses) {
    // LCM's udpm provider sends one of these whenever any process opens the bus (its multicast
    // self-test): `forehand status` or `deploy` of a running mission, or another launch checking.
    b.channels.erase("LCM_SELF_TEST");
    // `forehand deploy` of this very mission, run at once after `forehand launch` (the MOOS habit
    // and the demo's): its COMMANDs, resent until acknowledged, are for the launch being checked.
    const auto commands = b.channels.find("COMMAND");
    if (commands != b.channels.end() && b.command_ids.size() == 1 && b.command_ids.count(plan.mission_id) &&
        b.command_ids.at(plan.mission_id) == commands->second) {
      b.channels.erase(commands);
    }
    if (!b.channels.empty()) out.push_back(bus_problem(plan, b));
  }

  // The partition: every group of this mission id, wherever it runs.
  std::set<std::string> other_digests;
  for (const auto& d : partition.shoreside_digests)
    if (d != plan.mission_digest) other_digests.insert(d);
  for (const auto& a : partition.apps)
    if (whose(plan, a) == Whose::other_file) other_digests.insert(a.mission_digest);
  if (!other_digests.empty()) {
    out.push_back(partition.where + " already carries another mission file with the id '" + plan.mission_id + "' (digest " +
                  *other_digests.begin() + ", this file " + plan.mission_digest +
                  "): their vessels and shoresides would mix; give one of them another id");
  }
  for (const auto& g : partition.origins) {
    std::set<HeardApp> of_group;
    for (const auto& a : partition.apps)
      if (a.node == g) of_group.insert(a);
    const std::string heard = of_group.empty() ? "" : " (" + who(of_group) + ")";
    if (contains(plan.starts, g)) {
      out.push_back(partition.where + ": " + (g == "shoreside" ? "a shoreside" : "vessel " + g) + " of this mission id is already running" +
                    heard + "; a second one would mix with it. Stop it first (forehand stop " + plan.mission_id + ")");
    } else if (!contains(plan.mission_groups, g)) {
      out.push_back(partition.where + " carries vessel '" + g + "'" + heard + ", which this mission does not have: another mission uses the id '" +
                    plan.mission_id + "'; give one of them another id");
    }
  }
  return out;
}

}  // namespace forehand::tools
