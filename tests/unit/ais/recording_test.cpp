// The CSV archive readers (MarineCadastre, Danish Maritime Authority) on sample rows, their bad-row
// counts, and the UTC time parsing.
#include <gtest/gtest.h>

#include <sstream>

#include "ais/recording.hpp"

namespace forehand::ais {
namespace {

std::vector<Record> read(const std::string& text, DecodeStats& st, FileKind* kind = nullptr) {
  std::istringstream in(text);
  std::vector<Record> out;
  const FileKind k = read_recording(in, "sample.csv", [&](const Record& r) { out.push_back(r); }, st);
  if (kind) *kind = k;
  return out;
}

TEST(AisRecording, MarineCadastreRows) {
  const std::string csv =
      "MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading,VesselName,IMO,CallSign,VesselType,Status,Length,Width,Draft,Cargo,TransceiverClass\n"
      "367004670,2023-01-01T00:00:03,30.26064,-87.67632,0.0,311.5,511,\"SMITH, JOHN\",,WDC8598,31,15,19,7,,,A\n"
      "368084090,2023-01-01T00:00:07,29.3294,-94.79301,5.4,108.9,107.0,BOLIVAR,IMO9341106,WDK4474,31,0,27,8,3.2,31,A\n"
      "not-a-number,2023-01-01T00:00:07,29.3,-94.7,5.4,108.9,107.0,X,,,,,,,,,A\n"
      "368084090,yesterday,29.3,-94.7,5.4,108.9,107.0,X,,,,,,,,,A\n"
      "368084091,2023-01-01 00:01:00,91,181,102.3,360,511,,,,,,,,,,B\n";
  DecodeStats st;
  FileKind k;
  const auto r = read(csv, st, &k);
  EXPECT_EQ(k, FileKind::kMarineCadastre);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].msg.mmsi, 367004670u);
  EXPECT_EQ(r[0].time_s.value_or(0), 1672531203.0);  // 2023-01-01T00:00:03Z
  EXPECT_NEAR(r[0].msg.lat_deg.value_or(0), 30.26064, 1e-9);
  EXPECT_FALSE(r[0].msg.heading_deg.has_value());  // 511: not available
  EXPECT_EQ(r[0].msg.name.value_or(""), "SMITH, JOHN");
  EXPECT_EQ(r[0].msg.length_m.value_or(0), 19);
  EXPECT_EQ(r[1].msg.heading_deg.value_or(0), 107.0);
  EXPECT_NEAR(r[1].msg.sog_knots.value_or(0), 5.4, 1e-12);
  EXPECT_EQ(r[1].line, 3u);
  // Every not-available value missing, never a number.
  EXPECT_FALSE(r[2].msg.has_position());
  EXPECT_FALSE(r[2].msg.sog_knots || r[2].msg.cog_deg || r[2].msg.heading_deg);
  EXPECT_EQ(st.bad, 2u);
  ASSERT_EQ(st.bad_lines.size(), 2u);
  EXPECT_EQ(st.bad_lines[0].line, 4u);
  EXPECT_EQ(st.bad_lines[0].reason, "no MMSI (column MMSI)");
  EXPECT_EQ(st.bad_lines[1].line, 5u);
  EXPECT_EQ(st.bad_lines[1].reason, "bad time 'yesterday' (column BaseDateTime)");
}

TEST(AisRecording, DanishRows) {
  const std::string csv =
      "# Timestamp,Type of mobile,MMSI,Latitude,Longitude,Navigational status,ROT,SOG,COG,Heading,IMO,Callsign,Name,Ship type,Cargo type,"
      "Width,Length,Type of position fixing device,Draught,Destination,ETA,Data source type,A,B,C,D\n"
      "01/03/2023 00:00:00,Class A,219000873,56.990910,10.304543,Under way using engine,0.0,9.7,31.6,31,Unknown,OXPD2,"
      "SKAGEN,Fishing,,8,30,GPS,4.2,SKAGEN,,AIS,20,10,4,4\n"
      "01/03/2023 00:00:01,Class B,219005000,91.000000,0.000000,Unknown value,,,,,Unknown,Unknown,,Undefined,,,,Undefined,,Unknown,,AIS,,,,\n"
      "31/02/2023 00:00:01,Class B,219005000,55,12,Unknown value,,,,,,,,,,,,,,,,AIS,,,,\n";
  DecodeStats st;
  FileKind k;
  const auto r = read(csv, st, &k);
  EXPECT_EQ(k, FileKind::kDanish);
  ASSERT_EQ(r.size(), 3u);  // 31/02 is accepted as a day number (the archive's own rows are valid dates)
  EXPECT_EQ(r[0].msg.mmsi, 219000873u);
  EXPECT_EQ(r[0].time_s.value_or(0), 1677628800.0);  // 2023-03-01T00:00:00Z (day/month/year)
  EXPECT_NEAR(r[0].msg.lon_deg.value_or(0), 10.304543, 1e-9);
  EXPECT_EQ(r[0].msg.heading_deg.value_or(0), 31);
  EXPECT_EQ(r[0].msg.name.value_or(""), "SKAGEN");
  EXPECT_EQ(r[0].msg.length_m.value_or(0), 30);
  EXPECT_FALSE(r[1].msg.has_position());  // latitude 91
  EXPECT_FALSE(r[1].msg.sog_knots.has_value());
  EXPECT_EQ(st.bad, 0u);
}

TEST(AisRecording, CsvHeaderWithoutNeededColumnsIsAnErrorNamingTheFile) {
  DecodeStats st;
  try {
    read("MMSI,BaseDateTime,FOO\n1,2,3\n", st);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("sample.csv:1: the header names no MMSI, BaseDateTime, LAT and LON"), std::string::npos) << e.what();
  }
}

TEST(AisRecording, UtcTimes) {
  EXPECT_EQ(parse_iso_utc("1970-01-01T00:00:00").value_or(-1), 0.0);
  EXPECT_EQ(parse_iso_utc("2024-02-29T12:30:15Z").value_or(-1), 1709209815.0);
  EXPECT_NEAR(parse_iso_utc("2024-02-29 12:30:15.25").value_or(-1), 1709209815.25, 1e-9);
  EXPECT_FALSE(parse_iso_utc("2024-13-01T00:00:00"));
  EXPECT_FALSE(parse_iso_utc("2024-01-01T00:00"));
  EXPECT_EQ(parse_dmy_utc("29/02/2024 12:30:15").value_or(-1), 1709209815.0);
  EXPECT_EQ(format_iso_utc(1709209815.0), "2024-02-29T12:30:15Z");
}

}  // namespace
}  // namespace forehand::ais
