#include "dds/dds_fleet_link.hpp"

#include <dds/dds.h>

#include <array>
#include <cctype>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "envelope.h"

namespace forehand::dds {

namespace {

// Owns one DDS entity; deleting a participant deletes everything under it.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t e, const char* what) : e_(e) {
    if (e < 0) throw std::runtime_error(std::string("Cyclone DDS: ") + what + " failed: " + dds_strretcode(e));
  }
  Entity(Entity&& o) noexcept : e_(o.e_) { o.e_ = 0; }
  Entity& operator=(Entity&& o) noexcept {
    reset();
    e_ = o.e_;
    o.e_ = 0;
    return *this;
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  ~Entity() { reset(); }
  dds_entity_t get() const { return e_; }

 private:
  void reset() {
    if (e_ > 0) dds_delete(e_);
    e_ = 0;
  }
  dds_entity_t e_ = 0;
};

// Owns a dds_qos_t.
struct Qos {
  dds_qos_t* q = dds_create_qos();
  Qos() = default;
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  ~Qos() { dds_delete_qos(q); }
};

const char* topic_name(app::Lane lane) {
  switch (lane) {
    case app::Lane::reports: return "forehand_reports";
    case app::Lane::commands: return "forehand_commands";
    case app::Lane::mission: return "forehand_mission";
  }
  return "forehand_reports";
}

void lane_qos(app::Lane lane, dds_qos_t* q) {
  switch (lane) {
    case app::Lane::reports:
      dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 64);
      break;
    case app::Lane::commands:
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 256);
      break;
    case app::Lane::mission:
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 16);
      // Late joiners get the durability service's history, not the writer's (PLATFORM.md).
      dds_qset_durability_service(q, 0, DDS_HISTORY_KEEP_LAST, 16, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED,
                                  DDS_LENGTH_UNLIMITED);
      break;
  }
}

std::string text(const char* s) { return s ? std::string(s) : std::string(); }

// Addressing at the DDS level: a partition per destination, "<mission id>/<node>" ("<id>/all" for
// broadcasts). A writer sends a sample only to the readers whose partitions match its own, so a
// bridge's reader, in "<id>/<its node>" and "<id>/all", never receives what is meant for another
// node: each envelope reaches the one bridge it is for, not all N + 1 of the fleet. Partitions
// rather than Cyclone's content filters because in Cyclone DDS 0.10 a filter
// (dds_set_topic_filter_*) runs in the reader's process, after every sample has crossed the
// network to every reader and been taken apart there, which is the cost this removes. Mission ids and node names hold no '/', '*' or '?'
// (lib/mission checks), so "<id>/<node>" is unambiguous and no partition is a wildcard of another
// mission's; the monitor alone reads "<id>/*" on purpose.
std::string partition(const std::string& mission_id, const std::string& node) { return mission_id + "/" + node; }

// A partitioned publisher or subscriber.
Entity in_partitions(dds_entity_t participant, const std::vector<std::string>& names, bool publisher) {
  std::vector<const char*> ps;
  for (const auto& n : names) ps.push_back(n.c_str());
  Qos q;
  dds_qset_partition(q.q, static_cast<uint32_t>(ps.size()), ps.data());
  if (publisher) return Entity(dds_create_publisher(participant, q.q, nullptr), "create publisher");
  return Entity(dds_create_subscriber(participant, q.q, nullptr), "create subscriber");
}

}  // namespace

std::string localhost_config(const std::vector<std::string>& peers, const std::string& interface) {
  std::string p = "<Peer Address=\"127.0.0.1\"/>";
  for (const auto& a : peers) p += "<Peer Address=\"" + a + "\"/>";
  // With peers on other machines the real interface is needed (the mission's dds_interface, an
  // address when it starts with a digit, else Cyclone's choice); without, loopback only.
  std::string iface = "<NetworkInterface name=\"lo\"/>";
  if (!peers.empty() && interface.empty()) iface = "<NetworkInterface autodetermine=\"true\"/>";
  if (!peers.empty() && !interface.empty()) {
    const bool address = std::isdigit(static_cast<unsigned char>(interface[0])) != 0;
    iface = std::string("<NetworkInterface ") + (address ? "address" : "name") + "=\"" + interface + "\"/>";
  }
  return "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain Id=\"any\"><General>"
         "<Interfaces>" + iface + "</Interfaces><AllowMulticast>false</AllowMulticast>"
         "</General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
         "<MaxAutoParticipantIndex>200</MaxAutoParticipantIndex><Peers>" +
         p + "</Peers></Discovery></Domain></CycloneDDS>";
}

struct DdsFleetLink::Impl {
  // The writers to one destination: a publisher in its partition, a writer per lane.
  struct Route {
    Entity publisher;
    std::array<Entity, 3> writers;
  };

  DdsOptions opt;
  Entity participant;
  Entity subscriber;
  std::array<Entity, 3> topics, readers;
  std::map<std::string, Route> routes;  // by destination; used by the sending thread only
  Entity waitset;
  Entity guard;
  std::thread thread;
  std::mutex mutex;
  std::vector<app::Envelope> inbox;
  std::atomic<int64_t> sent{0}, taken{0}, received{0}, misaddressed{0};

  // Defensive: the partitions already deliver only what is addressed here. Anything else (a writer
  // of an older build in a matching partition, an envelope whose destination disagrees with its
  // partition, this node's own name in another process) is counted and dropped.
  bool for_me(const fhdds_Envelope& e) const {
    if (opt.monitor) return true;
    // Compared in place: no string is built for a sample that is dropped.
    const auto is = [](const char* s, const char* v) { return s && std::strcmp(s, v) == 0; };
    return !is(e.origin, opt.node.c_str()) && (is(e.destination, "all") || is(e.destination, opt.node.c_str()));
  }

  Route& route(const std::string& destination) {
    auto it = routes.find(destination);
    if (it != routes.end()) return it->second;
    Route r;
    r.publisher = in_partitions(participant.get(), {partition(opt.mission_id, destination)}, true);
    for (int lane = 0; lane < 3; ++lane) {
      Qos q;
      lane_qos(static_cast<app::Lane>(lane), q.q);
      r.writers[lane] = Entity(dds_create_writer(r.publisher.get(), topics[lane].get(), q.q, nullptr), "create writer");
    }
    return routes.emplace(destination, std::move(r)).first->second;
  }

  void drain(int lane) {
    void* samples[16] = {nullptr};
    dds_sample_info_t infos[16];
    for (;;) {
      const dds_return_t n = dds_take(readers[lane].get(), samples, infos, 16, 16);
      if (n <= 0) return;
      std::lock_guard<std::mutex> lock(mutex);
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        const auto* e = static_cast<const fhdds_Envelope*>(samples[i]);
        ++taken;
        if (!for_me(*e)) {
          ++misaddressed;
          continue;
        }
        app::Envelope out;
        out.origin = text(e->origin);
        out.destination = text(e->destination);
        out.channel = text(e->channel);
        out.payload.assign(e->payload._buffer, e->payload._buffer + e->payload._length);
        out.lane = static_cast<app::Lane>(lane);
        inbox.push_back(std::move(out));
        ++received;
      }
      dds_return_loan(readers[lane].get(), samples, n);
    }
  }

  void run() {
    dds_attach_t triggered[4];
    for (;;) {
      const dds_return_t n = dds_waitset_wait(waitset.get(), triggered, 4, DDS_SECS(1));
      if (n < 0) return;
      bool stop = false;
      dds_triggered(guard.get());
      dds_read_guardcondition(guard.get(), &stop);
      if (stop) return;
      for (int lane = 0; lane < 3; ++lane) drain(lane);
    }
  }
};

DdsFleetLink::DdsFleetLink(const DdsOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.opt = options;
  // Cyclone reads its configuration from CYCLONEDDS_URI (inline XML allowed); never let it
  // default to multicast on eth0 (PLATFORM.md).
  if (!std::getenv("CYCLONEDDS_URI") || !options.config.empty()) {
    setenv("CYCLONEDDS_URI", (options.config.empty() ? localhost_config() : options.config).c_str(), 1);
  }
  m.participant = Entity(dds_create_participant(static_cast<dds_domainid_t>(options.domain), nullptr, nullptr),
                         "create participant");
  // What is addressed to this node and to everyone; the monitor hears every destination.
  const std::vector<std::string> heard =
      options.monitor ? std::vector<std::string>{partition(options.mission_id, "*")}
                      : std::vector<std::string>{partition(options.mission_id, options.node), partition(options.mission_id, "all")};
  m.subscriber = in_partitions(m.participant.get(), heard, false);
  m.waitset = Entity(dds_create_waitset(m.participant.get()), "create waitset");
  m.guard = Entity(dds_create_guardcondition(m.participant.get()), "create guard condition");
  dds_waitset_attach(m.waitset.get(), m.guard.get(), 0);
  for (int lane = 0; lane < 3; ++lane) {
    Qos q;
    lane_qos(static_cast<app::Lane>(lane), q.q);
    m.topics[lane] = Entity(dds_create_topic(m.participant.get(), &fhdds_Envelope_desc, topic_name(static_cast<app::Lane>(lane)), q.q, nullptr),
                            "create topic");
    Qos rq;
    lane_qos(static_cast<app::Lane>(lane), rq.q);
    dds_qset_ignorelocal(rq.q, DDS_IGNORELOCAL_PARTICIPANT);
    m.readers[lane] = Entity(dds_create_reader(m.subscriber.get(), m.topics[lane].get(), rq.q, nullptr), "create reader");
    const dds_entity_t rc = dds_create_readcondition(m.readers[lane].get(), DDS_ANY_STATE);
    if (rc < 0) throw std::runtime_error(std::string("Cyclone DDS: create read condition failed: ") + dds_strretcode(rc));
    dds_waitset_attach(m.waitset.get(), rc, lane + 1);
  }
  // The known destinations' writers now, so that they are discovered before the first write (a
  // writer made at its first write would lose that write to a reader not matched yet).
  if (!options.monitor)
    for (const auto& d : options.destinations) m.route(d);
  m.thread = std::thread([&m] { m.run(); });
}

DdsFleetLink::~DdsFleetLink() {
  dds_set_guardcondition(impl_->guard.get(), true);
  if (impl_->thread.joinable()) impl_->thread.join();
  // Entities are deleted by their owners in reverse order; the participant goes last.
}

void DdsFleetLink::send(const app::Envelope& e) {
  if (impl_->opt.monitor) return;
  fhdds_Envelope msg{};
  msg.origin = const_cast<char*>(e.origin.c_str());
  msg.destination = const_cast<char*>(e.destination.c_str());
  msg.channel = const_cast<char*>(e.channel.c_str());
  msg.payload._buffer = const_cast<uint8_t*>(e.payload.data());
  msg.payload._length = static_cast<uint32_t>(e.payload.size());
  msg.payload._maximum = msg.payload._length;
  msg.payload._release = false;
  const int lane = static_cast<int>(e.lane);
  if (dds_write(impl_->route(e.destination).writers[lane].get(), &msg) >= 0) ++impl_->sent;
}

std::vector<app::Envelope> DdsFleetLink::receive() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<app::Envelope> out;
  out.swap(impl_->inbox);
  return out;
}

DdsLinkCounts DdsFleetLink::counts() const {
  return {impl_->sent.load(), impl_->taken.load(), impl_->received.load(), impl_->misaddressed.load()};
}

std::string DdsFleetLink::describe() const {
  const Impl& m = *impl_;
  const std::string where = m.opt.monitor ? partition(m.opt.mission_id, "*")
                                          : partition(m.opt.mission_id, m.opt.node) + " + " + partition(m.opt.mission_id, "all");
  std::string s = "Cyclone DDS domain " + std::to_string(m.opt.domain) + ", partitions " + where + ": " +
                  std::to_string(m.sent.load()) + " sent, " + std::to_string(m.received.load()) + " received";
  if (m.misaddressed.load() > 0) s += ", " + std::to_string(m.misaddressed.load()) + " misaddressed (dropped)";
  return s;
}

namespace {
DdsOptions mission_options(const mission::Mission& m, const std::string& node) {
  DdsOptions o;
  o.domain = m.dds_domain;
  o.mission_id = m.id;
  o.node = node;
  // Where this group sends: a vessel only to the shoreside; the shoreside to every vessel and all.
  if (node == "shoreside") {
    o.destinations.push_back("all");
    for (const auto& v : m.vessels) o.destinations.push_back(v.name);
  } else {
    o.destinations.push_back("shoreside");
  }
  std::vector<std::string> peers;
  std::stringstream ss(m.dds_peers);
  std::string p;
  while (std::getline(ss, p, ','))
    if (!p.empty()) peers.push_back(p);
  if (!peers.empty()) o.config = localhost_config(peers, m.dds_interface);
  return o;
}
}  // namespace

std::unique_ptr<app::FleetLink> make_link(const mission::Mission& m, const std::string& node) {
  return std::make_unique<DdsFleetLink>(mission_options(m, node));
}

std::unique_ptr<app::FleetLink> make_monitor(const mission::Mission& m) {
  DdsOptions o = mission_options(m, "monitor");
  o.monitor = true;
  return std::make_unique<DdsFleetLink>(o);
}

}  // namespace forehand::dds
