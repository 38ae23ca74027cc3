#include "host/app_main.hpp"
#include "shoreside/collisions/collisions_app.hpp"

int main(int argc, char** argv) { return forehand::host::app_main(forehand::shoreside::CollisionsApp::info(), argc, argv); }
