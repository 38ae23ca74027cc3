// The viewer's web server on real loopback sockets, with Beast's own client as the page.
#include "shoreside/viewer/web_server.hpp"

#include <utility>  // before Asio (Boost 1.74 with g++ 12)

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace forehand::shoreside {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

WebServerOptions options() {
  WebServerOptions o;
  o.port = 0;
  o.page = "<html>the page</html>";
  return o;
}

http::response<http::string_body> get(int port, const std::string& target, const std::string& host) {
  net::io_context ioc;
  tcp::socket s(ioc);
  s.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
  http::request<http::empty_body> req(http::verb::get, target, 11);
  req.set(http::field::host, host);
  http::write(s, req);
  beast::flat_buffer b;
  http::response<http::string_body> res;
  http::read(s, b, res);
  return res;
}

template <class Pred>
bool eventually(Pred p) {
  for (int i = 0; i < 500; ++i) {
    if (p()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

struct Page {
  net::io_context ioc;
  websocket::stream<tcp::socket> ws{ioc};
  explicit Page(int port, int receive_buffer = 0) {
    if (receive_buffer) {
      ws.next_layer().open(tcp::v4());
      ws.next_layer().set_option(net::socket_base::receive_buffer_size(receive_buffer));
    }
    ws.next_layer().connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
    ws.handshake("127.0.0.1:" + std::to_string(port), "/ws");
  }
  std::string read() {
    beast::flat_buffer b;
    ws.read(b);
    return beast::buffers_to_string(b.data());
  }
};

Frame text(std::string s) { return std::make_shared<const std::string>(std::move(s)); }

TEST(WebServer, ServesThePageAtTheRootAndRefusesOtherPathsAndHosts) {
  WebServer server(options());
  const std::string host = "127.0.0.1:" + std::to_string(server.port());
  auto res = get(server.port(), "/?token=abc", host);
  EXPECT_EQ(res.result(), http::status::ok);
  EXPECT_EQ(res.body(), "<html>the page</html>");
  EXPECT_EQ(get(server.port(), "/secret", host).result(), http::status::not_found);
  EXPECT_EQ(get(server.port(), "/", "attacker.example").result(), http::status::forbidden);
  EXPECT_EQ(get(server.port(), "/", "localhost:" + std::to_string(server.port())).result(), http::status::ok);
  const LinkStats s = server.stats();
  EXPECT_EQ(s.http_requests, 4);
  EXPECT_EQ(s.refused.at("HTTP path not found"), 1);
  EXPECT_EQ(s.refused.at("Host not allowed"), 1);
  EXPECT_EQ(s.url, "http://127.0.0.1:" + std::to_string(server.port()) + "/");
}

TEST(WebServer, ATakenPortMovesToTheNextFreeOneAndABadAddressIsNamed) {
  WebServer first(options());
  WebServerOptions o = options();
  o.port = first.port();
  WebServer second(o);
  EXPECT_NE(second.port(), first.port());
  EXPECT_GT(second.port(), first.port());
  o.port_tries = 1;
  try {
    WebServer third(o);
    FAIL() << "a taken port with no tries left was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(first.port())), std::string::npos) << e.what();
  }
  o.bind = "not-an-address";
  try {
    WebServer bad(o);
    FAIL() << "a bad bind address was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not-an-address"), std::string::npos) << e.what();
  }
}

TEST(WebServer, APageWaitsForItsSnapshotThenGetsBroadcastsAndItsFramesReachTheApp) {
  WebServer server(options());
  Page page(server.port());
  ASSERT_TRUE(eventually([&] { return server.waiting_clients().size() == 1; }));
  const uint64_t id = server.waiting_clients()[0];
  server.broadcast(text("before the snapshot"));  // never reaches a waiting page
  server.send_snapshot(id, text("snapshot"));
  server.broadcast(text("delta 1"));
  EXPECT_EQ(page.read(), "snapshot");
  EXPECT_EQ(page.read(), "delta 1");
  EXPECT_TRUE(server.waiting_clients().empty());
  page.ws.write(net::buffer(std::string("{\"type\":\"command\"}")));
  std::vector<ClientFrame> frames;
  ASSERT_TRUE(eventually([&] {
    for (auto& f : server.take_frames()) frames.push_back(f);
    return !frames.empty();
  }));
  EXPECT_EQ(frames[0].client, id);
  EXPECT_EQ(frames[0].text, "{\"type\":\"command\"}");
  EXPECT_EQ(server.stats().clients, 1);
}

TEST(WebServer, AStuckPageLosesItsOldestFramesAndIsResynchronisedWhileOthersGetEverything) {
  WebServerOptions o = options();
  o.max_queue = 8;
  WebServer server(o);
  Page stuck(server.port(), 4096);  // never reads
  Page healthy(server.port());
  ASSERT_TRUE(eventually([&] { return server.waiting_clients().size() == 2; }));
  for (uint64_t id : server.waiting_clients()) server.send_snapshot(id, text("snapshot"));
  std::atomic<int> received{0};
  std::thread reader([&] {
    EXPECT_EQ(healthy.read(), "snapshot");
    for (int i = 0; i < 200; ++i) {
      healthy.read();
      ++received;
    }
  });
  const Frame big = text(std::string(256 * 1024, 'x'));
  for (int i = 0; i < 200; ++i) {
    server.broadcast(big);  // returns at once whatever the pages do
    // The healthy page keeps up; pace the sender so only a page that reads nothing falls behind.
    eventually([&] { return received.load() >= i - 4; });
  }
  reader.join();
  EXPECT_EQ(received.load(), 200);
  const LinkStats s = server.stats();
  EXPECT_GT(s.frames_dropped, 0);
  EXPECT_GE(s.resyncs, 1);
  EXPECT_EQ(server.waiting_clients().size(), 1u);  // the stuck page, waiting for a fresh snapshot
}

}  // namespace
}  // namespace forehand::shoreside
