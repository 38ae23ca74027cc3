// UdpmSocket and the process host's UdpmBus against liblcm's own udpm publisher on a real multicast group:
// small and fragmented messages arrive byte for byte, other channels are not delivered, and a
// datagram that is not LCM's is counted and dropped without disturbing what follows.
#include "app/udpm_bus.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace forehand::app {
namespace {

std::string test_url() {
  const int port = 20000 + static_cast<int>(::getpid() % 20000);
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
}

// Waits for and receives datagrams until `done` or 3 s have passed.
template <class Done>
void pump(UdpmBus& bus, Done done) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (!done() && std::chrono::steady_clock::now() < until) {
    pollfd p{bus.fd(), POLLIN, 0};
    if (::poll(&p, 1, 50) > 0) {
      ASSERT_GE(bus.receive(), 0);
    }
  }
}

std::vector<uint8_t> bytes(size_t n, uint8_t seed) {
  std::vector<uint8_t> b(n);
  for (size_t i = 0; i < n; ++i) b[i] = static_cast<uint8_t>(seed + i * 13);
  return b;
}

TEST(UdpmAddress, ParsesTheProcessHostsUrlsAndNamesABadOne) {
  const UdpmAddress a = parse_udpm_url("udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4000000");
  EXPECT_EQ(a.group, "239.255.76.67");
  EXPECT_EQ(a.port, 7667);
  EXPECT_EQ(a.recv_buf_size, 4000000);
  EXPECT_EQ(parse_udpm_url("udpm://239.255.76.67:9001").recv_buf_size, 0);
  for (const char* bad : {"memq://", "udpm://239.255.76.67", "udpm://nowhere:1", "udpm://239.255.76.67:70000"}) {
    try {
      parse_udpm_url(bad);
      ADD_FAILURE() << bad << " parsed";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

TEST(UdpmBus, ReceivesWhatLiblcmPublishesSmallAndInFragments) {
  const std::string url = test_url();
  lcm::LCM publisher(url);
  ASSERT_TRUE(publisher.good()) << url << ": no multicast route (PLATFORM.md)";
  lcm::LCM own(url);
  UdpmBus bus(own, url, "test");
  std::map<std::string, std::vector<std::vector<uint8_t>>> got;
  for (const char* ch : {"SMALL", "BIG", "NODE_REPORT"}) {
    bus.subscribe_raw(ch, [&got, ch](const uint8_t* d, int n) { got[ch].emplace_back(d, d + n); });
  }
  const auto small = bytes(200, 1), big = bytes(150000, 2);  // LCM fragments above 1400 bytes
  publisher.publish("SMALL", small.data(), static_cast<unsigned>(small.size()));
  publisher.publish("BIG", big.data(), static_cast<unsigned>(big.size()));
  publisher.publish("NODE_REPORT_LOCAL", small.data(), static_cast<unsigned>(small.size()));  // not subscribed
  publisher.publish("NODE_REPORT", small.data(), static_cast<unsigned>(small.size()));
  bus.publish_raw("SMALL", big);  // its own messages come back too, as with liblcm's receiver
  pump(bus, [&] { return got["SMALL"].size() >= 2 && got["BIG"].size() >= 1 && got["NODE_REPORT"].size() >= 1; });
  ASSERT_EQ(got["SMALL"].size(), 2u);
  EXPECT_EQ(got["SMALL"][0], small);
  EXPECT_EQ(got["SMALL"][1], big);
  ASSERT_EQ(got["BIG"].size(), 1u);
  EXPECT_EQ(got["BIG"][0], big);
  EXPECT_EQ(got["NODE_REPORT"].size(), 1u) << "NODE_REPORT_LOCAL must not reach NODE_REPORT";
  EXPECT_EQ(bus.messages_in(), 4);
  EXPECT_EQ(bus.datagrams().malformed(), 0);
}

TEST(UdpmBus, ADatagramThatIsNotLcmsIsCountedAndTheNextMessageStillArrives) {
  const std::string url = test_url();
  lcm::LCM publisher(url);
  ASSERT_TRUE(publisher.good()) << url;
  UdpmBus bus(publisher, url, "test");
  int n = 0;
  bus.subscribe_raw("NAV", [&n](const uint8_t*, int) { ++n; });
  const UdpmAddress a = parse_udpm_url(url);
  const int s = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(s, 0);
  const unsigned char ttl = 0;
  ::setsockopt(s, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<uint16_t>(a.port));
  inet_pton(AF_INET, a.group.c_str(), &to.sin_addr);
  const char junk[] = "garbage on the bus";
  ASSERT_GT(::sendto(s, junk, sizeof junk, 0, reinterpret_cast<sockaddr*>(&to), sizeof to), 0);
  ::close(s);
  const uint8_t nav[8] = {};
  publisher.publish("NAV", nav, sizeof nav);
  pump(bus, [&] { return n == 1 && bus.datagrams().malformed() == 1; });
  EXPECT_EQ(n, 1);
  EXPECT_EQ(bus.datagrams().malformed(), 1);
  EXPECT_NE(bus.datagrams().last_error().find("not an LCM datagram"), std::string::npos) << bus.datagrams().last_error();
}

TEST(UdpmBus, ABadUrlIsAnErrorNamingIt) {
  lcm::LCM memq("memq://");
  try {
    UdpmBus bus(memq, "udpm://239.255.76.67", "x");
    FAIL() << "no port, yet a bus";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("udpm://239.255.76.67"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace forehand::app
