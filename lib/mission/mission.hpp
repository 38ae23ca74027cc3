#pragma once
// The mission file: one YAML document that drives both hosts and every tool.
// This layer reads the mission-wide keys and each vessel's identity; each app reads its own
// block (sim:, pid:, helm:) with its own parameter description (vehicles/*/..._config.hpp).

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mission/yaml_fields.hpp"

namespace forehand::mission {

struct Pose {
  double x = 0;        // m east
  double y = 0;        // m north
  double heading = 0;  // compass degrees
  double speed = 0;    // m/s
};

template <class V>
void visit(V& v, Pose& p) {
  v("x", p.x, "start position, metres east");
  v("y", p.y, "start position, metres north");
  v("heading", p.heading, "start heading, compass degrees", Limits::between(0, 360));
  v("speed", p.speed, "start speed, m/s", Limits::at_least(0));
}

struct VesselSpec {
  std::string name;
  std::string type = "kayak";
  std::string group;
  double length = 4;  // m
  int port = 0;       // LCM multicast port of this vessel's community
  Pose start;
  std::string path;   // "vessels[i]", for error messages
  YAML::Node sim;     // the app blocks, read by the apps themselves
  YAML::Node pid;
  YAML::Node helm;
  YAML::Node density;
  YAML::Node bridge;
  /// The vessel's `apps:` list (Antler's Run lines): which of its apps run; undefined = all of them.
  YAML::Node apps;
};

template <class V>
void visit(V& v, VesselSpec& s) {
  v("name", s.name, "vessel name, also its community name");
  v("type", s.type, "platform type for node reports (kayak, ship, ...)");
  v("group", s.group, "group for comms and collision ignore lists");
  v("length", s.length, "platform length, metres", Limits::above(0));
  v("port", s.port, "LCM udpm port of the vessel's community", Limits::between(1024, 65535));
}

/// The mission's geodetic origin (MOOS's LatOrigin / LongOrigin): local x east, y north metres
/// are about this point wherever the mission meets latitudes and longitudes (recorded AIS traffic).
struct GeoOrigin {
  double lat = 0;  // degrees, [-90, 90]
  double lon = 0;  // degrees, [-180, 180]
};

template <class V>
void visit(V& v, GeoOrigin& o) {
  v("lat", o.lat, "latitude of local (0, 0), degrees (MOOS LatOrigin)", Limits::between(-90, 90));
  v("lon", o.lon, "longitude of local (0, 0), degrees (MOOS LongOrigin)", Limits::between(-180, 180));
}

struct Mission {
  std::string file;               // where it was read from
  std::string name;               // mission name (defaults to the file's stem)
  std::string id;                 // mission id; keeps two missions on one network apart
  double duration = 600;          // mission seconds for run/launch unless overridden
  int seed = 1;                   // seed of every random draw
  double warp = 1;                // default warp for launch
  int shoreside_port = 7600;      // LCM port of the shoreside community
  std::string multicast_group = "239.255.76.67";
  int dds_domain = 0;             // Cyclone DDS domain id of the run
  std::string dds_peers;          // comma-separated addresses of other machines' groups; "" = this host only
  std::string dds_interface;      // with dds_peers: the interface DDS uses (name or address); "" = Cyclone's choice
  std::vector<VesselSpec> vessels;
  std::optional<GeoOrigin> origin;  // the origin: block; absent when the mission has none
  YAML::Node root;                // the document as read

  const VesselSpec* find(const std::string& vessel) const;
};

template <class V>
void visit(V& v, Mission& m) {
  v("name", m.name, "mission name");
  v("id", m.id, "mission id (defaults to the name)");
  v("duration", m.duration, "mission seconds to run", Limits::above(0));
  v("seed", m.seed, "seed of every random draw", Limits::at_least(0));
  v("warp", m.warp, "time warp for the process host", Limits{0, 1000, true, false});
  v("shoreside_port", m.shoreside_port, "LCM udpm port of the shoreside community", Limits::between(1024, 65535));
  v("multicast_group", m.multicast_group, "LCM udpm multicast group");
  v("dds_domain", m.dds_domain, "Cyclone DDS domain id joining the process groups", Limits::between(0, 230));
  v("dds_peers", m.dds_peers, "comma-separated peer addresses for groups on other machines (\"\" = localhost only)");
  v("dds_interface", m.dds_interface, "with dds_peers: the network interface DDS uses, a name (eth0) or an address (\"\" = Cyclone's choice)");
}

/// Reads and checks a mission file: YAML syntax, unknown keys, types, ranges, duplicate vessel
/// names and ports. Throws ConfigError with a one-line message naming file, line and key.
Mission load_mission(const std::string& path);

/// Parses a mission held in memory; `file` names it in errors.
Mission parse_mission(const std::string& yaml_text, const std::string& file);

/// The shoreside community in the shape of a vessel spec (name "shoreside", the shoreside port),
/// so shoreside apps are built and hosted like vessel apps.
VesselSpec shoreside_spec(const Mission& m);

/// The block of one shoreside app (shoreside.<app>), or an undefined node when absent.
YAML::Node shoreside_block(const Mission& m, const char* app);

/// "udpm://<group>:<port>?ttl=0": ttl 0 keeps every packet on this host (PLATFORM.md).
std::string udpm_url(const Mission& m, int port);

}  // namespace forehand::mission
