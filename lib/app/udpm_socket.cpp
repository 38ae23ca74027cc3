#include "app/udpm_socket.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <regex>
#include <stdexcept>

namespace forehand::app {

namespace {
constexpr int kBatch = 16;                      // datagrams per recvmmsg
constexpr size_t kDatagramBytes = 65536;        // the largest UDP datagram
constexpr int kDefaultReceiveBuffer = 4 << 20;  // PLATFORM.md: lossless to ~100k msg/s with 4 MB

[[noreturn]] void fail(const std::string& url, const std::string& what) {
  throw std::runtime_error("udpm bus " + url + ": " + what + ": " + std::strerror(errno));
}
}  // namespace

UdpmAddress parse_udpm_url(const std::string& url) {
  static const std::regex form(R"(udpm://([0-9.]+):([0-9]{1,5})(\?(.*))?)");
  std::smatch m;
  if (!std::regex_match(url, m, form)) throw std::invalid_argument(url + ": not a udpm://GROUP:PORT[?options] URL");
  UdpmAddress a;
  a.group = m[1];
  a.port = std::stoi(m[2]);
  in_addr probe{};
  if (inet_pton(AF_INET, a.group.c_str(), &probe) != 1 || a.port < 1 || a.port > 65535) {
    throw std::invalid_argument(url + ": not a udpm://GROUP:PORT[?options] URL");
  }
  static const std::regex buf(R"((^|&)recv_buf_size=([0-9]{1,10})(&|$))");
  const std::string options = m[4];
  std::smatch b;
  if (std::regex_search(options, b, buf)) a.recv_buf_size = static_cast<int>(std::min(std::stoll(b[2]), 1LL << 30));
  return a;
}

struct UdpmSocket::Batch {
  // Not zeroed (no vector): only the pages datagrams fill count towards the process's memory.
  std::unique_ptr<uint8_t[]> bytes{new uint8_t[kBatch * kDatagramBytes]};
  std::array<mmsghdr, kBatch> headers{};
  std::array<iovec, kBatch> iov{};
  std::array<sockaddr_in, kBatch> from{};
};

UdpmSocket::UdpmSocket(const std::string& url) : batch_(std::make_unique<Batch>()) {
  const UdpmAddress a = parse_udpm_url(url);
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) fail(url, "socket");
  try {
    const int one = 1;
    if (::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) < 0) fail(url, "SO_REUSEADDR");
    const int want = a.recv_buf_size > 0 ? a.recv_buf_size : kDefaultReceiveBuffer;
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &want, sizeof want);  // capped by net.core.rmem_max: best effort
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_ANY);
    addr.sin_port = htons(static_cast<uint16_t>(a.port));
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) fail(url, "bind");
    ip_mreq group{};
    inet_pton(AF_INET, a.group.c_str(), &group.imr_multiaddr);
    group.imr_interface.s_addr = htonl(INADDR_ANY);
    if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &group, sizeof group) < 0) fail(url, "joining the group");
  } catch (...) {
    ::close(fd_);
    throw;
  }
  Batch& b = *batch_;
  for (int i = 0; i < kBatch; ++i) {
    b.iov[i] = {b.bytes.get() + i * kDatagramBytes, kDatagramBytes};
    b.headers[i].msg_hdr.msg_iov = &b.iov[i];
    b.headers[i].msg_hdr.msg_iovlen = 1;
    b.headers[i].msg_hdr.msg_name = &b.from[i];
  }
}

UdpmSocket::~UdpmSocket() { ::close(fd_); }

int UdpmSocket::receive(const OnMessage& on_message) {
  Batch& b = *batch_;
  int total = 0;
  for (;;) {
    for (auto& h : b.headers) h.msg_hdr.msg_namelen = sizeof(sockaddr_in);
    const int n = ::recvmmsg(fd_, b.headers.data(), kBatch, MSG_DONTWAIT, nullptr);
    if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR ? total : -1;
    for (int i = 0; i < n; ++i) {
      const sockaddr_in& from = b.from[i];
      const uint64_t sender = (uint64_t{from.sin_addr.s_addr} << 16) | from.sin_port;
      LcmMessage m;
      if (reassembler_.add(sender, b.bytes.get() + i * kDatagramBytes, b.headers[i].msg_len, m)) on_message(m);
    }
    total += n;
    if (n < kBatch) return total;
  }
}

}  // namespace forehand::app
