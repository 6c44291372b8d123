#pragma once
// Helpers shared by the propagator and force-model tests: Keplerian elements to a Cartesian
// state and the closed-form two-body solution, written here so that the tests do not depend on
// the code under test.
#include <Eigen/Dense>
#include <cmath>

#include "argus/astro/constants.hpp"
#include "argus/astro/state.hpp"

namespace argus::astro::test {

struct Elements {
  double a_m = 7000e3;
  double e = 0.01;
  double i_rad = 0.9;
  double raan_rad = 0.3;
  double argp_rad = 0.5;
  double mean_anomaly_rad = 0.2;
};

// Kepler's equation M = E - e sin E by Newton's method (Vallado 4th ed., alg. 2), e < 1.
inline double eccentric_anomaly(double mean_anomaly_rad, double e) {
  double ecc_anomaly = mean_anomaly_rad + (e > 0.8 ? 0.0 : e * std::sin(mean_anomaly_rad));
  for (int k = 0; k < 50; ++k) {
    const double step = (ecc_anomaly - e * std::sin(ecc_anomaly) - mean_anomaly_rad) /
                        (1.0 - e * std::cos(ecc_anomaly));
    ecc_anomaly -= step;
    if (std::abs(step) < 1e-15) break;
  }
  return ecc_anomaly;
}

// Elements to GCRF position/velocity via the perifocal frame (Vallado 4th ed., alg. 10).
inline CartesianState state_from_elements(Epoch epoch, const Elements& el,
                                          double mu = constants::kEarthMu_m3s2) {
  const double ecc_anomaly = eccentric_anomaly(el.mean_anomaly_rad, el.e);
  const double cos_e = std::cos(ecc_anomaly);
  const double sin_e = std::sin(ecc_anomaly);
  const double b = el.a_m * std::sqrt(1.0 - el.e * el.e);
  const double r = el.a_m * (1.0 - el.e * cos_e);
  const double n = std::sqrt(mu / (el.a_m * el.a_m * el.a_m));
  const Eigen::Vector3d p_pqw(el.a_m * (cos_e - el.e), b * sin_e, 0.0);
  const Eigen::Vector3d v_pqw(-el.a_m * n * el.a_m / r * sin_e, b * n * el.a_m / r * cos_e, 0.0);
  const Eigen::Matrix3d rot = (Eigen::AngleAxisd(el.raan_rad, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(el.i_rad, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(el.argp_rad, Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
  return {epoch, rot * p_pqw, rot * v_pqw};
}

inline double specific_energy(const CartesianState& s, double mu = constants::kEarthMu_m3s2) {
  return 0.5 * s.velocity_mps.squaredNorm() - mu / s.position_m.norm();
}

// A fixed epoch, 2026-03-01 give or take, as TAI ns since J2000 (no calendar code involved).
inline constexpr Epoch kTestEpoch = Epoch::from_tai_ns(825'681'600'000'000'000LL);

// kTestEpoch + seconds, rounded to the nanosecond (kept apart from Epoch::plus_seconds so that
// these tests exercise the dynamics only).
inline Epoch after(double seconds) {
  return Epoch::from_tai_ns(kTestEpoch.tai_ns() + std::llround(seconds * 1e9));
}

}  // namespace argus::astro::test
