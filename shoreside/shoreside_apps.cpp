#include "shoreside/shoreside_apps.hpp"

#include "mission/yaml_fields.hpp"
#include "shoreside/ais/ais_app.hpp"
#include "shoreside/bridge/shore_bridge_app.hpp"
#include "shoreside/collisions/collisions_app.hpp"
#include "shoreside/comms/comms_app.hpp"
#include "shoreside/script/script_app.hpp"
#include "shoreside/viewer/viewer_app.hpp"

namespace forehand::shoreside {

const std::vector<const app::AppInfo*>& shoreside_apps() {
  static const std::vector<const app::AppInfo*> apps{&ShoreBridgeApp::info(), &CommsApp::info(), &CollisionsApp::info()};
  return apps;
}

void validate_shoreside(const mission::Mission& m) {
  const YAML::Node shore = m.root["shoreside"];
  if (shore && !shore.IsNull()) {
    mission::YamlReader r(shore, m.file, "shoreside");
    if (!shore.IsMap()) r.fail(shore, "", "expected a mapping", "bridge, comms, collisions, viewer");
    r.child("bridge");
    r.child("comms");
    r.child("collisions");
    r.child("viewer");
    r.finish();
  }
  const mission::VesselSpec spec = mission::shoreside_spec(m);
  for (const auto* info : shoreside_apps()) info->make(m, spec);
  viewer_settings(m);
  read_script(m);
  read_traffic_config(m);
}

std::vector<const app::AppInfo*> mission_shoreside_apps(const mission::Mission& m) {
  std::vector<const app::AppInfo*> apps = shoreside_apps();
  if (!read_script(m).empty()) apps.push_back(&ScriptApp::info());
  if (read_traffic_config(m).present) apps.push_back(&AisApp::info());
  return apps;
}

std::vector<const app::AppInfo*> launched_shoreside_apps(const mission::Mission& m) {
  std::vector<const app::AppInfo*> apps = mission_shoreside_apps(m);
  if (viewer_settings(m).present) apps.push_back(&ViewerApp::info());
  return apps;
}

}  // namespace forehand::shoreside
