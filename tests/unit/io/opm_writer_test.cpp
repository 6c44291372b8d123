// OPM KVN writer: write -> read gives back every value bit for bit (states, covariance,
// Keplerian elements, spacecraft parameters, maneuvers, epochs to the nanosecond, on UTC and on
// TAI); the blue book's figure G-2 survives a round trip; a maneuver report becomes an OPM whose
// maneuver blocks carry the burns.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "argus/io/ccsds.hpp"

namespace argus::io {
namespace {

using astro::Epoch;

std::string read_data(const std::string& name) {
  std::ifstream in(std::string(ARGUS_TEST_DATA_DIR) + "/" + name, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void expect_same(const OpmMessage& a, const OpmMessage& b) {
  EXPECT_EQ(a.header.originator, b.header.originator);
  EXPECT_EQ(a.header.creation_date, b.header.creation_date);
  EXPECT_EQ(a.header.message_id, b.header.message_id);
  EXPECT_EQ(a.header.comments, b.header.comments);
  EXPECT_EQ(a.metadata.object_name, b.metadata.object_name);
  EXPECT_EQ(a.metadata.object_id, b.metadata.object_id);
  EXPECT_EQ(a.metadata.ref_frame, b.metadata.ref_frame);
  EXPECT_EQ(a.metadata.time_system, b.metadata.time_system);
  EXPECT_EQ(a.state.epoch, b.state.epoch);
  EXPECT_EQ(a.state.position_m, b.state.position_m);
  EXPECT_EQ(a.state.velocity_mps, b.state.velocity_mps);
  EXPECT_EQ(a.keplerian.has_value(), b.keplerian.has_value());
  if (a.keplerian && b.keplerian) {
    EXPECT_EQ(a.keplerian->semi_major_axis_m, b.keplerian->semi_major_axis_m);
    EXPECT_EQ(a.keplerian->true_anomaly_deg, b.keplerian->true_anomaly_deg);
    EXPECT_EQ(a.keplerian->gm_m3ps2, b.keplerian->gm_m3ps2);
  }
  EXPECT_EQ(a.spacecraft.mass_kg, b.spacecraft.mass_kg);
  EXPECT_EQ(a.spacecraft.drag_coeff, b.spacecraft.drag_coeff);
  ASSERT_EQ(a.covariance.has_value(), b.covariance.has_value());
  if (a.covariance) {
    EXPECT_EQ(a.covariance->matrix, b.covariance->matrix);
  }
  ASSERT_EQ(a.maneuvers.size(), b.maneuvers.size());
  for (std::size_t i = 0; i < a.maneuvers.size(); ++i) {
    EXPECT_EQ(a.maneuvers[i].epoch_ignition, b.maneuvers[i].epoch_ignition);
    EXPECT_EQ(a.maneuvers[i].duration_s, b.maneuvers[i].duration_s);
    EXPECT_EQ(a.maneuvers[i].delta_mass_kg, b.maneuvers[i].delta_mass_kg);
    EXPECT_EQ(a.maneuvers[i].ref_frame, b.maneuvers[i].ref_frame);
    EXPECT_EQ(a.maneuvers[i].dv_mps, b.maneuvers[i].dv_mps);
    EXPECT_EQ(a.maneuvers[i].comments, b.maneuvers[i].comments);
  }
}

TEST(OpmWriter, BlueBookFigureG2RoundTrips) {
  const OpmMessage original = parse_opm(read_data("ccsds/opm_g2.kvn"));
  const std::string text = format_opm(original);
  expect_same(original, parse_opm(text));
  EXPECT_NE(text.find("MAN_REF_FRAME        = RTN"), std::string::npos) << text;
  EXPECT_NE(text.find("X                    = 6.6559942e+03 [km]"), std::string::npos) << text;
}

TEST(OpmWriter, RandomValuesRoundTripBitForBit) {
  std::mt19937_64 random(20260301);
  std::uniform_real_distribution<double> km(-5e4, 5e4);
  std::uniform_real_distribution<double> small(-1e-3, 1e-3);
  for (int trial = 0; trial < 200; ++trial) {
    OpmMessage opm;
    opm.header.creation_date = Epoch::from_utc_iso("2026-03-01T12:00:00Z");
    opm.header.originator = "ARGUS";
    opm.metadata.object_name = "SAT " + std::to_string(trial);
    opm.metadata.object_id = std::to_string(90000 + trial);
    opm.metadata.center_name = "EARTH";
    opm.metadata.ref_frame = "GCRF";
    opm.metadata.time_system = trial % 2 == 0 ? astro::TimeScale::UTC : astro::TimeScale::TAI;
    opm.state.epoch = Epoch::from_tai_ns(835000000000000000LL + trial * 123456789LL);
    for (int axis = 0; axis < 3; ++axis) {
      opm.state.position_m[axis] = km(random) * 1e3;
      opm.state.velocity_mps[axis] = km(random) * 1e-1;
    }
    CcsdsCovariance covariance;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j <= i; ++j) {
        const double value = i == j ? std::abs(km(random)) : small(random);
        covariance.matrix(i, j) = value;
        covariance.matrix(j, i) = value;
      }
    }
    opm.covariance = covariance;
    OpmManeuver m;
    m.epoch_ignition = opm.state.epoch.plus_seconds(-3600.123456789);
    m.duration_s = std::abs(small(random)) * 1e6;
    m.delta_mass_kg = -std::abs(small(random));
    m.ref_frame = "RTN";
    m.dv_mps = {small(random), small(random), small(random)};
    opm.maneuvers.push_back(m);
    const OpmMessage back = parse_opm(format_opm(opm));
    expect_same(opm, back);
    if (HasFailure()) break;
  }
}

TEST(OpmWriter, RejectsWhatTheBlueBookForbids) {
  OpmMessage opm = parse_opm(read_data("ccsds/opm_g1.kvn"));
  opm.state.position_m[0] = std::nan("");
  EXPECT_THROW((void)format_opm(opm), std::invalid_argument);
  opm = parse_opm(read_data("ccsds/opm_g1.kvn"));
  opm.header.originator = "";
  EXPECT_THROW((void)format_opm(opm), std::invalid_argument);
  opm = parse_opm(read_data("ccsds/opm_g1.kvn"));
  opm.metadata.object_name = "A\tB";
  EXPECT_THROW((void)format_opm(opm), std::invalid_argument);
}

TEST(OpmWriter, ManeuverReportBecomesAnOpmWithItsBurns) {
  ManeuverReport report;
  report.report_id = "90001-20260302T070000";
  report.object_id = "90001";
  report.model = "impulsive-2";
  report.detected_before = Epoch::from_utc_iso("2026-03-02T00:00:00Z");
  report.detected_after = Epoch::from_utc_iso("2026-03-02T12:00:00Z");
  Burn first;
  first.start = Epoch::from_utc_iso("2026-03-02T07:00:00.25Z");
  first.dv_rtn_mps = {0.01, 1.0, -0.02};
  Burn second;
  second.start = Epoch::from_utc_iso("2026-03-02T07:45:00Z");
  second.duration_s = 120.0;
  second.dv_rtn_mps = {0.0, 0.5, 0.0};
  report.burns = {first, second};
  report.dv_total_mps = 1.5;
  report.post_state.frame = astro::Frame::GCRF;
  report.post_state.state.epoch = report.detected_after;
  report.post_state.state.position_m = {6778137.0, 1.5, -2.25};
  report.post_state.state.velocity_mps = {0.125, 7668.5, 0.0};
  astro::Matrix6d covariance = astro::Matrix6d::Identity() * 100.0;
  covariance(3, 0) = covariance(0, 3) = 0.5;
  report.post_state.covariance = covariance;

  OpmFromReportOptions options;
  options.creation_date = Epoch::from_utc_iso("2026-03-03T00:00:00Z");
  const std::string text = format_opm_report(report, options);
  const OpmMessage opm = parse_opm(text);
  EXPECT_EQ(opm.metadata.object_id, "90001");
  EXPECT_EQ(opm.metadata.ref_frame, "GCRF");
  EXPECT_EQ(opm.header.message_id, report.report_id);
  EXPECT_EQ(opm.state.epoch, report.post_state.state.epoch);
  EXPECT_EQ(opm.state.position_m, report.post_state.state.position_m);
  EXPECT_EQ(opm.state.velocity_mps, report.post_state.state.velocity_mps);
  ASSERT_TRUE(opm.covariance);
  EXPECT_EQ(opm.covariance->matrix, covariance);
  ASSERT_EQ(opm.maneuvers.size(), 2u);
  EXPECT_EQ(opm.maneuvers[0].epoch_ignition, first.start);
  EXPECT_EQ(opm.maneuvers[0].duration_s, 0.0);
  EXPECT_EQ(opm.maneuvers[0].ref_frame, "RTN");
  EXPECT_EQ(opm.maneuvers[0].dv_mps, first.dv_rtn_mps);
  EXPECT_EQ(opm.maneuvers[1].duration_s, 120.0);
  EXPECT_EQ(opm.maneuvers[1].dv_mps, second.dv_rtn_mps);
  // And an Argus record again, the same state and covariance.
  const StateRecord record = to_state_record(opm);
  EXPECT_EQ(record.state.position_m, report.post_state.state.position_m);
  EXPECT_EQ(*record.covariance, covariance);
}

}  // namespace
}  // namespace argus::io
