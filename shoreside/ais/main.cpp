#include "host/app_main.hpp"
#include "shoreside/ais/ais_app.hpp"

int main(int argc, char** argv) { return forehand::host::app_main(forehand::shoreside::AisApp::info(), argc, argv); }
