// Drag: geodetic altitude, the exponential and Harris-Priester atmospheres, the drag term.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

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

// d(ln rho)/dh is continuous at the table's heights: the exponential layers' own slopes differ
// by 2-3 % across 400 km (M&G Table 3.8: ln(2.249/3.274)/20 against ln(1.558/2.249)/20 per km),
// which left a kink a fixed-step multistep integrator cannot step over. (The slopes are secants
// 30 m apart across the node: the interpolant's curvature moves them by a few 1e-4.)
TEST(HarrisPriester, LogDensitySlopeIsContinuousAtTableHeights) {
  const auto atmosphere = make_harris_priester_atmosphere(4);
  const Epoch t = test::kTestEpoch;
  const Eigen::Vector3d sun = sun_position_gcrf(t).normalized();
  const Eigen::Vector3d night = -sun;
  auto log_slope_per_m = [&](double h_lo, double h_hi) {
    return std::log(atmosphere->density_kgm3(t, at_altitude(t, night, h_hi)) /
                    atmosphere->density_kgm3(t, at_altitude(t, night, h_lo))) /
           (h_hi - h_lo);
  };
  for (const double node_m : {300e3, 400e3, 420e3, 800e3}) {
    const double below = log_slope_per_m(node_m - 20.0, node_m - 10.0);
    const double above = log_slope_per_m(node_m + 10.0, node_m + 20.0);
    EXPECT_NEAR(above / below, 1.0, 1e-3) << node_m;
  }
  // ...while across a layer it still changes as the table says.
  const double low = log_slope_per_m(380e3 + 9000.0, 380e3 + 11000.0);
  const double high = log_slope_per_m(420e3 + 9000.0, 420e3 + 11000.0);
  EXPECT_GT(std::abs(low / high - 1.0), 0.02);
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
  // Halfway between nodes M&G's exponential interpolation gives the geometric mean; the C1
  // interpolation of ln rho stays within 0.12 % of it here (drag.cpp, LogDensityProfile).
  EXPECT_NEAR(
      atmosphere->density_kgm3(t, at_altitude(t, -apex, 410e3)) / std::sqrt(2.249e-12 * 1.558e-12),
      1.0, 1.5e-3);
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

// Central differences of the density, 10 m steps: truncation (h/H)^2 / 6 < 2e-8 for H >= 30 km,
// which also bounds how much of the vertical gradient leaks into the horizontal components.
Eigen::Vector3d density_gradient_by_differences(const Atmosphere& atmosphere, Epoch t,
                                                const Eigen::Vector3d& r) {
  Eigen::Vector3d gradient;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[j] = 10.0;
    gradient[j] = (atmosphere.density_kgm3(t, r + d) - atmosphere.density_kgm3(t, r - d)) / 20.0;
  }
  return gradient;
}

// The analytic density gradients (which the drag partials use) against central differences,
// the horizontal part (the diurnal bulge, ~1e-3 of the vertical one) checked on its own.
TEST(Atmosphere, AnalyticDensityGradientsMatchDifferences) {
  const Epoch t = test::after(5000.0);
  const Eigen::Vector3d sun = sun_position_gcrf(t).normalized();
  // Directions from the bulge to the anti-bulge side, and altitudes inside table layers (the
  // profiles' slopes jump at the layer bases, where no gradient is defined).
  const std::vector<Eigen::Vector3d> directions = {
      sun, -sun, Eigen::Vector3d(0.3, -0.8, 0.5).normalized(), sun.cross(Eigen::Vector3d::UnitZ()),
      Eigen::Vector3d(-0.2, 0.1, -0.97).normalized()};
  const std::vector<std::shared_ptr<const Atmosphere>> atmospheres = {
      make_exponential_atmosphere(), make_harris_priester_atmosphere(2),
      make_harris_priester_atmosphere(3), make_harris_priester_atmosphere(4),
      make_harris_priester_atmosphere(6)};
  for (const auto& atmosphere : atmospheres) {
    for (const Eigen::Vector3d& direction : directions) {
      for (const double altitude_m : {215e3, 405e3, 467e3, 612e3}) {
        const Eigen::Vector3d r = at_altitude(t, direction, altitude_m);
        Eigen::Vector3d analytic;
        const double rho = atmosphere->density_and_gradient(t, r, analytic);
        EXPECT_EQ(rho, atmosphere->density_kgm3(t, r));
        const Eigen::Vector3d numeric = density_gradient_by_differences(*atmosphere, t, r);
        EXPECT_LT((analytic - numeric).norm(), 1e-6 * numeric.norm())
            << atmosphere->name() << " at " << altitude_m << " m, " << direction.transpose();
        const Eigen::Vector3d up = r.normalized();
        const Eigen::Vector3d horizontal_analytic = analytic - analytic.dot(up) * up;
        const Eigen::Vector3d horizontal_numeric = numeric - numeric.dot(up) * up;
        EXPECT_LT((horizontal_analytic - horizontal_numeric).norm(),
                  1e-4 * horizontal_numeric.norm() + 1e-7 * numeric.norm())
            << atmosphere->name() << " at " << altitude_m << " m, " << direction.transpose();
      }
    }
  }
  // Above the Harris-Priester table: no density, no gradient.
  Eigen::Vector3d above;
  EXPECT_EQ(make_harris_priester_atmosphere(4)->density_and_gradient(t, at_altitude(t, sun, 1200e3),
                                                                     above),
            0.0);
  EXPECT_EQ(above, Eigen::Vector3d::Zero());
}

// The drag partials (analytic: co-rotation, the quadratic law and the full density gradient)
// against central differences of the acceleration, position and velocity.
TEST(Drag, AnalyticPartialsMatchDifferencesOfTheAcceleration) {
  const Epoch t = test::after(5000.0);
  const Eigen::Vector3d sun = sun_position_gcrf(t).normalized();
  for (const auto& atmosphere :
       {make_exponential_atmosphere(), make_harris_priester_atmosphere(4)}) {
    const auto drag = make_drag(atmosphere, 0.02);
    for (const Eigen::Vector3d& direction :
         {Eigen::Vector3d(sun), Eigen::Vector3d(0.3, -0.8, 0.5).normalized()}) {
      const Eigen::Vector3d r = at_altitude(t, direction, 405e3);
      // A circular-speed velocity across the radius.
      const Eigen::Vector3d v =
          7670.0 * direction.cross(Eigen::Vector3d(0.1, 0.2, 0.97)).normalized();
      Eigen::Vector3d a;
      Eigen::Matrix3d da_dr, da_dv;
      drag->acceleration_and_partials(t, r, v, a, da_dr, da_dv);
      EXPECT_LT((a - drag->acceleration(t, r, v)).norm(), 1e-15 * a.norm());
      Eigen::Matrix3d separate_dr, separate_dv;
      drag->partials(t, r, v, separate_dr, separate_dv);
      EXPECT_EQ(separate_dr, da_dr);
      EXPECT_EQ(separate_dv, da_dv);
      Eigen::Matrix3d numeric_dr, numeric_dv;
      for (int j = 0; j < 3; ++j) {
        Eigen::Vector3d dr = Eigen::Vector3d::Zero();
        dr[j] = 10.0;
        numeric_dr.col(j) =
            (drag->acceleration(t, r + dr, v) - drag->acceleration(t, r - dr, v)) / 20.0;
        Eigen::Vector3d dv = Eigen::Vector3d::Zero();
        dv[j] = 0.01;
        numeric_dv.col(j) =
            (drag->acceleration(t, r, v + dv) - drag->acceleration(t, r, v - dv)) / 0.02;
      }
      EXPECT_LT((da_dr - numeric_dr).norm(), 1e-6 * numeric_dr.norm()) << atmosphere->name() << "\n"
                                                                       << da_dr << "\nvs\n"
                                                                       << numeric_dr;
      EXPECT_LT((da_dv - numeric_dv).norm(), 1e-8 * numeric_dv.norm()) << atmosphere->name();
    }
  }
}

}  // namespace
}  // namespace argus::astro
