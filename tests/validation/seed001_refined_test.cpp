// Seed 001's six verification cases (seed001_cases.hpp) after the Ceres refinement: the first
// guess of the case's model, refined against the OD before and the three ODs after the burn
// with the cases' own dynamics (J2), must meet issue 5's bars, which are far tighter than the
// paper's own errors: dV within 0.05 %, impulse epoch within 1 s, in-plane and out-of-plane
// angles within 0.1 deg, acceleration and arc within 0.5 %. Prints the table beside the paper's.
//
// The ODs are the exact states (no noise: the paper's cases are noise-free too); each is given a
// covariance of 10 m and 1 cm/s per axis, which only weighs position against velocity. Then the
// same cases once more with OD noise drawn from that covariance (fixed seed): the refined dV and
// epoch must lie within 4 of their reported sigmas, and the table prints both. (The sigmas'
// calibration over many draws is refine_validation_test.cpp's subject.)
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "argus/maneuver/first_guess.hpp"
#include "argus/maneuver/refine.hpp"
#include "seed001_cases.hpp"

namespace argus::validation {
namespace {

constexpr double kSigmaPosition_m = 10.0;
constexpr double kSigmaVelocity_mps = 0.01;

maneuver::OrbitDetermination exact_od(const astro::CartesianState& state) {
  astro::Vector6d variance;
  variance << Eigen::Vector3d::Constant(kSigmaPosition_m * kSigmaPosition_m),
      Eigen::Vector3d::Constant(kSigmaVelocity_mps * kSigmaVelocity_mps);
  return {state, variance.asDiagonal()};
}

// The state with noise drawn from exact_od's (diagonal) covariance.
maneuver::OrbitDetermination noisy_od(const astro::CartesianState& state, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  auto od = exact_od(state);
  for (int k = 0; k < 3; ++k) {
    od.state.position_m[k] += kSigmaPosition_m * normal(rng);
    od.state.velocity_mps[k] += kSigmaVelocity_mps * normal(rng);
  }
  return od;
}

// Issue 5's bar for one of the paper's quantities: absolute for angles [deg] and the impulse
// epoch [s], relative for the rest.
struct Bar {
  double value = 0.0;
  bool relative = true;
};
Bar issue5_bar(const std::string& quantity_name) {
  if (quantity_name == "dV") return {5e-4, true};
  if (quantity_name == "time") return {1.0, false};
  if (quantity_name == "theta" || quantity_name == "psi") return {0.1, false};
  return {5e-3, true};  // w (acceleration) and dphi (arc)
}

std::string format_bar_error(const Bar& bar, double error) {
  return bar.relative ? fmt::format("{:.4f} %", 100.0 * error) : fmt::format("{:.4f}", error);
}

TEST(Seed001Refined, MeetsIssue5BarsOnEverySeedCase) {
  const auto model = seed001_force_model();
  const astro::Propagator propagator(model);
  std::string table = fmt::format(
      "\nseed 001 verification after Ceres refinement (J2, a = {:.1f} km; 3 post ODs at 5, 5.5 "
      "and 6 h)\n",
      seed001_radius_m() / 1e3);
  table += fmt::format("{:<12} {:<6} {:>12} | {:>12} {:>9} | {:>12} {:>12} {:>12} {:>10}\n", "case",
                       "qty", "paper given", "paper est", "printed", "first guess", "refined",
                       "error", "bar");
  for (const Seed001Case& c : seed001_cases()) {
    const auto guesses = maneuver::first_guesses(propagator, c.before, c.after.front());
    const auto guess = std::find_if(guesses.begin(), guesses.end(),
                                    [&](const auto& g) { return g.model == c.truth.model; });
    ASSERT_NE(guess, guesses.end()) << c.name;
    std::vector<maneuver::OrbitDetermination> after;
    for (const auto& state : c.after) after.push_back(exact_od(state));
    maneuver::RefineOptions options;
    options.integrator.relative_tolerance = 1e-12;
    const maneuver::RefinementResult refined =
        maneuver::refine_maneuver(model, exact_od(c.before), after, *guess, options);
    ASSERT_EQ(refined.status, maneuver::RefineStatus::Converged) << c.name;
    ASSERT_EQ(refined.hypothesis.burns.size(), 1U) << c.name;
    for (const Seed001Quantity& q : c.paper) {
      const double first = quantity(q.name, *guess, c.before.epoch);
      const double value = quantity(q.name, refined.hypothesis, c.before.epoch);
      const Bar bar = issue5_bar(q.name);
      const double error =
          bar.relative ? std::abs(value - q.truth) / std::abs(q.truth) : std::abs(value - q.truth);
      table += fmt::format(
          "{:<12} {:<6} {:>12.6g} | {:>12.6g} {:>9} | {:>12.6g} {:>12.8g} {:>12} {:>10}\n", c.name,
          q.name, q.paper_given, q.paper_estimate, q.paper_error, first, value,
          format_bar_error(bar, error), format_bar_error(bar, bar.value));
      EXPECT_LE(error, bar.value) << c.name << " " << q.name << ": refined " << value
                                  << " against truth " << q.truth;
    }
    // The paper gives no epoch for its long burns: the refinement must place them too.
    const double start_error_s =
        refined.hypothesis.burns[0].start.seconds_since(c.truth.burns[0].start);
    table += fmt::format(
        "{:<12} epoch/ignition error {:+.3f} s, chi2 {:.3g} -> {:.3g} in {} iterations{}\n", "",
        start_error_s, refined.chi2_initial, refined.chi2, refined.iterations,
        c.rebuilt.empty() ? "" : "; rebuilt: " + c.rebuilt);
    EXPECT_LT(std::abs(start_error_s), 1.0) << c.name;
  }
  std::cout << table << std::flush;
}

TEST(Seed001Refined, NoisyOdsGiveErrorsWithinTheirSigmas) {
  const auto model = seed001_force_model();
  const astro::Propagator propagator(model);
  std::mt19937_64 rng(5001);
  std::string table = fmt::format(
      "\nseed 001 cases refined from noisy ODs ({} m, {} m/s per axis, 1 sigma; seed 5001)\n"
      "{:<12} {:>10} {:>12} {:>10} | {:>10} {:>9} {:>7}\n",
      kSigmaPosition_m, kSigmaVelocity_mps, "case", "dV [m/s]", "dV error", "sigma", "epoch err",
      "sigma", "iters");
  for (const Seed001Case& c : seed001_cases()) {
    const auto before = noisy_od(c.before, rng);
    std::vector<maneuver::OrbitDetermination> after;
    for (const auto& state : c.after) after.push_back(noisy_od(state, rng));
    const auto guesses = maneuver::first_guesses(propagator, before.state, after.front().state);
    const auto guess = std::find_if(guesses.begin(), guesses.end(),
                                    [&](const auto& g) { return g.model == c.truth.model; });
    ASSERT_NE(guess, guesses.end()) << c.name;
    maneuver::RefineOptions options;
    options.integrator.relative_tolerance = 1e-12;
    const auto refined = maneuver::refine_maneuver(model, before, after, *guess, options);
    ASSERT_NE(refined.status, maneuver::RefineStatus::Failed) << c.name;
    ASSERT_EQ(refined.sigmas.size(), 1U) << c.name;
    const auto& burn = refined.hypothesis.burns[0];
    const auto& sigma = refined.sigmas[0];
    ASSERT_TRUE(sigma.dv_mps && sigma.start_s) << c.name << ": no covariance";
    const double dv_error = burn.dv_rtn_mps.norm() - c.truth.burns[0].dv_rtn_mps.norm();
    const double epoch_error_s = burn.start.seconds_since(c.truth.burns[0].start);
    table += fmt::format("{:<12} {:>10.4f} {:>+12.2e} {:>10.2e} | {:>+10.3f} {:>9.3f} {:>7}\n",
                         c.name, burn.dv_rtn_mps.norm(), dv_error, *sigma.dv_mps, epoch_error_s,
                         *sigma.start_s, refined.iterations);
    EXPECT_LT(std::abs(dv_error), 4.0 * *sigma.dv_mps) << c.name;
    EXPECT_LT(std::abs(epoch_error_s), 4.0 * *sigma.start_s) << c.name;
  }
  std::cout << table << std::flush;
}

}  // namespace
}  // namespace argus::validation
