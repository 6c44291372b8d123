// Orbital elements, anomalies and Kepler's equation.
#include "argus/astro/elements.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

namespace argus::astro {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// Vallado's Earth gravitational parameter in his examples [km^3/s^2], here in m^3/s^2.
constexpr double kValladoMu_m3s2 = 398600.4418e9;

Vector6d state_km(double x, double y, double z, double vx, double vy, double vz) {
  Vector6d s;
  s << x * 1e3, y * 1e3, z * 1e3, vx * 1e3, vy * 1e3, vz * 1e3;
  return s;
}

double angle_difference(double a, double b) {
  return std::abs(std::remainder(a - b, 2 * kPi));
}

TEST(Elements, ValladoExample2_5StateToElements) {
  // Vallado 4th ed., Example 2-5 (RV2COE): r = (6524.834, 6862.875, 6448.296) km,
  // v = (4.901327, 5.533756, -1.976341) km/s -> p = 11067.790 km, a = 36127.343 km,
  // e = 0.832853, i = 87.870 deg, Omega = 227.898 deg, omega = 53.38 deg, nu = 92.335 deg.
  // His printed elements come from unrounded vectors: from the printed (1 mm, 1 mm/s) state they
  // reproduce to ~1e-6 relative (p 11067.798 km, a 36127.338 km, i 87.8691 deg), which is the
  // tolerance here.
  const KeplerianElements k = keplerian_from_cartesian(
      state_km(6524.834, 6862.875, 6448.296, 4.901327, 5.533756, -1.976341), kValladoMu_m3s2);
  const double p_km = k.semi_major_axis_m * (1 - k.eccentricity * k.eccentricity) / 1e3;
  EXPECT_NEAR(p_km, 11067.790, 0.01);
  EXPECT_NEAR(k.semi_major_axis_m / 1e3, 36127.343, 0.01);
  EXPECT_NEAR(k.eccentricity, 0.832853, 1e-6);
  EXPECT_NEAR(k.inclination_rad / kDeg, 87.870, 0.001);
  EXPECT_NEAR(k.raan_rad / kDeg, 227.898, 0.001);
  EXPECT_NEAR(k.arg_periapsis_rad / kDeg, 53.38, 0.005);
  EXPECT_NEAR(k.true_anomaly_rad / kDeg, 92.335, 0.001);
}

TEST(Elements, ValladoExample2_6ElementsToState) {
  // Vallado 4th ed., Example 2-6 (COE2RV): p = 11067.790 km, e = 0.83285, i = 87.87 deg,
  // Omega = 227.89 deg, omega = 53.38 deg, nu = 92.335 deg -> r = (6525.344, 6861.535,
  // 6449.125) km, v = (4.902276, 5.533124, -1.975709) km/s. The book's printed state is
  // ~25 m / 1 mm/s from what its own rounded inputs give (others note the same), so the check
  // is at that level; the round trip below is exact.
  KeplerianElements k;
  k.eccentricity = 0.83285;
  k.semi_major_axis_m = 11067.790e3 / (1 - k.eccentricity * k.eccentricity);
  k.inclination_rad = 87.87 * kDeg;
  k.raan_rad = 227.89 * kDeg;
  k.arg_periapsis_rad = 53.38 * kDeg;
  k.true_anomaly_rad = 92.335 * kDeg;
  const Vector6d rv = cartesian_from_keplerian(k, kValladoMu_m3s2);
  const Vector6d printed = state_km(6525.344, 6861.535, 6449.125, 4.902276, 5.533124, -1.975709);
  EXPECT_LT((rv.head<3>() - printed.head<3>()).norm(), 30.0);
  EXPECT_LT((rv.tail<3>() - printed.tail<3>()).norm(), 1.5);
  const Vector6d again =
      cartesian_from_keplerian(keplerian_from_cartesian(rv, kValladoMu_m3s2), kValladoMu_m3s2);
  EXPECT_LT((again.head<3>() - rv.head<3>()).norm(), 1e-6);
  EXPECT_LT((again.tail<3>() - rv.tail<3>()).norm(), 1e-9);
}

TEST(Kepler, ValladoExample2_1Elliptic) {
  // Vallado 4th ed., Example 2-1: M = 235.4 deg, e = 0.4 -> E = 220.512074767522 deg.
  const double ecc_anomaly = eccentric_from_mean_anomaly(235.4 * kDeg, 0.4);
  EXPECT_NEAR(ecc_anomaly / kDeg, 220.512074767522, 1e-10);
  EXPECT_NEAR(mean_from_eccentric_anomaly(ecc_anomaly, 0.4), 235.4 * kDeg, 1e-14);
  // The revolution is kept.
  EXPECT_NEAR(eccentric_from_mean_anomaly(235.4 * kDeg + 4 * kPi, 0.4) / kDeg,
              220.512074767522 + 720.0, 1e-9);
}

TEST(Kepler, EllipticResidualsForEveryEccentricity) {
  for (double e : {0.0, 1e-9, 0.1, 0.5, 0.9, 0.99, 0.999999}) {
    for (double m = -7.0; m <= 7.0; m += 0.05) {
      const double ecc_anomaly = eccentric_from_mean_anomaly(m, e);
      EXPECT_NEAR(ecc_anomaly - e * std::sin(ecc_anomaly), m, 2e-15 * std::max(1.0, std::abs(m)))
          << "e = " << e << ", M = " << m;
      const double nu = true_from_mean_anomaly(m, e);
      EXPECT_NEAR(mean_from_true_anomaly(nu, e), m, 1e-9) << "e = " << e << ", M = " << m;
    }
  }
  EXPECT_THROW(eccentric_from_mean_anomaly(1.0, 1.0), ElementsError);
  EXPECT_THROW(eccentric_from_mean_anomaly(1.0, -0.1), ElementsError);
}

TEST(Kepler, HyperbolicAndParabolicResiduals) {
  for (double e : {1.0 + 1e-9, 1.0001, 1.5, 2.4, 10.0}) {
    for (double m : {1e-9, 1e-3, 0.3, 4.108, 50.0, 1e4, -2.0}) {
      const double h = hyperbolic_from_mean_anomaly(m, e);
      EXPECT_NEAR(e * std::sinh(h) - h, m, 1e-13 * std::max(1.0, std::abs(m)))
          << "e = " << e << ", M = " << m;
    }
  }
  for (double m : {0.0, 1e-12, 1e-4, 0.5, 3.0, 1e3, 1e8, -7.0}) {
    const double b = parabolic_from_mean_anomaly(m);
    EXPECT_NEAR(b + b * b * b / 3.0, m, 1e-14 * std::max(1.0, std::abs(m))) << "M = " << m;
  }
  // Anomaly round trips on open orbits.
  for (double nu : {-2.0, -0.5, 0.0, 0.7, 1.9}) {
    EXPECT_NEAR(true_from_hyperbolic_anomaly(hyperbolic_from_true_anomaly(nu, 2.4), 2.4), nu,
                1e-14);
    EXPECT_NEAR(true_from_mean_anomaly(mean_from_true_anomaly(nu, 1.0), 1.0), nu, 1e-14);
    EXPECT_NEAR(true_from_mean_anomaly(mean_from_true_anomaly(nu, 1.7), 1.7), nu, 1e-12);
  }
  EXPECT_THROW(hyperbolic_from_true_anomaly(2.5, 1.5), ElementsError);  // past the asymptote
  EXPECT_THROW(parabolic_from_true_anomaly(kPi), ElementsError);
}

// Time of flight from periapsis by quadrature of dt = r^2 / h dnu (Simpson), an independent
// check of every Kepler equation: t = M / n, with n = sqrt(mu / |a|^3) for ellipses and
// hyperbolas and n_p = 2 sqrt(mu / p^3) for the parabola (Vallado 4th ed., sect. 2.2).
double time_of_flight_by_quadrature(double p, double e, double nu, double mu) {
  const int intervals = 4000;
  const double h = std::sqrt(mu * p);
  const auto dt_dnu = [&](double x) {
    const double r = p / (1.0 + e * std::cos(x));
    return r * r / h;
  };
  double sum = dt_dnu(0.0) + dt_dnu(nu);
  const double step = nu / intervals;
  for (int i = 1; i < intervals; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * dt_dnu(i * step);
  return sum * step / 3.0;
}

TEST(Kepler, MeanAnomaliesAreTimesOfFlight) {
  const double mu = constants::kEarthMu_m3s2;
  const double p = 12000e3;
  const double nu = 1.8;
  for (double e : {0.0, 0.3, 0.95, 1.0, 1.2, 3.0}) {
    const double t = time_of_flight_by_quadrature(p, e, nu, mu);
    double mean_motion = 0.0;
    if (e == 1.0) {
      mean_motion = 2.0 * std::sqrt(mu / (p * p * p));
    } else {
      mean_motion = mean_motion_radps(p / (1.0 - e * e), mu);
    }
    EXPECT_NEAR(mean_from_true_anomaly(nu, e) / mean_motion, t, 1e-6 * t) << "e = " << e;
  }
}

// A set of orbits that covers the special cases.
std::vector<KeplerianElements> test_orbits() {
  std::vector<KeplerianElements> orbits;
  const double a_values[] = {6778e3, 26560e3, 42164e3};
  const double e_values[] = {0.0, 1e-7, 0.01, 0.7};
  const double i_values[] = {0.0, 1e-8, 51.6 * kDeg, 98.7 * kDeg, 179.0 * kDeg};
  int n = 0;
  for (double a : a_values) {
    for (double e : e_values) {
      for (double i : i_values) {
        KeplerianElements k;
        k.semi_major_axis_m = a;
        k.eccentricity = e;
        k.inclination_rad = i;
        k.raan_rad = std::fmod(0.7 + 1.3 * n, 2 * kPi);
        k.arg_periapsis_rad = std::fmod(2.1 + 0.9 * n, 2 * kPi);
        k.true_anomaly_rad = std::fmod(0.3 + 2.3 * n, 2 * kPi);
        orbits.push_back(k);
        ++n;
      }
    }
  }
  return orbits;
}

TEST(Elements, CartesianRoundTripsThroughKeplerianIncludingSingularCases) {
  for (const KeplerianElements& k : test_orbits()) {
    const Vector6d rv = cartesian_from_keplerian(k);
    const KeplerianElements back = keplerian_from_cartesian(rv);
    const Vector6d again = cartesian_from_keplerian(back);
    EXPECT_LT((again.head<3>() - rv.head<3>()).norm(), 1e-6)
        << "a " << k.semi_major_axis_m << " e " << k.eccentricity << " i " << k.inclination_rad;
    EXPECT_LT((again.tail<3>() - rv.tail<3>()).norm(), 1e-9);
    EXPECT_NEAR(back.semi_major_axis_m, k.semi_major_axis_m, 1e-6 * k.semi_major_axis_m);
    EXPECT_NEAR(back.eccentricity, k.eccentricity, 1e-10);
    EXPECT_NEAR(back.inclination_rad, k.inclination_rad, 1e-10);
    // Where all angles are defined they come back too.
    if (k.eccentricity > 1e-3 && std::sin(k.inclination_rad) > 1e-3) {
      EXPECT_LT(angle_difference(back.raan_rad, k.raan_rad), 1e-10);
      EXPECT_LT(angle_difference(back.arg_periapsis_rad, k.arg_periapsis_rad), 1e-8);
      EXPECT_LT(angle_difference(back.true_anomaly_rad, k.true_anomaly_rad), 1e-8);
    }
  }
}

TEST(Elements, SingularCasesFollowTheConventions) {
  // Circular equatorial: the whole position is the true longitude.
  const double r = 7000e3;
  const double v = std::sqrt(constants::kEarthMu_m3s2 / r);
  const double longitude = 2.0;
  Vector6d rv;
  rv << r * std::cos(longitude), r * std::sin(longitude), 0.0, -v * std::sin(longitude),
      v * std::cos(longitude), 0.0;
  const KeplerianElements k = keplerian_from_cartesian(rv);
  EXPECT_NEAR(k.eccentricity, 0.0, 1e-12);
  EXPECT_EQ(k.raan_rad, 0.0);
  EXPECT_EQ(k.arg_periapsis_rad, 0.0);
  EXPECT_NEAR(k.true_anomaly_rad, longitude, 1e-12);
  const EquinoctialElements q = equinoctial_from_cartesian(rv);
  EXPECT_NEAR(q.mean_longitude_rad, longitude, 1e-12);
  EXPECT_NEAR(std::hypot(q.ex, q.ey), 0.0, 1e-12);
  EXPECT_EQ(q.hx, 0.0);
}

TEST(Elements, EquinoctialRoundTripsAndAgreesWithKeplerian) {
  for (const KeplerianElements& k : test_orbits()) {
    if (k.inclination_rad > 170 * kDeg) continue;  // the equinoctial singularity
    const Vector6d rv = cartesian_from_keplerian(k);
    const EquinoctialElements q = equinoctial_from_cartesian(rv);
    const Vector6d again = cartesian_from_equinoctial(q);
    EXPECT_LT((again.head<3>() - rv.head<3>()).norm(), 1e-6);
    EXPECT_LT((again.tail<3>() - rv.tail<3>()).norm(), 1e-9);
    // The Keplerian route gives the same equinoctial elements.
    const EquinoctialElements via_keplerian = equinoctial_from_keplerian(k);
    EXPECT_NEAR(q.semi_major_axis_m, via_keplerian.semi_major_axis_m, 1e-6 * k.semi_major_axis_m);
    EXPECT_NEAR(q.ex, via_keplerian.ex, 1e-10);
    EXPECT_NEAR(q.ey, via_keplerian.ey, 1e-10);
    EXPECT_NEAR(q.hx, via_keplerian.hx, 1e-10);
    EXPECT_NEAR(q.hy, via_keplerian.hy, 1e-10);
    EXPECT_LT(angle_difference(q.mean_longitude_rad, via_keplerian.mean_longitude_rad), 1e-9);
    const Vector6d via_back = cartesian_from_keplerian(keplerian_from_equinoctial(q));
    EXPECT_LT((via_back.head<3>() - rv.head<3>()).norm(), 1e-6);
  }
}

TEST(Elements, EquinoctialElementsAreSmoothThroughZeroEccentricityAndInclination) {
  // Nearby states have nearby equinoctial elements even where Keplerian angles jump.
  KeplerianElements k;
  k.semi_major_axis_m = 7000e3;
  k.eccentricity = 1e-9;
  k.inclination_rad = 1e-9;
  k.raan_rad = 1.0;
  k.arg_periapsis_rad = 2.0;
  k.true_anomaly_rad = 0.5;
  const Vector6d rv = cartesian_from_keplerian(k);
  Vector6d nudged = rv;
  nudged[4] += 1e-4;  // 0.1 mm/s
  const EquinoctialElements q0 = equinoctial_from_cartesian(rv);
  const EquinoctialElements q1 = equinoctial_from_cartesian(nudged);
  EXPECT_LT(std::abs(q1.ex - q0.ex) + std::abs(q1.ey - q0.ey), 1e-7);
  EXPECT_LT(std::abs(q1.hx - q0.hx) + std::abs(q1.hy - q0.hy), 1e-7);
  EXPECT_LT(angle_difference(q1.mean_longitude_rad, q0.mean_longitude_rad), 1e-7);
}

TEST(Elements, HyperbolicStatesRoundTrip) {
  KeplerianElements k;
  k.semi_major_axis_m = -20000e3;
  k.eccentricity = 1.4;
  k.inclination_rad = 0.6;
  k.raan_rad = 4.0;
  k.arg_periapsis_rad = 1.0;
  k.true_anomaly_rad = 5.8;  // -0.48 rad, before periapsis
  const Vector6d rv = cartesian_from_keplerian(k);
  const KeplerianElements back = keplerian_from_cartesian(rv);
  EXPECT_NEAR(back.semi_major_axis_m, k.semi_major_axis_m, 1e-6);
  EXPECT_NEAR(back.eccentricity, 1.4, 1e-12);
  EXPECT_LT(angle_difference(back.true_anomaly_rad, k.true_anomaly_rad), 1e-10);
  EXPECT_THROW(equinoctial_from_cartesian(rv), ElementsError);
  EXPECT_THROW((void)period_s(k.semi_major_axis_m), ElementsError);
  EXPECT_TRUE(std::isinf(apoapsis_radius_m(k.semi_major_axis_m, k.eccentricity)));
  EXPECT_NEAR(periapsis_radius_m(k.semi_major_axis_m, k.eccentricity), 8000e3, 1e-6);
}

TEST(Elements, PeriodMeanMotionAndApsides) {
  // The geostationary radius, 42164.17 km, has a period of one sidereal day, 86164.09 s.
  EXPECT_NEAR(period_s(42164.17e3), 86164.09, 0.02);
  EXPECT_NEAR(mean_motion_radps(42164.17e3), 2 * kPi / 86164.09, 1e-11);
  // Apsides of an ellipse, and the state at periapsis has that radius and no radial rate.
  KeplerianElements k;
  k.semi_major_axis_m = 7000e3;
  k.eccentricity = 0.1;
  k.inclination_rad = 0.5;
  EXPECT_DOUBLE_EQ(periapsis_radius_m(7000e3, 0.1), 6300e3);
  EXPECT_DOUBLE_EQ(apoapsis_radius_m(7000e3, 0.1), 7700e3);
  const Vector6d at_periapsis = cartesian_from_keplerian(k);
  EXPECT_NEAR(at_periapsis.head<3>().norm(), 6300e3, 1e-6);
  EXPECT_NEAR(at_periapsis.head<3>().dot(at_periapsis.tail<3>()), 0.0, 1e-3);
  k.true_anomaly_rad = kPi;
  EXPECT_NEAR(cartesian_from_keplerian(k).head<3>().norm(), 7700e3, 1e-6);
}

TEST(Elements, RejectsNonOrbits) {
  Vector6d radial;
  radial << 7000e3, 0, 0, 1e3, 0, 0;
  EXPECT_THROW(keplerian_from_cartesian(radial), ElementsError);
  KeplerianElements k;
  k.semi_major_axis_m = -7000e3;
  k.eccentricity = 0.5;
  EXPECT_THROW(cartesian_from_keplerian(k), ElementsError);
  k.eccentricity = 1.0;
  EXPECT_THROW(cartesian_from_keplerian(k), ElementsError);
}

}  // namespace
}  // namespace argus::astro
