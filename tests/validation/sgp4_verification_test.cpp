// SGP4/SDP4 against the reference implementation's output on its verification set:
// Vallado, Crawford, Hujsak & Kelso, "Revisiting Spacetrack Report #3", AIAA 2006-6753.
// tests/data/SGP4-VER.TLE holds the 33 element sets (each line 2 followed by the start, stop and
// step times in minutes); tests/data/tcppver.out is the reference C++ code's output (WGS-72,
// improved mode): per set a "NNNNN xx" header, then rows of tsince [min], r [km], v [km/s] in TEME.
// Every row of every set must agree within 1 mm and 1 mm/s, and the sets whose output stops early
// must end with the reference's error code at the next time step.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "argus/astro/sgp4.hpp"
#include "argus/io/tle.hpp"

namespace {

using argus::astro::Sgp4;
using argus::astro::Sgp4Error;

struct VerificationCase {
  argus::io::Tle tle;
  double start_min, stop_min, step_min;
};

struct ExpectedRow {
  double tsince_min;
  double r_km[3];
  double v_kms[3];
};

struct ExpectedBlock {
  std::uint32_t catalog_number;
  std::vector<ExpectedRow> rows;
};

std::vector<VerificationCase> read_cases() {
  std::ifstream in(std::string(ARGUS_TEST_DATA_DIR) + "/SGP4-VER.TLE");
  EXPECT_TRUE(in) << "tests/data/SGP4-VER.TLE missing";
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::vector<VerificationCase> cases;
  // Several sets have deliberately wrong checksums (33333..33335, and 25954, 29141 as printed):
  // the verification is about the propagator, so checksums are not enforced here.
  argus::io::TleParseOptions options;
  options.verify_checksum = false;
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
    if (lines[i].rfind("1 ", 0) != 0) continue;
    const std::string& l1 = lines[i];
    const std::string& l2 = lines[i + 1];
    VerificationCase c{argus::io::parse_tle(l1.substr(0, 69), l2.substr(0, 69), options, i + 1),
                       0.0, 0.0, 0.0};
    std::istringstream times(l2.substr(69));
    times >> c.start_min >> c.stop_min >> c.step_min;
    EXPECT_TRUE(times) << "no start/stop/step after line " << i + 2;
    cases.push_back(c);
    ++i;
  }
  return cases;
}

std::vector<ExpectedBlock> read_expected() {
  std::ifstream in(std::string(ARGUS_TEST_DATA_DIR) + "/tcppver.out");
  EXPECT_TRUE(in) << "tests/data/tcppver.out missing";
  std::vector<ExpectedBlock> blocks;
  for (std::string line; std::getline(in, line);) {
    if (line.find("xx") != std::string::npos) {
      blocks.push_back({static_cast<std::uint32_t>(std::stoul(line)), {}});
      continue;
    }
    std::istringstream fields(line);
    ExpectedRow row{};
    fields >> row.tsince_min >> row.r_km[0] >> row.r_km[1] >> row.r_km[2] >> row.v_kms[0] >>
        row.v_kms[1] >> row.v_kms[2];
    if (!fields || blocks.empty()) continue;
    blocks.back().rows.push_back(row);
  }
  return blocks;
}

// The times the reference driver (testcpp.cpp of AIAA 2006-6753) evaluates after t = 0: from the
// start (or one step after it when it is 0) by the step, the last one clamped to the stop time.
std::vector<double> reference_times(const VerificationCase& c) {
  std::vector<double> times;
  double t = c.start_min;
  if (std::fabs(t) > 1e-8) t -= c.step_min;
  while (t < c.stop_min) {
    t += c.step_min;
    if (t > c.stop_min) t = c.stop_min;
    times.push_back(t);
  }
  return times;
}

// Which sets end in an error, and with which code: the reference implementation's results on this
// set (the error list the python-sgp4 port checks in its tcppver test, in file order
// [1, 1, 6, 6, 4, 3, 6]). Key: catalog number and its occurrence in the file (20413 is there
// twice). The output file itself shows that exactly these sets stop before their stop time.
const std::map<std::pair<std::uint32_t, int>, Sgp4Error> kExpectedErrors = {
    {{22312, 1}, Sgp4Error::MeanEccentricity},       // decays: e leaves [-0.001, 1)
    {{28350, 1}, Sgp4Error::MeanEccentricity},       // near Earth, perigee 127 km
    {{28872, 1}, Sgp4Error::Decayed},                // sub-orbital, "lost in 50 minutes"
    {{29141, 1}, Sgp4Error::Decayed},                // "lost in under 420 min"
    {{33333, 1}, Sgp4Error::SemiLatusRectum},        // "check error code 4"
    {{33334, 1}, Sgp4Error::PerturbedEccentricity},  // at t = 0
    {{20413, 2}, Sgp4Error::Decayed},                // 1844345 min after epoch
};

constexpr double kPositionToleranceKm = 1e-6;   // 1 mm
constexpr double kVelocityToleranceKms = 1e-6;  // 1 mm/s

TEST(Sgp4Verification, WholeSetMatchesReferenceOutput) {
  const auto cases = read_cases();
  const auto blocks = read_expected();
  ASSERT_EQ(cases.size(), 33u);
  ASSERT_EQ(blocks.size(), cases.size());

  std::map<std::uint32_t, int> occurrences;
  std::size_t rows_compared = 0;
  std::size_t errors_checked = 0;
  double worst_position_km = 0.0;
  double worst_velocity_kms = 0.0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const VerificationCase& c = cases[i];
    const ExpectedBlock& block = blocks[i];
    ASSERT_EQ(c.tle.catalog_number, block.catalog_number) << "set " << i;
    ASSERT_FALSE(block.rows.empty());
    const int occurrence = ++occurrences[c.tle.catalog_number];
    const auto expected_error = kExpectedErrors.find({c.tle.catalog_number, occurrence});
    SCOPED_TRACE("catalog " + std::to_string(c.tle.catalog_number));

    const Sgp4 sgp4(argus::io::to_sgp4_elements(c.tle));
    const auto at_epoch = sgp4.propagate(0.0);
    if (!at_epoch.ok()) {
      // The reference fails at t = 0 and prints the previous set's values: only the code counts.
      ASSERT_NE(expected_error, kExpectedErrors.end());
      EXPECT_EQ(at_epoch.error, expected_error->second);
      EXPECT_EQ(block.rows.size(), 1u);
      ++errors_checked;
      continue;
    }

    std::vector<double> times = reference_times(c);
    times.insert(times.begin(), 0.0);
    ASSERT_LE(block.rows.size(), times.size());
    for (std::size_t k = 0; k < block.rows.size(); ++k) {
      const ExpectedRow& row = block.rows[k];
      ASSERT_NEAR(row.tsince_min, times[k], 1e-6) << "row " << k;
      const auto state = sgp4.propagate(row.tsince_min);
      ASSERT_TRUE(state.ok()) << "t = " << row.tsince_min << ": " << to_string(state.error);
      for (int axis = 0; axis < 3; ++axis) {
        const double dr = std::fabs(state.position_km[axis] - row.r_km[axis]);
        const double dv = std::fabs(state.velocity_kms[axis] - row.v_kms[axis]);
        worst_position_km = std::max(worst_position_km, dr);
        worst_velocity_kms = std::max(worst_velocity_kms, dv);
        EXPECT_LE(dr, kPositionToleranceKm) << "t = " << row.tsince_min << " axis " << axis;
        EXPECT_LE(dv, kVelocityToleranceKms) << "t = " << row.tsince_min << " axis " << axis;
      }
      ++rows_compared;
    }

    if (block.rows.size() < times.size()) {
      // The output stops early: the next time must fail with the reference's code.
      ASSERT_NE(expected_error, kExpectedErrors.end()) << "output ends early without an error";
      const double next = times[block.rows.size()];
      const auto failed = sgp4.propagate(next);
      EXPECT_EQ(failed.error, expected_error->second)
          << "t = " << next << ": got " << to_string(failed.error);
      ++errors_checked;
    } else {
      EXPECT_EQ(expected_error, kExpectedErrors.end()) << "expected an error, output is complete";
    }
  }
  EXPECT_EQ(errors_checked, kExpectedErrors.size());
  EXPECT_GT(rows_compared, 600u);
  RecordProperty("rows_compared", static_cast<int>(rows_compared));
  std::printf("SGP4 verification: %zu rows, worst |dr| = %.3g mm, worst |dv| = %.3g mm/s\n",
              rows_compared, worst_position_km * 1e6, worst_velocity_kms * 1e6);
}

}  // namespace
