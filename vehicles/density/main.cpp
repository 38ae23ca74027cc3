#include "host/app_main.hpp"
#include "vehicles/density/density_app.hpp"

int main(int argc, char** argv) { return forehand::host::app_main(forehand::vehicles::DensityApp::info(), argc, argv); }
