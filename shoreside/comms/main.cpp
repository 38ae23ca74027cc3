#include "host/app_main.hpp"
#include "shoreside/comms/comms_app.hpp"

int main(int argc, char** argv) { return forehand::host::app_main(forehand::shoreside::CommsApp::info(), argc, argv); }
