#include "argus/maneuver/tle_delta_v.hpp"

#include <cmath>
#include <numbers>

#include "argus/astro/sgp4.hpp"

namespace argus::maneuver {

TleDeltaV tle_delta_v(double mean_semi_major_axis_m, double semi_major_axis_jump_m,
                      double inclination_jump_deg) {
  const double mu_m3s2 = astro::sgp4_wgs72::kMu_km3s2 * 1e9;
  const double speed_mps = std::sqrt(mu_m3s2 / mean_semi_major_axis_m);
  TleDeltaV dv;
  // da/a = 2 dv_T / v (Gauss, near-circular).
  dv.tangential_mps = 0.5 * speed_mps * semi_major_axis_jump_m / mean_semi_major_axis_m;
  // di = dv_N cos(u) / v: the smallest |dv_N| that gives di (a burn at a node).
  dv.normal_mps = speed_mps * inclination_jump_deg * std::numbers::pi / 180.0;
  return dv;
}

std::optional<TleTangentialPair> tle_tangential_pair(double mean_semi_major_axis_m,
                                                     double semi_major_axis_jump_m,
                                                     const Eigen::Vector2d& eccentricity_jump,
                                                     double min_mismatch, double min_fraction) {
  const double single_burn_de = std::abs(semi_major_axis_jump_m) / mean_semi_major_axis_m;
  const double de = eccentricity_jump.norm();
  // Only a smaller change than one burn's: the pair then costs what the one burn would, and
  // splits it. A larger one (opposite burns) is also what eccentricity noise looks like: the
  // element sets of a new object (CryoSat-2 in 2010) scatter by more than 1e-4.
  const double shortfall = single_burn_de - de;
  if (!(shortfall > min_mismatch) || !(shortfall > min_fraction * single_burn_de)) {
    return std::nullopt;
  }
  const double mu_m3s2 = astro::sgp4_wgs72::kMu_km3s2 * 1e9;
  const double speed_mps = std::sqrt(mu_m3s2 / mean_semi_major_axis_m);
  const double sum_mps = 0.5 * speed_mps * semi_major_axis_jump_m / mean_semi_major_axis_m;
  const double difference_mps = 0.5 * speed_mps * de;
  TleTangentialPair pair;
  pair.first_mps = 0.5 * (sum_mps + difference_mps);
  pair.second_mps = 0.5 * (sum_mps - difference_mps);
  pair.first_argument_of_latitude_rad = std::atan2(eccentricity_jump.y(), eccentricity_jump.x());
  return pair;
}

}  // namespace argus::maneuver
