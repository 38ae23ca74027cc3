#pragma once
// The process host's Bus: publishes with liblcm over udpm and receives on a UdpmSocket of its
// own, on the app's thread (many datagrams per system call, no receive thread, no pipe; see
// lcm_datagram.hpp for why). Every process of a community still sees every message of its udpm
// group; this only makes each one cheaper.

#include <lcm/lcm-cpp.hpp>

#include <string>
#include <string_view>
#include <unordered_map>

#include "app/bus.hpp"
#include "app/udpm_socket.hpp"

namespace forehand::app {

class UdpmBus : public Bus {
 public:
  /// `lcm` (on the same udpm URL) publishes and must outlive the UdpmBus. Throws as UdpmSocket.
  UdpmBus(lcm::LCM& lcm, const std::string& url, std::string community);

  /// The socket to wait on (readable when datagrams are waiting).
  int fd() const { return socket_.fd(); }
  /// Hands every message waiting to its channel's handlers, without blocking. Returns the
  /// datagrams read; -1 when the socket failed (errno set).
  int receive();
  /// Datagrams that were not LCM's or did not fit together, and why the last.
  const LcmReassembler& datagrams() const { return socket_.datagrams(); }

 protected:
  void publish_bytes(const std::string& channel, const uint8_t* data, int size) override;
  void open_channel(Channel& ch) override;

 private:
  struct Hash {
    using is_transparent = void;
    size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  lcm::LCM& lcm_;
  UdpmSocket socket_;
  std::unordered_map<std::string, Channel*, Hash, std::equal_to<>> channels_;
  UdpmSocket::OnMessage on_message_;
};

}  // namespace forehand::app
