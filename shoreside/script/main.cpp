#include "host/app_main.hpp"
#include "shoreside/script/script_app.hpp"

int main(int argc, char** argv) { return forehand::host::app_main(forehand::shoreside::ScriptApp::info(), argc, argv); }
