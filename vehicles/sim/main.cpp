#include "host/app_main.hpp"
#include "vehicles/sim/sim_app.hpp"

int main(int argc, char** argv) { return forehand::host::app_main(forehand::vehicles::SimApp::info(), argc, argv); }
