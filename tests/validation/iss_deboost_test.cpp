// The ISS deboost of 2021-358 (NASA JSC predicted ephemeris, tests/data/iss-oem/
// ISS.OEM_J2K_EPH-12-17-21.deboost.xml): header TIG 358:01:18:00 GMT, dv 1.1 m/s. The burn is in
// the states: the ephemeris steps every 2 s from 01:18:00 to 01:27:28.9 while it thrusts (the
// dense steps' accelerations, less gravity, give about 1.9e-3 m/s^2 retrograde throughout; see
// tests/data/README.md), and every 4 min elsewhere. Sampled like ODs (every 20 min, 10 m and
// 1 cm/s per axis), the finite-burn fit (lowthrust-1) must give the header's 1.1 m/s within its
// printed precision (1.05-1.15) and put the burn where the ephemeris has it, ignition and
// cut-off each within a minute. Hourly sampling is printed beside it, unchecked.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "argus/astro/frames.hpp"
#include "argus/io/ccsds.hpp"
#include "argus/maneuver/first_guess.hpp"
#include "argus/maneuver/model_choice.hpp"

namespace argus::validation {
namespace {

const astro::Epoch kIgnition = astro::Epoch::from_utc_iso("2021-12-24T01:18:00Z");
const astro::Epoch kCutoff = astro::Epoch::from_utc_iso("2021-12-24T01:27:28.908Z");

std::vector<io::StateRecord> read_slice() {
  std::ifstream in(std::string(ARGUS_TEST_DATA_DIR) +
                   "/iss-oem/ISS.OEM_J2K_EPH-12-17-21.deboost.xml");
  std::stringstream text;
  text << in.rdbuf();
  return io::to_state_records(io::parse_oem(text.str()));
}

// Every model fitted to the states sampled every `period_s` (the prior: the last sample before
// ignition; `post_count` samples after cut-off), each OD weighted as `sigma_m` per axis and
// sigma_m [mm/s]. Appends one table line per model.
maneuver::ModelChoice estimate(const std::vector<io::StateRecord>& records, double period_s,
                               std::size_t post_count, double sigma_m, std::string& table) {
  std::vector<astro::CartesianState> sampled;
  for (const auto& record : records) {
    if (!sampled.empty() && record.state.epoch.seconds_since(sampled.back().epoch) < period_s - 1.0)
      continue;
    sampled.push_back(astro::to_gcrf(record.state, record.frame));
  }
  const auto prior = std::find_if(sampled.rbegin(), sampled.rend(),
                                  [](const auto& s) { return s.epoch < kIgnition; });
  if (prior == sampled.rend()) throw std::runtime_error("no sample before the burn");
  astro::Vector6d variance;
  variance << Eigen::Vector3d::Constant(sigma_m * sigma_m),
      Eigen::Vector3d::Constant(1e-6 * sigma_m * sigma_m);
  const astro::Matrix6d covariance = variance.asDiagonal();
  const maneuver::OrbitDetermination before{*prior, covariance};
  std::vector<maneuver::OrbitDetermination> after;
  for (const auto& s : sampled) {
    if (s.epoch > kCutoff && after.size() < post_count) after.push_back({s, covariance});
  }
  if (after.size() < post_count) throw std::runtime_error("too few samples after the burn");
  // The ISS's own ballistic coefficient, from the header: Cd A / m = 1.3 * 1439.7 / 454862.
  astro::ObjectParameters iss;
  iss.drag_m2kg = 1.3 * 1439.7 / 454862.0;
  const auto model = astro::make_force_model(astro::ForceModelPreset::Leo, iss);
  const astro::Propagator propagator(model);
  const auto guesses = maneuver::first_guesses(propagator, before.state, after.front().state);
  const auto restarts = maneuver::lowthrust1_restarts(guesses, before.state, after.front().state);
  auto choice = maneuver::choose_maneuver_model(model, before, after, guesses, restarts, {});
  table +=
      fmt::format("ODs every {:.0f} min ({:.0f} m, {:.0f} mm/s), prior {}, {} post ODs to {}\n",
                  period_s / 60.0, sigma_m, sigma_m, before.state.epoch.to_utc_iso(0), after.size(),
                  after.back().state.epoch.to_utc_iso(0));
  for (const auto& fit : choice.fits) {
    const auto& burns = fit.refinement.hypothesis.burns;
    double dv = 0.0;
    for (const auto& b : burns) dv += b.dv_rtn_mps.norm();
    const auto& sigmas = fit.refinement.sigmas;
    table += fmt::format(
        "  {:<12} {:>7.4f} m/s  start {:>+7.1f} s  end {:>+7.1f} s  (start sigma {})  chi2 "
        "{:.3g}  BIC {:.2f}\n",
        maneuver::to_string(fit.model), dv, burns.front().start.seconds_since(kIgnition),
        burns.back().end().seconds_since(kCutoff),
        sigmas.empty() || !sigmas.front().start_s
            ? std::string("-")
            : fmt::format("{:.0f} s", *sigmas.front().start_s),
        fit.refinement.chi2, fit.bic);
  }
  return choice;
}

TEST(IssDeboost, FiniteBurnEstimateMatchesTheHeaderAndTheEphemeris) {
  const auto records = read_slice();
  ASSERT_GT(records.size(), 400U);
  std::string table =
      "\nISS deboost 2021-358: header TIG 01:18:00, 1.1 m/s; the ephemeris thrusts 01:18:00 to "
      "01:27:28.9 (errors against those)\n";
  // The check: ODs every 20 minutes over two hours after the burn.
  const auto choice = estimate(records, 1200.0, 6, 10.0, table);
  // For scale, hourly ODs (printed, not checked): the burn's length is then barely observable.
  estimate(records, 3600.0, 3, 10.0, table);
  std::cout << table << std::flush;

  const auto finite = std::find_if(choice.fits.begin(), choice.fits.end(), [](const auto& fit) {
    return fit.model == maneuver::ManeuverModel::LowThrust1;
  });
  ASSERT_NE(finite, choice.fits.end());
  ASSERT_NE(finite->refinement.status, maneuver::RefineStatus::Failed);
  const auto& burn = finite->refinement.hypothesis.burns.front();
  EXPECT_GE(burn.dv_rtn_mps.norm(), 1.05) << "1.1 m/s as printed: 1.05 to 1.15";
  EXPECT_LT(burn.dv_rtn_mps.norm(), 1.15);
  EXPECT_LT(burn.dv_rtn_mps.y(), 0.0) << "a deboost is retrograde";
  EXPECT_LT(std::abs(burn.start.seconds_since(kIgnition)), 60.0);
  EXPECT_LT(std::abs(burn.end().seconds_since(kCutoff)), 60.0);
}

}  // namespace
}  // namespace argus::validation
