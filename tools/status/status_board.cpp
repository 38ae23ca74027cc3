#include "tools/status/status_board.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "host/appcast.hpp"
#include "shoreside/shoreside_apps.hpp"
#include "vehicles/vessel_apps.hpp"

namespace forehand::tools {

std::vector<ExpectedApp> expected_apps(const mission::Mission& m) {
  std::vector<ExpectedApp> out;
  for (const auto* info : shoreside::launched_shoreside_apps(m)) out.push_back({"shoreside", info->kind});
  for (const auto& v : m.vessels) {
    for (const auto* info : vehicles::vessel_apps(m, v)) out.push_back({v.name, info->kind});
  }
  return out;
}

void StatusBoard::add(const fhmsg::node_report_t& r) {
  vessels[r.name] = r;
  newest = std::max(newest, r.utime);
}

void StatusBoard::add(const fhmsg::appcast_t& a) { note(a, static_cast<double>(a.utime) * 1e-6, a.period); }

// On the listener's wall clock an APPCAST comes about every kAppcastPeriod (below warp 1 less
// often, which the message cannot tell: the window is as it was before APPCASTs had a period).
void StatusBoard::add(const fhmsg::appcast_t& a, double received) { note(a, received, host::kAppcastPeriod); }

void StatusBoard::note(const fhmsg::appcast_t& a, double received, double period) {
  const std::string key = a.node + "/" + a.app;
  apps[key] = a;
  newest = std::max(newest, a.utime);
  senders.note(key, a.source, received, period);
  last_received = std::max(last_received, received);
}

MissionHealth mission_health(const StatusBoard& b, const std::vector<ExpectedApp>& expected, double stale_after_s,
                             const MissionIdentity& identity) {
  MissionHealth h;
  std::set<std::string> keys;
  for (const auto& e : expected) {
    keys.insert(e.key());
    AppHealth a;
    a.app = e;
    const auto it = b.apps.find(e.key());
    if (it != b.apps.end()) {
      a.heard = true;
      a.silent_s = b.now() - static_cast<double>(it->second.utime) * 1e-6;
      // By default each app by its own period: at warp 10 APPCASTs come every 10 mission seconds.
      const double period = it->second.period > 0 ? it->second.period : host::kAppcastPeriod;
      a.stale = a.silent_s > (stale_after_s > 0 ? stale_after_s : host::kSilentPeriods * period);
    }
    h.apps.push_back(a);
  }
  for (const auto& [key, a] : b.apps) {
    if (!keys.count(key)) h.strays.push_back(key);
    // An app of a build before mission ids were stamped says nothing: no judgement.
    if (identity.id.empty() || a.mission_id.empty()) continue;
    if (a.mission_id != identity.id) {
      h.foreign.push_back(key + ": APPCAST of mission '" + a.mission_id + "', not '" + identity.id + "'");
    } else if (!identity.digest.empty() && !a.mission_digest.empty() && a.mission_digest != identity.digest) {
      h.foreign.push_back(key + ": runs another mission file with the id '" + a.mission_id + "' (digest " + a.mission_digest +
                          ", this file " + identity.digest + ")");
    }
  }
  h.conflicts = b.senders.conflicts(b.last_received);
  return h;
}

std::vector<std::string> MissionHealth::warnings() const {
  std::vector<std::string> out;
  for (const auto& a : apps) {
    if (a.ok()) continue;
    std::ostringstream os;
    os.setf(std::ios::fixed);
    os.precision(1);
    os << a.app.key() << ": ";
    if (!a.heard) {
      os << "no APPCAST heard (not running, or not started yet)";
    } else {
      os << "silent for " << a.silent_s << " s of mission time (dead or hung?)";
    }
    out.push_back(os.str());
  }
  for (const auto& s : strays) out.push_back(s + ": heard, but the mission runs no such app (another mission on this port?)");
  for (const auto& f : foreign) out.push_back(f);
  for (const auto& c : conflicts) out.push_back(fleet::describe(c));
  return out;
}

bool MissionHealth::helm_stale(const std::string& vessel) const {
  for (const auto& a : apps) {
    if (a.app.node == vessel && a.app.kind == "helm") return !a.ok();
  }
  return false;  // the vessel runs no helm: nothing to be stale
}

}  // namespace forehand::tools
