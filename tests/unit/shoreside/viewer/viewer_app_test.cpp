#include "shoreside/viewer/viewer_app.hpp"

#include <fhmsg/command_t.hpp>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "unit/support/mock_bus.hpp"

namespace forehand::shoreside {
namespace {

using nlohmann::json;

// The pages as the app sees them: frames in, frames out, no sockets.
class FakeLink : public ViewerLink {
 public:
  std::vector<uint64_t> waiting;
  std::map<uint64_t, std::vector<json>> got;
  std::vector<json> broadcasts;
  std::vector<ClientFrame> inbox;

  std::vector<uint64_t> waiting_clients() override { return waiting; }
  void send_snapshot(uint64_t client, Frame f) override {
    got[client].push_back(json::parse(*f));
    waiting.erase(std::remove(waiting.begin(), waiting.end(), client), waiting.end());
  }
  void broadcast(Frame f) override { broadcasts.push_back(json::parse(*f)); }
  void send_reply(uint64_t client, Frame f) override { got[client].push_back(json::parse(*f)); }
  std::vector<ClientFrame> take_frames() override {
    std::vector<ClientFrame> out;
    out.swap(inbox);
    return out;
  }
  LinkStats stats() const override {
    LinkStats s;
    s.url = "http://127.0.0.1:1/";
    return s;
  }
};

PictureMission mission() {
  PictureMission m;
  m.name = m.id = "m";
  m.vessels = {{"henry", "kayak", ""}, {"abe", "kayak", ""}};
  return m;
}

struct ViewerFixture : testing::Test {
  ViewerConfig config;
  test_support::MockBus bus{"shoreside"};
  FakeLink link;
  std::unique_ptr<ViewerApp> app;
  double t = 0;

  void SetUp() override {
    app = std::make_unique<ViewerApp>(config, mission(), "tok");
    app->set_link(&link);
    app->attach(bus);
  }
  void step(int frames = 1) {
    for (int i = 0; i < frames; ++i) {
      t += 0.1;
      bus.set_time(t);
      app->iterate(t);
    }
  }
  void page_sends(uint64_t client, const json& j) { link.inbox.push_back({client, j.dump()}); }
  json last_reply(uint64_t client) {
    for (auto it = link.got[client].rbegin(); it != link.got[client].rend(); ++it)
      if ((*it)["type"] == "reply") return *it;
    return nullptr;
  }
  void report(const std::string& name, double x) {
    fhmsg::node_report_t r{};
    r.utime = static_cast<int64_t>(t * 1e6);
    r.name = name;
    r.x = x;
    bus.inject("NODE_REPORT", r);
  }
};

// Recorded AIS ships (forehand-ais, names = the traffic block's prefix + MMSI) are shown as
// contacts, never offered commands: a command to one is refused with why, "all" leaves them out.
TEST(ViewerAisContacts, ARecordedShipIsAContactThatTakesNoCommands) {
  PictureMission m = mission();
  m.ais_prefix = "ais_";
  m.ais_names = {{"219000873", "ASTRID"}};
  test_support::MockBus bus{"shoreside"};
  FakeLink link;
  ViewerApp app(ViewerConfig{}, m, "tok");
  app.set_link(&link);
  app.attach(bus);
  for (const char* name : {"henry", "ais_219000873", "ais_211000001", "stranger"}) {
    fhmsg::node_report_t r{};
    r.name = name;
    bus.inject("NODE_REPORT", r);
  }
  link.waiting = {1};
  bus.set_time(0.1);
  app.iterate(0.1);
  ASSERT_EQ(link.got[1].size(), 1u);
  std::map<std::string, json> shown;
  for (const auto& v : link.got[1][0]["vessels"]) shown[v["name"]] = v;
  EXPECT_FALSE(shown["henry"].contains("commandable"));
  EXPECT_EQ(shown["ais_219000873"]["commandable"], false);
  EXPECT_EQ(shown["ais_219000873"]["contact"], (json{{"kind", "AIS"}, {"mmsi", "219000873"}, {"ship", "ASTRID"}}));
  EXPECT_EQ(shown["ais_211000001"]["contact"]["ship"], "");
  EXPECT_EQ(shown["stranger"]["commandable"], false);
  EXPECT_FALSE(shown["stranger"].contains("contact"));

  link.inbox.push_back({1, json{{"type", "command"}, {"id", 4}, {"token", "tok"}, {"verb", "ALLSTOP"}, {"vessel", "ais_219000873"}}.dump()});
  link.inbox.push_back({1, json{{"type", "command"}, {"id", 5}, {"token", "tok"}, {"verb", "ALLSTOP"}, {"vessel", "stranger"}}.dump()});
  link.inbox.push_back({1, json{{"type", "command"}, {"id", 6}, {"token", "tok"}, {"verb", "ALLSTOP"}, {"vessel", "all"}}.dump()});
  bus.set_time(0.2);
  app.iterate(0.2);
  std::map<int, json> replies;
  for (const auto& f : link.got[1])
    if (f["type"] == "reply") replies[f["id"].get<int>()] = f;
  ASSERT_EQ(replies.size(), 3u);
  EXPECT_EQ(replies[4]["ok"], false);
  EXPECT_EQ(replies[4]["category"], "not commandable");
  EXPECT_EQ(replies[4]["reason"], "'ais_219000873' is a recorded AIS contact (MMSI 219000873, ASTRID, replayed by forehand-ais): it takes no commands");
  EXPECT_EQ(replies[5]["category"], "not commandable");
  EXPECT_TRUE(replies[6]["ok"].get<bool>());
  std::vector<std::string> targets;
  for (const auto& c : bus.sent_on<fhmsg::command_t>("COMMAND")) targets.push_back(c.target);
  EXPECT_EQ(targets, (std::vector<std::string>{"henry", "abe"}));  // "all": the mission's vessels only
  app::Report r;
  app.report(r);
  bool counted = false;
  for (const auto& w : r.warnings) counted |= w.find("not commandable 2") != std::string::npos;
  EXPECT_TRUE(counted);
}

TEST_F(ViewerFixture, AWaitingPageGetsASnapshotAndNotTheDeltaOfThatFrame) {
  report("henry", 5);
  link.waiting = {1};
  step();
  ASSERT_EQ(link.got[1].size(), 1u);
  EXPECT_EQ(link.got[1][0]["type"], "snapshot");
  EXPECT_DOUBLE_EQ(link.got[1][0]["vessels"][0]["x"].back().get<double>(), 5.0);
  ASSERT_EQ(link.broadcasts.size(), 1u);  // to the pages that already had their snapshot (none yet)
  report("henry", 6);
  step();
  ASSERT_EQ(link.broadcasts.size(), 2u);
  EXPECT_DOUBLE_EQ(link.broadcasts[1]["reports"][0]["x"].get<double>(), 6.0);
  EXPECT_EQ(link.got[1].size(), 1u);
}

TEST_F(ViewerFixture, FramesFollowTheWallClockWhateverTheWarp) {
  EXPECT_DOUBLE_EQ(app->rate_hz(), 10.0);
  app->set_warp(10);
  EXPECT_DOUBLE_EQ(app->rate_hz(), 1.0);  // 1 per mission second = 10 per wall second at warp 10
}

TEST_F(ViewerFixture, AButtonBecomesACommandPerVesselAndTheAckReachesEveryPage) {
  page_sends(3, {{"type", "command"}, {"id", 9}, {"token", "tok"}, {"verb", "ALLSTOP"}, {"vessel", "all"}});
  step();
  const auto sent = bus.sent_on<fhmsg::command_t>("COMMAND");
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[0].target, "henry");
  EXPECT_EQ(sent[1].target, "abe");
  EXPECT_EQ(sent[0].verb, "ALLSTOP");
  EXPECT_EQ(sent[0].mission_id, "m");
  EXPECT_EQ(sent[0].sender, "forehand-viewer");
  const json r = last_reply(3);
  EXPECT_TRUE(r["ok"].get<bool>());
  EXPECT_EQ(r["id"], 9);
  EXPECT_EQ(r["sequence"], sent[0].sequence);
  for (const auto& target : {"henry", "abe"}) {
    fhmsg::command_ack_t a{};
    a.mission_id = "m";
    a.vessel = target;
    a.verb = "ALLSTOP";
    a.sequence = sent[0].sequence;
    a.sender = "forehand-viewer";
    a.accepted = true;
    a.mode = "INACTIVE";
    bus.inject("COMMAND_ACK", a);
  }
  bus.clear_sent();
  step(40);
  EXPECT_TRUE(bus.sent_on<fhmsg::command_t>("COMMAND").empty()) << "acknowledged commands are not resent";
  size_t acks = 0;
  for (const auto& b : link.broadcasts) acks += b["acks"].size();
  EXPECT_EQ(acks, 2u);
  app::Report rep;
  app->report(rep);
  EXPECT_NE(rep.lines[3].find("2 sent, 2 acknowledged, 0 unanswered"), std::string::npos) << rep.lines[3];
}

TEST_F(ViewerFixture, AnUnansweredCommandIsResentThenReportedToEveryPage) {
  page_sends(3, {{"type", "command"}, {"token", "tok"}, {"verb", "RETURN"}, {"vessel", "abe"}});
  step(40);  // 4 wall seconds at 10 frames a second
  const auto sent = bus.sent_on<fhmsg::command_t>("COMMAND");
  EXPECT_EQ(sent.size(), 6u);  // at once, then every half second until 3 s are up
  bool noted = false;
  for (const auto& b : link.broadcasts)
    for (const auto& n : b["notes"]) noted = noted || (n["warning"].get<bool>() && n["text"] == "RETURN to abe: no acknowledgement within 3 s");
  EXPECT_TRUE(noted);
}

TEST_F(ViewerFixture, ARefusedFrameIsAnsweredCountedAndPublishesNothing) {
  page_sends(4, {{"type", "command"}, {"id", 1}, {"token", "nope"}, {"verb", "ALLSTOP"}, {"vessel", "abe"}});
  link.inbox.push_back({4, "{{{"});
  step();
  EXPECT_TRUE(bus.sent().empty());
  ASSERT_EQ(link.got[4].size(), 2u);
  EXPECT_EQ(link.got[4][0]["category"], "bad token");
  EXPECT_EQ(link.got[4][0]["id"], 1);
  EXPECT_EQ(link.got[4][1]["category"], "malformed");
  EXPECT_EQ(app->refused().at("bad token"), 1);
  app::Report rep;
  app->report(rep);
  ASSERT_FALSE(rep.warnings.empty());
  EXPECT_NE(rep.warnings.back().find("bad token 1; malformed 1;"), std::string::npos) << rep.warnings.back();
}

TEST_F(ViewerFixture, AClickedPointIsPublishedAsAShoresideVisual) {
  page_sends(2, {{"type", "point"}, {"id", 5}, {"token", "tok"}, {"name", "rv"}, {"x", 3.5}, {"y", -4}});
  step();
  const auto v = bus.sent_on<fhmsg::visual_t>("VISUAL");
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].vessel, "shoreside");
  EXPECT_EQ(v[0].label, "rv");
  EXPECT_EQ(v[0].kind, "point");
  EXPECT_DOUBLE_EQ(v[0].xs[0], 3.5);
  EXPECT_EQ(app->picture().snapshot(t)["visuals"].size(), 1u);
}

TEST_F(ViewerFixture, AppcastsOfAnotherMissionAreNotShown) {
  fhmsg::appcast_t a{};
  a.node = "henry";
  a.app = "helm";
  a.mission_id = "other";
  bus.inject("APPCAST", a);
  a.mission_id = "m";
  a.app = "sim";
  bus.inject("APPCAST", a);
  const json s = app->picture().snapshot(0);
  ASSERT_EQ(s["appcasts"].size(), 1u);
  EXPECT_EQ(s["appcasts"][0]["app"], "sim");
}

TEST_F(ViewerFixture, ARestartedViewerResumesTrailsFromTheLog) {
  fhmsg::node_report_t r{};
  r.name = "abe";
  r.utime = 2'000'000;
  r.x = 7;
  std::vector<uint8_t> b(static_cast<size_t>(r.getEncodedSize()));
  r.encode(b.data(), 0, static_cast<int>(b.size()));
  EXPECT_TRUE(app->resume("NODE_REPORT", b.data(), static_cast<int>(b.size())));
  EXPECT_FALSE(app->resume("NODE_REPORT", b.data(), 3));
  const json s = app->picture().snapshot(3);
  EXPECT_DOUBLE_EQ(s["vessels"][1]["x"].back().get<double>(), 7.0);
}

TEST(ViewerSettings, TheBlocksPresenceStartsTheViewerAndItsKeysAreChecked) {
  auto m = mission::parse_mission("name: a\nshoreside: {viewer: {port: 9000}}\nvessels: [{name: v, port: 9101}]\n", "a.yaml");
  auto s = viewer_settings(m);
  EXPECT_TRUE(s.present);
  EXPECT_EQ(s.config.port, 9000);
  m = mission::parse_mission("name: a\nvessels: [{name: v, port: 9101}]\n", "a.yaml");
  EXPECT_FALSE(viewer_settings(m).present);
  m = mission::parse_mission("name: a\nshoreside: {viewer: }\nvessels: [{name: v, port: 9101}]\n", "a.yaml");
  EXPECT_TRUE(viewer_settings(m).present);
  m = mission::parse_mission("name: a\nshoreside: {viewer: {prot: 9000}}\nvessels: [{name: v, port: 9101}]\n", "a.yaml");
  try {
    viewer_settings(m);
    FAIL() << "an unknown key was accepted";
  } catch (const mission::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("shoreside.viewer.prot"), std::string::npos) << e.what();
  }
  m = mission::parse_mission("name: a\nshoreside: {viewer: {frame_rate: 30}}\nvessels: [{name: v, port: 9101}]\n", "a.yaml");
  EXPECT_THROW(viewer_settings(m), mission::ConfigError);
}

}  // namespace
}  // namespace forehand::shoreside
