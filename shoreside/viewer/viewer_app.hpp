#pragma once
// forehand-viewer (pMarineViewer): watches the shoreside bus and keeps the fleet's picture
// (FleetPicture); at up to 10 frames per wall second sends each page a delta, or a snapshot when
// it just connected; turns the pages' buttons into COMMANDs on the shoreside bus, the path the
// CLI uses, and their acknowledgements back into the picture. The web server is its link
// (viewer_link.hpp), provided by the host like a bridge's fleet link: the app opens no socket.

#include <map>
#include <memory>
#include <set>

#include "app/app.hpp"
#include "shoreside/command_sender.hpp"
#include "shoreside/viewer/fleet_picture.hpp"
#include "shoreside/viewer/page_requests.hpp"
#include "shoreside/viewer/viewer_config.hpp"
#include "shoreside/viewer/viewer_link.hpp"

namespace forehand::shoreside {

class ViewerApp : public app::App {
 public:
  ViewerApp(ViewerConfig config, PictureMission mission, std::string token);
  static const app::AppInfo& info();

  /// The page link; without one the app still keeps the picture (and says so in its appcast).
  void set_link(ViewerLink* link) { link_ = link; }
  /// The token a page's commands must carry.
  void set_token(std::string token) { token_ = std::move(token); }
  /// The run's warp: frames are per wall second, the host iterates per mission second.
  void set_warp(double warp) { warp_ = warp > 0 ? warp : 1; }

  void iterate(double now) override;
  double rate_hz() const override { return config_.frame_rate / warp_; }
  std::string kind() const override { return "viewer"; }
  void report(app::Report& out) const override;
  /// A restarted viewer shows the trails, shapes and encounters so far at once.
  std::vector<std::string> resume_channels() const override { return {"NODE_REPORT", "VISUAL", "ENCOUNTER"}; }
  bool resume(const std::string& channel, const uint8_t* data, int size) override;

  const FleetPicture& picture() const { return picture_; }
  const std::map<std::string, int64_t>& refused() const { return refused_; }

 protected:
  void on_attach(app::Bus& bus) override;

 private:
  void handle(const ClientFrame& f, double now);
  void send_command(const PageRequest& r, uint64_t client, double now);
  void publish_point(const PageRequest& r, double now);
  void reply(uint64_t client, nlohmann::json j);

  ViewerConfig config_;
  FleetPicture picture_;
  std::string mission_id_;
  std::string token_;
  ViewerLink* link_ = nullptr;
  double warp_ = 1;
  int64_t frames_ = 0;
  CommandSender commands_;
  std::map<std::string, int64_t> refused_;           // page frames refused, by category
  std::string last_refusal_;
  int64_t snapshots_ = 0;
};

/// A new token for a launch's pages: 128 bits from the kernel's entropy, as hex.
std::string new_page_token();

/// The viewer's picture facts of a mission (vessel names, types, groups, comms range).
PictureMission picture_mission(const mission::Mission& m);

}  // namespace forehand::shoreside
