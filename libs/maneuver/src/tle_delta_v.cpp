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

}  // namespace argus::maneuver
