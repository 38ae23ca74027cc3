#pragma once
// The viewer's web server (Boost.Beast, HTTP and WebSocket on one port): serves the page at /
// and carries frames on /ws. It is the ViewerLink of the process host. One I/O thread does all
// socket work; the app's thread only queues frames, so a slow or stuck page never slows the
// shoreside bus: each client's queue is bounded, and when it is full its oldest frames are
// dropped and the client gets a fresh snapshot instead of a gap.

#include <memory>
#include <string>

#include "shoreside/viewer/viewer_link.hpp"

namespace forehand::shoreside {

struct WebServerOptions {
  std::string bind = "127.0.0.1";
  int port = 8480;      // first port tried; 0 = any free port
  int port_tries = 20;  // port, port + 1, ... while taken
  int max_clients = 16;
  int max_queue = 64;
  std::string page;     // the HTML served at /
};

class WebServer : public ViewerLink {
 public:
  /// Binds and starts serving; throws std::runtime_error naming the address when no port is free
  /// or the address is not one of this machine's.
  explicit WebServer(WebServerOptions options);
  ~WebServer() override;
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  int port() const;
  /// http://<bind>:<port>/
  std::string url() const;

  std::vector<uint64_t> waiting_clients() override;
  void send_snapshot(uint64_t client, Frame frame) override;
  void broadcast(Frame frame) override;
  void send_reply(uint64_t client, Frame frame) override;
  std::vector<ClientFrame> take_frames() override;
  LinkStats stats() const override;

  struct Impl;  // the sockets (web_server.cpp)

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace forehand::shoreside
