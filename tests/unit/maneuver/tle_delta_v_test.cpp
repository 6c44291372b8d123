// tle_delta_v against the exact two-body effect of a burn: a tangential impulse on a circular
// orbit changes a by the vis-viva amount, a normal impulse at a node tilts the plane by
// atan(dv/v); the Gauss estimate must return the impulse to first order in dv/v.
#include "argus/maneuver/tle_delta_v.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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

}  // namespace
}  // namespace argus::maneuver
