#pragma once
// The Monte Carlo scenario the estimation validation tests share: a prior OD on a ~500 km
// near-circular LEO orbit (51.6 deg-like inclination of 0.9 rad, slightly eccentric), and ODs
// drawn from a diagonal covariance (fixed seed), x + L u with L L^T the covariance.
#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <random>

#include "argus/astro/constants.hpp"
#include "argus/astro/state.hpp"
#include "argus/maneuver/refine.hpp"

namespace argus::maneuver::validation {

inline const astro::Epoch kT0 = astro::Epoch::from_utc_iso("2026-03-01T00:00:00Z");

// r = 6878 km on the x axis, speed 1.0005 x circular (e ~ 1e-3), inclination 0.9 rad.
inline astro::CartesianState leo_prior() {
  const double r = 6878e3;
  const double v = std::sqrt(astro::constants::kEarthMu_m3s2 / r) * 1.0005;
  return {kT0, {r, 0.0, 0.0}, {0.0, v * std::cos(0.9), v * std::sin(0.9)}};
}

class NoisyOds {
 public:
  NoisyOds(double sigma_position_m, double sigma_velocity_mps, std::uint64_t seed) : rng_(seed) {
    astro::Vector6d d;
    d << Eigen::Vector3d::Constant(sigma_position_m * sigma_position_m),
        Eigen::Vector3d::Constant(sigma_velocity_mps * sigma_velocity_mps);
    covariance_ = d.asDiagonal();
    l_ = Eigen::LLT<astro::Matrix6d>(covariance_).matrixL();
  }
  // An OD of the true state `x`: x plus a draw from the covariance, which it carries.
  OrbitDetermination draw(const astro::CartesianState& x) {
    astro::Vector6d u;
    for (int i = 0; i < 6; ++i) u[i] = normal_(rng_);
    return {astro::CartesianState::from_vector(x.epoch, x.as_vector() + l_ * u), covariance_};
  }
  std::mt19937_64& rng() { return rng_; }

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  astro::Matrix6d covariance_;
  astro::Matrix6d l_;
};

}  // namespace argus::maneuver::validation
