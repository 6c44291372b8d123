// Drag: geodetic altitude, the exponential and Harris-Priester atmospheres, the drag term.
#include <gtest/gtest.h>

#include <cmath>

#include "argus/astro/constants.hpp"
#include "argus/astro/forces/drag.hpp"
#include "argus/astro/forces/third_body.hpp"
#include "argus/astro/frames.hpp"
#include "orbit_test_util.hpp"

namespace argus::astro {
namespace {

constexpr double kA = constants::kWgs84Radius_m;
constexpr double kF = constants::kWgs84Flattening;

// Geodetic (latitude, longitude, height) to ECEF (Vallado 4th ed., eq. 3-14).
Eigen::Vector3d from_geodetic(double lat, double lon, double h) {
  const double e2 = kF * (2.0 - kF);
  const double n = kA / std::sqrt(1.0 - e2 * std::sin(lat) * std::sin(lat));
  return {(n + h) * std::cos(lat) * std::cos(lon), (n + h) * std::cos(lat) * std::sin(lon),
          (n * (1.0 - e2) + h) * std::sin(lat)};
}

TEST(GeodeticAltitude, InvertsTheGeodeticToCartesianFormula) {
  for (double lat_deg : {0.0, 10.0, 45.0, 63.4, 89.0, 89.999, -30.0, -90.0}) {
    for (double h : {0.0, 400e3, 35786e3}) {
      const Eigen::Vector3d r = from_geodetic(lat_deg * constants::kPi / 180.0, 1.0, h);
      EXPECT_NEAR(geodetic_altitude_m(r), h, 1e-6) << lat_deg << " " << h;
    }
  }
}

TEST(ExponentialAtmosphere, ReproducesValladoTable8_4) {
  // Base values of Vallado 4th ed., Table 8-4.
  EXPECT_DOUBLE_EQ(exponential_atmosphere_density_kgm3(0.0), 1.225);
  EXPECT_DOUBLE_EQ(exponential_atmosphere_density_kgm3(400e3), 3.725e-12);
  EXPECT_DOUBLE_EQ(exponential_atmosphere_density_kgm3(1000e3), 3.019e-15);
  EXPECT_NEAR(exponential_atmosphere_density_kgm3(458e3), 1.585e-12 * std::exp(-8.0 / 60.828),
              1e-25);
  // The table is continuous to a few per cent at every layer boundary: a check on each row.
  const double bases_km[] = {25,  30,  40,  50,  60,  70,  80,  90,  100, 110, 120, 130, 140, 150,
                             180, 200, 250, 300, 350, 400, 450, 500, 600, 700, 800, 900, 1000};
  for (const double base : bases_km) {
    const double below = exponential_atmosphere_density_kgm3(base * 1e3 - 1e-3);
    const double at = exponential_atmosphere_density_kgm3(base * 1e3);
    EXPECT_NEAR(below / at, 1.0, 0.06) << base << " km";
  }
}

// A GCRF position at geodetic altitude `h` in direction `direction` at epoch t.
Eigen::Vector3d at_altitude(Epoch t, const Eigen::Vector3d& direction, double h) {
  double r = kA + h;
  for (int k = 0; k < 10; ++k) r += h - geodetic_altitude_gcrf_m(t, r * direction);
  return r * direction;
}

TEST(HarrisPriester, ReachesItsMinimumAndMaximumProfiles) {
  const auto atmosphere = make_harris_priester_atmosphere(2);
  const Epoch t = test::kTestEpoch;
  const Eigen::Vector3d sun = sun_position_gcrf(t);
  const double ra = std::atan2(sun.y(), sun.x()) + 30.0 * constants::kPi / 180.0;
  const double dec = std::asin(sun.z() / sun.norm());
  const Eigen::Vector3d apex(std::cos(dec) * std::cos(ra), std::cos(dec) * std::sin(ra),
                             std::sin(dec));
  // Montenbruck & Gill Table 3.8 at 400 km: 2.249 (min) and 7.492 (max) 1e-12 kg/m^3. (The
  // atmosphere's altitude is within 3 m of the geodetic one: 1e-4 relative covers that.)
  EXPECT_NEAR(atmosphere->density_kgm3(t, at_altitude(t, apex, 400e3)) / 7.492e-12, 1.0, 1e-4);
  EXPECT_NEAR(atmosphere->density_kgm3(t, at_altitude(t, -apex, 400e3)) / 2.249e-12, 1.0, 1e-4);
  // Halfway between nodes the exponential interpolation gives the geometric mean.
  EXPECT_NEAR(
      atmosphere->density_kgm3(t, at_altitude(t, -apex, 410e3)) / std::sqrt(2.249e-12 * 1.558e-12),
      1.0, 1e-4);
  EXPECT_EQ(atmosphere->density_kgm3(t, at_altitude(t, apex, 1200e3)), 0.0);
  EXPECT_THROW(make_harris_priester_atmosphere(7), std::invalid_argument);
}

TEST(Drag, OpposesTheVelocityRelativeToTheCorotatingAir) {
  const auto atmosphere = make_exponential_atmosphere();
  const double b = 0.02;  // Cd A / m
  const auto drag = make_drag(atmosphere, b);
  const Epoch t = test::kTestEpoch;
  const Eigen::Vector3d r(6778e3, 0.0, 0.0);
  const Eigen::Vector3d v(0.0, 7668.0, 0.0);
  const Eigen::Vector3d omega(0.0, 0.0, constants::kEarthRotation_radps);
  const Eigen::Vector3d v_rel = v - omega.cross(r);
  const double rho = atmosphere->density_kgm3(t, r);
  const Eigen::Vector3d a = drag->acceleration(t, r, v);
  EXPECT_NEAR(a.norm(), 0.5 * rho * b * v_rel.squaredNorm(), 1e-12 * a.norm());
  EXPECT_NEAR(a.normalized().dot(-v_rel.normalized()), 1.0, 1e-14);
  // At rest in the rotating atmosphere: no drag.
  EXPECT_LT(drag->acceleration(t, r, omega.cross(r)).norm(), 1e-20);
  EXPECT_THROW(make_drag(atmosphere, -1.0), std::invalid_argument);
  // Numerical partials: da/dv for a quadratic law, -1/2 rho B (|v| I + v v^T/|v|).
  Eigen::Matrix3d da_dr, da_dv;
  drag->partials(t, r, v, da_dr, da_dv);
  const double speed = v_rel.norm();
  const Eigen::Matrix3d expected_dv =
      -0.5 * rho * b * (speed * Eigen::Matrix3d::Identity() + v_rel * v_rel.transpose() / speed);
  EXPECT_LT((da_dv - expected_dv).norm(), 1e-6 * expected_dv.norm());
  // da/dr (co-rotation and the radial density gradient) against central differences.
  Eigen::Matrix3d numeric_dr;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[j] = 10.0;
    numeric_dr.col(j) = (drag->acceleration(t, r + d, v) - drag->acceleration(t, r - d, v)) / 20.0;
  }
  EXPECT_LT((da_dr - numeric_dr).norm(), 1e-3 * numeric_dr.norm()) << da_dr << "\nvs\n"
                                                                   << numeric_dr;
}

}  // namespace
}  // namespace argus::astro
