#pragma once
// Log tools for any channel of any run, MOOS's alogscan / alog2csv / alogclip / aloggrep for LCM
// logs: every message is named and decoded by its fingerprint (lcm_schema.hpp), read through the
// one damage-aware reader (lib/log), so a cut or corrupt log gives a warning naming the damage and
// everything before it is used.
//
// Time: an event's time is its message's `utime` (mission time: every project type has one);
// an event of no known type takes the time of the known event before it (0 at the start).

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace forehand::logtools {

struct ChannelScan {
  std::string type;           // "fhmsg.nav_t", or "" when no message of it had a known fingerprint
  int64_t count = 0;
  int64_t undecodable = 0;    // known fingerprint, bytes not exactly one message; or unknown type
  int64_t bytes = 0;
  double first_t = 0, last_t = 0;  // seconds, see above
};

struct LogScan {
  std::filesystem::path path;
  int64_t events = 0;
  double first_t = 0, last_t = 0;
  std::map<std::string, ChannelScan> channels;
  std::string warning;  // the reader's damage warning, "" when intact
};

/// Reads the whole log. Throws std::runtime_error naming the file when it cannot be read at all.
LogScan scan_log(const std::filesystem::path& log);
/// alogscan's table: channel, type, count, rate, first and last time, bytes.
void print_scan(const LogScan& s, std::ostream& out);
nlohmann::ordered_json scan_json(const LogScan& s);

/// Every message on `channel` as CSV (header `t,` then the fields: nested structs dotted,
/// arrays as a JSON array in one cell) or as JSON lines; `fields` picks and orders columns
/// ("" = all). Returns the number of rows; throws std::runtime_error naming an unknown
/// channel or field (with the allowed ones).
int64_t write_channel(const std::filesystem::path& log, const std::string& channel, const std::vector<std::string>& fields,
                      bool json, std::ostream& out, std::string& warning);

/// Copies the events with time in [from, to] to a new log at `out` (a valid LCM log, events
/// renumbered from 0, bytes and log timestamps unchanged). Returns the number copied.
int64_t clip_log(const std::filesystem::path& log, double from, double to, const std::filesystem::path& out, std::string& warning);

/// Prints "t channel {fields}" for every event whose channel or decoded text matches the regular
/// expression `pattern` (ECMAScript). Returns the number printed; throws std::runtime_error for a
/// bad pattern.
int64_t grep_log(const std::filesystem::path& log, const std::string& pattern, std::ostream& out, std::string& warning);

struct LcmStruct;

/// One event as every log tool sees it.
struct LoggedMessage {
  const std::string& channel;
  const LcmStruct* type;                  // nullptr: no known fingerprint
  const nlohmann::ordered_json* fields;   // nullptr: not decodable
  double t;                               // mission seconds, see above
};
/// Hands every intact event of `log` to `visit`, in order, and returns the damage warning (""
/// when intact). Throws std::runtime_error naming the file when it is not a readable LCM log.
std::string for_each_message(const std::filesystem::path& log, const std::function<void(const LoggedMessage&)>& visit);

/// The fields of a decoded message flattened for CSV: {"report.x": 1.5, "xs": "[1,2]"}.
nlohmann::ordered_json flatten(const nlohmann::ordered_json& message);

}  // namespace forehand::logtools
