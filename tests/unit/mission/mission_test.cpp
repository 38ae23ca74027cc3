#include "mission/mission.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <ostream>
#include <string>

#include "mission/config_error.hpp"
#include "mission/fields.hpp"
#include "vehicles/vessel_apps.hpp"

namespace forehand::mission {
namespace {

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\"\n  does not contain \"" << part << "\"";
}

// Where a bad mission is caught: by the mission layer itself, or only when the apps read
// their own blocks (sim:, pid:, helm:) in validate_vessels.
enum class Stage { parse, validate };

struct BadCase {
  const char* name;
  Stage stage;
  const char* yaml;
  int line;             // 1-based line the message must name
  const char* key;      // full key path; "" when the error has none (YAML syntax)
  const char* problem;  // text right after "<key>: "
  const char* allowed;  // text after "; allowed: "; "" when the message has no allowed part
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

// Returns the ConfigError message, or a gtest failure when the stage did not throw one.
std::string error_of(const BadCase& c, const std::string& file) {
  Mission m;
  try {
    m = parse_mission(c.yaml, file);
  } catch (const ConfigError& e) {
    if (c.stage == Stage::parse) return e.what();
    ADD_FAILURE() << "parse_mission threw, expected only validate_vessels to: " << e.what();
    return e.what();
  }
  if (c.stage == Stage::parse) {
    ADD_FAILURE() << "parse_mission accepted the mission";
    return "";
  }
  try {
    vehicles::validate_vessels(m);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "validate_vessels accepted the mission";
  return "";
}

class MissionBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(MissionBadInput, MessageNamesFileLineKeyAndAllowed) {
  const BadCase& c = GetParam();
  const std::string file = std::string("bad_") + c.name + ".yaml";
  const std::string msg = error_of(c, file);
  const std::string where = file + ":" + std::to_string(c.line) + ": ";
  EXPECT_EQ(msg.rfind(where, 0), 0u) << msg << "\n  does not start with \"" << where << "\"";
  if (*c.key) {
    EXPECT_TRUE(contains(msg, where + c.key + ": " + c.problem));
  } else {
    EXPECT_TRUE(contains(msg, where + c.problem));
  }
  if (*c.allowed) {
    EXPECT_TRUE(contains(msg, std::string("; allowed: ") + c.allowed));
  }
}

INSTANTIATE_TEST_SUITE_P(
    MissionTable, MissionBadInput,
    ::testing::Values(
        BadCase{"unknown_top_level_key", Stage::parse,
                "name: t\n"
                "nmae: t\n"
                "vessels:\n"
                "  - name: a\n",
                2, "nmae", "unknown key",
                "name, id, duration, seed, warp, shoreside_port, multicast_group, dds_domain, dds_peers, dds_interface, vessels, shoreside"},
        BadCase{"dds_interface_not_a_name", Stage::parse,
                "name: t\n"
                "dds_peers: 10.0.0.2\n"
                "dds_interface: \"eth0\\\"/>\"\n"
                "vessels:\n"
                "  - name: a\n",
                3, "dds_interface", "'eth0\"/>' is not an interface name or address", "e.g. eth0 or 10.0.0.2"},
        BadCase{"dds_interface_without_peers", Stage::parse,
                "name: t\n"
                "dds_interface: eth0\n"
                "vessels:\n"
                "  - name: a\n",
                2, "dds_interface", "dds_interface without dds_peers (without peers DDS stays on lo)", "give dds_peers too, or drop dds_interface"},
        BadCase{"dds_peers_not_addresses", Stage::parse,
                "name: t\n"
                "dds_peers: \"10.0.0.2 10.0.0.3\"\n"
                "vessels:\n"
                "  - name: a\n",
                2, "dds_peers", "'10.0.0.2 10.0.0.3' is not a list of addresses", "comma-separated host names or IP addresses, e.g. 10.0.0.2,10.0.0.3"},
        BadCase{"unknown_sim_key", Stage::validate,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    sim:\n"
                "      rate: 10\n"
                "      turn_rat: 70\n",
                6, "vessels[0].sim.turn_rat", "unknown key",
                "rate, report_rate, turn_rate, thrust_factor, thrust_map, thrust_reflect, max_acceleration, "
                "max_deceleration, turn_speed_loss, turn_rate_speed_scaled, full_turn_speed, rotate_speed, "
                "drift_x, drift_y"},
        BadCase{"unknown_vessel_key", Stage::parse,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    prot: 7601\n",
                4, "vessels[0].prot", "unknown key", "name, type, group, length, port, start, sim, pid, helm"},
        BadCase{"unknown_app_in_apps", Stage::validate,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    apps: [sim, pid, helm, densty]\n",
                4, "vessels[0].apps", "unknown app 'densty'", "a list of sim, pid, helm, density, bridge (sim required)"},
        BadCase{"apps_without_sim", Stage::validate,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    apps: [pid, helm]\n",
                4, "vessels[0].apps", "a vessel needs its simulator (sim)", "a list of sim, pid, helm, density, bridge"},
        BadCase{"app_named_twice", Stage::validate,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    apps:\n"
                "      - sim\n"
                "      - sim\n",
                6, "vessels[0].apps", "app 'sim' named twice", "a list of sim"},
        BadCase{"apps_not_a_list", Stage::validate,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    apps: sim\n",
                4, "vessels[0].apps", "expected a list of app kinds", "a list of sim"},
        BadCase{"duration_not_a_number", Stage::parse,
                "name: t\n"
                "duration: \"abc\"\n"
                "vessels:\n"
                "  - name: a\n",
                2, "duration", "'abc' is not a number", "a number > 0"},
        BadCase{"port_not_a_whole_number", Stage::parse,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    port: 7601.5\n",
                4, "vessels[0].port", "'7601.5' is not a whole number", "a whole number in [1024, 65535]"},
        BadCase{"negative_seed", Stage::parse,
                "name: t\n"
                "seed: -1\n"
                "vessels:\n"
                "  - name: a\n",
                2, "seed", "-1 is out of range", "a whole number >= 0"},
        BadCase{"seed_beyond_int", Stage::parse,
                "name: t\n"
                "seed: 2147483648\n"
                "vessels:\n"
                "  - name: a\n",
                2, "seed", "2147483648 is out of range", "a whole number >= 0 (a 32-bit int)"},
        BadCase{"negative_start_speed", Stage::parse,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    start: {x: 0, y: -20, heading: 180, speed: -1}\n",
                4, "vessels[0].start.speed", "-1 is out of range", "a number >= 0"},
        BadCase{"negative_waypoint_speed", Stage::validate,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    helm:\n"
                "      behaviors:\n"
                "        - type: waypoint\n"
                "          name: w\n"
                "          points: [[0, 0], [10, 0]]\n"
                "          speed: -2\n",
                9, "vessels[0].helm.behaviors[0].speed", "-2 is out of range", "a number >= 0"},
        BadCase{"sim_turn_rate_out_of_range", Stage::validate,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    sim:\n"
                "      turn_rate: 150\n",
                5, "vessels[0].sim.turn_rate", "150 is out of range", "a number in [0, 100]"},
        BadCase{"duplicate_vessel_name", Stage::parse,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "  - name: a\n",
                4, "vessels[1].name", "duplicate vessel name 'a'", "a name used by no other vessel"},
        BadCase{"invalid_vessel_name", Stage::parse,
                "name: t\n"
                "vessels:\n"
                "  - name: all\n",
                3, "vessels[0].name", "'all' is not a valid vessel name",
                "1-32 letters, digits, '_' or '-', not 'all' or 'shoreside'"},
        BadCase{"duplicate_port", Stage::parse,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    port: 7601\n"
                "  - name: b\n"
                "    port: 7601\n",
                6, "vessels[1].port", "port 7601 is already used by another community",
                "a port used by no other vessel or the shoreside"},
        BadCase{"port_of_the_shoreside", Stage::parse,
                "name: t\n"
                "shoreside_port: 7700\n"
                "vessels:\n"
                "  - name: a\n"
                "    port: 7700\n",
                5, "vessels[0].port", "port 7700 is already used by another community",
                "a port used by no other vessel or the shoreside"},
        BadCase{"unknown_behavior_type", Stage::validate,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    helm:\n"
                "      behaviors:\n"
                "        - name: w\n"
                "          type: wayp\n",
                7, "vessels[0].helm.behaviors[0].type", "unknown behavior type 'wayp'",
                "waypoint | return | station_keep"},
        BadCase{"unknown_behavior_key", Stage::validate,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    helm:\n"
                "      behaviors:\n"
                "        - type: station_keep\n"
                "          name: s\n"
                "          inner_radiu: 3\n",
                8, "vessels[0].helm.behaviors[0].inner_radiu", "unknown key",
                "type, name, pwt, mode, on_complete, duration, center_activate, point, inner_radius, outer_radius, "
                "outer_speed, transit_speed"},
        BadCase{"negative_repeat", Stage::validate,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    helm:\n"
                "      behaviors:\n"
                "        - type: waypoint\n"
                "          name: w\n"
                "          points: [[0, 0], [10, 0]]\n"
                "          repeat: -1\n",
                9, "vessels[0].helm.behaviors[0].repeat", "'-1' is not a whole number >= 0 or forever",
                "a whole number >= 0 | forever"},
        BadCase{"bad_on_complete", Stage::validate,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    helm:\n"
                "      behaviors:\n"
                "        - type: waypoint\n"
                "          name: w\n"
                "          points: [[0, 0], [10, 0]]\n"
                "          on_complete: HOME\n",
                9, "vessels[0].helm.behaviors[0].on_complete", "'HOME' is not a known value",
                "one of \"\" | RETURN | STATION | ALLSTOP"},
        // Issue 12: holes in the input checks.
        BadCase{"duplicate_top_level_key", Stage::parse,
                "name: t\n"
                "duration: 10\n"
                "vessels:\n"
                "  - name: a\n"
                "duration: 20\n",
                5, "duration", "duplicate key (first at line 2)", "each key once in a mapping"},
        BadCase{"duplicate_nested_key", Stage::parse,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    sim:\n"
                "      rate: 10\n"
                "      rate: 20\n",
                6, "vessels[0].sim.rate", "duplicate key (first at line 5)", "each key once in a mapping"},
        BadCase{"multicast_group_not_an_address", Stage::parse,
                "name: t\n"
                "multicast_group: notanip\n"
                "vessels:\n"
                "  - name: a\n",
                2, "multicast_group", "'notanip' is not an IPv4 multicast address",
                "a dotted address in 224.0.0.0 - 239.255.255.255, e.g. 239.255.76.67"},
        BadCase{"multicast_group_unicast", Stage::parse,
                "name: t\n"
                "multicast_group: 10.0.0.1\n"
                "vessels:\n"
                "  - name: a\n",
                2, "multicast_group", "'10.0.0.1' is not an IPv4 multicast address", "a dotted address in 224.0.0.0"},
        BadCase{"multicast_group_octet_too_big", Stage::parse,
                "name: t\n"
                "multicast_group: 239.255.76.670\n"
                "vessels:\n"
                "  - name: a\n",
                2, "multicast_group", "'239.255.76.670' is not an IPv4 multicast address", "a dotted address"},
        BadCase{"mission_id_wildcard", Stage::parse,
                "name: t\n"
                "id: \"*\"\n"
                "vessels:\n"
                "  - name: a\n",
                2, "id", "'*' is not a valid mission id",
                "1-64 characters without / \\ * ? [ ] quotes or control characters, not starting with '.' or a space (DDS takes '*' and '?' as wildcards)"},
        BadCase{"mission_name_path", Stage::parse,
                "name: ../up\n"
                "vessels:\n"
                "  - name: a\n",
                1, "name", "'../up' is not a valid mission name", "1-64 characters without /"},
        BadCase{"yaml_nan_duration", Stage::parse,
                "name: t\n"
                "duration: .nan\n"
                "vessels:\n"
                "  - name: a\n",
                2, "duration", "'.nan' is not a number", "a number > 0"},
        BadCase{"yaml_inf_start_point", Stage::parse,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    start: {x: .inf, y: 0}\n",
                4, "vessels[0].start.x", "'.inf' is not a number", "a number"},
        BadCase{"seglist_trailing_garbage", Stage::validate,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    helm:\n"
                "      behaviors:\n"
                "        - type: waypoint\n"
                "          name: w\n"
                "          points: \"60abc,90zz:110,90\"\n",
                8, "vessels[0].helm.behaviors[0].points", "'60abc,90zz:110,90' is not a point list",
                "[[x, y], ...] or \"x1,y1:x2,y2\""},
        BadCase{"seglist_nan", Stage::validate,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    helm:\n"
                "      behaviors:\n"
                "        - type: waypoint\n"
                "          name: w\n"
                "          points: \"nan,0:10,0\"\n",
                8, "vessels[0].helm.behaviors[0].points", "'nan,0:10,0' is not a point list", "[[x, y], ...]"},
        BadCase{"helm_axis_too_fine", Stage::validate,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    helm:\n"
                "      domain: {speed_step: 1e-7}\n",
                5, "vessels[0].helm.domain",
                "speed: step 1e-07 gives 50000001 points from 0 to 5, over the limit of 100000 (use a larger step)",
                "min <= max, a step that divides max - min, at most 100000 points per axis and 1000000 cells"},
        BadCase{"helm_axis_beyond_int", Stage::validate,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    helm:\n"
                "      domain: {speed_max: 50, speed_step: 1e-300}\n",
                5, "vessels[0].helm.domain", "speed: step 1e-300 gives 5e+301 points", "min <= max"},
        BadCase{"helm_grid_too_many_cells", Stage::validate,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    helm:\n"
                "      domain: {speed_step: 0.001}\n",
                5, "vessels[0].helm.domain", "course x speed: 360 x 5001 = 1800360 cells, over the limit of 1000000 (use larger steps)",
                "min <= max"},
        BadCase{"yaml_syntax", Stage::parse,
                "name: t\n"
                "vessels:\n"
                "  - name: a\n"
                "    start: {x: 0, y: -20\n"
                "duration: 5\n",
                5, "", "YAML syntax error", ""},
        BadCase{"empty_vessels", Stage::parse,
                "name: t\n"
                "vessels: []\n",
                2, "vessels", "a mission needs at least one vessel", "a list of vessel mappings"},
        BadCase{"vessel_not_a_mapping", Stage::parse,
                "name: t\n"
                "vessels:\n"
                "  - henry\n",
                3, "vessels[0]", "expected a vessel mapping", "name, port, start, sim, pid, helm"}),
    [](const ::testing::TestParamInfo<BadCase>& p) { return std::string(p.param.name); });

TEST(MissionLoad, MissingFileNamesThePath) {
  const std::string path = ::testing::TempDir() + "forehand_no_such_dir/no_such_mission.yaml";
  try {
    load_mission(path);
    FAIL() << "load_mission accepted a missing file";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(contains(e.what(), path + ": cannot read the mission file"));
  }
}

TEST(MissionLoad, NoVesselsKeyAtAll) {
  try {
    parse_mission("name: t\nduration: 5\n", "novessels.yaml");
    FAIL() << "a mission without vessels was accepted";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(contains(e.what(), "novessels.yaml:"));
    EXPECT_TRUE(contains(e.what(), "vessels: a mission needs at least one vessel; allowed: a list of vessel mappings"));
  }
}

TEST(MissionLoad, DocumentMustBeAMapping) {
  struct Doc {
    const char* text;
    const char* where;  // an empty document has no line to name
  };
  for (const Doc& d : {Doc{"", "flat.yaml: "}, Doc{"just a string\n", "flat.yaml:1: "}, Doc{"- a\n- b\n", "flat.yaml:1: "}}) {
    try {
      parse_mission(d.text, "flat.yaml");
      ADD_FAILURE() << "accepted: " << d.text;
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string(d.where) + "a mission file must be a mapping; allowed: top-level keys such as name, duration, vessels");
    }
  }
}

TEST(MissionLoad, AlphaLoadsAndValidates) {
  const std::string path = std::string(FOREHAND_SOURCE_DIR) + "/missions/alpha.yaml";
  const Mission m = load_mission(path);
  EXPECT_EQ(m.file, path);
  EXPECT_EQ(m.name, "alpha");
  EXPECT_EQ(m.id, "alpha");
  EXPECT_DOUBLE_EQ(m.duration, 1500);
  EXPECT_EQ(m.seed, 1);
  EXPECT_EQ(m.shoreside_port, 7600);
  ASSERT_EQ(m.vessels.size(), 1u);
  const VesselSpec& v = m.vessels[0];
  EXPECT_EQ(v.name, "henry");
  EXPECT_EQ(v.port, 7601);
  EXPECT_EQ(v.path, "vessels[0]");
  EXPECT_DOUBLE_EQ(v.start.x, 0);
  EXPECT_DOUBLE_EQ(v.start.y, -20);
  EXPECT_DOUBLE_EQ(v.start.heading, 180);
  EXPECT_TRUE(v.sim.IsMap());
  EXPECT_TRUE(v.pid.IsMap());
  EXPECT_TRUE(v.helm.IsMap());
  EXPECT_EQ(m.find("henry"), &v);
  EXPECT_EQ(m.find("nobody"), nullptr);
  EXPECT_NO_THROW(vehicles::validate_vessels(m));
  EXPECT_EQ(udpm_url(m, v.port), "udpm://239.255.76.67:7601?ttl=0");
}

TEST(MissionLoad, RepeatAcceptsWholeNumbersAndForever) {
  for (const char* repeat : {"0", "3", "forever"}) {
    const Mission m = parse_mission(std::string("vessels:\n  - name: a\n    helm:\n      behaviors:\n"
                                                "        - {type: waypoint, name: w, points: [[0, 0], [9, 9]], repeat: ") +
                                        repeat + "}\n",
                                    "repeat.yaml");
    EXPECT_NO_THROW(vehicles::validate_vessels(m)) << "repeat: " << repeat;
  }
  for (const char* repeat : {"1.5", "two", "\"\""}) {
    const Mission m = parse_mission(std::string("vessels:\n  - name: a\n    helm:\n      behaviors:\n"
                                                "        - {type: waypoint, name: w, points: [[0, 0], [9, 9]], repeat: ") +
                                        repeat + "}\n",
                                    "repeat.yaml");
    try {
      vehicles::validate_vessels(m);
      ADD_FAILURE() << "accepted repeat: " << repeat;
    } catch (const ConfigError& e) {
      EXPECT_TRUE(contains(e.what(), "repeat.yaml:5: vessels[0].helm.behaviors[0].repeat: "));
      EXPECT_TRUE(contains(e.what(), "; allowed: a whole number >= 0 | forever"));
    }
  }
}

TEST(MissionLoad, DefaultsAndPortsByPosition) {
  const Mission m = parse_mission("vessels:\n  - name: a\n  - name: b\n    port: 7700\n  - name: c\n", "/some/dir/harbor.yaml");
  EXPECT_EQ(m.name, "harbor");  // the file's stem
  EXPECT_EQ(m.id, "harbor");    // the name
  EXPECT_DOUBLE_EQ(m.duration, 600);
  ASSERT_EQ(m.vessels.size(), 3u);
  EXPECT_EQ(m.vessels[0].port, 7601);
  EXPECT_EQ(m.vessels[1].port, 7700);
  EXPECT_EQ(m.vessels[2].port, 7603);
  EXPECT_EQ(m.vessels[2].path, "vessels[2]");
  EXPECT_NO_THROW(vehicles::validate_vessels(m));
}

// ---------------------------------------------------------------- Limits and Choices

constexpr double kInf = std::numeric_limits<double>::infinity();

struct LimitsCase {
  const char* name;
  Limits lim;
  const char* text;
  double inside;
  double outside;  // NaN: no finite value outside
};

void PrintTo(const LimitsCase& c, std::ostream* os) { *os << c.name; }

class MissionLimitsGolden : public ::testing::TestWithParam<LimitsCase> {};

TEST_P(MissionLimitsGolden, DescribeAndContains) {
  const LimitsCase& c = GetParam();
  EXPECT_EQ(c.lim.describe(), c.text);
  EXPECT_TRUE(c.lim.contains(c.inside)) << c.inside;
  if (!std::isnan(c.outside)) {
    EXPECT_FALSE(c.lim.contains(c.outside)) << c.outside;
  }
  EXPECT_FALSE(c.lim.contains(std::nan(""))) << "NaN is never in range";
}

INSTANTIATE_TEST_SUITE_P(
    MissionGolden, MissionLimitsGolden,
    ::testing::Values(LimitsCase{"any", Limits::any(), "a number", -1e300, std::nan("")},
                      LimitsCase{"at_least_zero", Limits::at_least(0), "a number >= 0", 0.0, -1e-12},
                      LimitsCase{"above_zero", Limits::above(0), "a number > 0", 1e-12, 0.0},
                      LimitsCase{"between_closed", Limits::between(0, 100), "a number in [0, 100]", 100.0, 100.0001},
                      LimitsCase{"between_closed_low_end", Limits::between(0, 100), "a number in [0, 100]", 0.0, -0.0001},
                      LimitsCase{"open_low", Limits{0, 1000, true, false}, "a number in (0, 1000]", 1000.0, 0.0},
                      LimitsCase{"open_high", Limits{0, 1, false, true}, "a number in [0, 1)", 0.0, 1.0},
                      LimitsCase{"fractions", Limits::between(0.5, 2.5), "a number in [0.5, 2.5]", 0.5, 2.51},
                      LimitsCase{"ports", Limits::between(1024, 65535), "a number in [1024, 65535]", 65535.0, 1023.0},
                      LimitsCase{"at_most", Limits{-kInf, 5, false, false}, "a number <= 5", 5.0, 5.5},
                      LimitsCase{"below", Limits{-kInf, 5, false, true}, "a number < 5", -1e300, 5.0},
                      LimitsCase{"negative_low", Limits::at_least(-1), "a number >= -1", -1.0, -1.5}),
    [](const ::testing::TestParamInfo<LimitsCase>& p) { return std::string(p.param.name); });

TEST(MissionLimits, InfinityIsInsideOnlyUnboundedSides) {
  EXPECT_TRUE(Limits::any().contains(kInf));
  EXPECT_TRUE(Limits::at_least(0).contains(kInf));
  EXPECT_FALSE(Limits::at_least(0).contains(-kInf));
  EXPECT_FALSE(Limits::between(0, 1).contains(kInf));
}

TEST(MissionChoices, DescribeAndContains) {
  const Choices c{{"exact", "stepped"}};
  EXPECT_EQ(c.describe(), "one of exact | stepped");
  EXPECT_TRUE(c.contains("exact"));
  EXPECT_TRUE(c.contains("stepped"));
  EXPECT_FALSE(c.contains("Exact"));
  EXPECT_FALSE(c.contains(""));
  // An empty allowed value is shown quoted, not as a blank.
  const Choices with_empty{{"", "RETURN"}};
  EXPECT_EQ(with_empty.describe(), "one of \"\" | RETURN");
  EXPECT_TRUE(with_empty.contains(""));
}

TEST(VesselApps, AppsListPicksTheVesselsProcessGroupInTheFixedOrder) {
  const Mission m = parse_mission(
      "name: t\n"
      "vessels:\n"
      "  - name: a\n"
      "  - name: b\n"
      "    apps: [bridge, sim, helm, pid]\n",
      "apps.yaml");
  std::vector<std::string> all, b;
  for (const auto* i : vehicles::vessel_apps(m, m.vessels[0])) all.push_back(i->kind);
  for (const auto* i : vehicles::vessel_apps(m, m.vessels[1])) b.push_back(i->kind);
  EXPECT_EQ(all, (std::vector<std::string>{"sim", "pid", "helm", "density", "bridge"}));
  EXPECT_EQ(b, (std::vector<std::string>{"sim", "pid", "helm", "bridge"}));
  EXPECT_NO_THROW(vehicles::validate_vessels(m));
}

TEST(MissionSeed, TheWholeIntRangeIsAccepted) {
  // forehand batch gives runs seeds up to 2^31 - 1 (a full-size batch 6 met 2127820013).
  const Mission m = parse_mission("name: t\nseed: 2147483647\nvessels:\n  - name: a\n", "seed.yaml");
  EXPECT_EQ(m.seed, 2147483647);
}

}  // namespace
}  // namespace forehand::mission
