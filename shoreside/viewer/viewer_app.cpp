#include "shoreside/viewer/viewer_app.hpp"

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "clock/clock.hpp"
#include "mission/yaml_fields.hpp"
#include "shoreside/ais/ais_app.hpp"
#include "shoreside/comms/comms_app.hpp"

namespace forehand::shoreside {

namespace {

using nlohmann::json;

constexpr const char* kSender = "forehand-viewer";

// Resend until acknowledged, as the CLI does (a vessel still starting, a DDS link still
// discovering, is deaf): every half wall second, for three; frames come at frame_rate a wall second.
CommandSender::Timing command_timing(double frame_rate) {
  return {std::max(1, static_cast<int>(std::ceil(0.5 * frame_rate))), static_cast<int>(std::ceil(3.0 * frame_rate))};
}

Frame frame_of(const json& j) {
  return std::make_shared<const std::string>(j.dump(-1, ' ', false, json::error_handler_t::replace));
}

template <class T>
bool decode(T& msg, const uint8_t* data, int size) {
  return msg.decode(data, 0, size) == size;
}

}  // namespace

std::string new_page_token() {
  std::random_device rd;  // the kernel's entropy: nothing a page of another site could guess
  char buf[40];
  std::snprintf(buf, sizeof buf, "%08x%08x%08x%08x", rd(), rd(), rd(), rd());
  return buf;
}

PictureMission picture_mission(const mission::Mission& m) {
  PictureMission p;
  p.name = m.name;
  p.id = m.id;
  for (const auto& v : m.vessels) p.vessels.push_back({v.name, v.type, v.group});
  // Recorded AIS ships: known by the traffic block's prefix, named from its file. A bad block or
  // file is forehand-ais's error to report; the viewer then only knows the prefix, or nothing.
  try {
    p.ais_prefix = recorded_prefix(m);
    const TrafficConfig traffic = read_traffic_config(m);
    ais::DecodeStats stats;
    if (traffic.present) {
      for (const auto& tr : load_mission_traffic(m, traffic, stats).tracks)
        if (!tr.name.empty()) p.ais_names[std::to_string(tr.mmsi)] = tr.name;
    }
  } catch (const std::exception&) {
  }
  // Pulses show the range the comms relay uses; a bad comms block is the comms app's error to report.
  try {
    p.comms_range = comms_config(m).params.comms_range;
  } catch (const mission::ConfigError&) {
    p.comms_range = -1;
  }
  return p;
}

ViewerApp::ViewerApp(ViewerConfig config, PictureMission mission, std::string token)
    : App("shoreside"),
      config_(config),
      picture_(config, mission),
      mission_id_(mission.id),
      token_(std::move(token)),
      commands_(mission.id, kSender, command_timing(config.frame_rate)) {}

void ViewerApp::on_attach(app::Bus& bus) {
  bus.subscribe<fhmsg::node_report_t>("NODE_REPORT", [this](const fhmsg::node_report_t& r) { picture_.add_report(r); });
  bus.subscribe<fhmsg::visual_t>("VISUAL", [this](const fhmsg::visual_t& v) { picture_.add_visual(v); });
  bus.subscribe<fhmsg::encounter_t>("ENCOUNTER", [this](const fhmsg::encounter_t& e) { picture_.add_encounter(e); });
  bus.subscribe<fhmsg::appcast_t>("APPCAST", [this](const fhmsg::appcast_t& a) {
    if (a.mission_id == mission_id_) picture_.add_appcast(a);
  });
  bus.subscribe<fhmsg::command_ack_t>("COMMAND_ACK", [this](const fhmsg::command_ack_t& a) {
    if (a.mission_id != mission_id_) return;
    picture_.add_ack(a);
    commands_.on_ack(a);
  });
}

bool ViewerApp::resume(const std::string& channel, const uint8_t* data, int size) {
  if (channel == "NODE_REPORT") {
    fhmsg::node_report_t r;
    if (!decode(r, data, size)) return false;
    picture_.add_report(r);
  } else if (channel == "VISUAL") {
    fhmsg::visual_t v;
    if (!decode(v, data, size)) return false;
    picture_.add_visual(v);
  } else if (channel == "ENCOUNTER") {
    fhmsg::encounter_t e;
    if (!decode(e, data, size)) return false;
    picture_.add_encounter(e);
  }
  return true;
}

void ViewerApp::iterate(double now) {
  ++frames_;
  if (link_) {
    for (const auto& f : link_->take_frames()) handle(f, now);
  }
  for (const auto& u : commands_.tick(bus(), now)) {
    picture_.add_note(now, u.verb + " to " + u.target + ": no acknowledgement within 3 s", true);
  }
  // Appcasts are the bulk of a frame and come about once a wall second per app
  // (host::appcast_period): they go out once a wall second too.
  const int64_t per_second = std::max<int64_t>(1, std::llround(config_.frame_rate));
  json delta = picture_.take_delta(now, frames_ % per_second == 1 || per_second == 1);
  if (!link_) return;
  // A waiting page gets the snapshot, which already holds this frame's changes, and not the delta.
  const auto waiting = link_->waiting_clients();
  if (!delta.is_null()) link_->broadcast(frame_of(delta));
  if (!waiting.empty()) {
    const Frame snap = frame_of(picture_.snapshot(now));
    for (uint64_t c : waiting) link_->send_snapshot(c, snap);
    snapshots_ += static_cast<int64_t>(waiting.size());
  }
}

void ViewerApp::handle(const ClientFrame& f, double now) {
  const std::vector<std::string> names = picture_.commandable_names();
  std::map<std::string, std::string> uncommandable;
  for (const auto& n : picture_.vessel_names()) {
    if (std::string why = picture_.why_not_commandable(n); !why.empty()) uncommandable.emplace(n, std::move(why));
  }
  const ParsedRequest p = parse_page_request(f.text, token_, std::set<std::string>(names.begin(), names.end()), uncommandable);
  if (p.refusal) {
    ++refused_[p.refusal->category];
    last_refusal_ = p.refusal->category + ": " + p.refusal->reason;
    json r = {{"type", "reply"}, {"ok", false}, {"reason", p.refusal->reason}, {"category", p.refusal->category}};
    if (p.refusal->id) r["id"] = *p.refusal->id;
    reply(f.client, r);
    return;
  }
  if (p.request->kind == PageRequest::Kind::command) {
    send_command(*p.request, f.client, now);
  } else {
    publish_point(*p.request, now);
    reply(f.client, {{"type", "reply"}, {"id", p.request->id}, {"ok", true}, {"text", "point '" + p.request->name + "' published on VISUAL"}});
  }
}

void ViewerApp::send_command(const PageRequest& r, uint64_t client, double now) {
  // "all" is the mission's vessels: recorded ships and other reporters have no helm to answer.
  const std::vector<std::string> targets = r.vessel == "all" ? picture_.commandable_names() : std::vector<std::string>{r.vessel};
  const int64_t sequence = commands_.send(bus(), now, r.verb, targets, client);
  const std::string text = r.verb + " sent to " + r.vessel;
  picture_.add_note(now, text, false);
  reply(client, {{"type", "reply"}, {"id", r.id}, {"ok", true}, {"sequence", sequence}, {"text", text}});
}

void ViewerApp::publish_point(const PageRequest& r, double now) {
  fhmsg::visual_t v;
  v.utime = clock::to_utime(now);
  v.vessel = "shoreside";
  v.source = "viewer";
  v.label = r.name;
  v.kind = "point";
  v.active = true;
  v.n = 1;
  v.xs = {r.x};
  v.ys = {r.y};
  bus().publish("VISUAL", v);
  picture_.add_visual(v);  // at once, whether or not the bus hands our own message back
}

void ViewerApp::reply(uint64_t client, json j) {
  if (link_) link_->send_reply(client, frame_of(j));
}

void ViewerApp::report(app::Report& out) const {
  std::ostringstream os;
  if (!link_) {
    out.warnings.push_back("no web server: the picture is kept but no page can see it");
  } else {
    const LinkStats s = link_->stats();
    os << "serving " << s.url << "  (commands need the launch's token)";
    out.lines.push_back(os.str());
    os.str("");
    os << "pages: " << s.clients << " connected, " << s.connections << " since start; " << s.frames_sent << " frames, "
       << s.bytes_sent / 1024 << " KiB sent; " << snapshots_ << " snapshots";
    out.lines.push_back(os.str());
    if (s.frames_dropped) {
      out.warnings.push_back("slow page(s): " + std::to_string(s.frames_dropped) + " frame(s) dropped, " + std::to_string(s.resyncs) +
                             " resynchronised with a snapshot");
    }
    for (const auto& [why, n] : s.refused) out.warnings.push_back("refused " + std::to_string(n) + " connection(s) or frame(s): " + why);
  }
  os.str("");
  os << "vessels: " << picture_.vessel_count() << ", reports: " << picture_.reports();
  out.lines.push_back(os.str());
  os.str("");
  os << "commands: " << commands_.sent() << " sent, " << commands_.acknowledged() << " acknowledged, " << commands_.unanswered()
     << " unanswered";
  out.lines.push_back(os.str());
  if (picture_.rejected_reports()) out.warnings.push_back(std::to_string(picture_.rejected_reports()) + " node report(s) with a non-finite pose ignored");
  int64_t refused = 0;
  for (const auto& [cat, n] : refused_) refused += n;
  if (refused) {
    std::ostringstream w;
    w << "refused " << refused << " page request(s):";
    for (const auto& [cat, n] : refused_) w << " " << cat << " " << n << ";";
    w << " last: " << last_refusal_;
    out.warnings.push_back(w.str());
  }
}

ViewerSettings viewer_settings(const mission::Mission& m) {
  ViewerSettings s;
  const YAML::Node block = mission::shoreside_block(m, "viewer");
  // `viewer:` with nothing after it is a viewer with every default. (shoreside_block gives a
  // defined null node when there is no block at all, so ask the shoreside mapping itself.)
  const YAML::Node shore = m.root["shoreside"];
  s.present = shore && shore.IsMap() && shore["viewer"].IsDefined();
  s.config = mission::read_checked_block(
      block, m.file, "shoreside.viewer", ViewerConfig{},
      [](const ViewerConfig& c) {
        if (c.bind.empty()) throw std::invalid_argument("'bind' must be an address, e.g. 127.0.0.1");
      },
      "see forehand-viewer --example");
  return s;
}

const app::AppInfo& ViewerApp::info() {
  static const app::AppInfo i{
      "viewer",
      "pMarineViewer",
      "the fleet in a web page: vessels, trails, behavior shapes, encounters, appcasts, and command buttons",
      {{"NODE_REPORT", "fhmsg.node_report_t", "every vessel's node report", "name=abe x=80 y=20"},
       {"VISUAL", "fhmsg.visual_t", "behavior shapes from the vessels' helms", "vessel=nelson source=density label=lane kind=polygon"},
       {"ENCOUNTER", "fhmsg.encounter_t", "encounter events with running totals", "a=abe b=nelson cpa=22.4 event_class=encounter"},
       {"APPCAST", "fhmsg.appcast_t", "every app's status", "app=helm node=abe"},
       {"COMMAND_ACK", "fhmsg.command_ack_t", "acknowledgements of commands", "vessel=abe verb=ALLSTOP accepted=true"}},
      {{"COMMAND", "fhmsg.command_t", "the pages' DEPLOY / RETURN / STATION / ALLSTOP buttons", "target=abe verb=ALLSTOP sender=forehand-viewer"},
       {"VISUAL", "fhmsg.visual_t", "a point clicked on a page and sent by name", "vessel=shoreside source=viewer label=p1 kind=point"}},
      [](std::ostream& os) {
        os << "shoreside:\n  viewer:\n";
        mission::print_example(os, 4, ViewerConfig{});
      },
      [](const mission::Mission& m, const mission::VesselSpec&) -> std::unique_ptr<app::App> {
        return std::make_unique<ViewerApp>(viewer_settings(m).config, picture_mission(m), "");
      },
      true};
  return i;
}

}  // namespace forehand::shoreside
