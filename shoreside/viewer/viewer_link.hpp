#pragma once
// What the viewer app sees of its pages: the web server on the process host, an in-memory fake
// in unit tests. The app decides what to say and answers what pages ask; the link only carries
// text frames, so everything a page can send is checked in the app, where tests reach it.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace forehand::shoreside {

/// One frame's text, shared by every client it goes to (one copy however many pages watch).
using Frame = std::shared_ptr<const std::string>;

/// A text frame a page sent.
struct ClientFrame {
  uint64_t client = 0;
  std::string text;
};

struct LinkStats {
  std::string url;              // where the page is served, e.g. http://127.0.0.1:8480/
  int clients = 0;              // connected now
  int64_t connections = 0;      // since start
  int64_t frames_sent = 0, bytes_sent = 0;
  int64_t frames_dropped = 0;   // oldest frames dropped from a slow client's full queue
  int64_t resyncs = 0;          // clients sent a fresh snapshot after dropping
  int64_t http_requests = 0;
  std::map<std::string, int64_t> refused;  // transport-level refusals by reason (bad path, binary frame, ...)
};

class ViewerLink {
 public:
  virtual ~ViewerLink() = default;
  /// Clients waiting for a full picture: new ones, and ones whose queue overflowed. A waiting
  /// client gets no broadcast until its snapshot, so it never sees a delta it cannot apply.
  virtual std::vector<uint64_t> waiting_clients() = 0;
  virtual void send_snapshot(uint64_t client, Frame frame) = 0;
  /// To every client that has had its snapshot; never blocks (a slow client's queue drops its oldest).
  virtual void broadcast(Frame frame) = 0;
  /// An answer to one client's frame.
  virtual void send_reply(uint64_t client, Frame frame) = 0;
  /// Text frames received since the last call, in arrival order.
  virtual std::vector<ClientFrame> take_frames() = 0;
  virtual LinkStats stats() const = 0;
};

}  // namespace forehand::shoreside
