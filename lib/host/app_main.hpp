#pragma once

#include <functional>
#include <memory>

#include "app/app.hpp"

namespace CLI {
class App;
}

namespace forehand::host {

/// Makes the fleet link (DDS) of a bridge process; only the bridge executables pass one.
using LinkFactory = std::function<std::unique_ptr<app::FleetLink>(const mission::Mission&, const std::string& node)>;

struct ProcessOptions;

/// What an app executable adds to the common main(): the viewer its options and web server.
struct AppHooks {
  LinkFactory make_link;
  /// Adds the app's own command-line options.
  std::function<void(CLI::App&)> add_options;
  /// Just before the app runs on the process host: gives it what the host provides besides the
  /// bus (the viewer its web server). The returned object lives as long as the app runs. A
  /// std::runtime_error ends the process with exit code 3 and its message.
  std::function<std::shared_ptr<void>(app::App&, const mission::Mission&, const ProcessOptions&)> prepare;
};

/// The whole main() of an app executable: --help, --example, --interface, or
/// `MISSION --vessel NAME [--warp W] [--wall0 T] [--duration S]` to run it on the process host
/// (shoreside apps take no --vessel).
int app_main(const app::AppInfo& info, int argc, char** argv, const LinkFactory& make_link = {});
int app_main(const app::AppInfo& info, int argc, char** argv, const AppHooks& hooks);

/// Prints the --interface text (channels in and out with sample values).
void print_interface(const app::AppInfo& info, std::ostream& os);

}  // namespace forehand::host
