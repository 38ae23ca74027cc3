#include "vehicles/vessel_apps.hpp"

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

void validate_vessels(const mission::Mission& m) {
  for (const auto& v : m.vessels)
    for (const auto* info : vessel_apps()) info->make(m, v);
}

}  // namespace forehand::vehicles
