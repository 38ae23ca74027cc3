#include "vehicles/vessel_apps.hpp"

#include <algorithm>
#include <set>

#include "mission/config_error.hpp"
#include "vehicles/bridge/bridge_app.hpp"
#include "vehicles/density/density_app.hpp"
#include "vehicles/helm/helm_app.hpp"
#include "vehicles/pid/pid_app.hpp"
#include "vehicles/sim/sim_app.hpp"

namespace forehand::vehicles {

const std::vector<const app::AppInfo*>& vessel_apps() {
  static const std::vector<const app::AppInfo*> apps{&SimApp::info(), &PidApp::info(), &HelmApp::info(), &DensityApp::info(), &BridgeApp::info()};
  return apps;
}

namespace {
[[noreturn]] void fail_apps(const mission::Mission& m, const mission::VesselSpec& v, const YAML::Node& at, const std::string& problem) {
  std::string where = m.file;
  if (at.IsDefined() && at.Mark().line >= 0) where += ":" + std::to_string(at.Mark().line + 1);
  std::string kinds;
  for (const auto* info : vessel_apps()) kinds += (kinds.empty() ? "" : ", ") + info->kind;
  throw mission::ConfigError(where + ": " + v.path + ".apps: " + problem + "; allowed: a list of " + kinds + " (sim required)");
}
}  // namespace

std::vector<const app::AppInfo*> vessel_apps(const mission::Mission& m, const mission::VesselSpec& v) {
  if (!v.apps.IsDefined() || v.apps.IsNull()) return vessel_apps();
  if (!v.apps.IsSequence()) fail_apps(m, v, v.apps, "expected a list of app kinds");
  std::set<std::string> named;
  for (const auto& n : v.apps) {
    const std::string kind = n.IsScalar() ? n.Scalar() : "";
    const auto& all = vessel_apps();
    if (std::none_of(all.begin(), all.end(), [&](const app::AppInfo* i) { return i->kind == kind; }))
      fail_apps(m, v, n, n.IsScalar() ? "unknown app '" + kind + "'" : "expected an app kind");
    if (!named.insert(kind).second) fail_apps(m, v, n, "app '" + kind + "' named twice");
  }
  if (!named.count("sim")) fail_apps(m, v, v.apps, "a vessel needs its simulator (sim)");
  std::vector<const app::AppInfo*> out;
  for (const auto* info : vessel_apps())
    if (named.count(info->kind)) out.push_back(info);
  return out;
}

void validate_vessels(const mission::Mission& m) {
  // Every block is checked, also those of apps the vessel does not run: a typo never hides.
  for (const auto& v : m.vessels) {
    vessel_apps(m, v);
    for (const auto* info : vessel_apps()) info->make(m, v);
  }
}

}  // namespace forehand::vehicles
