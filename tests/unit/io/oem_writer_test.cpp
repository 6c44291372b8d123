// CCSDS OEM 2.0 KVN writer: the exact text of a message in the shape of the blue book's example
// (CCSDS 502.0-B-3 annex G6, whose first block is reproduced with its published numbers), the
// 16-digit rule, round trips of numbers and epochs, and every rejection.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "argus/io/oem.hpp"

namespace argus::io {
namespace {

using astro::CartesianState;
using astro::Epoch;

Epoch utc(const char* text) {
  return Epoch::from_utc_iso(text);
}

// A state from km and km/s, as the blue book prints them.
CartesianState state_km(const char* epoch, double x, double y, double z, double vx, double vy,
                        double vz) {
  return {utc(epoch), Eigen::Vector3d(x, y, z) * 1e3, Eigen::Vector3d(vx, vy, vz) * 1e3};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

OemHeader blue_book_header() {
  OemHeader header;
  header.creation_date = utc("1996-11-04T17:22:31Z");
  header.originator = "NASA/JPL";
  return header;
}

// 502.0-B-3 annex G6, first block: metadata and the four data lines it prints.
OemSegment blue_book_segment() {
  OemSegment segment;
  segment.object_name = "MARS GLOBAL SURVEYOR";
  segment.object_id = "1996-062A";
  segment.center_name = "MARS BARYCENTER";
  segment.frame = astro::Frame::EME2000;
  segment.useable_start = utc("2019-12-18T12:10:00.331Z");
  segment.useable_stop = utc("2019-12-28T21:23:00.331Z");
  segment.interpolation = OemInterpolation{"HERMITE", 7};
  segment.data_comments = {"This block follows the shape of CCSDS 502.0-B-3 annex G6."};
  segment.states = {
      state_km("2019-12-18T12:00:00.331Z", 2789.619, -280.045, -1746.755, 4.73372, -2.49586,
               -1.04195),
      state_km("2019-12-18T12:01:00.331Z", 2783.419, -308.143, -1877.071, 5.18604, -2.42124,
               -1.99608),
      state_km("2019-12-18T12:02:00.331Z", 2776.033, -336.859, -2008.682, 5.63678, -2.33951,
               -1.94687),
      state_km("2019-12-28T21:28:00.331Z", -3881.024, 563.959, -682.773, -3.28827, -3.66735,
               1.63861),
  };
  return segment;
}

// A second object, Earth-centred in GCRF, with only the mandatory metadata.
OemSegment earth_segment() {
  OemSegment segment;
  segment.object_name = "90002";
  segment.object_id = "90002";
  segment.metadata_comments = {"second object"};
  segment.states = {
      state_km("2026-03-01T00:00:00Z", 6778.137, 0.0, 0.0, 0.0, 7.66856, 0.0),
      state_km("2026-03-01T00:10:00Z", 4542.25, 4887.002, 1.5, -5.13903, 5.69112, 0.00001),
  };
  return segment;
}

OemFormat blue_book_format() {
  OemFormat format;
  format.epoch_decimals = 3;
  format.position_decimals = 3;
  format.velocity_decimals = 5;
  return format;
}

TEST(OemWriter, WritesTheBlueBookExampleShapeExactly) {
  const std::string text =
      format_oem(blue_book_header(), {blue_book_segment(), earth_segment()}, blue_book_format());
  const std::string expected =
      "CCSDS_OEM_VERS       = 2.0\n"
      "CREATION_DATE        = 1996-11-04T17:22:31\n"
      "ORIGINATOR           = NASA/JPL\n"
      "\n"
      "META_START\n"
      "OBJECT_NAME          = MARS GLOBAL SURVEYOR\n"
      "OBJECT_ID            = 1996-062A\n"
      "CENTER_NAME          = MARS BARYCENTER\n"
      "REF_FRAME            = EME2000\n"
      "TIME_SYSTEM          = UTC\n"
      "START_TIME           = 2019-12-18T12:00:00.331\n"
      "USEABLE_START_TIME   = 2019-12-18T12:10:00.331\n"
      "USEABLE_STOP_TIME    = 2019-12-28T21:23:00.331\n"
      "STOP_TIME            = 2019-12-28T21:28:00.331\n"
      "INTERPOLATION        = HERMITE\n"
      "INTERPOLATION_DEGREE = 7\n"
      "META_STOP\n"
      "COMMENT This block follows the shape of CCSDS 502.0-B-3 annex G6.\n"
      "\n"
      "2019-12-18T12:00:00.331 2789.619 -280.045 -1746.755 4.73372 -2.49586 -1.04195\n"
      "2019-12-18T12:01:00.331 2783.419 -308.143 -1877.071 5.18604 -2.42124 -1.99608\n"
      "2019-12-18T12:02:00.331 2776.033 -336.859 -2008.682 5.63678 -2.33951 -1.94687\n"
      "2019-12-28T21:28:00.331 -3881.024 563.959 -682.773 -3.28827 -3.66735 1.63861\n"
      "\n"
      "META_START\n"
      "COMMENT second object\n"
      "OBJECT_NAME          = 90002\n"
      "OBJECT_ID            = 90002\n"
      "CENTER_NAME          = EARTH\n"
      "REF_FRAME            = GCRF\n"
      "TIME_SYSTEM          = UTC\n"
      "START_TIME           = 2026-03-01T00:00:00.000\n"
      "STOP_TIME            = 2026-03-01T00:10:00.000\n"
      "META_STOP\n"
      "\n"
      "2026-03-01T00:00:00.000 6778.137 0.000 0.000 0.00000 7.66856 0.00000\n"
      "2026-03-01T00:10:00.000 4542.250 4887.002 1.500 -5.13903 5.69112 0.00001\n";
  EXPECT_EQ(text, expected);
}

TEST(OemWriter, HeaderCommentsFollowTheVersionLine) {
  OemHeader header = blue_book_header();
  header.comments = {"made by a test", "  white space kept"};
  EXPECT_EQ(format_oem_header(header),
            "CCSDS_OEM_VERS       = 2.0\n"
            "COMMENT made by a test\n"
            "COMMENT   white space kept\n"
            "CREATION_DATE        = 1996-11-04T17:22:31\n"
            "ORIGINATOR           = NASA/JPL\n");
}

TEST(OemWriter, FramesMapToTheirRefFrameNames) {
  EXPECT_EQ(oem_ref_frame(astro::Frame::GCRF), "GCRF");
  EXPECT_EQ(oem_ref_frame(astro::Frame::EME2000), "EME2000");
  EXPECT_EQ(oem_ref_frame(astro::Frame::TEME), "TEME");
  EXPECT_EQ(oem_ref_frame(astro::Frame::ITRF), "ITRF");
  OemSegment segment = earth_segment();
  segment.frame = astro::Frame::TEME;
  EXPECT_NE(format_oem_segment(segment).find("REF_FRAME            = TEME\n"), std::string::npos);
}

TEST(OemWriter, DefaultFormatWritesMicrosecondsMillimetresAndMicrometresPerSecond) {
  OemSegment segment;
  segment.object_name = segment.object_id = "1";
  segment.states = {{utc("2026-03-01T12:00:00.1234567Z"), Eigen::Vector3d(6778137.0, -1.0, 0.5),
                     Eigen::Vector3d(0.0, 7668.558, -0.0015)}};
  const auto lines = lines_of(format_oem_segment(segment));
  ASSERT_FALSE(lines.empty());
  // The epoch rounds to the microsecond (.1234567 -> .123457).
  EXPECT_EQ(lines.back(),
            "2026-03-01T12:00:00.123457 6778.137000 -0.001000 0.000500 0.000000000 7.668558000 "
            "-0.000001500");
}

TEST(OemWriter, KeepsEveryNumberWithinSixteenDigits) {
  // 502.0-B-2 7.5.6: a fixed-point number has at most 16 digits. 12345678901.2 km has 11 integer
  // digits, so it gets 5 decimals instead of the requested 6; 1234567890.12 km keeps 6.
  OemSegment segment;
  segment.object_name = segment.object_id = "far";
  segment.states = {{utc("2026-03-01T00:00:00Z"),
                     Eigen::Vector3d(1.23456789012e13, 1.23456789012e12, 0.0),
                     Eigen::Vector3d::Zero()}};
  const auto lines = lines_of(format_oem_segment(segment));
  EXPECT_EQ(lines.back(),
            "2026-03-01T00:00:00.000000 12345678901.20000 1234567890.120000 0.000000 0.000000000 "
            "0.000000000 0.000000000");
  // 17 integer digits cannot be written at all.
  segment.states[0].position_m.x() = 1.0e19;
  EXPECT_THROW(format_oem_segment(segment), std::invalid_argument);
}

TEST(OemWriter, NumbersAndEpochsReadBackWithinHalfTheLastDigit) {
  std::mt19937_64 random(20260301);
  std::uniform_real_distribution<double> position_m(-4.5e7, 4.5e7);
  std::uniform_real_distribution<double> velocity_mps(-1.1e4, 1.1e4);
  std::uniform_real_distribution<double> step_s(0.5, 900.0);
  OemSegment segment;
  segment.object_name = segment.object_id = "random";
  Epoch epoch = utc("2026-03-01T00:00:00Z");
  for (int i = 0; i < 200; ++i) {
    epoch = epoch.plus_seconds(step_s(random));
    segment.states.push_back({epoch,
                              {position_m(random), position_m(random), position_m(random)},
                              {velocity_mps(random), velocity_mps(random), velocity_mps(random)}});
  }
  const auto lines = lines_of(format_oem_segment(segment));
  ASSERT_GE(lines.size(), segment.states.size());
  const std::size_t first_data = lines.size() - segment.states.size();
  for (std::size_t i = 0; i < segment.states.size(); ++i) {
    std::istringstream fields(lines[first_data + i]);
    std::string epoch_text;
    double values_km[6];
    fields >> epoch_text;
    for (double& v : values_km) fields >> v;
    ASSERT_FALSE(fields.fail()) << lines[first_data + i];
    const CartesianState& s = segment.states[i];
    EXPECT_LE(std::fabs(Epoch::from_utc_iso(epoch_text + "Z").seconds_since(s.epoch)),
              0.5e-6 + 1e-9);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(values_km[axis], s.position_m[axis] * 1e-3, 0.5e-6 + 1e-9);
      EXPECT_NEAR(values_km[3 + axis], s.velocity_mps[axis] * 1e-3, 0.5e-9 + 1e-12);
    }
  }
  // START_TIME and STOP_TIME are the first and last epochs as the data lines write them.
  const std::string first_epoch = lines[first_data].substr(0, lines[first_data].find(' '));
  const std::string last_epoch = lines.back().substr(0, lines.back().find(' '));
  const std::string text = format_oem_segment(segment);
  EXPECT_NE(text.find("START_TIME           = " + first_epoch + "\n"), std::string::npos);
  EXPECT_NE(text.find("STOP_TIME            = " + last_epoch + "\n"), std::string::npos);
}

TEST(OemWriter, RejectsWhatTheBlueBookForbids) {
  const OemFormat format = blue_book_format();
  auto rejects = [&](OemSegment segment) {
    EXPECT_THROW(format_oem_segment(segment, format), std::invalid_argument);
  };
  {
    OemSegment s = earth_segment();
    s.states.clear();
    rejects(s);
  }
  {
    OemSegment s = earth_segment();
    std::swap(s.states[0], s.states[1]);  // decreasing epochs
    rejects(s);
  }
  {
    // 0.2 ms apart: distinct instants, but the same text with 3 decimals.
    OemSegment s = earth_segment();
    s.states[1].epoch = s.states[0].epoch.plus_seconds(2e-4);
    rejects(s);
    EXPECT_NO_THROW(format_oem_segment(s));  // 6 decimals tell them apart
  }
  {
    OemSegment s = earth_segment();
    s.object_id = "";
    rejects(s);
  }
  {
    OemSegment s = earth_segment();
    s.object_name = "two\nlines";
    rejects(s);
  }
  {
    OemSegment s = earth_segment();
    s.data_comments = {std::string(300, 'x')};  // a line over 254 characters
    rejects(s);
  }
  {
    OemSegment s = earth_segment();
    s.states[1].velocity_mps.y() = std::numeric_limits<double>::quiet_NaN();
    rejects(s);
  }
  {
    OemSegment s = earth_segment();
    s.useable_start = s.states[0].epoch.plus_seconds(-1.0);
    rejects(s);
  }
  {
    OemSegment s = earth_segment();
    s.useable_start = s.states[1].epoch;
    s.useable_stop = s.states[0].epoch;
    rejects(s);
  }
  {
    OemSegment s = earth_segment();
    s.interpolation = OemInterpolation{"LAGRANGE", 0};
    rejects(s);
  }
  OemHeader header = blue_book_header();
  header.originator = " ";
  EXPECT_THROW(format_oem_header(header), std::invalid_argument);
  EXPECT_THROW(format_oem(blue_book_header(), {}), std::invalid_argument);
}

}  // namespace
}  // namespace argus::io
