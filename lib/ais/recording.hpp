#pragma once
// Reading a recorded AIS file of any of the common kinds into timed messages:
//   * an NMEA 0183 feed (!AIVDM / !AIVDO lines, NMEA 4.0 tag blocks for time and source);
//   * a MarineCadastre CSV archive (header MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading,...);
//   * a Danish Maritime Authority CSV archive (header # Timestamp,Type of mobile,MMSI,Latitude,...).
// The kind is recognised from the first line. Bad lines and rows are counted with their numbers;
// reading goes on.

#include <functional>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ais/decoder.hpp"
#include "ais/message.hpp"

namespace forehand::ais {

enum class FileKind { kNmea, kMarineCadastre, kDanish, kTraffic };
const char* to_string(FileKind k);
/// The kind of a file from its first non-empty line (anything unrecognised is read as NMEA).
FileKind detect_kind(std::string_view first_line);

struct Record {
  Message msg;
  std::optional<double> time_s;  // UNIX seconds; nullopt for an untimed NMEA sentence
  size_t line = 0;
};

/// Parses "YYYY-MM-DDTHH:MM:SS[.fff]" (also with a space, optional trailing Z) as UTC; nullopt when malformed.
std::optional<double> parse_iso_utc(std::string_view s);
/// Parses "DD/MM/YYYY HH:MM:SS" (the Danish archive) as UTC.
std::optional<double> parse_dmy_utc(std::string_view s);
/// UNIX seconds as "YYYY-MM-DDTHH:MM:SSZ".
std::string format_iso_utc(double unix_s);

/// One CSV line split into fields ("..." quoting with "" escapes).
std::vector<std::string_view> split_csv(std::string_view line, std::vector<std::string>& storage);

/// Reads every record of `in` (named `name` in messages), calling `on_record` for each in file order.
/// Returns the kind read. A traffic file is not a recording: std::runtime_error names it.
FileKind read_recording(std::istream& in, const std::string& name, const std::function<void(const Record&)>& on_record,
                        DecodeStats& stats, DecoderOptions options = {});

/// read_recording on a file; std::runtime_error when it cannot be opened.
FileKind read_recording_file(const std::string& path, const std::function<void(const Record&)>& on_record, DecodeStats& stats,
                             DecoderOptions options = {});

}  // namespace forehand::ais
