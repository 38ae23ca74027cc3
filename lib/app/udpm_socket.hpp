#pragma once
// A socket joined to a udpm:// URL's multicast group, read without liblcm's receive thread:
// many datagrams per system call, put together into LCM messages (lcm_datagram.hpp says why).
// The process host's UdpmBus and forehand-logger receive through it.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "app/lcm_datagram.hpp"

namespace forehand::app {

/// The group and port of a udpm:// URL ("udpm://239.255.76.67:7667?ttl=0"), and recv_buf_size
/// when given. Throws std::invalid_argument naming the URL when it is not one.
struct UdpmAddress {
  std::string group;
  int port = 0;
  int recv_buf_size = 0;  // 0: not given
};
UdpmAddress parse_udpm_url(const std::string& url);

class UdpmSocket {
 public:
  /// Joins the URL's group (every socket on the port gets every datagram of the group). Throws
  /// std::invalid_argument for a URL that is not udpm's and std::runtime_error naming the URL
  /// when the socket cannot be made.
  explicit UdpmSocket(const std::string& url);
  ~UdpmSocket();
  UdpmSocket(const UdpmSocket&) = delete;
  UdpmSocket& operator=(const UdpmSocket&) = delete;

  /// Readable when datagrams are waiting.
  int fd() const { return fd_; }
  using OnMessage = std::function<void(const LcmMessage&)>;
  /// Hands every whole message waiting to `on_message`, without blocking. Returns the datagrams
  /// read; -1 when the socket failed (errno set).
  int receive(const OnMessage& on_message);
  /// Datagrams that were not LCM's or did not fit together, and why the last.
  const LcmReassembler& datagrams() const { return reassembler_; }

 private:
  int fd_ = -1;
  LcmReassembler reassembler_;
  struct Batch;
  std::unique_ptr<Batch> batch_;  // recvmmsg's buffers
};

}  // namespace forehand::app
