// Seed 001's one-impulse estimate (orbit intersection) on noise-free burns: the recovered burn
// must match the injected one, for along-track, radial and out-of-plane impulses.
#include "argus/maneuver/single_impulse.hpp"

#include <gtest/gtest.h>

#include "argus/astro/frames.hpp"

namespace argus::maneuver {
namespace {

struct Scenario {
  Eigen::Vector3d dv_rtn_mps;
  double burn_after_s;
};

class OrbitIntersection : public ::testing::TestWithParam<Scenario> {};

TEST_P(OrbitIntersection, RecoversTheInjectedImpulse) {
  const astro::Propagator propagator(astro::make_force_model(astro::ForceModelPreset::J2));
  const double v = std::sqrt(3.986004418e14 / 6911e3);  // ~533 km circular, as in seed 001
  const astro::CartesianState before{astro::Epoch::from_utc_iso("2026-03-01T00:00:00Z"),
                                     {6911e3, 0.0, 0.0},
                                     {0.0, v * std::cos(0.9), v * std::sin(0.9)}};
  const auto& scenario = GetParam();
  auto at_burn = propagator.propagate_to(before, before.epoch.plus_seconds(scenario.burn_after_s));
  const Eigen::Matrix3d to_rtn = astro::rtn_frame(at_burn.position_m, at_burn.velocity_mps);
  at_burn.velocity_mps += to_rtn.transpose() * scenario.dv_rtn_mps;
  const auto after = propagator.propagate_to(at_burn, before.epoch.plus_seconds(3 * 3600.0));

  const auto estimate = estimate_impulse_at_orbit_intersection(propagator, before, after);
  EXPECT_NEAR(estimate.epoch.seconds_since(before.epoch), scenario.burn_after_s, 2.0);
  EXPECT_LT((estimate.dv_rtn_mps - scenario.dv_rtn_mps).norm(), 2e-3 * scenario.dv_rtn_mps.norm());
  EXPECT_LT(estimate.miss_distance_m, 1.0);
  // Through the estimated impulse the prior OD lands on the posterior OD.
  EXPECT_LT((apply_impulse(propagator, estimate, after.epoch).position_m - after.position_m).norm(),
            20.0);
}

INSTANTIATE_TEST_SUITE_P(Directions, OrbitIntersection,
                         ::testing::Values(Scenario{{0.0, 1.0, 0.0}, 2000.0},
                                           Scenario{{0.0, -5.0, 0.0}, 7000.0},
                                           Scenario{{0.5, 0.0, 0.0}, 4321.0},
                                           Scenario{{0.0, 0.3, 2.0}, 9000.0}));

TEST(OrbitIntersection, RejectsAnEmptyInterval) {
  const astro::Propagator propagator(astro::make_force_model(astro::ForceModelPreset::TwoBody));
  const astro::CartesianState s{astro::Epoch::from_tai_ns(0), {7e6, 0, 0}, {0, 7546, 0}};
  EXPECT_THROW(estimate_impulse_at_orbit_intersection(propagator, s, s), std::invalid_argument);
}

}  // namespace
}  // namespace argus::maneuver
