#pragma once

#include <functional>
#include <memory>

#include "app/app.hpp"

namespace forehand::host {

/// Makes the fleet link (DDS) of a bridge process; only the bridge executables pass one.
using LinkFactory = std::function<std::unique_ptr<app::FleetLink>(const mission::Mission&, const std::string& node)>;

/// The whole main() of an app executable: --help, --example, --interface, or
/// `MISSION --vessel NAME [--warp W] [--wall0 T] [--duration S]` to run it on the process host
/// (shoreside apps take no --vessel).
int app_main(const app::AppInfo& info, int argc, char** argv, const LinkFactory& make_link = {});

/// Prints the --interface text (channels in and out with sample values).
void print_interface(const app::AppInfo& info, std::ostream& os);

}  // namespace forehand::host
