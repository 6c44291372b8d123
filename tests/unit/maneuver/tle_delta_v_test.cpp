// tle_delta_v against the exact two-body effect of a burn: a tangential impulse on a circular
// orbit changes a by the vis-viva amount, a normal impulse at a node tilts the plane by
// atan(dv/v); the Gauss estimate must return the impulse to first order in dv/v. And
// tle_tangential_pair against exact two-body impulses on a frozen near-circular orbit like
// Jason-2's (a 7 714 km, e 8e-4, argument of perigee 270 deg, i 66 deg).
#include "argus/maneuver/tle_delta_v.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "argus/astro/elements.hpp"
#include "argus/astro/sgp4.hpp"

namespace argus::maneuver {
namespace {

constexpr double kMu_m3s2 = astro::sgp4_wgs72::kMu_km3s2 * 1e9;

// Vis-viva: the semi-major axis after a tangential impulse dv on a circular orbit of radius r.
double semi_major_axis_after_tangential(double r_m, double dv_mps) {
  const double v = std::sqrt(kMu_m3s2 / r_m) + dv_mps;
  return 1.0 / (2.0 / r_m - v * v / kMu_m3s2);
}

TEST(TleDeltaV, TangentialBurnIsRecoveredFromTheSemiMajorAxisJump) {
  const double r_m = 7095e3;  // CryoSat-2's ~717 km
  for (const double dv : {0.02, 0.055, -0.3, 1.0, 5.0}) {
    const double da_m = semi_major_axis_after_tangential(r_m, dv) - r_m;
    const TleDeltaV est = tle_delta_v(r_m, da_m, 0.0);
    // First order in dv/v: vis-viva gives da/a = 2 dv/v + 5 (dv/v)^2 + ..., so the estimate is
    // dv + 2.5 dv^2/v (0.17 % high at 5 m/s).
    EXPECT_NEAR(est.tangential_mps, dv, 3.0 * dv * dv / 7400.0 + 1e-12) << dv;
    EXPECT_EQ(est.normal_mps, 0.0);
    EXPECT_NEAR(est.dv_mps(), std::abs(dv), 3.0 * dv * dv / 7400.0 + 1e-12);
  }
  // The operator's 0.055 m/s CryoSat-2 burn of 2020-07-16 (IDS cs2man.txt) raised a by ~104 m.
  const double da_m = semi_major_axis_after_tangential(r_m, 0.055) - r_m;
  EXPECT_NEAR(da_m, 104.0, 1.5);
}

TEST(TleDeltaV, NormalBurnAtANodeIsRecoveredFromTheInclinationJump) {
  const double r_m = 7165e3;
  const double v = std::sqrt(kMu_m3s2 / r_m);
  for (const double dv : {0.1, -0.5, 2.0}) {
    const double di_deg = std::atan2(dv, v) * 180.0 / std::numbers::pi;  // exact tilt at a node
    const TleDeltaV est = tle_delta_v(r_m, 0.0, di_deg);
    EXPECT_NEAR(est.normal_mps, dv, 1e-9 * std::abs(dv) + std::abs(dv) * dv * dv / (v * v));
    EXPECT_EQ(est.tangential_mps, 0.0);
  }
}

// The elements after a tangential (RTN T) impulse at argument of latitude u on the orbit `k`.
astro::KeplerianElements after_tangential_impulse(astro::KeplerianElements k, double u_rad,
                                                  double dv_mps) {
  k.true_anomaly_rad = u_rad - k.arg_periapsis_rad;
  astro::Vector6d s = astro::cartesian_from_keplerian(k, kMu_m3s2);
  const Eigen::Vector3d r = s.head<3>();
  const Eigen::Vector3d h = r.cross(Eigen::Vector3d(s.tail<3>()));
  s.tail<3>() += dv_mps * h.normalized().cross(r.normalized());
  return astro::keplerian_from_cartesian(s, kMu_m3s2);
}

Eigen::Vector2d eccentricity_vector(const astro::KeplerianElements& k) {
  return k.eccentricity *
         Eigen::Vector2d(std::cos(k.arg_periapsis_rad), std::sin(k.arg_periapsis_rad));
}

astro::KeplerianElements jason2_like() {
  astro::KeplerianElements k;
  k.semi_major_axis_m = 7714e3;
  k.eccentricity = 8e-4;
  k.inclination_rad = 66.04 * std::numbers::pi / 180.0;
  k.raan_rad = 1.0;
  k.arg_periapsis_rad = 1.5 * std::numbers::pi;
  return k;
}

// Two burns, the second `revolutions_after` revolutions of argument of latitude after the first.
std::optional<TleTangentialPair> pair_from_two_burns(double u1_rad, double dv1_mps, double dv2_mps,
                                                     double revolutions_after) {
  const astro::KeplerianElements before = jason2_like();
  const astro::KeplerianElements middle = after_tangential_impulse(before, u1_rad, dv1_mps);
  const astro::KeplerianElements after = after_tangential_impulse(
      middle, u1_rad + 2.0 * std::numbers::pi * revolutions_after, dv2_mps);
  return tle_tangential_pair(before.semi_major_axis_m,
                             after.semi_major_axis_m - before.semi_major_axis_m,
                             eccentricity_vector(after) - eccentricity_vector(before));
}

TEST(TleTangentialPair, BurnsHalfARevolutionApartAreRecovered) {
  struct Case {
    double u1_deg, dv1_mps, dv2_mps;
  };
  // Jason-2's 2016-10-02 record: -2.3344 and -2.3341 m/s along-track, 1.5 revolutions apart.
  for (const Case c : {Case{30.0, -2.3344, -2.3341}, Case{200.0, 2.3, 2.3}, Case{75.0, 1.0, 0.6},
                       Case{-120.0, -2.0, -1.2}, Case{10.0, 0.4, 0.25}}) {
    const double u1 = c.u1_deg * std::numbers::pi / 180.0;
    const auto pair = pair_from_two_burns(u1, c.dv1_mps, c.dv2_mps, 1.5);
    ASSERT_TRUE(pair.has_value()) << c.dv1_mps << " and " << c.dv2_mps;
    // First order in dv/v and in e: the recovered burns within 1 % of their sum (+- 1 mm/s).
    const double tolerance = 0.01 * std::abs(c.dv1_mps + c.dv2_mps) + 1e-3;
    // `first` is the burn at the direction of de: the algebraically larger one.
    const bool first_is_first = c.dv1_mps >= c.dv2_mps;
    EXPECT_NEAR(pair->first_mps, first_is_first ? c.dv1_mps : c.dv2_mps, tolerance);
    EXPECT_NEAR(pair->second_mps, first_is_first ? c.dv2_mps : c.dv1_mps, tolerance);
    EXPECT_NEAR(pair->first_mps + pair->second_mps, c.dv1_mps + c.dv2_mps, tolerance);
    if (std::abs(c.dv1_mps - c.dv2_mps) > 0.1) {
      // Its argument of latitude (the other burn's is half a revolution away).
      const double expected = first_is_first ? u1 : u1 + std::numbers::pi;
      EXPECT_NEAR(
          std::remainder(pair->first_argument_of_latitude_rad - expected, 2.0 * std::numbers::pi),
          0.0, 0.03)
          << c.u1_deg;
    }
  }
}

TEST(TleTangentialPair, WhatOneBurnExplainsIsNotSplit) {
  // One burn; a pair a whole revolution apart (the same argument of latitude: CryoSat-2's
  // 2020-07 records, 1.0 revolution apart); a pair whose smaller burn is under a quarter of the
  // sum; a pair below the element sets' noise (0.02 m/s each: |da| / a 1e-5).
  EXPECT_FALSE(pair_from_two_burns(0.7, 1.0, 0.0, 0.5).has_value());
  EXPECT_FALSE(pair_from_two_burns(0.7, 0.0337, 0.0337, 1.0).has_value());
  EXPECT_FALSE(pair_from_two_burns(0.7, 2.0, 2.1, 1.0).has_value());
  EXPECT_FALSE(pair_from_two_burns(0.7, 1.0, 0.2, 0.5).has_value());
  EXPECT_FALSE(pair_from_two_burns(0.7, 0.02, 0.02, 0.5).has_value());
  // Opposite burns (|de| larger than one burn's) are not split either (tle_delta_v.hpp).
  EXPECT_FALSE(pair_from_two_burns(0.7, 1.0, -0.6, 0.5).has_value());
}

}  // namespace
}  // namespace argus::maneuver
