#include "dds/dds_fleet_link.hpp"
#include "host/app_main.hpp"
#include "vehicles/bridge/bridge_app.hpp"

int main(int argc, char** argv) {
  return forehand::host::app_main(forehand::vehicles::BridgeApp::info(), argc, argv, forehand::dds::make_link);
}
