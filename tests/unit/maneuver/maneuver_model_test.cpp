// The maneuver models' names and counts, and propagation through a hypothesis: an impulse is the
// velocity step it says, a tangential finite burn raises the orbit as Gauss's equation predicts,
// and a very short finite burn is the impulse of the same delta-v.
#include "argus/maneuver/maneuver_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "argus/astro/constants.hpp"
#include "argus/astro/elements.hpp"
#include "argus/astro/frames.hpp"

namespace argus::maneuver {
namespace {

const astro::Epoch kT0 = astro::Epoch::from_utc_iso("2026-03-01T00:00:00Z");

astro::CartesianState circular(double radius_m) {
  const double v = std::sqrt(astro::constants::kEarthMu_m3s2 / radius_m);
  return {kT0, {radius_m, 0.0, 0.0}, {0.0, v * std::cos(0.5), v * std::sin(0.5)}};
}

TEST(ManeuverModel, NamesRoundTripAndCounts) {
  for (const ManeuverModel m : {ManeuverModel::Impulsive1, ManeuverModel::Impulsive2,
                                ManeuverModel::LowThrust1, ManeuverModel::LowThrust2}) {
    EXPECT_EQ(parse_maneuver_model(to_string(m)), m);
  }
  EXPECT_EQ(to_string(ManeuverModel::LowThrust2), "lowthrust-2");
  EXPECT_FALSE(parse_maneuver_model("impulsive-3").has_value());
  EXPECT_FALSE(parse_maneuver_model("").has_value());
  EXPECT_EQ(burn_count(ManeuverModel::Impulsive1), 1);
  EXPECT_EQ(burn_count(ManeuverModel::LowThrust2), 2);
  EXPECT_EQ(parameter_count(ManeuverModel::Impulsive1), 4);
  EXPECT_EQ(parameter_count(ManeuverModel::Impulsive2), 8);
  EXPECT_EQ(parameter_count(ManeuverModel::LowThrust1), 5);
  EXPECT_EQ(parameter_count(ManeuverModel::LowThrust2), 10);
  EXPECT_TRUE(is_impulsive(ManeuverModel::Impulsive2));
  EXPECT_FALSE(is_impulsive(ManeuverModel::LowThrust1));
}

TEST(ManeuverModel, BurnAccelerationEndAndTotal) {
  ManeuverHypothesis h;
  h.model = ManeuverModel::Impulsive2;
  h.burns.push_back({kT0, 0.0, {3.0, 4.0, 0.0}});
  h.burns.push_back({kT0.plus_seconds(100.0), 20.0, {0.0, 0.0, -2.0}});
  EXPECT_FALSE(h.burns[0].accel_mps2().has_value());
  EXPECT_EQ(h.burns[0].end(), kT0);
  EXPECT_DOUBLE_EQ(*h.burns[1].accel_mps2(), 0.1);
  EXPECT_EQ(h.burns[1].end(), kT0.plus_seconds(120.0));
  EXPECT_DOUBLE_EQ(h.dv_total_mps(), 7.0);
}

TEST(ManeuverModel, ImpulseIsTheVelocityStepInRtn) {
  const auto model = astro::make_force_model(astro::ForceModelPreset::J2);
  const astro::IntegratorSettings settings;
  const astro::Propagator propagator(model, settings);
  const astro::CartesianState before = circular(6878e3);
  ManeuverHypothesis h;
  h.burns.push_back({kT0.plus_seconds(1000.0), 0.0, {0.2, 1.0, -0.5}});
  const astro::Epoch target = kT0.plus_seconds(4000.0);
  const astro::CartesianState through =
      propagate_through_maneuver(model, settings, before, h, target);
  astro::CartesianState manual = propagator.propagate_to(before, h.burns[0].start);
  manual.velocity_mps +=
      astro::rtn_frame(manual.position_m, manual.velocity_mps).transpose() * h.burns[0].dv_rtn_mps;
  manual = propagator.propagate_to(manual, target);
  EXPECT_LT((through.position_m - manual.position_m).norm(), 1e-6);
  // Without burns it is plain propagation.
  ManeuverHypothesis none;
  none.burns.clear();
  EXPECT_LT((propagate_through_maneuver(model, settings, before, none, target).position_m -
             propagator.propagate_to(before, target).position_m)
                .norm(),
            1e-6);
}

TEST(ManeuverModel, TangentialThrustRaisesTheOrbitAsGaussPredicts) {
  // Two-body, circular: da/dt = 2 a^2 v a_t / mu = 2 a_t / n (Gauss's variational equation,
  // Vallado 4th ed., eq. 9-24, e = 0), so a_t = 1e-3 m/s^2 for 600 s adds 2 * 0.6 / n metres.
  const auto model = astro::make_force_model(astro::ForceModelPreset::TwoBody);
  const astro::IntegratorSettings settings;
  const double radius_m = 6878e3;
  const astro::CartesianState before = circular(radius_m);
  ManeuverHypothesis h;
  h.model = ManeuverModel::LowThrust1;
  h.burns.push_back({kT0.plus_seconds(300.0), 600.0, {0.0, 0.6, 0.0}});
  const astro::CartesianState after =
      propagate_through_maneuver(model, settings, before, h, kT0.plus_seconds(2000.0));
  const double mu = astro::constants::kEarthMu_m3s2;
  const double energy = 0.5 * after.velocity_mps.squaredNorm() - mu / after.position_m.norm();
  const double a_after = -mu / (2.0 * energy);
  const double n = std::sqrt(mu / std::pow(radius_m, 3));
  EXPECT_NEAR(a_after - radius_m, 2.0 * 0.6 / n, 0.01 * 2.0 * 0.6 / n);
}

TEST(ManeuverModel, AShortFiniteBurnIsTheImpulse) {
  const auto model = astro::make_force_model(astro::ForceModelPreset::J2);
  const astro::IntegratorSettings settings;
  const astro::CartesianState before = circular(6878e3);
  ManeuverHypothesis impulse;
  // In-plane: an out-of-plane thrust would turn the RTN frame during the burn (by dv_n / v), a
  // difference from the impulse that does not shrink with the burn's length.
  impulse.burns.push_back({kT0.plus_seconds(1000.0), 0.0, {0.3, 1.0, 0.0}});
  const astro::Epoch target = kT0.plus_seconds(3000.0);
  const auto a = propagate_through_maneuver(model, settings, before, impulse, target);
  // Centred on the impulse, a burn of length dt differs from it at second order in dt: halving
  // dt must cut the difference about fourfold, down to the integration error.
  std::vector<double> misses;
  for (const double duration_s : {4.0, 2.0, 1.0}) {
    ManeuverHypothesis finite;
    finite.model = ManeuverModel::LowThrust1;
    finite.burns.push_back(
        {kT0.plus_seconds(1000.0 - 0.5 * duration_s), duration_s, {0.3, 1.0, 0.0}});
    const auto b = propagate_through_maneuver(model, settings, before, finite, target);
    misses.push_back((a.position_m - b.position_m).norm());
    std::printf("duration %.1f s: miss %.6f m\n", duration_s, misses.back());
  }
  EXPECT_LT(misses[2], 0.01);
  EXPECT_LT(misses[1], 0.4 * misses[0] + 1e-4);
}

TEST(ManeuverModel, RejectsBurnsOutsideTheSpan) {
  const auto model = astro::make_force_model(astro::ForceModelPreset::TwoBody);
  const astro::CartesianState before = circular(6878e3);
  ManeuverHypothesis h;
  h.burns.push_back({kT0.plus_seconds(-10.0), 0.0, {0.0, 1.0, 0.0}});
  EXPECT_THROW(propagate_through_maneuver(model, {}, before, h, kT0.plus_seconds(100.0)),
               std::invalid_argument);
  h.burns[0] = {kT0.plus_seconds(50.0), 100.0, {0.0, 1.0, 0.0}};
  EXPECT_THROW(propagate_through_maneuver(model, {}, before, h, kT0.plus_seconds(100.0)),
               std::invalid_argument);
  h.burns[0] = {kT0.plus_seconds(50.0), -1.0, {0.0, 1.0, 0.0}};
  EXPECT_THROW(propagate_through_maneuver(model, {}, before, h, kT0.plus_seconds(100.0)),
               std::invalid_argument);
  EXPECT_THROW(propagate_through_maneuver(model, {}, before, {}, kT0.plus_seconds(-1.0)),
               std::invalid_argument);
}

}  // namespace
}  // namespace argus::maneuver
