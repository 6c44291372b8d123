// SGP4/SDP4 unit tests: the error-code contract, sidereal time at J2000, consistency of the
// state with the mean elements and with J2 theory, and the properties propagate() promises
// (const, order-independent, decayed states kept). The full reference comparison is
// tests/validation/sgp4_verification_test.cpp.
#include "argus/astro/sgp4.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

namespace {

using argus::astro::Sgp4;
using argus::astro::Sgp4Elements;
using argus::astro::Sgp4Error;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kRevPerDay = 2.0 * kPi / 1440.0;  // rev/day -> rad/min

// Elements typed in from TLEs (degrees, rev/day) to keep this suite free of the TLE parser.
Sgp4Elements elements(double epoch_days, double bstar, double incl_deg, double raan_deg, double ecc,
                      double argp_deg, double ma_deg, double n_revpd) {
  Sgp4Elements e;
  e.epoch_days_since_1950 = epoch_days;
  e.bstar_per_earth_radii = bstar;
  e.inclination_rad = incl_deg * kDeg;
  e.raan_rad = raan_deg * kDeg;
  e.eccentricity = ecc;
  e.arg_perigee_rad = argp_deg * kDeg;
  e.mean_anomaly_rad = ma_deg * kDeg;
  e.mean_motion_radpmin = n_revpd * kRevPerDay;
  return e;
}

// CBERS 2 (28057 of the verification set): near Earth, near circular, sun-synchronous.
Sgp4Elements cbers2() {
  return elements(20635.78615833, 0.35940e-4, 98.4283, 247.6961, 0.0000884, 88.1964, 271.9322,
                  14.35478080);
}
// ITALSAT 2 (24208): geosynchronous, 24 h resonance.
Sgp4Elements italsat2() {
  return elements(20636.04061740, 0.10000e-3, 3.8536, 80.0121, 0.0026640, 311.0977, 48.3000,
                  1.00778054);
}
// MINOTAUR R/B (28872): sub-orbital, decays within an hour.
Sgp4Elements minotaur() {
  return elements(20425.02012661, 0.24476e-3, 96.4736, 157.9986, 0.0303955, 244.0492, 110.6523,
                  16.46015938);
}

Eigen::Vector3d unit_normal(const argus::astro::Sgp4State& s) {
  return s.position_km.cross(s.velocity_kms).normalized();
}

TEST(Sgp4, ErrorCodesKeepTheReferenceNumbers) {
  EXPECT_EQ(static_cast<int>(Sgp4Error::None), 0);
  EXPECT_EQ(static_cast<int>(Sgp4Error::MeanEccentricity), 1);
  EXPECT_EQ(static_cast<int>(Sgp4Error::MeanMotion), 2);
  EXPECT_EQ(static_cast<int>(Sgp4Error::PerturbedEccentricity), 3);
  EXPECT_EQ(static_cast<int>(Sgp4Error::SemiLatusRectum), 4);
  EXPECT_EQ(static_cast<int>(Sgp4Error::SubOrbitalEpoch), 5);
  EXPECT_EQ(static_cast<int>(Sgp4Error::Decayed), 6);
  std::set<std::string> names;
  for (int code = 0; code <= 6; ++code) {
    const auto error = static_cast<Sgp4Error>(code);
    names.insert(std::string(argus::astro::to_string(error)));
    EXPECT_FALSE(argus::astro::describe(error).empty());
  }
  EXPECT_EQ(names.size(), 7u);
}

TEST(Sgp4, SiderealTimeAtJ2000) {
  // GMST at JD 2451545.0 UT1 is 67310.54841 s = 280.46061837504 deg (IAU 1982; Vallado 4th ed.
  // eq. 3-45). The SGP4 epoch count starts at JD 2433281.5.
  const Sgp4 sgp4(elements(2451545.0 - 2433281.5, 0.0, 51.6, 0.0, 0.001, 0.0, 0.0, 15.5));
  EXPECT_NEAR(sgp4.gmst_at_epoch_rad(), 280.46061837504 * kDeg, 1e-12);
}

TEST(Sgp4, BranchSelectionAt225Minutes) {
  EXPECT_FALSE(Sgp4(cbers2()).is_deep_space());
  EXPECT_TRUE(Sgp4(italsat2()).is_deep_space());
  // 6.4 rev/day = 225 min period: the boundary belongs to deep space (Spacetrack Report #3).
  const Sgp4Elements boundary = elements(20000.0, 0.0, 30.0, 0.0, 0.01, 0.0, 0.0, 6.5);
  const Sgp4 just_below(boundary);
  EXPECT_EQ(just_below.is_deep_space(),
            2.0 * kPi / just_below.brouwer_mean_motion_radpmin() >= 225.0);
}

TEST(Sgp4, StateAgreesWithTheMeanElements) {
  const Sgp4 sgp4(cbers2());
  const auto s = sgp4.propagate(0.0);
  ASSERT_TRUE(s.ok());
  // Near-circular: the radius is the mean semi-major axis within the J2 short-period terms
  // (about 10 km); the speed is circular-orbit speed within the same relative amount.
  const double a_km = sgp4.semi_major_axis_er() * argus::astro::sgp4_wgs72::kEarthRadius_km;
  EXPECT_NEAR(s.position_km.norm(), a_km, 15.0);
  EXPECT_NEAR(s.velocity_kms.norm(), std::sqrt(argus::astro::sgp4_wgs72::kMu_km3s2 / a_km), 0.02);
  // The orbit normal gives the inclination within the short-period amplitude (~0.01 deg).
  const double incl_deg = std::acos(unit_normal(s).z()) / kDeg;
  EXPECT_NEAR(incl_deg, 98.4283, 0.05);
  // Position and velocity are nearly perpendicular for e = 1e-4.
  EXPECT_LT(std::fabs(s.position_km.normalized().dot(s.velocity_kms.normalized())), 2e-3);
}

TEST(Sgp4, NodeRegressesAtTheJ2SecularRate) {
  // Over 10 days the ascending node of a sun-synchronous orbit moves east by ~0.9856 deg/day;
  // the first-order J2 rate -1.5 n J2 (Re/p)^2 cos i gives the expected value (STR#3 eq. for
  // Omega-dot, leading term).
  const Sgp4 sgp4(cbers2());
  auto node_deg = [&](double t_min) {
    const Eigen::Vector3d h = unit_normal(sgp4.propagate(t_min));
    return std::atan2(h.x(), -h.y()) / kDeg;
  };
  const double days = 10.0;
  double moved = node_deg(days * 1440.0) - node_deg(0.0);
  if (moved < -180.0) moved += 360.0;
  const double n = sgp4.brouwer_mean_motion_radpmin();
  const double a = sgp4.semi_major_axis_er();
  const double p = a * (1.0 - 0.0000884 * 0.0000884);
  const double rate_deg_per_day =
      -1.5 * n * argus::astro::sgp4_wgs72::kJ2 / (p * p) * std::cos(98.4283 * kDeg) * 1440.0 / kDeg;
  EXPECT_NEAR(moved / days, rate_deg_per_day, 0.01 * std::fabs(rate_deg_per_day));
  EXPECT_NEAR(rate_deg_per_day, 0.9856, 0.01);  // sun-synchronous by design
}

TEST(Sgp4, VelocityIsTheDerivativeOfPosition) {
  for (const Sgp4Elements& e : {cbers2(), italsat2()}) {
    const Sgp4 sgp4(e);
    for (double t : {0.0, 333.0, 1440.0}) {
      const double h_min = 1e-3;
      const auto before = sgp4.propagate(t - h_min);
      const auto after = sgp4.propagate(t + h_min);
      const auto at = sgp4.propagate(t);
      const Eigen::Vector3d numeric_kms =
          (after.position_km - before.position_km) / (2.0 * h_min * 60.0);
      // SGP4's velocity omits the rates of its short-period node and inclination terms
      // (O(J2) of the speed, metres per second): the bound reflects the theory, not rounding.
      EXPECT_LT((numeric_kms - at.velocity_kms).norm(), 2e-3) << "t = " << t;
    }
  }
}

TEST(Sgp4, PropagateIsConstAndOrderIndependent) {
  // The 24 h resonance is integrated from the epoch on every call: no hidden cache, so the
  // result at a time does not depend on what was asked before, and copies agree bit for bit.
  const Sgp4 sgp4(italsat2());
  const auto first = sgp4.propagate(5000.0);
  (void)sgp4.propagate(-3000.0);
  (void)sgp4.propagate(100.0);
  const Sgp4 copy = sgp4;
  const auto again = copy.propagate(5000.0);
  EXPECT_EQ(first.position_km, again.position_km);
  EXPECT_EQ(first.velocity_kms, again.velocity_kms);
  // Radius within perigee..apogee of the mean orbit (plus short-period terms) throughout.
  const double a_km = sgp4.semi_major_axis_er() * argus::astro::sgp4_wgs72::kEarthRadius_km;
  for (double t = -2880.0; t <= 2880.0; t += 480.0) {
    const auto s = sgp4.propagate(t);
    ASSERT_TRUE(s.ok());
    EXPECT_NEAR(s.position_km.norm(), a_km, a_km * 0.0026640 + 20.0) << t;
  }
}

TEST(Sgp4, DecayedObjectReportsCodeSixAndKeepsTheState) {
  const Sgp4 sgp4(minotaur());
  ASSERT_TRUE(sgp4.propagate(0.0).ok());
  // The reference output of this object stops after 50 min (tcppver.out).
  const auto s = sgp4.propagate(55.0);
  EXPECT_EQ(s.error, Sgp4Error::Decayed);
  EXPECT_LT(s.position_km.norm(), argus::astro::sgp4_wgs72::kEarthRadius_km);
  EXPECT_TRUE(s.position_km.allFinite());
}

TEST(Sgp4, HyperbolicOrDegenerateElementsFailWithTheirCode) {
  Sgp4Elements e = cbers2();
  e.eccentricity = 1.2;
  const auto s = Sgp4(e).propagate(0.0);
  EXPECT_EQ(s.error, Sgp4Error::MeanEccentricity);
  EXPECT_FALSE(s.position_km.allFinite());  // NaN, never a plausible-looking state
  e = cbers2();
  e.mean_motion_radpmin = 0.0;
  EXPECT_EQ(Sgp4(e).propagate(10.0).error, Sgp4Error::MeanMotion);
}

// The caller-owned resonance cache must not change a single bit: forward, backward, jumping
// across the epoch and back, and after being used with another object.
TEST(Sgp4, ResonanceCacheGivesBitIdenticalStates) {
  // 24 h resonance (ITALSAT 2) and a 12 h Molniya-like orbit (e = 0.7, half-day resonance).
  const Sgp4 geo(italsat2());
  const Sgp4 molniya(elements(20636.5, 0.0, 63.4, 120.0, 0.7, 270.0, 10.0, 2.00563));
  ASSERT_TRUE(geo.is_deep_space());
  ASSERT_TRUE(molniya.is_deep_space());
  const double times[] = {0.0,   10.0,    719.0,   720.0,  1440.0, 5000.0, 4000.0,  20000.0,
                          -30.0, -1500.0, -1400.0, 7200.5, 725.0,  0.0,    -7200.0, 86400.0};
  argus::astro::Sgp4ResonanceCache cache;
  for (const Sgp4* sgp4 : {&geo, &molniya, &geo}) {  // the cache moves between objects
    for (double t : times) {
      const auto plain = sgp4->propagate(t);
      const auto cached = sgp4->propagate(t, cache);
      ASSERT_TRUE(plain.ok()) << t;
      EXPECT_EQ(plain.error, cached.error) << t;
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(plain.position_km[i], cached.position_km[i]) << "t = " << t << " i = " << i;
        EXPECT_EQ(plain.velocity_kms[i], cached.velocity_kms[i]) << "t = " << t << " i = " << i;
      }
    }
  }
  EXPECT_TRUE(cache.valid);
  EXPECT_EQ(cache.elements.mean_motion_radpmin, geo.elements().mean_motion_radpmin);
  EXPECT_NE(cache.atime_min, 0.0);  // it did advance
}

}  // namespace
