// Reentry predictions from a GCRF state, against the de-orbit scenario of the same burn.
#include "argus/entry/reentry_prediction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "argus/entry/scenarios.hpp"

namespace argus::entry {
namespace {

astro::CartesianState circular_state(double altitude_m, double dv_mps) {
  const Planet pl;
  const double r = pl.radius_m + altitude_m;
  const double v = std::sqrt(pl.mu_m3s2 / r);
  astro::CartesianState s;
  s.epoch = astro::Epoch::from_utc_iso("2026-03-01T12:00:00Z");
  s.position_m = {r, 0.0, 0.0};
  s.velocity_mps = {0.0, v - dv_mps, 0.0};
  return s;
}

TEST(ReentryPrediction, NoPredictionAbovePerigeeThreshold) {
  EXPECT_FALSE(predict_reentry(circular_state(300e3, 0.0), 250.0));
  EXPECT_FALSE(predict_reentry(circular_state(300e3, 20.0), 250.0));  // perigee ~ 230 km
  EXPECT_THROW(predict_reentry(circular_state(300e3, 150.0), 0.0), std::invalid_argument);
}

TEST(ReentryPrediction, AgreesWithTheDeorbitScenarioOfTheSameBurn) {
  ReentryOptions options;
  options.atmosphere = seed_nominal_atmosphere();
  options.end_altitude_m = 15e3;
  const auto prediction = predict_reentry(circular_state(300e3, 150.0), 250.0, options);
  ASSERT_TRUE(prediction);
  ASSERT_TRUE(prediction->numeric);
  EXPECT_NEAR(prediction->entry_state.altitude_m, 120e3, 1.0);
  EXPECT_LT(prediction->perigee_altitude_m, 120e3);

  // The same burn through the scenario path (equatorial, Kepler coast, system (1)).
  EntryProblem p;
  p.atmosphere = options.atmosphere;
  p.vehicle.ballistic_coefficient_kgm2 = 250.0;
  const auto ei = deorbit_entry_interface(DeorbitScenario{}, p.planet);
  ASSERT_TRUE(ei);
  p.initial = ei->state;
  p.end_altitude_m = 15e3;
  const EntryResult n = integrate_entry(p);
  const EntryResult a = analytic_entry(p);
  // The GCRF equator is ~0.1 deg off the ITRF one in 2026: agreement to ~1e-3, not exactly.
  EXPECT_NEAR(prediction->entry_interface_epoch.seconds_since(circular_state(300e3, 0).epoch),
              ei->coast_s, 1e-3 * ei->coast_s);
  EXPECT_NEAR(prediction->numeric->trajectory.final_state.time_s, n.final_state.time_s,
              1e-3 * n.final_state.time_s);
  EXPECT_NEAR(prediction->numeric->downrange_m, n.final_state.range_m,
              2e-3 * n.final_state.range_m);
  EXPECT_NEAR(prediction->analytic.trajectory.final_state.time_s, a.final_state.time_s,
              1e-3 * a.final_state.time_s);
  EXPECT_NEAR(prediction->analytic.downrange_m, a.final_state.range_m,
              2e-3 * a.final_state.range_m);
  EXPECT_LT(std::abs(prediction->numeric->crossrange_m), 2e3);
  // Peak load of a shallow de-orbit entry: ~9.7 g (numeric).
  EXPECT_NEAR(prediction->numeric->trajectory.peak_load_g, n.peak_load_g, 0.01 * n.peak_load_g);
  ASSERT_TRUE(prediction->impact);
  EXPECT_GT(prediction->impact->end_epoch, prediction->numeric->end_epoch);

  const nlohmann::json j = to_json(*prediction);
  for (const char* key :
       {"entry_interface", "analytic", "numeric", "impact", "perigee_altitude_km"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_NEAR(j["analytic"]["t_s"].get<double>(), a.final_state.time_s,
              1e-3 * a.final_state.time_s);
  EXPECT_TRUE(j["entry_interface"].contains("epoch_utc"));
}

}  // namespace
}  // namespace argus::entry
