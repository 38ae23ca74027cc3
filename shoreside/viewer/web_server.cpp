#include "shoreside/viewer/web_server.hpp"

// Boost.Beast (Debian's libboost-dev, header-only) over Boost.Asio: HTTP and WebSocket from one
// well-kept library, no second event loop. Only this file includes it, so the rest of the
// viewer builds fast and knows nothing of sockets.
#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange without it (g++ 12)

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

namespace forehand::shoreside {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

constexpr size_t kMaxFrameIn = 64 * 1024;  // a page's request is a few dozen bytes
constexpr auto kHttpTimeout = std::chrono::seconds(30);

// The host part of a Host or Origin value ("127.0.0.1:8480" -> "127.0.0.1", "[::1]:80" -> "::1").
std::string host_part(std::string v) {
  if (const auto scheme = v.find("://"); scheme != std::string::npos) v = v.substr(scheme + 3);
  if (!v.empty() && v[0] == '[') {
    const auto close = v.find(']');
    return close == std::string::npos ? v : v.substr(1, close - 1);
  }
  const auto colon = v.find(':');
  return colon == std::string::npos ? v : v.substr(0, colon);
}

bool is_loopback_name(const std::string& host) {
  return host == "127.0.0.1" || host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

}  // namespace

struct WsSession;

struct WebServer::Impl : std::enable_shared_from_this<WebServer::Impl> {
  WebServerOptions options;
  net::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  std::thread thread;
  int port = 0;
  bool loopback = true;

  mutable std::mutex mutex;  // guards everything below; sessions' queues too
  std::map<uint64_t, std::shared_ptr<WsSession>> clients;
  uint64_t next_id = 1;
  std::vector<ClientFrame> inbox;
  LinkStats stats;

  void refuse(const std::string& why) {
    std::lock_guard<std::mutex> lock(mutex);
    ++stats.refused[why];
  }
  void accept();
  void kick(const std::shared_ptr<WsSession>& s);
  void push(uint64_t client, Frame frame, bool snapshot);
};

// One page's WebSocket. Its queue is filled under Impl::mutex by any thread; everything else
// happens on the I/O thread.
struct WsSession : std::enable_shared_from_this<WsSession> {
  WsSession(std::shared_ptr<WebServer::Impl> owner, tcp::socket socket, uint64_t client_id)
      : server(std::move(owner)), ws(std::move(socket)), id(client_id) {}

  std::shared_ptr<WebServer::Impl> server;
  websocket::stream<beast::tcp_stream> ws;
  uint64_t id;
  beast::flat_buffer in;
  // Under server->mutex:
  std::deque<Frame> queue;
  bool waiting = true;  // wants a snapshot before any broadcast
  bool open = false;
  // I/O thread only:
  bool writing = false;

  void start(http::request<http::string_body> req) {
    ws.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws.read_message_max(kMaxFrameIn);
    ws.auto_fragment(false);  // one frame per message: a snapshot is one write, not hundreds of 4 KiB pieces
    ws.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return self->close();
      {
        std::lock_guard<std::mutex> lock(self->server->mutex);
        self->open = true;
      }
      self->read();
    });
  }

  void read() {
    ws.async_read(in, [self = shared_from_this()](beast::error_code ec, size_t) {
      if (ec) {
        if (ec == websocket::error::message_too_big || ec == websocket::error::buffer_overflow) self->server->refuse("frame over 64 KiB (connection closed)");
        return self->close();
      }
      if (!self->ws.got_text()) {
        self->server->refuse("binary frame (the page sends JSON text)");
      } else {
        std::lock_guard<std::mutex> lock(self->server->mutex);
        self->server->inbox.push_back({self->id, beast::buffers_to_string(self->in.data())});
      }
      self->in.consume(self->in.size());
      self->read();
    });
  }

  void write_next() {
    if (writing) return;
    Frame next;
    {
      std::lock_guard<std::mutex> lock(server->mutex);
      if (!open || queue.empty()) return;
      next = queue.front();
      queue.pop_front();
    }
    writing = true;
    ws.text(true);
    ws.async_write(net::buffer(*next), [self = shared_from_this(), next](beast::error_code ec, size_t n) {
      self->writing = false;
      if (ec) return self->close();
      {
        std::lock_guard<std::mutex> lock(self->server->mutex);
        ++self->server->stats.frames_sent;
        self->server->stats.bytes_sent += static_cast<int64_t>(n);
      }
      self->write_next();
    });
  }

  void close() {
    std::lock_guard<std::mutex> lock(server->mutex);
    open = false;
    queue.clear();
    server->clients.erase(id);
  }
};

// One HTTP connection until it asks for a WebSocket or closes.
struct HttpSession : std::enable_shared_from_this<HttpSession> {
  HttpSession(std::shared_ptr<WebServer::Impl> owner, tcp::socket socket) : server(std::move(owner)), stream(std::move(socket)) {}

  std::shared_ptr<WebServer::Impl> server;
  beast::tcp_stream stream;
  beast::flat_buffer buffer;
  std::optional<http::request_parser<http::string_body>> parser;

  void read() {
    parser.emplace();
    parser->body_limit(8 * 1024);
    stream.expires_after(kHttpTimeout);
    http::async_read(stream, buffer, *parser, [self = shared_from_this()](beast::error_code ec, size_t) {
      if (ec == http::error::end_of_stream) return self->shut();
      if (ec) {
        if (ec != beast::error::timeout) self->server->refuse("unreadable HTTP request (" + ec.message() + ")");
        return self->shut();
      }
      self->handle(self->parser->release());
    });
  }

  // Pages of this server only: a request whose Host is not this machine's name for the server is
  // another site's page reaching in through a DNS name it controls (DNS rebinding).
  bool host_allowed(const http::request<http::string_body>& req) const {
    if (!server->loopback) return true;
    return is_loopback_name(host_part(std::string(req[http::field::host])));
  }

  void handle(http::request<http::string_body> req) {
    {
      std::lock_guard<std::mutex> lock(server->mutex);
      ++server->stats.http_requests;
    }
    if (!host_allowed(req)) return reply(req, http::status::forbidden, "text/plain", "Host not allowed: this viewer serves " + server->options.bind + " only\n", "Host not allowed");
    const std::string target(req.target());
    const std::string path = target.substr(0, target.find('?'));
    if (websocket::is_upgrade(req)) {
      if (path != "/ws") return reply(req, http::status::not_found, "text/plain", "no WebSocket at " + path + "; use /ws\n", "WebSocket at an unknown path");
      const std::string origin(req[http::field::origin]);
      // A browser always sends Origin; a page of another site must not read the fleet.
      if (!origin.empty() && host_part(origin) != host_part(std::string(req[http::field::host]))) {
        return reply(req, http::status::forbidden, "text/plain", "WebSocket from another origin refused\n", "WebSocket from another origin");
      }
      std::shared_ptr<WsSession> ws;
      {
        std::lock_guard<std::mutex> lock(server->mutex);
        if (static_cast<int>(server->clients.size()) >= server->options.max_clients) {
          ws = nullptr;
        } else {
          const uint64_t id = server->next_id++;
          ws = std::make_shared<WsSession>(server, stream.release_socket(), id);
          server->clients[id] = ws;
          ++server->stats.connections;
        }
      }
      if (!ws) {
        return reply(req, http::status::service_unavailable, "text/plain",
                     "too many pages connected (max_clients " + std::to_string(server->options.max_clients) + ")\n", "too many pages");
      }
      beast::get_lowest_layer(ws->ws).expires_never();
      ws->start(std::move(req));
      return;
    }
    if (req.method() != http::verb::get && req.method() != http::verb::head) {
      return reply(req, http::status::method_not_allowed, "text/plain", "only GET\n", "HTTP method other than GET");
    }
    if (path == "/" || path == "/index.html") return reply(req, http::status::ok, "text/html; charset=utf-8", server->options.page, "");
    if (path == "/favicon.ico") return reply(req, http::status::no_content, "text/plain", "", "");
    reply(req, http::status::not_found, "text/plain", "not found: " + path + "\n", "HTTP path not found");
  }

  void reply(const http::request<http::string_body>& req, http::status status, const char* type, std::string body,
             const std::string& refusal) {
    if (!refusal.empty()) server->refuse(refusal);
    auto res = std::make_shared<http::response<http::string_body>>(status, req.version());
    res->set(http::field::server, "forehand-viewer");
    res->set(http::field::content_type, type);
    // The page and its data never go to a cache or another site.
    res->set(http::field::cache_control, "no-store");
    res->set("X-Content-Type-Options", "nosniff");
    res->set("Content-Security-Policy", "default-src 'self'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; connect-src 'self'; img-src 'self' data:");
    res->keep_alive(req.keep_alive() && status == http::status::ok);
    if (req.method() != http::verb::head) res->body() = std::move(body);
    res->prepare_payload();
    http::async_write(stream, *res, [self = shared_from_this(), res](beast::error_code ec, size_t) {
      if (ec || !res->keep_alive()) return self->shut();
      self->read();
    });
  }

  void shut() {
    beast::error_code ec;
    stream.socket().shutdown(tcp::socket::shutdown_send, ec);
  }
};

void WebServer::Impl::accept() {
  acceptor.async_accept(ioc, [self = shared_from_this()](beast::error_code ec, tcp::socket socket) {
    if (!self->acceptor.is_open()) return;
    if (!ec) std::make_shared<HttpSession>(self, std::move(socket))->read();
    self->accept();
  });
}

void WebServer::Impl::kick(const std::shared_ptr<WsSession>& s) {
  net::post(ioc, [s] { s->write_next(); });
}

void WebServer::Impl::push(uint64_t client, Frame frame, bool snapshot) {
  std::shared_ptr<WsSession> s;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = clients.find(client);
    if (it == clients.end() || !it->second->open) return;
    s = it->second;
    if (snapshot) {
      s->waiting = false;
      s->queue.clear();  // the snapshot supersedes whatever was left
    }
    s->queue.push_back(std::move(frame));
  }
  kick(s);
}

WebServer::WebServer(WebServerOptions options) : impl_(std::make_shared<Impl>()) {
  impl_->options = std::move(options);
  beast::error_code ec;
  const auto address = net::ip::make_address(impl_->options.bind, ec);
  if (ec) throw std::runtime_error("cannot serve on '" + impl_->options.bind + "': not an IP address (" + ec.message() + ")");
  impl_->loopback = address.is_loopback();
  const int first = impl_->options.port;
  const int tries = first == 0 ? 1 : std::max(1, impl_->options.port_tries);
  std::string last_error;
  for (int i = 0; i < tries && first + i <= 65535; ++i) {
    beast::error_code e;
    tcp::acceptor a(impl_->ioc);
    const tcp::endpoint ep(address, static_cast<unsigned short>(first == 0 ? 0 : first + i));
    a.open(ep.protocol(), e);
    if (!e) a.set_option(net::socket_base::reuse_address(true), e);
    if (!e) a.bind(ep, e);
    if (!e) a.listen(net::socket_base::max_listen_connections, e);
    if (!e) {
      impl_->acceptor = std::move(a);
      impl_->port = impl_->acceptor.local_endpoint().port();
      break;
    }
    last_error = e.message();
    if (e != net::error::address_in_use) break;  // another port will not help
  }
  if (!impl_->port) {
    throw std::runtime_error("cannot serve on " + impl_->options.bind + ":" + std::to_string(first) +
                             (tries > 1 ? " to " + std::to_string(first + tries - 1) : std::string()) + ": " + last_error +
                             " (set shoreside.viewer.port or --port; 0 takes any free port)");
  }
  impl_->stats.url = url();
  impl_->accept();
  impl_->thread = std::thread([impl = impl_] { impl->ioc.run(); });
}

WebServer::~WebServer() {
  net::post(impl_->ioc, [impl = impl_] {
    beast::error_code ec;
    impl->acceptor.close(ec);
    impl->ioc.stop();
  });
  if (impl_->thread.joinable()) impl_->thread.join();
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->clients.clear();  // sessions hold the server; break the cycle
}

int WebServer::port() const { return impl_->port; }

std::string WebServer::url() const {
  const std::string& b = impl_->options.bind;
  const std::string host = b.find(':') != std::string::npos ? "[" + b + "]" : b;
  return "http://" + host + ":" + std::to_string(impl_->port) + "/";
}

std::vector<uint64_t> WebServer::waiting_clients() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<uint64_t> out;
  for (const auto& [id, s] : impl_->clients)
    if (s->open && s->waiting) out.push_back(id);
  return out;
}

void WebServer::send_snapshot(uint64_t client, Frame frame) { impl_->push(client, std::move(frame), true); }

void WebServer::send_reply(uint64_t client, Frame frame) { impl_->push(client, std::move(frame), false); }

void WebServer::broadcast(Frame frame) {
  std::vector<std::shared_ptr<WsSession>> kicked;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    for (auto& [id, s] : impl_->clients) {
      if (!s->open || s->waiting) continue;
      if (static_cast<int>(s->queue.size()) >= impl_->options.max_queue) {
        // Dropping the oldest deltas would leave the page a wrong picture; it gets a snapshot.
        impl_->stats.frames_dropped += static_cast<int64_t>(s->queue.size());
        ++impl_->stats.resyncs;
        s->queue.clear();
        s->waiting = true;
        continue;
      }
      s->queue.push_back(frame);
      kicked.push_back(s);
    }
  }
  for (const auto& s : kicked) impl_->kick(s);
}

std::vector<ClientFrame> WebServer::take_frames() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<ClientFrame> out;
  out.swap(impl_->inbox);
  return out;
}

LinkStats WebServer::stats() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  LinkStats s = impl_->stats;
  s.clients = 0;
  for (const auto& [id, c] : impl_->clients) s.clients += c->open ? 1 : 0;
  return s;
}

}  // namespace forehand::shoreside
