// The pipeline's integrator defaults (pipeline_integrator_defaults, config.hpp): a relative
// tolerance looser than the astro default, held to what the pipeline needs from a prediction.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "argus/astro/elements.hpp"
#include "argus/astro/force_model.hpp"
#include "argus/astro/propagator.hpp"
#include "argus/maneuver/jump_test.hpp"
#include "argus/pipeline/config.hpp"

namespace argus::pipeline {
namespace {

const astro::Epoch kStart = astro::Epoch::from_tai_ns(825'681'600'000'000'000LL);

// A near-circular LEO state at kStart, `altitude_m` above the equatorial radius.
astro::CartesianState leo_state(double altitude_m) {
  astro::KeplerianElements elements;
  elements.semi_major_axis_m = 6378137.0 + altitude_m;
  elements.eccentricity = 0.001;
  elements.inclination_rad = 0.9;
  elements.raan_rad = 0.3;
  elements.arg_periapsis_rad = 0.5;
  elements.true_anomaly_rad = 0.2;
  const astro::Vector6d rv = astro::cartesian_from_keplerian(elements);
  return {kStart, rv.head<3>(), rv.tail<3>()};
}

// DOP853 at 1e-14: the reference.
astro::IntegratorSettings tight_settings() {
  astro::IntegratorSettings tight;
  tight.method = astro::IntegrationMethod::Dop853;
  tight.relative_tolerance = 1e-14;
  tight.absolute_tolerance = 1e-10;
  return tight;
}

// The largest element of `settings`' STM of `model` over `span_s` from a 400 km orbit, relative
// to the largest of DOP853's at 1e-14.
double stm_error(const std::shared_ptr<const astro::ForceModel>& model,
                 const astro::IntegratorSettings& settings, double span_s) {
  const astro::CartesianState state = leo_state(400e3);
  const astro::Epoch end = kStart.plus_seconds(span_s);
  const astro::Matrix6d reference =
      astro::Propagator(model, tight_settings()).propagate_with_stm(state, end).stm;
  const astro::Matrix6d got = astro::Propagator(model, settings).propagate_with_stm(state, end).stm;
  return (got - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
}

// A 6-hour gap (the OD cadence of the e2e bench) and a day, on 400 and 600 km near-circular
// orbits with the Leo preset, against DOP853 at 1e-14: within a centimetre (measured: 3e-4 m
// at most for 6 h, 1.4e-3 m for a day), where the pipeline compares against ODs with metres
// of noise. The default config is the one argusd and `argus detect` run with.
TEST(PipelineIntegrator, DefaultsPredictWithinACentimetre) {
  const PipelineConfig config;
  EXPECT_EQ(config.integrator.relative_tolerance,
            pipeline_integrator_defaults().relative_tolerance);
  ASSERT_GT(config.integrator.relative_tolerance, astro::IntegratorSettings{}.relative_tolerance);
  ASSERT_LT(config.integrator.multistep_stm_order, astro::IntegratorSettings{}.multistep_stm_order);
  const auto model = astro::make_force_model(astro::ForceModelPreset::Leo);
  const astro::IntegratorSettings tight = tight_settings();
  for (const double altitude_m : {400e3, 600e3}) {
    const astro::CartesianState state = leo_state(altitude_m);
    for (const double span_s : {21600.0, 86400.0}) {
      const astro::Epoch end = kStart.plus_seconds(span_s);
      const astro::CartesianState reference =
          astro::Propagator(model, tight).propagate_to(state, end);
      const astro::CartesianState got =
          astro::Propagator(model, config.integrator).propagate_to(state, end);
      EXPECT_LT((got.position_m - reference.position_m).norm(), 1e-2)
          << altitude_m / 1e3 << " km over " << span_s / 3600.0 << " h";
    }
  }
}

// The STM the detector carries covariances with (point mass + J2 along its own trajectory,
// maneuver::approximate_stm_integrator of the pipeline's settings) against DOP853 at 1e-14 with
// the same model, over a day and the 10-day longest gap of a 400 km orbit: far below the 1e-4
// by which that STM differs from the full model's after 6 h (jump_test_statistical_test.cpp).
// Measured (largest element, relative): 1e-6 and 2e-5.
TEST(PipelineIntegrator, StmOfTheDetectorStaysWellBelowItsModelError) {
  const PipelineConfig config;
  const auto model = astro::make_force_model(astro::ForceModelPreset::J2);
  const astro::IntegratorSettings settings =
      maneuver::approximate_stm_integrator(config.integrator);
  for (const double span_s : {86400.0, 10 * 86400.0}) {
    const double relative = stm_error(model, settings, span_s);
    std::printf("STM over %.0f d: %.1e relative\n", span_s / 86400.0, relative);
    EXPECT_LT(relative, 1e-4) << span_s / 86400.0 << " days";
  }
}

// The STM of the full model's propagations at the pipeline's settings (multistep STM order 7,
// 1e-10), with the point-mass + J2 partials the refinement and the first guesses take, against
// DOP853 at 1e-14 with the same model: over a day and the 10-day longest gap of a 400 km orbit,
// far below the 1e-3 those partials leave out. Measured: 1e-7 and 3e-6 (order 6 gives 3e-6
// and 3e-4, order 9 6e-10 and 2e-8).
TEST(PipelineIntegrator, FullModelStmAtOrderSevenStaysWellBelowItsPartialsError) {
  const PipelineConfig config;
  const auto model =
      astro::with_approximate_partials(astro::make_force_model(astro::ForceModelPreset::Leo),
                                       astro::make_force_model(astro::ForceModelPreset::J2));
  for (const double span_s : {86400.0, 10 * 86400.0}) {
    const double relative = stm_error(model, config.integrator, span_s);
    std::printf("full-model STM over %.0f d: %.1e relative\n", span_s / 86400.0, relative);
    EXPECT_LT(relative, 1e-4) << span_s / 86400.0 << " days";
  }
}

}  // namespace
}  // namespace argus::pipeline
