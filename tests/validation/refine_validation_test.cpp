// Calibration of the refinement's sigmas over a larger Monte Carlo than the unit tests afford:
// impulsive and low-thrust burns on a ~500 km LEO orbit, J2 force model, ODs drawn from their
// covariance (fixed seed). Checks issue 5's criteria: the refined dv within max(2 sigma, 1 %) of
// truth in >= 90 % of cases, and normalised errors with a spread within 0.7-1.5.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "argus/astro/constants.hpp"
#include "argus/maneuver/refine.hpp"
#include "noisy_leo_ods.hpp"

namespace argus::maneuver {
namespace {

using validation::kT0;

struct Summary {
  double spread = 0.0;
  double within_fraction = 0.0;
};

Summary run(const ManeuverHypothesis& truth, const std::vector<double>& post_offsets_s, int trials,
            double sigma_position_m, double sigma_velocity_mps, std::uint64_t seed) {
  const auto model = astro::make_force_model(astro::ForceModelPreset::J2);
  RefineOptions options;
  options.integrator.relative_tolerance = 1e-11;
  const astro::CartesianState prior = validation::leo_prior();
  std::vector<astro::CartesianState> exact;
  for (const double offset_s : post_offsets_s) {
    exact.push_back(propagate_through_maneuver(model, options.integrator, prior, truth,
                                               kT0.plus_seconds(offset_s)));
  }
  validation::NoisyOds ods(sigma_position_m, sigma_velocity_mps, seed);
  auto noisy = [&ods](const astro::CartesianState& x) { return ods.draw(x); };
  std::vector<double> normalised;
  int within = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const OrbitDetermination before = noisy(prior);
    std::vector<OrbitDetermination> after;
    for (const auto& x : exact) after.push_back(noisy(x));
    const RefinementResult result = refine_maneuver(model, before, after, truth, options);
    EXPECT_NE(result.status, RefineStatus::Failed);
    if (!result.covariance) continue;
    const BurnHypothesis& burn = result.hypothesis.burns[0];
    const BurnHypothesis& true_burn = truth.burns[0];
    const BurnSigmas& sigma = result.sigmas[0];
    normalised.push_back(burn.start.seconds_since(true_burn.start) / *sigma.start_s);
    for (int c = 0; c < 3; ++c) {
      normalised.push_back((burn.dv_rtn_mps[c] - true_burn.dv_rtn_mps[c]) / (*sigma.dv_rtn_mps)[c]);
    }
    if (!burn.is_impulsive()) {
      normalised.push_back((burn.duration_s - true_burn.duration_s) / *sigma.duration_s);
      normalised.push_back((*burn.accel_mps2() - *true_burn.accel_mps2()) / *sigma.accel_mps2);
    }
    const double error = std::abs(burn.dv_rtn_mps.norm() - true_burn.dv_rtn_mps.norm());
    if (error <= std::max(2.0 * *sigma.dv_mps, 0.01 * true_burn.dv_rtn_mps.norm())) ++within;
  }
  double sum2 = 0.0;
  for (const double e : normalised) sum2 += e * e;
  Summary s;
  s.spread = std::sqrt(sum2 / static_cast<double>(std::max<std::size_t>(normalised.size(), 1)));
  s.within_fraction = static_cast<double>(within) / trials;
  return s;
}

TEST(RefineValidation, ImpulsiveSigmasAreCalibrated) {
  ManeuverHypothesis truth;
  truth.model = ManeuverModel::Impulsive1;
  truth.burns.push_back({kT0.plus_seconds(2100.0), 0.0, {0.3, 1.2, -0.4}});
  const Summary s = run(truth, {6000.0, 9000.0}, 80, 30.0, 0.03, 11);
  std::printf(
      "impulsive-1, 80 trials: spread of normalised errors %.3f, dv within max(2 sigma, 1 %%) "
      "in %.0f %%\n",
      s.spread, 100.0 * s.within_fraction);
  EXPECT_GT(s.spread, 0.7);
  EXPECT_LT(s.spread, 1.5);
  EXPECT_GE(s.within_fraction, 0.9);
}

TEST(RefineValidation, LowThrustSigmasAreCalibrated) {
  ManeuverHypothesis truth;
  truth.model = ManeuverModel::LowThrust1;
  const Eigen::Vector3d accel{0.5e-4, 4.6e-4, 1.8e-4};
  truth.burns.push_back({kT0.plus_seconds(1200.0), 1800.0, accel * 1800.0});
  const Summary s = run(truth, {5000.0, 8000.0, 11000.0}, 30, 10.0, 0.01, 12);
  std::printf(
      "lowthrust-1, 30 trials: spread of normalised errors %.3f, dv within max(2 sigma, 1 "
      "%%) in %.0f %%\n",
      s.spread, 100.0 * s.within_fraction);
  EXPECT_GT(s.spread, 0.7);
  EXPECT_LT(s.spread, 1.5);
  EXPECT_GE(s.within_fraction, 0.9);
}

}  // namespace
}  // namespace argus::maneuver
