// forehand-viewer: the viewer app on the process host, with its web server as the link.
#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>

#include "host/app_main.hpp"
#include "host/process_host.hpp"
#include "shoreside/viewer/page/fleet_page.hpp"
#include "shoreside/viewer/viewer_app.hpp"
#include "shoreside/viewer/web_server.hpp"

namespace {

using namespace forehand;

struct ViewerArgs {
  std::string bind, token, url_file;
  int port = -1;
};

}  // namespace

int main(int argc, char** argv) {
  ViewerArgs args;
  host::AppHooks hooks;
  hooks.add_options = [&args](CLI::App& cli) {
    cli.add_option("--bind", args.bind, "address to serve on (default: shoreside.viewer.bind, 127.0.0.1)");
    cli.add_option("--port", args.port, "TCP port, 0 = any free one (default: shoreside.viewer.port, 8480)")
        ->check(CLI::Range(0, 65535));
    cli.add_option("--token", args.token, "the token page commands need (default: a new random one, printed)");
    cli.add_option("--url-file", args.url_file, "write {url, token} here as JSON once serving (forehand launch reads it)");
    cli.footer(
        "Normally started by 'forehand launch' (when the mission has a shoreside.viewer block) or by\n"
        "'forehand view MISSION' against a launched mission. Open the printed address in a browser;\n"
        "the ?token= part lets that page command the fleet.\n"
        "Exit codes: 0 ok, 2 bad mission or arguments, 3 bus or port could not be opened.");
  };
  hooks.prepare = [&args](app::App& a, const mission::Mission& m, const host::ProcessOptions& opt) -> std::shared_ptr<void> {
    auto& viewer = static_cast<shoreside::ViewerApp&>(a);  // info() below makes only ViewerApps
    const shoreside::ViewerConfig config = shoreside::viewer_settings(m).config;
    shoreside::WebServerOptions w;
    w.bind = args.bind.empty() ? config.bind : args.bind;
    w.port = args.port >= 0 ? args.port : config.port;
    w.max_clients = config.max_clients;
    w.max_queue = config.max_queue;
    w.page = shoreside::fleet_page({{"live", {{"ws", "/ws"}, {"mission", m.name}}}});
    auto server = std::make_shared<shoreside::WebServer>(w);
    const std::string token = args.token.empty() ? shoreside::new_page_token() : args.token;
    viewer.set_token(token);
    viewer.set_link(server.get());
    viewer.set_warp(opt.clock.warp);
    const std::string address = server->url() + "?token=" + token;
    if (!args.url_file.empty()) {
      const std::string tmp = args.url_file + ".tmp";
      std::ofstream(tmp) << nlohmann::json{{"url", server->url()}, {"token", token}, {"address", address}}.dump() << "\n";
      std::rename(tmp.c_str(), args.url_file.c_str());
    }
    std::cout << "forehand-viewer: serving " << m.name << " at " << address << std::endl;
    return server;
  };
  return host::app_main(shoreside::ViewerApp::info(), argc, argv, hooks);
}
