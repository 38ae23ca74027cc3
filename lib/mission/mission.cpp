#include "mission/mission.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <set>
#include <string_view>

#include "mission/yaml_load.hpp"

namespace forehand::mission {

const VesselSpec* Mission::find(const std::string& vessel) const {
  for (const auto& v : vessels)
    if (v.name == vessel) return &v;
  return nullptr;
}

namespace {

bool valid_name(const std::string& s) {
  if (s.empty() || s.size() > 32) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return s != "all" && s != "shoreside";
}

// A mission name names run directories (runs/<name>-<host>-<time>) and, as the default id,
// the mission's DDS partition, where '*' and '?' are wildcards that would join other missions.
bool valid_mission_label(const std::string& s) {
  if (s.empty() || s.size() > 64 || s.front() == '.' || s.front() == ' ' || s.back() == ' ') return false;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f || std::string_view("/\\*?[]\"'").find(c) != std::string_view::npos) return false;
  }
  return true;
}

// A dotted IPv4 address in 224.0.0.0/4, each part 0-255 in plain decimal. Checked here, at
// load: LCM would only fail later, and the launcher's preflight took the failure for a missing
// multicast route.
bool valid_multicast_group(const std::string& s) {
  int parts[4] = {0, 0, 0, 0};
  size_t i = 0;
  for (int k = 0; k < 4; ++k) {
    if (k && (i >= s.size() || s[i++] != '.')) return false;
    size_t digits = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])) && digits < 4) {
      parts[k] = parts[k] * 10 + (s[i++] - '0');
      ++digits;
    }
    if (digits == 0 || digits > 3 || parts[k] > 255) return false;
  }
  return i == s.size() && parts[0] >= 224 && parts[0] <= 239;
}

Mission from_node(const YAML::Node& root, const std::string& file) {
  Mission m;
  m.file = file;
  m.root = root;
  m.name = std::filesystem::path(file).stem().string();
  if (!root.IsMap()) {
    YamlReader(YAML::Node(YAML::NodeType::Map), file, "").fail(root, "", "a mission file must be a mapping", "top-level keys such as name, duration, vessels");
  }
  YamlReader top(root, file, "");
  visit(top, m);
  const bool id_given = !m.id.empty();
  if (!id_given) m.id = m.name;
  const std::string label_rule = "1-64 characters without / \\ * ? [ ] quotes or control characters, not starting with '.' or a space";
  if (!valid_mission_label(m.name)) {
    top.fail(root["name"], "name", "'" + m.name + "' is not a valid mission name" + (top.has("name") ? "" : " (from the file name)"),
             label_rule);
  }
  if (id_given && !valid_mission_label(m.id)) {
    top.fail(root["id"], "id", "'" + m.id + "' is not a valid mission id", label_rule + " (DDS takes '*' and '?' as wildcards)");
  }
  if (!valid_multicast_group(m.multicast_group)) {
    top.fail(root["multicast_group"], "multicast_group", "'" + m.multicast_group + "' is not an IPv4 multicast address",
             "a dotted address in 224.0.0.0 - 239.255.255.255, e.g. 239.255.76.67");
  }
  const auto bad_char = [](const std::string& t, const char* extra) {
    return std::any_of(t.begin(), t.end(), [extra](char c) { return !std::isalnum(static_cast<unsigned char>(c)) && !std::strchr(extra, c); });
  };
  if (bad_char(m.dds_peers, ".:-,[]")) {
    top.fail(root["dds_peers"], "dds_peers", "'" + m.dds_peers + "' is not a list of addresses", "comma-separated host names or IP addresses, e.g. 10.0.0.2,10.0.0.3");
  }
  if (bad_char(m.dds_interface, ".:-_")) {
    top.fail(root["dds_interface"], "dds_interface", "'" + m.dds_interface + "' is not an interface name or address", "e.g. eth0 or 10.0.0.2");
  }
  if (!m.dds_interface.empty() && m.dds_peers.empty()) {
    top.fail(root["dds_interface"], "dds_interface", "dds_interface without dds_peers (without peers DDS stays on lo)", "give dds_peers too, or drop dds_interface");
  }
  const YAML::Node vessels = top.child("vessels");
  top.child("shoreside");  // claimed here, read by the shoreside apps
  top.child("script");     // claimed here, read by the script app (shoreside/script)
  top.child("traffic");    // claimed here, read by the AIS replay app (shoreside/ais)
  if (const YAML::Node o = top.child("origin"); o && !o.IsNull()) {
    GeoOrigin g;
    read_block(o, file, "origin", g);
    YamlReader r(o, file, "origin");
    if (!o["lat"] || !o["lon"]) r.fail(o, "", "an origin needs both lat and lon", "origin: {lat: 55.68, lon: 12.60}");
    m.origin = g;
  }
  top.finish();
  if (!vessels || !vessels.IsSequence() || vessels.size() == 0) {
    top.fail(vessels, "vessels", "a mission needs at least one vessel", "a list of vessel mappings");
  }
  std::set<std::string> names;
  std::set<int> ports{m.shoreside_port};
  for (size_t i = 0; i < vessels.size(); ++i) {
    const YAML::Node vn = vessels[i];
    VesselSpec s;
    s.path = "vessels[" + std::to_string(i) + "]";
    if (!vn.IsMap()) top.fail(vn, s.path, "expected a vessel mapping", "name, port, start, sim, pid, helm, ...");
    YamlReader r(vn, file, s.path);
    visit(r, s);
    s.port = s.port ? s.port : m.shoreside_port + 1 + static_cast<int>(i);
    read_block(r.child("start"), file, s.path + ".start", s.start);
    s.sim = r.child("sim");
    s.pid = r.child("pid");
    s.helm = r.child("helm");
    s.density = r.child("density");
    s.bridge = r.child("bridge");
    s.apps = r.child("apps");  // checked against the app kinds by vehicles::vessel_apps(m, v)
    r.finish();
    if (!valid_name(s.name)) {
      r.fail(vn["name"], "name", "'" + s.name + "' is not a valid vessel name",
             "1-32 letters, digits, '_' or '-', not 'all' or 'shoreside'");
    }
    if (!names.insert(s.name).second) {
      r.fail(vn["name"], "name", "duplicate vessel name '" + s.name + "'", "a name used by no other vessel");
    }
    if (!ports.insert(s.port).second) {
      r.fail(vn["port"], "port", "port " + std::to_string(s.port) + " is already used by another community",
             "a port used by no other vessel or the shoreside");
    }
    m.vessels.push_back(std::move(s));
  }
  return m;
}

}  // namespace

Mission parse_mission(const std::string& yaml_text, const std::string& file) { return from_node(parse_yaml(yaml_text, file), file); }

Mission load_mission(const std::string& path) { return parse_mission(read_yaml_text(path, "mission file"), path); }

VesselSpec shoreside_spec(const Mission& m) {
  VesselSpec s;
  s.name = "shoreside";
  s.type = "shoreside";
  s.port = m.shoreside_port;
  s.path = "shoreside";
  return s;
}

YAML::Node shoreside_block(const Mission& m, const char* app) {
  const YAML::Node shore = m.root["shoreside"];
  return shore && shore.IsMap() ? shore[app] : YAML::Node();
}

std::string udpm_url(const Mission& m, int port) {
  return "udpm://" + m.multicast_group + ":" + std::to_string(port) + "?ttl=0";
}

}  // namespace forehand::mission
