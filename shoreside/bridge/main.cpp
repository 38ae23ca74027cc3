#include "dds/dds_fleet_link.hpp"
#include "host/app_main.hpp"
#include "shoreside/bridge/shore_bridge_app.hpp"

int main(int argc, char** argv) {
  return forehand::host::app_main(forehand::shoreside::ShoreBridgeApp::info(), argc, argv, forehand::dds::make_link);
}
