#include "host/app_main.hpp"
#include "vehicles/helm/helm_app.hpp"

int main(int argc, char** argv) { return forehand::host::app_main(forehand::vehicles::HelmApp::info(), argc, argv); }
