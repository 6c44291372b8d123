// Sun and Moon ephemerides against Meeus's worked examples, and the third-body perturbation.
#include <gtest/gtest.h>

#include <cmath>

#include "argus/astro/constants.hpp"
#include "argus/astro/forces/third_body.hpp"
#include "orbit_test_util.hpp"

namespace argus::astro {
namespace {

constexpr double kDeg = constants::kPi / 180.0;
constexpr double kObliquity = 23.43929111 * kDeg;

struct Ecliptic {
  double longitude_deg;
  double latitude_deg;
  double distance_m;
};

// GCRF (~ J2000 equator) to J2000 ecliptic coordinates, then precessed in longitude to the
// equinox of date by the general precession 1.3972 deg per Julian century (Montenbruck & Gill
// sec. 3.3.2), as Meeus's examples give them.
Ecliptic ecliptic_of_date(const Eigen::Vector3d& r, Epoch epoch) {
  const double c = std::cos(kObliquity);
  const double s = std::sin(kObliquity);
  const Eigen::Vector3d ecl(r.x(), c * r.y() + s * r.z(), -s * r.y() + c * r.z());
  const double t_centuries = epoch.tt_seconds_since_j2000() / (36525.0 * 86400.0);
  double lon = std::atan2(ecl.y(), ecl.x()) / kDeg + 1.3972 * t_centuries;
  lon = std::fmod(lon + 360.0, 360.0);
  return {lon, std::asin(ecl.z() / ecl.norm()) / kDeg, ecl.norm()};
}

TEST(SunEphemeris, MatchesMeeusExample25a) {
  // Meeus, Astronomical Algorithms, 2nd ed., example 25.a: 1992 October 13.0 TD, true
  // geometric longitude 199.90988 deg, R = 0.99766 au. Montenbruck & Gill quote ~1 arcmin.
  const Epoch epoch = Epoch::from_calendar(1992, 10, 13, 0, 0, 0.0, TimeScale::TT);
  const Ecliptic sun = ecliptic_of_date(sun_position_gcrf(epoch), epoch);
  // The two-term series of the equation of centre is off by 1.4 arcmin here.
  EXPECT_NEAR(sun.longitude_deg, 199.90988, 3.0 / 60.0);
  EXPECT_NEAR(sun.latitude_deg, 0.0, 1e-9);
  EXPECT_NEAR(sun.distance_m / constants::kAstronomicalUnit_m, 0.99766, 2e-4);
}

TEST(MoonEphemeris, MatchesMeeusExample47a) {
  // Meeus, example 47.a: 1992 April 12.0 TD, lambda = 133.162655 deg, beta = -3.229126 deg,
  // distance 368409.7 km. Montenbruck & Gill quote a few arcmin and ~500 km for the series.
  const Epoch epoch = Epoch::from_calendar(1992, 4, 12, 0, 0, 0.0, TimeScale::TT);
  const Ecliptic moon = ecliptic_of_date(moon_position_gcrf(epoch), epoch);
  EXPECT_NEAR(moon.longitude_deg, 133.162655, 0.1);
  EXPECT_NEAR(moon.latitude_deg, -3.229126, 0.05);
  EXPECT_NEAR(moon.distance_m, 368409.7e3, 500e3);
}

TEST(ThirdBodyGravity, VanishesAtTheGeocentreAndIsTidalNearIt) {
  for (const auto& body : {make_sun_gravity(), make_moon_gravity()}) {
    const Epoch t = test::kTestEpoch;
    EXPECT_LT(body->acceleration(t, Eigen::Vector3d::Zero(), {}).norm(), 1e-25);
    const Eigen::Vector3d s = body->name() == "sun" ? sun_position_gcrf(t) : moon_position_gcrf(t);
    const double mu = body->name() == "sun" ? constants::kSunMu_m3s2 : constants::kMoonMu_m3s2;
    // Along the body's direction the tidal acceleration is 2 mu r / s^3 (first order in r/s).
    const double r = 7000e3;
    const Eigen::Vector3d a = body->acceleration(t, r * s.normalized(), {});
    const double s_norm = s.norm();
    const double tidal = 2.0 * mu * r / (s_norm * s_norm * s_norm);
    EXPECT_NEAR(a.dot(s.normalized()), tidal, 3.0 * (r / s_norm) * tidal) << body->name();
    EXPECT_LT((a - a.dot(s.normalized()) * s.normalized()).norm(), 1e-6 * tidal);
  }
}

TEST(ThirdBodyGravity, PartialsMatchFiniteDifferences) {
  const Eigen::Vector3d r(30000e3, -20000e3, 5000e3);
  for (const auto& body : {make_sun_gravity(), make_moon_gravity()}) {
    Eigen::Matrix3d da_dr, da_dv;
    body->partials(test::kTestEpoch, r, {}, da_dr, da_dv);
    Eigen::Matrix3d numeric;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[j] = 1000.0;
      numeric.col(j) = (body->acceleration(test::kTestEpoch, r + d, {}) -
                        body->acceleration(test::kTestEpoch, r - d, {})) /
                       2000.0;
    }
    EXPECT_LT((da_dr - numeric).norm(), 1e-6 * numeric.norm()) << body->name();
    EXPECT_EQ(da_dv, Eigen::Matrix3d::Zero());
  }
}

TEST(ThirdBodyGravity, AccelerationAndPartialsTogetherMatchTheSeparateCalls) {
  const Eigen::Vector3d r(6778e3, -200e3, 300e3);
  for (const auto& body : {make_sun_gravity(), make_moon_gravity()}) {
    Eigen::Vector3d a;
    Eigen::Matrix3d da_dr, da_dv;
    body->acceleration_and_partials(test::kTestEpoch, r, {}, a, da_dr, da_dv);
    const Eigen::Vector3d expected = body->acceleration(test::kTestEpoch, r, {});
    Eigen::Matrix3d expected_dr, expected_dv;
    body->partials(test::kTestEpoch, r, {}, expected_dr, expected_dv);
    EXPECT_LT((a - expected).norm(), 1e-12 * expected.norm()) << body->name();
    EXPECT_LT((da_dr - expected_dr).norm(), 1e-14 * expected_dr.norm()) << body->name();
    EXPECT_EQ(da_dv, Eigen::Matrix3d::Zero());
  }
}

}  // namespace
}  // namespace argus::astro
