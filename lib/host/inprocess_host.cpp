#include "host/inprocess_host.hpp"

#include "app/lcm_bus.hpp"
#include "app/local_bus.hpp"
#include "log/log_file_writer.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <numeric>
#include <stdexcept>

namespace forehand::host {

namespace {
constexpr size_t kLogBufferBytes = size_t{1} << 20;
// All the logs' buffers together stay under this: 1000 vessels' logs would hold 1 GiB of buffers.
constexpr size_t kAllLogBuffersBytes = size_t{128} << 20;
constexpr size_t kMinLogBufferBytes = size_t{64} << 10;

// 1 MiB per log up to 128 communities, less beyond (at least 64 KiB, still few large writes).
size_t log_buffer_bytes(size_t communities) {
  return std::clamp(kAllLogBuffersBytes / std::max<size_t>(1, communities), kMinLogBufferBytes, kLogBufferBytes);
}
}  // namespace

bool parse_bus_kind(const std::string& text, BusKind& out) {
  if (text == "local") out = BusKind::local;
  else if (text == "memq") out = BusKind::memq;
  else return false;
  return true;
}

struct InProcessHost::Community {
  std::string name;
  std::unique_ptr<app::LocalHub> hub;  // BusKind::local
  std::unique_ptr<lcm::LCM> lcm;       // BusKind::memq
  std::unique_ptr<logs::LogFileWriter> log;
  const clock::SteppedClock* clock = nullptr;
  const EventTap* tap = nullptr;
  int64_t events = 0;
  // memq: messages published through the Buses and not yet delivered. Every publish is queued:
  // the catch-all subscription (add_community) means memq never drops one for want of a
  // subscriber.
  int64_t pending = 0;
  lcm::LogEvent event;  // reused, so the channel string keeps its allocation
  std::unique_ptr<app::Bus> endpoint;  // bus(): a test's own Bus

  // Every message, before any app sees it: the log and the tap.
  void record(const std::string& channel, const void* data, int size) {
    const bool tapped = tap && *tap;
    if (!log && !tapped) return;
    const int64_t number = events++;
    if (log) log->write(number, clock->utime, channel, data, static_cast<int32_t>(size));
    if (!tapped) return;
    event.eventnum = number;
    event.timestamp = clock->utime;
    event.channel.assign(channel);
    event.datalen = static_cast<int32_t>(size);
    event.data = const_cast<void*>(data);
    (*tap)(name, event);
  }
  void on_any(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    record(channel, rbuf->data, static_cast<int>(rbuf->data_size));
  }

  std::unique_ptr<app::Bus> make_bus() {
    if (hub) return std::make_unique<app::LocalBus>(*hub, name);
    auto b = std::make_unique<app::LcmBus>(*lcm, name);
    b->count_publishes(&pending);
    return b;
  }
};

struct InProcessHost::Slot {
  std::unique_ptr<app::App> app;
  std::unique_ptr<app::Bus> bus;
  Community* community = nullptr;
  int64_t period_us = 0;
  AppStats stats;
};

InProcessHost::InProcessHost(BusKind kind) : kind_(kind) {}
InProcessHost::~InProcessHost() = default;

void InProcessHost::add_community(const std::string& name) {
  for (const auto& c : communities_)
    if (c->name == name) throw std::invalid_argument("community '" + name + "' added twice");
  auto c = std::make_unique<Community>();
  c->name = name;
  c->clock = &clock_;
  if (tap_) c->tap = &tap_;
  if (kind_ == BusKind::local) {
    c->hub = std::make_unique<app::LocalHub>();
    Community* raw = c.get();
    c->hub->set_tap([raw](const std::string& channel, const uint8_t* data, int size) { raw->record(channel, data, size); });
  } else {
    c->lcm = std::make_unique<lcm::LCM>("memq://");
    if (!c->lcm->good()) throw std::runtime_error("cannot create the memq:// bus for community " + name);
    // For the log and the tap once there are; before that it only guarantees that every publish
    // is queued (memq drops a message nobody subscribes to), which deliver_pending() relies on.
    c->lcm->subscribe(".*", &Community::on_any, c.get());
  }
  communities_.push_back(std::move(c));
}

InProcessHost::Community& InProcessHost::community(const std::string& name) {
  for (auto& c : communities_)
    if (c->name == name) return *c;
  throw std::invalid_argument("no community named '" + name + "'");
}

app::Bus& InProcessHost::bus(const std::string& name) {
  Community& c = community(name);
  if (!c.endpoint) {
    c.endpoint = c.make_bus();
    c.endpoint->set_clock([this] { return clock_.now(); });
  }
  return *c.endpoint;
}

void InProcessHost::add_app(const std::string& community_name, std::unique_ptr<app::App> a) {
  if (started_) throw std::logic_error("add_app after run");
  auto s = std::make_unique<Slot>();
  s->community = &community(community_name);
  s->bus = s->community->make_bus();
  s->bus->set_clock([this] { return clock_.now(); });
  const double rate = a->rate_hz();
  if (!(rate > 0)) throw std::invalid_argument(a->kind() + ": rate must be > 0");
  // Periods are whole milliseconds: a rate such as 3 Hz would otherwise make the gcd step 1 us.
  s->period_us = std::max<int64_t>(1000, (clock::to_utime(1.0 / rate) + 500) / 1000 * 1000);
  if (a->needs_fleet_link()) a->set_fleet_link(&fleet_.connect(a->node()));
  a->attach(*s->bus);
  s->app = std::move(a);
  slots_.push_back(std::move(s));
}

std::vector<app::App*> InProcessHost::apps() const {
  std::vector<app::App*> out;
  for (const auto& s : slots_) out.push_back(s->app.get());
  return out;
}

void InProcessHost::record_logs(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  for (auto& c : communities_) {
    const auto path = (dir / (c->name + ".lcmlog")).string();
    // Few large writes instead of one per 4 KiB: a long run logs hundreds of megabytes.
    c->log = std::make_unique<logs::LogFileWriter>(path, log_buffer_bytes(communities_.size()));
  }
}

void InProcessHost::tap_events(EventTap tap) {
  if (started_) throw std::logic_error("tap_events after run");
  tap_ = std::move(tap);
  for (auto& c : communities_) c->tap = &tap_;
}

void InProcessHost::set_mission_identity(const std::string& mission_id, const std::string& mission_digest) {
  sender_.mission_id = mission_id;
  sender_.mission_digest = mission_digest;
}

void InProcessHost::set_appcast_period(double seconds) {
  if (started_) throw std::logic_error("set_appcast_period after run");
  const int64_t us = clock::to_utime(seconds) / 1000 * 1000;
  if (!(seconds > 0) || us <= 0) throw std::invalid_argument("appcast period must be at least 1 ms");
  appcast_us_ = us;
}

void InProcessHost::compute_step() {
  if (appcast_us_ == 0) appcast_us_ = clock::to_utime(kAppcastPeriod);
  int64_t step = 0;
  for (const auto& s : slots_) step = std::gcd(step, s->period_us);
  step = std::gcd(step, appcast_us_);
  clock_.step_us = step > 0 ? step : 50000;
}

void InProcessHost::drain() {
  // Handlers may publish in turn; keep going until every bus is empty.
  bool any = true;
  while (any) {
    any = false;
    for (auto& c : communities_) {
      if (c->hub) {
        while (c->hub->deliver_one()) any = true;
      } else {
        while (c->lcm->handleTimeout(0) > 0) any = true;
      }
    }
  }
  for (auto& c : communities_) c->pending = 0;
}

void InProcessHost::deliver_pending() {
  // The same order as drain(): each bus until it is empty, then the next, and round again while
  // any handler published. A memq handle() takes exactly one queued message (and would block on
  // an empty queue), so it is called exactly once per counted publish.
  bool any = true;
  while (any) {
    any = false;
    for (auto& c : communities_) {
      if (c->hub) {
        while (c->hub->deliver_one()) any = true;
        continue;
      }
      while (c->pending > 0) {
        --c->pending;  // before handle(): its handlers may publish on this bus again
        c->lcm->handle();
        any = true;
      }
    }
  }
}

void InProcessHost::run(double until, const std::function<void(double)>& progress) {
  if (!started_) {
    compute_step();
    started_ = true;
  }
  const int64_t end = clock::to_utime(until);
  const int64_t appcast_us = appcast_us_;
  int64_t next_progress = clock_.utime;
  // The first step sweeps the buses with drain(), which also finds what was published on
  // lcm() since the last run (tests do); the later steps deliver the counted publishes only.
  bool first_step = true;
  while (clock_.utime <= end) {
    const double t = clock_.now();
    for (auto& s : slots_) {
      if (clock_.utime % s->period_us == 0) {
        s->app->iterate(t);
        ++s->stats.iterations;
      }
      if (clock_.utime % appcast_us == 0 && clock_.utime > 0) {
        s->bus->publish("APPCAST", make_appcast(*s->app, *s->bus, t, s->stats, sender_, static_cast<double>(appcast_us) * 1e-6));
      }
    }
    if (first_step) {
      drain();
      first_step = false;
    } else {
      deliver_pending();
    }
    if (progress && clock_.utime >= next_progress) {
      progress(t);
      next_progress += 60'000'000;
    }
    clock_.advance();
  }
}

void InProcessHost::finish() {
  for (auto& s : slots_) s->app->finish(clock_.now());
  drain();
  for (auto& c : communities_) {
    if (c->log) c->log->flush();  // here, so a failure is an error of the run and not a line on stderr
    c->log.reset();
  }
}

}  // namespace forehand::host
