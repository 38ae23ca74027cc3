#pragma once

#include "app/app.hpp"

namespace forehand::host {

/// The whole main() of an app executable: --help, --example, --interface, or
/// `MISSION --vessel NAME [--warp W] [--wall0 T] [--duration S]` to run it on the process host.
int app_main(const app::AppInfo& info, int argc, char** argv);

/// Prints the --interface text (channels in and out with sample values).
void print_interface(const app::AppInfo& info, std::ostream& os);

}  // namespace forehand::host
