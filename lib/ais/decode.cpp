#include "ais/decode.hpp"

#include <stdexcept>

namespace forehand::ais {

namespace {

// Not-available codes (ITU-R M.1371-5, table 45 / 48 / 49 and message 27).
constexpr int32_t kLonNa = 181 * 600000, kLatNa = 91 * 600000;  // 1/10000 minute
constexpr int32_t kLonNa27 = 181 * 600, kLatNa27 = 91 * 600;    // 1/10 minute

std::optional<double> lon_of(int32_t raw, double per_deg, int32_t na) {
  if (raw == na || raw > 180 * per_deg || raw < -180 * per_deg) return std::nullopt;
  return raw / per_deg;
}
std::optional<double> lat_of(int32_t raw, double per_deg, int32_t na) {
  if (raw == na || raw > 90 * per_deg || raw < -90 * per_deg) return std::nullopt;
  return raw / per_deg;
}
std::optional<double> sog_of(uint32_t raw) {  // 1/10 knot, 1023 n/a
  if (raw == 1023) return std::nullopt;
  return raw / 10.0;
}
std::optional<double> cog_of(uint32_t raw) {  // 1/10 degree, 3600 n/a, above is invalid
  if (raw >= 3600) return std::nullopt;
  return raw / 10.0;
}
std::optional<double> heading_of(uint32_t raw) {  // degrees, 511 n/a
  if (raw >= 360) return std::nullopt;
  return static_cast<double>(raw);
}
std::optional<int> second_of(uint32_t raw) {  // 60 n/a, 61-63 positioning states
  if (raw >= 60) return std::nullopt;
  return static_cast<int>(raw);
}
std::optional<int> status_of(uint32_t raw) {
  if (raw == 15) return std::nullopt;
  return static_cast<int>(raw);
}
// ROT_AIS = 4.733 sqrt(ROT) in degrees a minute; -128 n/a, +-127 turning faster than 5 deg/30 s (no value).
std::optional<double> rot_of(int32_t raw) {
  if (raw == -128 || raw == 127 || raw == -127) return std::nullopt;
  const double r = raw / 4.733;
  return raw < 0 ? -r * r : r * r;
}
// Size from the antenna's distances to bow, stern, port and starboard; 0 means not available.
void size_of(Message& m, uint32_t bow, uint32_t stern, uint32_t port, uint32_t stbd) {
  if (bow > 0 && stern > 0) m.length_m = static_cast<double>(bow + stern);
  if (port > 0 && stbd > 0) m.beam_m = static_cast<double>(port + stbd);
}
std::optional<int> ship_type_of(uint32_t raw) {
  if (raw == 0) return std::nullopt;
  return static_cast<int>(raw);
}

void need(const Payload& p, size_t bits, int type) {
  if (p.bits() < bits) {
    throw std::invalid_argument("type " + std::to_string(type) + " payload of " + std::to_string(p.bits()) +
                                " bits, expected at least " + std::to_string(bits));
  }
}

// Class A (types 1-3) and class B (18, 19) positions carry the same fields from speed to the
// time stamp, class B 4 bits earlier (no status and rate of turn, 8 reserved bits instead).
void position_fields(const Payload& p, Message& m, size_t sog_bit) {
  m.sog_knots = sog_of(p.u(sog_bit, 10));
  m.position_accuracy = p.u(sog_bit + 10, 1) != 0;
  m.lon_deg = lon_of(p.s(sog_bit + 11, 28), 600000.0, kLonNa);
  m.lat_deg = lat_of(p.s(sog_bit + 39, 27), 600000.0, kLatNa);
  m.cog_deg = cog_of(p.u(sog_bit + 66, 12));
  m.heading_deg = heading_of(p.u(sog_bit + 78, 9));
  m.utc_second = second_of(p.u(sog_bit + 87, 6));
}

void class_a_position(const Payload& p, Message& m) {
  need(p, 168, m.type);
  m.nav_status = status_of(p.u(38, 4));
  m.rot_deg_min = rot_of(p.s(42, 8));
  position_fields(p, m, 50);
}

void static_voyage(const Payload& p, Message& m) {
  // 424 bits by the standard; real transponders send 420 or fewer (a cut destination), which gpsd
  // accepts too: require the fields up to the draught, read the destination as far as it goes.
  need(p, 302, 5);
  const uint32_t imo = p.u(40, 30);
  if (imo != 0) m.imo = imo;
  m.callsign = p.text(70, 7);
  m.name = p.text(112, 20);
  m.ship_type = ship_type_of(p.u(232, 8));
  size_of(m, p.u(240, 9), p.u(249, 9), p.u(258, 6), p.u(264, 6));
  const uint32_t draught = p.u(294, 8);
  if (draught != 0) m.draught_m = draught / 10.0;
  m.destination = p.text(302, 20);
}

void class_b_static(const Payload& p, Message& m) {
  need(p, 160, 24);
  m.part = static_cast<int>(p.u(38, 2));
  if (*m.part == 0) {
    m.name = p.text(40, 20);
  } else if (*m.part == 1) {
    need(p, 162, 24);
    m.ship_type = ship_type_of(p.u(40, 8));
    m.callsign = p.text(90, 7);
    // An auxiliary craft (MMSI 98XXXYYYY) gives its mother ship's MMSI here instead of its size.
    if (m.mmsi / 10000000 != 98) size_of(m, p.u(132, 9), p.u(141, 9), p.u(150, 6), p.u(156, 6));
  } else {
    throw std::invalid_argument("type 24 part number " + std::to_string(*m.part) + " (only 0 = A and 1 = B exist)");
  }
}

void long_range(const Payload& p, Message& m) {
  need(p, 96, 27);
  m.position_accuracy = p.u(38, 1) != 0;
  m.nav_status = status_of(p.u(40, 4));
  m.lon_deg = lon_of(p.s(44, 18), 600.0, kLonNa27);
  m.lat_deg = lat_of(p.s(62, 17), 600.0, kLatNa27);
  const uint32_t sog = p.u(79, 6), cog = p.u(85, 9);
  if (sog != 63) m.sog_knots = static_cast<double>(sog);
  if (cog < 360) m.cog_deg = static_cast<double>(cog);
}

}  // namespace

bool is_decoded_type(int type) {
  switch (type) {
    case 1: case 2: case 3: case 5: case 18: case 19: case 24: case 27: return true;
    default: return false;
  }
}

Message decode(const Payload& p) {
  if (p.bits() < 38) throw std::invalid_argument("payload of " + std::to_string(p.bits()) + " bits is too short for a message header (38)");
  Message m;
  m.type = static_cast<int>(p.u(0, 6));
  m.repeat = static_cast<int>(p.u(6, 2));
  m.mmsi = p.u(8, 30);
  switch (m.type) {
    case 1: case 2: case 3: class_a_position(p, m); break;
    case 5: static_voyage(p, m); break;
    case 18: need(p, 168, 18); position_fields(p, m, 46); break;
    case 19:
      need(p, 312, 19);
      position_fields(p, m, 46);  // types 18 and 19 share their first 139 bits
      m.name = p.text(143, 20);
      m.ship_type = ship_type_of(p.u(263, 8));
      size_of(m, p.u(271, 9), p.u(280, 9), p.u(289, 6), p.u(295, 6));
      break;
    case 24: class_b_static(p, m); break;
    case 27: long_range(p, m); break;
    default: break;
  }
  return m;
}

}  // namespace forehand::ais
