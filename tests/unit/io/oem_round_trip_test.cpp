// OEM writers (KVN format_oem, XML format_oem_xml) against the OEM reader: write -> read gives
// back every segment, epoch (to the written microsecond) and state (to half the last written
// digit: 0.5 mm and 0.5 nm/s... with the default 6 and 9 decimals), in both notations, with
// multi-segment messages; XML text is escaped.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "argus/io/ccsds.hpp"
#include "argus/io/oem.hpp"

namespace argus::io {
namespace {

using astro::Epoch;

std::vector<OemSegment> random_segments(std::mt19937_64& random) {
  std::uniform_real_distribution<double> km(-42000.0, 42000.0);
  std::uniform_real_distribution<double> kms(-8.0, 8.0);
  std::vector<OemSegment> segments;
  for (int s = 0; s < 3; ++s) {
    OemSegment segment;
    segment.object_name = "SAT <" + std::to_string(s) + "> & co";
    segment.object_id = std::to_string(90001 + s);
    segment.frame = s == 0   ? astro::Frame::GCRF
                    : s == 1 ? astro::Frame::EME2000
                             : astro::Frame::ITRF;
    segment.interpolation = OemInterpolation{"HERMITE", 7};
    segment.data_comments = {"segment " + std::to_string(s)};
    Epoch t = Epoch::from_utc_iso("2026-03-01T00:00:00.123456Z").plus_seconds(86400.0 * s);
    for (int i = 0; i < 50; ++i) {
      astro::CartesianState state;
      state.epoch = t.plus_seconds(60.0 * i);
      state.position_m = {km(random) * 1e3, km(random) * 1e3, km(random) * 1e3};
      state.velocity_mps = {kms(random) * 1e3, kms(random) * 1e3, kms(random) * 1e3};
      segment.states.push_back(state);
    }
    segments.push_back(segment);
  }
  return segments;
}

void expect_close(const std::vector<OemSegment>& written, const OemMessage& read) {
  ASSERT_EQ(read.segments.size(), written.size());
  for (std::size_t s = 0; s < written.size(); ++s) {
    const OemEphemeris& r = read.segments[s];
    EXPECT_EQ(r.metadata.object_name, written[s].object_name);
    EXPECT_EQ(r.metadata.object_id, written[s].object_id);
    EXPECT_EQ(odm_frame(r.metadata.ref_frame), written[s].frame);
    EXPECT_EQ(r.interpolation_degree, 7);
    EXPECT_EQ(r.data_comments, written[s].data_comments);
    ASSERT_EQ(r.states.size(), written[s].states.size());
    for (std::size_t i = 0; i < r.states.size(); ++i) {
      EXPECT_LE(std::abs(r.states[i].epoch.seconds_since(written[s].states[i].epoch)), 0.5e-6);
      EXPECT_LE((r.states[i].position_m - written[s].states[i].position_m).cwiseAbs().maxCoeff(),
                0.5e-3 * (1 + 1e-9));
      EXPECT_LE(
          (r.states[i].velocity_mps - written[s].states[i].velocity_mps).cwiseAbs().maxCoeff(),
          0.5e-6 * (1 + 1e-9));
    }
  }
}

TEST(OemRoundTrip, KvnWriterThenReader) {
  std::mt19937_64 random(7);
  const auto segments = random_segments(random);
  const OemHeader header{Epoch::from_utc_iso("2026-03-05T00:00:00Z"), "ARGUS", {"test"}};
  const OemMessage read = parse_oem(format_oem(header, segments));
  EXPECT_EQ(read.header.originator, "ARGUS");
  EXPECT_EQ(read.header.comments, header.comments);
  expect_close(segments, read);
}

TEST(OemRoundTrip, XmlWriterThenReader) {
  std::mt19937_64 random(8);
  const auto segments = random_segments(random);
  const OemHeader header{Epoch::from_utc_iso("2026-03-05T00:00:00Z"), "ARGUS & co", {"a < b"}};
  const std::string xml = format_oem_xml(header, segments);
  EXPECT_NE(xml.find("<OBJECT_NAME>SAT &lt;0&gt; &amp; co</OBJECT_NAME>"), std::string::npos);
  EXPECT_NE(xml.find("<X units=\"km\">"), std::string::npos);
  const OemMessage read = parse_oem(xml);
  EXPECT_EQ(read.header.originator, "ARGUS & co");
  EXPECT_EQ(read.header.creation_date, header.creation_date);
  expect_close(segments, read);
  // The XML and the KVN of the same message read to the same values.
  const OemMessage kvn = parse_oem(format_oem(header, segments));
  for (std::size_t s = 0; s < segments.size(); ++s) {
    for (std::size_t i = 0; i < segments[s].states.size(); ++i) {
      EXPECT_EQ(kvn.segments[s].states[i].position_m, read.segments[s].states[i].position_m);
      EXPECT_EQ(kvn.segments[s].states[i].epoch, read.segments[s].states[i].epoch);
    }
  }
}

TEST(OemRoundTrip, XmlWriterRefusesWhatTheKvnWriterRefuses) {
  std::mt19937_64 random(9);
  auto segments = random_segments(random);
  segments[1].states[3].epoch = segments[1].states[2].epoch;
  const OemHeader header{Epoch::from_utc_iso("2026-03-05T00:00:00Z"), "ARGUS", {}};
  EXPECT_THROW((void)format_oem_xml(header, segments), std::invalid_argument);
  EXPECT_THROW((void)format_oem_xml(header, {}), std::invalid_argument);
}

}  // namespace
}  // namespace argus::io
