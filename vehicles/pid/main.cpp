#include "host/app_main.hpp"
#include "vehicles/pid/pid_app.hpp"

int main(int argc, char** argv) { return forehand::host::app_main(forehand::vehicles::PidApp::info(), argc, argv); }
