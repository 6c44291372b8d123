// The TLE-to-TLE test in SGP4 space, on element sets built from known mean elements.
#include "argus/maneuver/tle_jump.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "argus/maneuver/chi_square.hpp"

namespace argus::maneuver {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRevPerDayToRadPerMin = 2.0 * kPi / 1440.0;

astro::Sgp4Elements leo_elements() {
  astro::Sgp4Elements e;
  e.epoch_days_since_1950 = 27450.25;
  e.bstar_per_earth_radii = 2e-5;
  e.eccentricity = 0.0006;
  e.inclination_rad = 51.6 * kPi / 180.0;
  e.raan_rad = 1.2;
  e.arg_perigee_rad = 0.7;
  e.mean_anomaly_rad = 2.1;
  e.mean_motion_radpmin = 15.5 * kRevPerDayToRadPerMin;
  return e;
}

// The same orbit one SGP4 step later: the mean anomaly the set had advanced to, re-epoched.
astro::Sgp4Elements later_set(const astro::Sgp4Elements& e, double days) {
  astro::Sgp4Elements next = e;
  const astro::Sgp4 sgp4(e);
  next.epoch_days_since_1950 += days;
  // Advance the mean anomaly by the mean motion (the secular J2 rates of node and perigee are
  // small enough over `days` for the position test's sigmas at these gaps, ~km/day along-track).
  next.mean_anomaly_rad =
      std::fmod(e.mean_anomaly_rad + sgp4.brouwer_mean_motion_radpmin() * days * 1440.0, 2 * kPi);
  return next;
}

TEST(TleJump, AnElementSetAgainstItselfIsQuiet) {
  const TleJumpDetector detector;
  const TleSample set{astro::Sgp4(leo_elements()), 0.0};
  const auto result = detector.test(set, set);
  EXPECT_FALSE(result.is_jump);
  EXPECT_NEAR(result.position_residual_rtn_m.norm(), 0.0, 1e-6);
  EXPECT_NEAR(result.semi_major_axis_jump_m, 0.0, 1e-6);
  EXPECT_EQ(result.driver, "none");
  // Bonferroni: each of the three statistics at p/3.
  EXPECT_NEAR(result.element_threshold_sigma, std::sqrt(chi_square_quantile_upper(1e-3 / 3.0, 1)),
              1e-12);
  EXPECT_NEAR(result.position_threshold_chi2, chi_square_quantile_upper(1e-3 / 3.0, 3), 1e-12);
}

TEST(TleJump, RaisedSemiMajorAxisIsFlaggedByTheMeanElementTest) {
  const TleJumpDetector detector;
  const auto before = leo_elements();
  auto after = before;
  // +300 m of mean semi-major axis: n changes by -3/2 n da/a.
  const astro::Sgp4 sgp4_before(before);
  const double a_m = sgp4_before.semi_major_axis_er() * astro::sgp4_wgs72::kEarthRadius_km * 1e3;
  after.mean_motion_radpmin *= 1.0 - 1.5 * 300.0 / a_m;
  const auto result = detector.test({sgp4_before, 0.0}, {astro::Sgp4(after), 0.0});
  EXPECT_TRUE(result.is_jump);
  EXPECT_NEAR(result.semi_major_axis_jump_m, 300.0, 3.0);
  EXPECT_NE(result.driver.find("semi-major-axis"), std::string::npos) << result.driver;
  EXPECT_EQ(result.driver.find("inclination"), std::string::npos) << result.driver;
}

TEST(TleJump, InclinationChangeIsFlagged) {
  const TleJumpDetector detector;
  const auto before = leo_elements();
  auto after = before;
  after.inclination_rad += 0.05 * kPi / 180.0;
  const auto result = detector.test({astro::Sgp4(before), 0.0}, {astro::Sgp4(after), 0.0});
  EXPECT_TRUE(result.is_jump);
  EXPECT_NEAR(result.inclination_jump_deg, 0.05, 1e-9);
  EXPECT_NE(result.driver.find("inclination"), std::string::npos) << result.driver;
  // 0.05 deg at 6780 km is ~6 km cross-track at the nodes' quarter: the position test sees it too.
  EXPECT_GT(std::abs(result.position_residual_rtn_m.z()), 1000.0);
}

TEST(TleJump, DragDecayThePreviousSetPredictsIsNotAJump) {
  const TleJumpDetector detector;
  const auto before = leo_elements();
  // ndot/2 = 1e-4 rev/day^2: n grows by 2e-4 rev/day in one day; a decays by (2/3) a dn/n.
  const double half_ndot = 1e-4;
  auto after = later_set(before, 1.0);
  after.mean_motion_radpmin += 2.0 * half_ndot * kRevPerDayToRadPerMin;
  const auto result =
      detector.test({astro::Sgp4(before), half_ndot}, {astro::Sgp4(after), half_ndot});
  // Uncorrected, that is a 2/3 * 6780 km * 2e-4 / 15.5 = 58 m drop; corrected, almost nothing.
  EXPECT_LT(std::abs(result.semi_major_axis_jump_m), 2.0);
  EXPECT_GT(result.gap_days, 0.99);
}

}  // namespace
}  // namespace argus::maneuver
