// Ceres refinement of maneuver hypotheses: the analytic Jacobians against central differences,
// recovery of injected burns (LEO and GEO, noise-free), sigma calibration in a small Monte Carlo,
// the ambiguity of an along-track impulse's epoch, model choice, and the report conversion.
#include "argus/maneuver/refine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "argus/astro/constants.hpp"
#include "argus/astro/elements.hpp"
#include "argus/maneuver/chi_square.hpp"
#include "argus/maneuver/first_guess.hpp"
#include "argus/maneuver/model_choice.hpp"
#include "argus/maneuver/straddling_maneuvers.hpp"

namespace argus::maneuver {
namespace {

const astro::Epoch kT0 = astro::Epoch::from_utc_iso("2026-03-01T00:00:00Z");

// Near-circular orbit at `radius_m`, inclined, slightly eccentric (so that no element is
// degenerate).
astro::CartesianState orbit_state(double radius_m, double inclination_rad) {
  const double v = std::sqrt(astro::constants::kEarthMu_m3s2 / radius_m) * 1.0005;
  return {kT0,
          {radius_m, 0.0, 0.0},
          {0.0, v * std::cos(inclination_rad), v * std::sin(inclination_rad)}};
}

astro::Matrix6d od_covariance(double sigma_position_m, double sigma_velocity_mps) {
  astro::Vector6d d;
  d << Eigen::Vector3d::Constant(sigma_position_m * sigma_position_m),
      Eigen::Vector3d::Constant(sigma_velocity_mps * sigma_velocity_mps);
  astro::Matrix6d c = d.asDiagonal();
  // Some position-velocity correlation, as a real OD has.
  for (int i = 0; i < 3; ++i) {
    c(i, i + 3) = c(i + 3, i) = 0.3 * sigma_position_m * sigma_velocity_mps;
  }
  return c;
}

astro::Vector6d draw(const astro::Matrix6d& covariance, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  astro::Vector6d u;
  for (int i = 0; i < 6; ++i) {
    u[i] = normal(rng);
  }
  return Eigen::LLT<astro::Matrix6d>(covariance).matrixL() * u;
}

struct Scenario {
  std::shared_ptr<const astro::ForceModel> force_model;
  astro::IntegratorSettings settings;
  OrbitDetermination before;
  std::vector<OrbitDetermination> after;
  ManeuverHypothesis truth;
};

// The truth propagated through `truth` to each post epoch; ODs perturbed by their covariance
// when `rng` is given.
Scenario make_scenario(const astro::CartesianState& prior, const ManeuverHypothesis& truth,
                       const std::vector<double>& post_offsets_s, const astro::Matrix6d& covariance,
                       std::mt19937_64* rng,
                       astro::ForceModelPreset preset = astro::ForceModelPreset::J2) {
  Scenario s;
  s.force_model = astro::make_force_model(preset);
  s.settings.relative_tolerance = 1e-11;
  s.truth = truth;
  s.before = {prior, covariance};
  for (const double offset_s : post_offsets_s) {
    // Only the burns before this OD act on it.
    ManeuverHypothesis so_far = truth;
    std::erase_if(so_far.burns,
                  [&](const BurnHypothesis& b) { return b.end() > kT0.plus_seconds(offset_s); });
    const astro::CartesianState x = propagate_through_maneuver(s.force_model, s.settings, prior,
                                                               so_far, kT0.plus_seconds(offset_s));
    s.after.push_back({x, covariance});
  }
  if (rng != nullptr) {
    s.before.state =
        astro::CartesianState::from_vector(prior.epoch, prior.as_vector() + draw(covariance, *rng));
    for (auto& od : s.after) {
      od.state = astro::CartesianState::from_vector(od.state.epoch,
                                                    od.state.as_vector() + draw(covariance, *rng));
    }
  }
  return s;
}

RefineOptions options_for(const Scenario& s) {
  RefineOptions options;
  options.integrator = s.settings;
  return options;
}

ManeuverHypothesis impulses(const std::vector<std::pair<double, Eigen::Vector3d>>& burns) {
  ManeuverHypothesis h;
  h.model = burns.size() == 1 ? ManeuverModel::Impulsive1 : ManeuverModel::Impulsive2;
  for (const auto& [offset_s, dv] : burns) {
    h.burns.push_back({kT0.plus_seconds(offset_s), 0.0, dv});
  }
  h.method = "truth";
  return h;
}

ManeuverHypothesis finite_burns(
    const std::vector<std::tuple<double, double, Eigen::Vector3d>>& burns) {
  ManeuverHypothesis h;
  h.model = burns.size() == 1 ? ManeuverModel::LowThrust1 : ManeuverModel::LowThrust2;
  for (const auto& [start_s, duration_s, accel] : burns) {
    h.burns.push_back({kT0.plus_seconds(start_s), duration_s, accel * duration_s});
  }
  h.method = "truth";
  return h;
}

// --- Jacobians ------------------------------------------------------------------------------

void expect_partials_match_differences(const Scenario& s, const std::vector<double>& steps) {
  const QuadratureSettings quadrature;
  const Eigen::VectorXd p = burn_parameters(s.truth, kT0);
  std::vector<astro::Epoch> epochs;
  for (const auto& od : s.after) {
    epochs.push_back(od.state.epoch);
  }
  const PredictionWithPartials analytic = predict_with_partials(
      s.force_model, s.settings, quadrature, s.before.state, s.truth.model, p, epochs, true);
  // The states without partials are the same trajectory.
  const PredictionWithPartials plain = predict_with_partials(
      s.force_model, s.settings, quadrature, s.before.state, s.truth.model, p, epochs, false);
  for (std::size_t k = 0; k < epochs.size(); ++k) {
    EXPECT_LT((analytic.states[k].position_m - plain.states[k].position_m).norm(), 1e-3);
  }
  auto predict = [&](const astro::CartesianState& x0, const Eigen::VectorXd& q) {
    return predict_with_partials(s.force_model, s.settings, quadrature, x0, s.truth.model, q,
                                 epochs, false)
        .states;
  };
  auto check_column = [&](const std::vector<astro::CartesianState>& plus,
                          const std::vector<astro::CartesianState>& minus, double h,
                          auto analytic_column, const std::string& what) {
    for (std::size_t k = 0; k < epochs.size(); ++k) {
      const astro::Vector6d fd = (plus[k].as_vector() - minus[k].as_vector()) / (2.0 * h);
      const astro::Vector6d an = analytic_column(k);
      // Positions and velocities compared on the scale of the orbit (|v| ~ n |r|).
      Eigen::Matrix<double, 6, 1> scale;
      scale << Eigen::Vector3d::Constant(1.0), Eigen::Vector3d::Constant(1e3);
      const double error = (scale.asDiagonal() * (an - fd)).norm();
      const double size = (scale.asDiagonal() * fd).norm();
      EXPECT_LT(error, 2e-5 * size + 1e-7) << what << " at post OD " << k << "\nanalytic "
                                           << an.transpose() << "\ndifference " << fd.transpose();
    }
  };
  for (int j = 0; j < p.size(); ++j) {
    const double h = steps[static_cast<std::size_t>(j)];
    Eigen::VectorXd up = p;
    Eigen::VectorXd down = p;
    up[j] += h;
    down[j] -= h;
    check_column(
        predict(s.before.state, up), predict(s.before.state, down), h,
        [&](std::size_t k) -> astro::Vector6d { return analytic.d_state_d_burns[k].col(j); },
        "burn parameter " + std::to_string(j));
  }
  for (int j = 0; j < 6; ++j) {
    const double h = j < 3 ? 1.0 : 1e-3;
    astro::Vector6d up = s.before.state.as_vector();
    astro::Vector6d down = up;
    up[j] += h;
    down[j] -= h;
    check_column(
        predict(astro::CartesianState::from_vector(kT0, up), p),
        predict(astro::CartesianState::from_vector(kT0, down), p), h,
        [&](std::size_t k) -> astro::Vector6d { return analytic.d_state_d_prior[k].col(j); },
        "prior component " + std::to_string(j));
  }
}

TEST(RefineJacobian, TwoImpulsesMatchCentralDifferences) {
  const Scenario s = make_scenario(
      orbit_state(6878e3, 0.9), impulses({{1500.0, {0.4, 2.0, -0.7}}, {3900.0, {-0.3, -1.1, 0.5}}}),
      {5000.0, 8000.0}, od_covariance(10.0, 0.01), nullptr);
  expect_partials_match_differences(s, {0.5, 1e-3, 1e-3, 1e-3, 0.5, 1e-3, 1e-3, 1e-3});
}

TEST(RefineJacobian, FiniteBurnsMatchCentralDifferences) {
  // Two burns, one post epoch inside the second burn's arc and two after it; the first arc is
  // longer than one quadrature sub-arc.
  Scenario s =
      make_scenario(orbit_state(6878e3, 0.9), finite_burns({{600.0, 1500.0, {2e-4, 8e-4, 3e-4}}}),
                    {5200.0, 7000.0}, od_covariance(10.0, 0.01), nullptr);
  s.truth =
      finite_burns({{600.0, 1500.0, {2e-4, 8e-4, 3e-4}}, {3000.0, 700.0, {-1e-4, -6e-4, 2e-4}}});
  OrbitDetermination inside_second_arc = s.after.front();
  inside_second_arc.state.epoch = kT0.plus_seconds(3300.0);
  s.after.insert(s.after.begin(), inside_second_arc);
  expect_partials_match_differences(s, {0.5, 0.5, 1e-7, 1e-7, 1e-7, 0.5, 0.5, 1e-7, 1e-7, 1e-7});
}

// --- recovery of injected burns ---------------------------------------------------------------

TEST(Refine, ImpulsiveLeoRecoversTheBurnFromSeveralPostOds) {
  const ManeuverHypothesis truth = impulses({{2100.0, {0.3, 1.2, -0.4}}});
  const Scenario s = make_scenario(orbit_state(6878e3, 0.9), truth, {6000.0, 9000.0, 12000.0},
                                   od_covariance(10.0, 0.01), nullptr);
  // Start 200 s late with a 10 % wrong delta-v.
  ManeuverHypothesis start = impulses({{2300.0, {0.25, 1.32, -0.36}}});
  const RefinementResult r =
      refine_maneuver(s.force_model, s.before, s.after, start, options_for(s));
  ASSERT_EQ(r.status, RefineStatus::Converged) << r.termination;
  ASSERT_EQ(r.hypothesis.burns.size(), 1U);
  const BurnHypothesis& burn = r.hypothesis.burns[0];
  EXPECT_LT((burn.dv_rtn_mps - truth.burns[0].dv_rtn_mps).norm(),
            5e-4 * truth.burns[0].dv_rtn_mps.norm());
  EXPECT_LT(std::abs(burn.start.seconds_since(truth.burns[0].start)), 1.0);
  EXPECT_GT(r.chi2_initial, 1e3);
  EXPECT_LT(r.chi2, 1e-2);  // noise-free ODs: the fit is exact up to integration error
  EXPECT_EQ(r.degrees_of_freedom, 18 - 4);
  EXPECT_EQ(r.residual_count, 24);
  ASSERT_TRUE(r.covariance.has_value());
  ASSERT_EQ(r.sigmas.size(), 1U);
  EXPECT_TRUE(r.sigmas[0].start_s.has_value());
  EXPECT_FALSE(r.ambiguous);
  EXPECT_EQ(r.hypothesis.method, "ceres");
  // The post state is the last post OD (noise-free) and carries a covariance.
  EXPECT_LT((r.post_state.position_m - s.after.back().state.position_m).norm(), 1.0);
  ASSERT_TRUE(r.post_covariance.has_value());
  EXPECT_GT(r.post_covariance->trace(), 0.0);
}

TEST(Refine, ApproximatePartialsReachTheExactPartialsResultUnderTheLeoModel) {
  // RefineOptions::approximate_partials (the default): point-mass + J2 Jacobians, full-model
  // residuals. Under the Leo preset (12x12 field, drag, Sun, Moon) the fit must reach the
  // minimum the exact Jacobians reach, with sigmas that differ by a small fraction of
  // themselves, for an impulse and for a finite burn. (Measured: estimates 1e-4 sigma apart,
  // sigmas within 1e-4 of each other; the bars leave a margin of 10 and 50.)
  std::mt19937_64 rng(77);
  const std::vector<ManeuverHypothesis> truths = {
      impulses({{2100.0, {0.3, 1.2, -0.4}}}),
      finite_burns({{1200.0, 1800.0, {0.5e-4, 4.6e-4, 1.8e-4}}})};
  for (const ManeuverHypothesis& truth : truths) {
    const Scenario s = make_scenario(orbit_state(6878e3, 0.9), truth, {6000.0, 9000.0},
                                     od_covariance(10.0, 0.01), &rng, astro::ForceModelPreset::Leo);
    RefineOptions exact = options_for(s);
    exact.approximate_partials = false;
    RefineOptions approximate = options_for(s);
    approximate.approximate_partials = true;
    const RefinementResult e = refine_maneuver(s.force_model, s.before, s.after, truth, exact);
    const RefinementResult a =
        refine_maneuver(s.force_model, s.before, s.after, truth, approximate);
    ASSERT_EQ(e.status, RefineStatus::Converged) << e.termination;
    ASSERT_EQ(a.status, RefineStatus::Converged) << a.termination;
    const auto& be = e.hypothesis.burns[0];
    const auto& ba = a.hypothesis.burns[0];
    const auto& se = e.sigmas[0];
    const auto& sa = a.sigmas[0];
    ASSERT_TRUE(se.dv_mps && sa.dv_mps && se.start_s && sa.start_s);
    const std::string name(to_string(truth.model));
    EXPECT_LT((ba.dv_rtn_mps - be.dv_rtn_mps).norm(), 1e-3 * *se.dv_mps) << name;
    EXPECT_LT(std::abs(ba.start.seconds_since(be.start)), 1e-3 * *se.start_s) << name;
    EXPECT_NEAR(a.chi2, e.chi2, 1e-6 * e.chi2 + 1e-9) << name;
    EXPECT_NEAR(*sa.dv_mps, *se.dv_mps, 5e-3 * *se.dv_mps) << name;
    EXPECT_NEAR(*sa.start_s, *se.start_s, 5e-3 * *se.start_s) << name;
    if (!truth.burns[0].is_impulsive()) {
      ASSERT_TRUE(se.duration_s && sa.duration_s);
      EXPECT_NEAR(*sa.duration_s, *se.duration_s, 5e-3 * *se.duration_s) << name;
    }
  }
}

TEST(Refine, ImpulsiveGeoRecoversANorthSouthBurn) {
  const ManeuverHypothesis truth = impulses({{20000.0, {0.0, 0.05, 2.5}}});
  const Scenario s = make_scenario(orbit_state(42164e3, 0.001), truth, {60000.0, 90000.0},
                                   od_covariance(50.0, 0.005), nullptr);
  const ManeuverHypothesis start = impulses({{21500.0, {0.02, 0.0, 2.3}}});
  const RefinementResult r =
      refine_maneuver(s.force_model, s.before, s.after, start, options_for(s));
  ASSERT_EQ(r.status, RefineStatus::Converged) << r.termination;
  const BurnHypothesis& burn = r.hypothesis.burns[0];
  EXPECT_LT((burn.dv_rtn_mps - truth.burns[0].dv_rtn_mps).norm(),
            5e-4 * truth.burns[0].dv_rtn_mps.norm());
  EXPECT_LT(std::abs(burn.start.seconds_since(truth.burns[0].start)), 1.0);
}

TEST(Refine, LowThrustLeoRecoversAccelerationAndArc) {
  // 0.5 mm/s^2 for 1800 s (about a third of an orbit), mostly along-track, yawed out of plane.
  const Eigen::Vector3d accel{0.5e-4, 4.6e-4, 1.8e-4};
  const ManeuverHypothesis truth = finite_burns({{1200.0, 1800.0, accel}});
  const Scenario s = make_scenario(orbit_state(6878e3, 0.9), truth, {5000.0, 8000.0, 11000.0},
                                   od_covariance(10.0, 0.01), nullptr);
  // Start from the equivalent impulse's neighbourhood: a short burn 600 s off, 15 % weak.
  const ManeuverHypothesis start = finite_burns({{1700.0, 1000.0, accel * 1.8 * 0.85}});
  const RefinementResult r =
      refine_maneuver(s.force_model, s.before, s.after, start, options_for(s));
  ASSERT_EQ(r.status, RefineStatus::Converged) << r.termination;
  const BurnHypothesis& burn = r.hypothesis.burns[0];
  EXPECT_NEAR(*burn.accel_mps2(), accel.norm(), 5e-3 * accel.norm());
  EXPECT_NEAR(burn.duration_s, 1800.0, 0.005 * 1800.0);
  EXPECT_NEAR(burn.start.seconds_since(kT0), 1200.0, 5.0);
  const Eigen::Vector2d angles = thrust_angles_deg(burn.dv_rtn_mps);
  const Eigen::Vector2d true_angles = thrust_angles_deg(accel);
  EXPECT_NEAR(angles[0], true_angles[0], 0.1);
  EXPECT_NEAR(angles[1], true_angles[1], 0.1);
  ASSERT_TRUE(r.sigmas[0].accel_mps2.has_value());
  ASSERT_TRUE(r.sigmas[0].duration_s.has_value());
  ASSERT_TRUE(r.sigmas[0].in_plane_angle_deg.has_value());
}

// A finite burn's thrust acceleration stays within +-1 g per RTN component, from a start beyond
// it too (clamped into the bound: Ceres refuses an infeasible start). Unbounded, this fit ends at
// 17 m/s^2, and in argus simulate's scenarios Levenberg-Marquardt's steps from poor starts reached
// 930 m/s^2, whose propagations ground towards min_step_s for half a minute each. (From this
// start the fit stops at a poor minimum either way; model choice's other starts find the truth.)
TEST(Refine, ThrustAccelerationStaysWithinOneG) {
  const Eigen::Vector3d accel{0.5e-4, 4.6e-4, 1.8e-4};
  const ManeuverHypothesis truth = finite_burns({{1200.0, 1800.0, accel}});
  const Scenario s = make_scenario(orbit_state(6878e3, 0.9), truth, {5000.0, 8000.0, 11000.0},
                                   od_covariance(10.0, 0.01), nullptr);
  // The truth's dv in 10 s of the window's minimum arc: 0.09 m/s^2, and a start of 50 m/s^2.
  const ManeuverHypothesis start = finite_burns({{2100.0, 10.0, Eigen::Vector3d{0.0, 50.0, 0.0}}});
  const RefinementResult r =
      refine_maneuver(s.force_model, s.before, s.after, start, options_for(s));
  ASSERT_NE(r.status, RefineStatus::Failed) << r.termination;
  for (const BurnHypothesis& burn : r.hypothesis.burns) {
    const Eigen::Vector3d a = burn.dv_rtn_mps / burn.duration_s;
    EXPECT_LE(a.cwiseAbs().maxCoeff(), 9.80665 * (1.0 + 1e-12)) << a.transpose();
  }
}

// RefineOptions::max_burn_revolutions: by default a finite burn lasts at most one revolution (seed
// 001's one-burn arcs), and a fit pressed against that says so; an along-track burn of 1.4
// revolutions (electric orbit raising) is recovered when the cap allows it.
TEST(Refine, LongBurnsLastAtMostTheAllowedRevolutions) {
  const astro::CartesianState prior = orbit_state(6878e3, 0.9);
  // The osculating period of the prior state, as the refinement takes it.
  const double a_m = 1.0 / (2.0 / prior.position_m.norm() -
                            prior.velocity_mps.squaredNorm() / astro::constants::kEarthMu_m3s2);
  const double period_s =
      2.0 * std::numbers::pi * std::sqrt(a_m * a_m * a_m / astro::constants::kEarthMu_m3s2);
  const double duration_s = 1.4 * period_s;
  const Eigen::Vector3d accel{0.0, 1e-4, 0.0};
  const ManeuverHypothesis truth = finite_burns({{600.0, duration_s, accel}});
  const Scenario s = make_scenario(prior, truth, {duration_s + 2000.0, duration_s + 5000.0},
                                   od_covariance(10.0, 0.01), nullptr);
  const ManeuverHypothesis start = finite_burns({{900.0, 0.8 * period_s, accel * 1.6}});
  RefineOptions options = options_for(s);
  const RefinementResult capped = refine_maneuver(s.force_model, s.before, s.after, start, options);
  EXPECT_LE(capped.hypothesis.burns[0].duration_s, period_s * (1.0 + 1e-6));
  EXPECT_TRUE(std::any_of(capped.hypothesis.notes.begin(), capped.hypothesis.notes.end(),
                          [](const std::string& n) { return n.find("longest arc") != n.npos; }))
      << "the one-revolution bound is active and said";
  EXPECT_GT(capped.chi2, 100.0) << "a one-revolution burn cannot fit a 1.4-revolution one";
  options.max_burn_revolutions = 2.0;
  const RefinementResult free = refine_maneuver(s.force_model, s.before, s.after, start, options);
  ASSERT_EQ(free.status, RefineStatus::Converged) << free.termination;
  EXPECT_NEAR(free.hypothesis.burns[0].duration_s, duration_s, 0.005 * duration_s);
  EXPECT_NEAR(*free.hypothesis.burns[0].accel_mps2(), accel.norm(), 0.005 * accel.norm());
  EXPECT_LT(free.chi2, 1e-3);
}

// RefineOptions::radial_thrust false: seed 001's long burn, thrust along T and N only. The radial
// acceleration stays exactly zero, the fit has one degree of freedom more, the covariance gives
// the radial parts no variance, and the burn is recovered when the truth has no radial thrust; a
// truth with one cannot be fitted so.
// A long burn along T and N, 2800 s of (0, 2e-4, 0.6e-4) m/s^2 from 1000 s, seen by two
// noise-free post ODs.
constexpr double kTandNArc_s = 2800.0;
Eigen::Vector3d t_and_n_accel_mps2() {
  return {0.0, 2e-4, 0.6e-4};
}
Scenario t_and_n_long_burn() {
  return make_scenario(orbit_state(6878e3, 0.9),
                       finite_burns({{1000.0, kTandNArc_s, t_and_n_accel_mps2()}}),
                       {5000.0, 8000.0}, od_covariance(10.0, 0.01), nullptr);
}

TEST(Refine, HoldsTheRadialThrustAtZeroWhenAsked) {
  const Eigen::Vector3d accel = t_and_n_accel_mps2();
  const Scenario s = t_and_n_long_burn();
  const ManeuverHypothesis start =
      finite_burns({{1300.0, 2000.0, Eigen::Vector3d{0.5e-4, 2.4e-4, 0.8e-4}}});
  RefineOptions options = options_for(s);
  const RefinementResult free = refine_maneuver(s.force_model, s.before, s.after, start, options);
  options.radial_thrust = false;
  const RefinementResult in_plane =
      refine_maneuver(s.force_model, s.before, s.after, start, options);
  ASSERT_EQ(in_plane.status, RefineStatus::Converged) << in_plane.termination;
  const BurnHypothesis& burn = in_plane.hypothesis.burns[0];
  EXPECT_EQ(burn.dv_rtn_mps.x(), 0.0);
  EXPECT_NEAR(burn.dv_rtn_mps.y(), accel.y() * 2800.0, 1e-3 * accel.y() * 2800.0);
  EXPECT_NEAR(burn.dv_rtn_mps.z(), accel.z() * 2800.0, 1e-2 * accel.z() * 2800.0);
  EXPECT_NEAR(burn.duration_s, 2800.0, 0.01 * 2800.0);
  EXPECT_LT(in_plane.chi2, 1e-3);
  EXPECT_EQ(in_plane.degrees_of_freedom, free.degrees_of_freedom + 1);
  ASSERT_TRUE(in_plane.covariance.has_value());
  ASSERT_EQ(in_plane.parameter_names[8], "burn1.accel_r_mps2");
  EXPECT_EQ(in_plane.covariance->row(8).norm(), 0.0);
  ASSERT_TRUE(in_plane.sigmas[0].dv_rtn_mps.has_value());
  EXPECT_EQ(in_plane.sigmas[0].dv_rtn_mps->x(), 0.0);
  EXPECT_GT(in_plane.sigmas[0].dv_rtn_mps->y(), 0.0);
  EXPECT_FALSE(in_plane.weakly_determined) << "the held component is not a singular direction";
  // With the radial part free, the radial sigma is there.
  ASSERT_TRUE(free.sigmas[0].dv_rtn_mps.has_value());
  EXPECT_GT(free.sigmas[0].dv_rtn_mps->x(), 0.0);

  // A burn of 1000 s with twice as much radial as along-track thrust: held at zero, the fit fails
  // by far. (Over half a revolution a radial thrust's effect is much like a shifted along-track
  // one's: that same thrust over 2800 s, held at zero, fitted to a chi-square of 12.)
  const ManeuverHypothesis radial_truth =
      finite_burns({{1000.0, 1000.0, Eigen::Vector3d{4e-4, 2e-4, 0.0}}});
  const Scenario r = make_scenario(orbit_state(6878e3, 0.9), radial_truth, {5000.0, 8000.0},
                                   od_covariance(10.0, 0.01), nullptr);
  RefineOptions radial_options = options_for(r);
  const RefinementResult radial_free =
      refine_maneuver(r.force_model, r.before, r.after, radial_truth, radial_options);
  radial_options.radial_thrust = false;
  const RefinementResult radial_held =
      refine_maneuver(r.force_model, r.before, r.after, radial_truth, radial_options);
  EXPECT_LT(radial_free.chi2, 1e-3);
  EXPECT_GT(radial_held.chi2, 100.0);
}

// RefineOptions::hold_duration: the arc stays where the start put it, the fit has one degree of
// freedom more, and no covariance is computed (a stepping stone for model_choice.cpp). Freed
// from where the held fit ended, the refinement reaches the truth.
TEST(Refine, HoldsTheDurationWhenAsked) {
  const Scenario s = t_and_n_long_burn();
  const ManeuverHypothesis start =
      finite_burns({{1300.0, 2000.0, Eigen::Vector3d{0.0, 2.4e-4, 0.8e-4}}});
  RefineOptions options = options_for(s);
  options.hold_duration = true;
  const RefinementResult held = refine_maneuver(s.force_model, s.before, s.after, start, options);
  ASSERT_NE(held.status, RefineStatus::Failed) << held.termination;
  EXPECT_EQ(held.hypothesis.burns[0].duration_s, 2000.0);
  EXPECT_FALSE(held.covariance.has_value());
  EXPECT_TRUE(held.sigmas.empty() || !held.sigmas[0].dv_mps.has_value());
  EXPECT_GT(held.chi2, 1.0) << "the truth's arc is 2800 s";
  options.hold_duration = false;
  const RefinementResult freed =
      refine_maneuver(s.force_model, s.before, s.after, held.hypothesis, options);
  ASSERT_EQ(freed.status, RefineStatus::Converged) << freed.termination;
  EXPECT_EQ(held.degrees_of_freedom, freed.degrees_of_freedom + 1);
  EXPECT_NEAR(freed.hypothesis.burns[0].duration_s, kTandNArc_s, 0.01 * kTandNArc_s);
  EXPECT_LT(freed.chi2, 1e-3);
}

// --- honest uncertainty ------------------------------------------------------------------------

TEST(Refine, SigmasAreCalibratedInASmallMonteCarlo) {
  // Noisy ODs drawn from their covariance (fixed seed); the normalised errors
  // (estimate - truth) / sigma of the epoch and the three dv components must have a spread near 1.
  const ManeuverHypothesis truth = impulses({{2100.0, {0.3, 1.2, -0.4}}});
  const astro::Matrix6d covariance = od_covariance(30.0, 0.03);
  std::mt19937_64 rng(20260301);
  std::vector<double> normalised;
  constexpr int kTrials = 12;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Scenario s =
        make_scenario(orbit_state(6878e3, 0.9), truth, {6000.0, 9000.0}, covariance, &rng);
    const RefinementResult r =
        refine_maneuver(s.force_model, s.before, s.after, truth, options_for(s));
    ASSERT_NE(r.status, RefineStatus::Failed) << r.termination;
    ASSERT_TRUE(r.sigmas[0].dv_rtn_mps.has_value());
    const BurnHypothesis& burn = r.hypothesis.burns[0];
    normalised.push_back(burn.start.seconds_since(truth.burns[0].start) / *r.sigmas[0].start_s);
    for (int c = 0; c < 3; ++c) {
      normalised.push_back((burn.dv_rtn_mps[c] - truth.burns[0].dv_rtn_mps[c]) /
                           (*r.sigmas[0].dv_rtn_mps)[c]);
    }
  }
  double sum2 = 0.0;
  for (const double e : normalised) {
    sum2 += e * e;
  }
  const double spread = std::sqrt(sum2 / static_cast<double>(normalised.size()));
  EXPECT_GT(spread, 0.7);
  EXPECT_LT(spread, 1.5);
}

// Finite burns whose arc the ODs hardly fix, refined from the truth against noisy ODs (fixed
// seed): every trial's refinement, and the spread of its normalised |dv| errors.
struct ArcTrials {
  std::vector<RefinementResult> results;
  double dv_spread = 0.0;
};
ArcTrials refine_noisy_arcs(const ManeuverHypothesis& truth, const std::vector<double>& posts_s,
                            const astro::Matrix6d& covariance, std::size_t burns_before_post_od) {
  std::mt19937_64 rng(20261224);
  ArcTrials trials;
  double sum2 = 0.0;
  constexpr int kTrials = 12;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Scenario s = make_scenario(orbit_state(42164e3, 0.02), truth, posts_s, covariance, &rng);
    RefineOptions options = options_for(s);
    options.burns_before_post_od = burns_before_post_od;
    trials.results.push_back(refine_maneuver(s.force_model, s.before, s.after, truth, options));
    const RefinementResult& r = trials.results.back();
    const double variance =
        r.dv_total_sigma_mps ? *r.dv_total_sigma_mps * *r.dv_total_sigma_mps : 0.0;
    const double error_mps = r.hypothesis.dv_total_mps() - truth.dv_total_mps();
    sum2 += variance > 0.0 ? error_mps * error_mps / variance : 0.0;
  }
  trials.dv_spread = std::sqrt(sum2 / kTrials);
  return trials;
}

// A 20 min arc in GEO (1/72 revolution) seen by two post ODs 8 and 16 h after the prior, with
// loose ODs (200 m, 2 cm/s). The ODs fix the arc's dv and centre, its length only through the
// second-order loss of a thrust that turns with the orbit: alone they gave a duration sigma of
// ~50000 s, beyond the 8 h window the burn had to lie in. The covariance takes ignition and
// duration as uniform over their bounds (refine.cpp, BoundedParameterPrior), which keeps the
// duration sigma to the window's 28800 / sqrt(12) s.
TEST(Refine, TheBoundsOfAnArcTheOdsHardlyFixKeepItsSigmas) {
  const ManeuverHypothesis truth =
      finite_burns({{9000.0, 1200.0, Eigen::Vector3d(0.05, 0.8, 0.3) / 1200.0}});
  const ArcTrials trials =
      refine_noisy_arcs(truth, {28800.0, 57600.0}, od_covariance(200.0, 0.02), 1);
  for (const RefinementResult& r : trials.results) {
    ASSERT_NE(r.status, RefineStatus::Failed) << r.termination;
    ASSERT_TRUE(r.sigmas[0].dv_mps && r.sigmas[0].duration_s);
    EXPECT_FALSE(r.covariance_from_bounds);
    EXPECT_LE(*r.sigmas[0].duration_s, 28800.0 / std::sqrt(12.0));
  }
  std::printf("20 min arc in GEO: |dv| normalised error spread %.2f\n", trials.dv_spread);
  EXPECT_GT(trials.dv_spread, 0.4) << "0.65 when this was written";
  EXPECT_LT(trials.dv_spread, 1.5) << "0.65 when this was written";
}

// Two 2 h arcs in GEO 6 h apart, the first cut by an OD (argus simulate's lowthrust-2 with an OD
// inside, GEO, 8 h ODs, 10 m / 2 mm/s): three post ODs, burns before the second. The arcs' lengths
// trade against their thrust, and ceres::Covariance refuses the Jacobian (reciprocal condition
// ~1e-19: the acceleration columns, in mm/s^2 over hours, dwarf the rest), so these reports had
// no sigma. With the bounds in the scaled Jacobian (covariance_with_scaled_columns) every trial has
// one, and it is not too narrow. Here it looks wide (spread 0.17 when this was written): started
// from the truth, a fit stays near it along the flat valley of arc length, where a fit from a
// first guess ends anywhere in it (argus simulate, lowthrust-2 along T with an OD inside, GEO:
// rms normalised error 0.68 over 15 reports, 15 of 15 within max(2 sigma, 1 %)).
TEST(Refine, TwoArcsTheOdsCannotSeparateHaveSigmasFromTheirBounds) {
  const ManeuverHypothesis truth =
      finite_burns({{23862.0, 7200.0, Eigen::Vector3d(-0.05, 0.22, -0.1) / 7200.0},
                    {45462.0, 7200.0, Eigen::Vector3d(-0.11, 0.21, 0.05) / 7200.0}});
  const ArcTrials trials =
      refine_noisy_arcs(truth, {28800.0, 57600.0, 86400.0}, od_covariance(10.0, 0.002), 2);
  for (const RefinementResult& r : trials.results) {
    ASSERT_NE(r.status, RefineStatus::Failed) << r.termination;
    ASSERT_TRUE(r.covariance.has_value());
    EXPECT_TRUE(r.covariance_from_bounds);
    EXPECT_TRUE(r.ambiguous);
    EXPECT_TRUE(r.weakly_determined) << "the ODs alone do not determine it";
    for (const BurnSigmas& sigma : r.sigmas) {
      ASSERT_TRUE(sigma.dv_mps && sigma.duration_s);
      EXPECT_LE(*sigma.duration_s, 57600.0 / std::sqrt(12.0) * 1.001);
    }
  }
  std::printf("two 2 h arcs in GEO: |dv| normalised error spread %.2f\n", trials.dv_spread);
  EXPECT_GT(trials.dv_spread, 0.05) << "0.17 when this was written";
  EXPECT_LT(trials.dv_spread, 1.5) << "0.17 when this was written";
}

TEST(Refine, FlagsThePoorlyObservableEpochOfAnAlongTrackImpulse) {
  // A pure along-track impulse seen by one post OD with km-level errors: the fit fixes dv (the
  // semi-major axis change) but hardly when the burn happened.
  const ManeuverHypothesis truth = impulses({{2500.0, {0.0, 0.5, 0.0}}});
  const Scenario s =
      make_scenario(orbit_state(6878e3, 0.9), truth, {5400.0}, od_covariance(1000.0, 1.0), nullptr);
  const RefinementResult r =
      refine_maneuver(s.force_model, s.before, s.after, truth, options_for(s));
  EXPECT_TRUE(r.ambiguous);
  bool noted = false;
  for (const auto& note : r.hypothesis.notes) {
    noted = noted || note.find("epoch") != std::string::npos;
  }
  EXPECT_TRUE(noted);
  if (r.sigmas[0].start_s) {
    EXPECT_GT(*r.sigmas[0].start_s, 60.0);
  }
}

TEST(Refine, ANearlySingularFitKeepsItsCovarianceAndSaysItIsWeak) {
  // A small along-track impulse seen by two post ODs 3 and 6 h later, 10 m / 2 mm/s ODs: the
  // case of argus simulate's LEO scenario whose reports had no sigma. The epoch column of the
  // Jacobian is ~1e-7 of the prior state's, below ceres::Covariance's default (1e-14 on J^T J),
  // yet the epoch sigma it implies (hundreds of seconds) is real information: the second pass
  // gives the covariance, flags the fit weakly determined and the epoch ambiguous.
  const ManeuverHypothesis truth = impulses({{2000.0, {0.0, 0.03, 0.0}}});
  const Scenario s = make_scenario(orbit_state(6778e3, 1.7), truth, {3.0 * 3600.0, 6.0 * 3600.0},
                                   od_covariance(10.0, 2e-3), nullptr);
  const RefinementResult r =
      refine_maneuver(s.force_model, s.before, s.after, truth, options_for(s));
  ASSERT_TRUE(r.covariance.has_value());
  EXPECT_TRUE(r.weakly_determined);
  EXPECT_TRUE(r.ambiguous);
  ASSERT_TRUE(r.sigmas[0].start_s && r.sigmas[0].dv_mps);
  EXPECT_GT(*r.sigmas[0].start_s, 60.0);
  // The dv stays determined: its sigma is a fraction of it.
  EXPECT_LT(*r.sigmas[0].dv_mps, 0.5 * 0.03);
  bool noted = false;
  for (const auto& note : r.hypothesis.notes) {
    noted = noted || note.find("weakly determined") != std::string::npos;
  }
  EXPECT_TRUE(noted);
}

TEST(Refine, RejectsBadInput) {
  const Scenario s = make_scenario(orbit_state(6878e3, 0.9), impulses({{100.0, {0, 1, 0}}}),
                                   {3000.0}, od_covariance(10.0, 0.01), nullptr);
  EXPECT_THROW(refine_maneuver(s.force_model, s.before, {}, s.truth), std::invalid_argument);
  OrbitDetermination bad = s.after.front();
  bad.covariance(0, 0) = -1.0;
  EXPECT_THROW(refine_maneuver(s.force_model, s.before, {bad}, s.truth), std::invalid_argument);
  ManeuverHypothesis wrong = s.truth;
  wrong.model = ManeuverModel::Impulsive2;
  EXPECT_THROW(refine_maneuver(s.force_model, s.before, s.after, wrong), std::invalid_argument);
}

// --- model choice -----------------------------------------------------------------------------

// Starting points as a first-guess stage would give them: one impulse near the middle of the
// maneuver with its total dv; two impulses; one or two finite burns around them.
std::vector<ManeuverHypothesis> candidate_hypotheses(double centre_s, const Eigen::Vector3d& dv,
                                                     double spread_s) {
  std::vector<ManeuverHypothesis> out;
  out.push_back(impulses({{centre_s, dv}}));
  out.push_back(impulses({{centre_s - spread_s, 0.5 * dv}, {centre_s + spread_s, 0.5 * dv}}));
  out.push_back(finite_burns({{centre_s - spread_s, 2.0 * spread_s, dv / (2.0 * spread_s)}}));
  out.push_back(finite_burns({{centre_s - spread_s, spread_s, 0.5 * dv / spread_s},
                              {centre_s + 0.5 * spread_s, spread_s, 0.5 * dv / spread_s}}));
  return out;
}

TEST(ModelChoice, PicksTwoImpulsesForATwoBurnTruth) {
  // Post ODs after both burns fix only the post-burn orbit: impulsive-2 is then a family of exact
  // fits, chosen because one impulse cannot explain the jump, and flagged as ambiguous.
  const ManeuverHypothesis truth =
      impulses({{1500.0, {0.0, 1.5, 0.2}}, {4300.0, {0.1, -0.8, 0.6}}});
  const Scenario s = make_scenario(orbit_state(6878e3, 0.9), truth, {6500.0, 9000.0, 12000.0},
                                   od_covariance(10.0, 0.01), nullptr);
  std::vector<ManeuverHypothesis> candidates;
  candidates.push_back(impulses({{2900.0, {0.1, 0.7, 0.8}}}));
  candidates.push_back(impulses({{1650.0, {0.0, 1.3, 0.3}}, {4100.0, {0.0, -0.6, 0.5}}}));
  candidates.push_back(finite_burns({{2000.0, 1500.0, Eigen::Vector3d{1e-4, 4e-4, 5e-4}}}));
  ModelChoiceOptions options;
  options.refine = options_for(s);
  const ModelChoice choice =
      choose_maneuver_model(s.force_model, s.before, s.after, candidates, options);
  ASSERT_EQ(choice.chosen().model, ManeuverModel::Impulsive2);
  EXPECT_EQ(choice.fits.size(), 3U);
  const RefinementResult& best = choice.chosen().refinement;
  EXPECT_LT(best.chi2, 1e-2);
  EXPECT_TRUE(best.underdetermined);
  EXPECT_TRUE(choice.ambiguous);
  const auto alternatives = choice.alternatives();
  ASSERT_EQ(alternatives.size(), 2U);
  for (const auto& alternative : alternatives) {
    EXPECT_GT(alternative.chi2, 100.0);
  }
}

TEST(ModelChoice, OfTwoExactTwoBurnFitsPrefersTheImpulses) {
  // With every post OD after both burns, impulsive-2 and lowthrust-2 are both exact fits of the
  // post-burn orbit with the same determined parameters: their BIC differ only by the solver's
  // convergence, so the order is not left to it; the nested, simpler impulsive-2 is chosen and
  // the choice is flagged as ambiguous, with lowthrust-2 as the first alternative. The finite
  // burns are listed first so that the input order does not decide either; with these noisy
  // ODs (seed 1) the lowthrust-2 fit ends 1e-9 below impulsive-2 in BIC, so ordering by BIC
  // alone would pick it on round-off.
  const ManeuverHypothesis truth =
      impulses({{1500.0, {0.0, 1.5, 0.2}}, {4300.0, {0.1, -0.8, 0.6}}});
  std::mt19937_64 rng(1);
  const Scenario s = make_scenario(orbit_state(6878e3, 0.9), truth, {6500.0, 9000.0, 12000.0},
                                   od_covariance(10.0, 0.01), &rng);
  std::vector<ManeuverHypothesis> candidates;
  candidates.push_back(finite_burns({{1400.0, 200.0, Eigen::Vector3d{0.0, 1.3, 0.3} / 200.0},
                                     {4200.0, 200.0, Eigen::Vector3d{0.0, -0.6, 0.5} / 200.0}}));
  candidates.push_back(impulses({{1650.0, {0.0, 1.3, 0.3}}, {4100.0, {0.0, -0.6, 0.5}}}));
  ModelChoiceOptions options;
  options.refine = options_for(s);
  const ModelChoice choice =
      choose_maneuver_model(s.force_model, s.before, s.after, candidates, options);
  ASSERT_EQ(choice.fits.size(), 2U);
  ASSERT_TRUE(choice.fits[1].refinement.underdetermined);
  ASSERT_LT(std::abs(choice.fits[1].bic - choice.fits[0].bic), options.bic_ambiguity);
  EXPECT_EQ(choice.chosen().model, ManeuverModel::Impulsive2);
  EXPECT_TRUE(choice.ambiguous);
  EXPECT_EQ(choice.alternatives().front().model, "lowthrust-2");
  bool noted = false;
  for (const auto& note : choice.notes) {
    noted = noted || (note.find("impulsive-2 and lowthrust-2") != std::string::npos &&
                      note.find("cannot tell them apart") != std::string::npos);
  }
  EXPECT_TRUE(noted);
}

TEST(ModelChoice, AnOdBetweenTheBurnsMakesTheirSplitObservable) {
  const ManeuverHypothesis truth =
      impulses({{1500.0, {0.0, 1.5, 0.2}}, {4300.0, {0.1, -0.8, 0.6}}});
  const Scenario s = make_scenario(orbit_state(6878e3, 0.9), truth, {3000.0, 6500.0, 9000.0},
                                   od_covariance(10.0, 0.01), nullptr);
  std::vector<ManeuverHypothesis> candidates;
  candidates.push_back(impulses({{2900.0, {0.1, 0.7, 0.8}}}));
  candidates.push_back(impulses({{1650.0, {0.0, 1.3, 0.3}}, {4100.0, {0.0, -0.6, 0.5}}}));
  ModelChoiceOptions options;
  options.refine = options_for(s);
  options.refine.burns_before_post_od = 2;
  const ModelChoice choice =
      choose_maneuver_model(s.force_model, s.before, s.after, candidates, options);
  ASSERT_EQ(choice.chosen().model, ManeuverModel::Impulsive2);
  const RefinementResult& best = choice.chosen().refinement;
  EXPECT_FALSE(best.underdetermined);
  ASSERT_TRUE(best.covariance.has_value());
  const auto& burns = best.hypothesis.burns;
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(burns[i].start.seconds_since(truth.burns[i].start), 0.0, 1.0);
    EXPECT_LT((burns[i].dv_rtn_mps - truth.burns[i].dv_rtn_mps).norm(),
              5e-4 * truth.burns[i].dv_rtn_mps.norm());
  }
}

// straddling_impulse_starts: two impulses with an OD between them, the first mostly radial (as
// in argus simulate's case, 0.70 m/s radial of 0.73), seen by noisy ODs. Each start is an
// impulsive-2 pair with one impulse in each OD gap; the gap-by-gap start lies near the truth,
// and the refinement from the starts recovers both impulses, with sigmas that cover them.
TEST(StraddlingImpulses, StartsOneImpulseInEachOdGapAndRecoverBoth) {
  const ManeuverHypothesis truth =
      impulses({{1500.0, {-0.70, 0.20, -0.05}}, {4300.0, {-0.37, 0.56, -0.29}}});
  std::mt19937_64 rng(7);
  const Scenario s = make_scenario(orbit_state(6878e3, 0.9), truth, {3000.0, 6500.0},
                                   od_covariance(10.0, 0.01), &rng);
  const astro::Propagator propagator(s.force_model, s.settings);
  const std::vector<ManeuverHypothesis> starts = straddling_impulse_starts(
      s.force_model, propagator, s.before, s.after[0], s.after[1], options_for(s));
  ASSERT_GE(starts.size(), 2u);  // the analytic pair, the gap-by-gap pair, perhaps other minima
  for (const ManeuverHypothesis& start : starts) {
    ASSERT_EQ(start.model, ManeuverModel::Impulsive2);
    ASSERT_EQ(start.burns.size(), 2u);
    EXPECT_LT(start.burns[0].start, s.after[0].state.epoch) << start.method;
    EXPECT_GT(start.burns[1].start, s.after[0].state.epoch) << start.method;
  }
  // A start, in the truth's basin: each gap's fit has only its end OD (the second impulse's
  // prior is the noisy OD between, 1 cm/s per axis), so its dv is off by up to ~0.1 m/s here.
  const ManeuverHypothesis& gap_by_gap = starts[1];
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(gap_by_gap.burns[i].start.seconds_since(truth.burns[i].start), 0.0, 120.0) << i;
    EXPECT_LT((gap_by_gap.burns[i].dv_rtn_mps - truth.burns[i].dv_rtn_mps).norm(), 0.2) << i;
  }
  ModelChoiceOptions options;
  options.refine = options_for(s);
  options.refine.burns_before_post_od = 2;
  const ModelChoice choice =
      choose_maneuver_model(s.force_model, s.before, s.after, starts, {}, options);
  const RefinementResult& best = choice.chosen().refinement;
  ASSERT_EQ(choice.chosen().model, ManeuverModel::Impulsive2);
  EXPECT_FALSE(best.underdetermined);
  EXPECT_EQ(best.degrees_of_freedom, 4);
  EXPECT_LT(best.chi2, chi_square_quantile_upper(1e-3, 4));
  ASSERT_EQ(best.sigmas.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(best.sigmas[i].dv_mps.has_value());
    EXPECT_LT(
        std::abs(best.hypothesis.burns[i].dv_rtn_mps.norm() - truth.burns[i].dv_rtn_mps.norm()),
        4.0 * *best.sigmas[i].dv_mps)
        << i;
  }
}

// A mostly radial first impulse in a 3 h OD gap (about two LEO revolutions): the OD between
// the impulses alone barely tells it from the same impulse a revolution earlier or later, the
// joint fit with the ODs after the second impulse does. argus simulate's case (LEO, 3 h ODs,
// seed 11, object 90006): the gap-by-gap pair sat a revolution early, and the joint fit stopped
// there at chi-square 30.9 with 1.099 m/s against the truth's 1.077 (3.4 sigma).
TEST(StraddlingImpulses, TriesEachGapsOtherRevolutionsInTheJointFit) {
  const ManeuverHypothesis truth =
      impulses({{10200.0, {-0.538, 0.021, 0.007}}, {20400.0, {0.274, -0.370, -0.280}}});
  // One noise draw of 40 (seeds 1-40) where the gap-by-gap pair is a revolution early and the
  // joint fit from it stays there; in 2 of the 5 such draws the joint fit from the other
  // revolution is better, and in the other 3 the ODs prefer the early one.
  std::mt19937_64 rng(27);
  const Scenario s = make_scenario(orbit_state(7000e3, 0.9), truth, {10800.0, 21600.0, 32400.0},
                                   od_covariance(10.0, 0.002), &rng);
  const double period_s = astro::period_s(7000e3);
  const astro::Propagator propagator(s.force_model, s.settings);
  const std::vector<ManeuverHypothesis> starts = straddling_impulse_starts(
      s.force_model, propagator, s.before, s.after[0], s.after[1], options_for(s));
  ASSERT_GE(starts.size(), 3u);
  const auto first_impulse_off_s = [&](const ManeuverHypothesis& h) {
    return h.burns.front().start.seconds_since(truth.burns.front().start);
  };
  EXPECT_NEAR(first_impulse_off_s(starts[1]), -period_s, 120.0);  // the gap-by-gap pair
  ModelChoiceOptions options;
  options.refine = options_for(s);
  options.refine.burns_before_post_od = 2;
  const ModelChoice without_other_minima =
      choose_maneuver_model(s.force_model, s.before, s.after, {starts[0], starts[1]}, {}, options);
  const ModelChoice with_them =
      choose_maneuver_model(s.force_model, s.before, s.after, starts, {}, options);
  const RefinementResult& early = without_other_minima.chosen().refinement;
  const RefinementResult& found = with_them.chosen().refinement;
  ASSERT_EQ(with_them.chosen().model, ManeuverModel::Impulsive2);
  EXPECT_NEAR(first_impulse_off_s(early.hypothesis), -period_s, 120.0);
  EXPECT_NEAR(first_impulse_off_s(found.hypothesis), 0.0, 120.0);
  EXPECT_LT(found.chi2, early.chi2);
  EXPECT_LT(std::abs(found.hypothesis.dv_total_mps() - truth.dv_total_mps()),
            std::abs(early.hypothesis.dv_total_mps() - truth.dv_total_mps()));
}

TEST(StraddlingImpulses, RefusesEpochsOutOfOrder) {
  const Scenario s = make_scenario(orbit_state(6878e3, 0.9), impulses({{1500.0, {0.0, 0.5, 0.0}}}),
                                   {3000.0, 6500.0}, od_covariance(10.0, 0.01), nullptr);
  const astro::Propagator propagator(s.force_model, s.settings);
  EXPECT_THROW(first_guess_straddling_impulses(propagator, s.before.state, s.after[1].state,
                                               s.after[0].state),
               std::invalid_argument);
  EXPECT_THROW(straddling_impulse_starts(s.force_model, propagator, s.before, s.before, s.after[1],
                                         options_for(s)),
               std::invalid_argument);
}

// The impulse pairs about an OD read as one long burn the OD cuts: with the OD at m = 2000 s and
// impulses at 1400 s and 2300 s (the centres of the parts), the burn runs 800-2600 s with their
// summed dv; each part alone runs on a hundredth of the other gap past the OD at its own thrust.
// A pair with both impulses on one side of the OD, or not a pair, gives no start.
TEST(StraddlingLongBurns, ReadEachImpulsePairAsOneBurnThatTheOdCuts) {
  const astro::CartesianState before = orbit_state(6878e3, 0.9);
  const astro::Epoch between = kT0.plus_seconds(2000.0);
  const astro::Epoch after = kT0.plus_seconds(5000.0);
  const ManeuverHypothesis pair =
      impulses({{1400.0, {0.0, 0.3, 0.1}}, {2300.0, {0.0, 0.15, 0.05}}});
  const StraddlingLongBurnStarts starts = straddling_long_burn_starts(
      {pair, impulses({{500.0, {0.0, 0.1, 0.0}}, {900.0, {0.0, 0.1, 0.0}}}),
       impulses({{1400.0, {0.0, 0.3, 0.0}}})},
      before, between, after);
  ASSERT_EQ(starts.whole.size(), 1u);
  const BurnHypothesis& whole = starts.whole[0].burns.at(0);
  EXPECT_EQ(starts.whole[0].model, ManeuverModel::LowThrust1);
  EXPECT_NEAR(whole.start.seconds_since(kT0), 800.0, 1e-6);
  EXPECT_NEAR(whole.duration_s, 1800.0, 1e-6);
  EXPECT_LT((whole.dv_rtn_mps - Eigen::Vector3d(0.0, 0.45, 0.15)).norm(), 1e-12);
  ASSERT_EQ(starts.one_part.size(), 2u);
  // The first part, 800-2000 s, carried 30 s past the OD: 1230 s at 0.3 m/s per 1200 s.
  const BurnHypothesis& first = starts.one_part[0].burns.at(0);
  EXPECT_NEAR(first.start.seconds_since(kT0), 800.0, 1e-6);
  EXPECT_NEAR(first.duration_s, 1230.0, 1e-6);
  EXPECT_NEAR(first.dv_rtn_mps.y(), 0.3 * 1230.0 / 1200.0, 1e-12);
  // The second, 2000-2600 s, begun 20 s before it: 620 s at 0.15 m/s per 600 s.
  const BurnHypothesis& second = starts.one_part[1].burns.at(0);
  EXPECT_NEAR(second.start.seconds_since(kT0), 1980.0, 1e-6);
  EXPECT_NEAR(second.duration_s, 620.0, 1e-6);
  EXPECT_NEAR(second.dv_rtn_mps.y(), 0.15 * 620.0 / 600.0, 1e-12);
  // Kept inside the interval: impulses at 300 s and 4800 s would give -1400-7600 s.
  const StraddlingLongBurnStarts clamped = straddling_long_burn_starts(
      {impulses({{300.0, {0.0, 0.2, 0.0}}, {4800.0, {0.0, 0.2, 0.0}}})}, before, between, after);
  ASSERT_EQ(clamped.whole.size(), 1u);
  EXPECT_NEAR(clamped.whole[0].burns[0].start.seconds_since(kT0), 0.0, 1e-6);
  EXPECT_NEAR(clamped.whole[0].burns[0].duration_s, 5000.0, 1e-6);
}

TEST(ModelChoice, PicksOneLowThrustBurnForALongBurn) {
  const Eigen::Vector3d accel{0.0, 8e-4, 2e-4};
  const ManeuverHypothesis truth = finite_burns({{1000.0, 2400.0, accel}});
  const Scenario s = make_scenario(orbit_state(6878e3, 0.9), truth, {5500.0, 8000.0},
                                   od_covariance(10.0, 0.01), nullptr);
  ModelChoiceOptions options;
  options.refine = options_for(s);
  const ModelChoice choice =
      choose_maneuver_model(s.force_model, s.before, s.after,
                            candidate_hypotheses(2200.0, accel * 2400.0, 600.0), options);
  EXPECT_EQ(choice.chosen().model, ManeuverModel::LowThrust1);
  EXPECT_NEAR(choice.chosen().refinement.hypothesis.burns[0].duration_s, 2400.0, 12.0);
  EXPECT_FALSE(choice.alternatives().empty());
}

TEST(ModelChoice, PrefersOneImpulseWhenItExplainsTheJump) {
  const ManeuverHypothesis truth = impulses({{1500.0, {0.0, 1.0, 0.3}}});
  std::mt19937_64 rng(7);
  const Scenario s =
      make_scenario(orbit_state(6878e3, 0.9), truth, {4000.0}, od_covariance(10.0, 0.01), &rng);
  ModelChoiceOptions options;
  options.refine = options_for(s);
  const ModelChoice choice = choose_maneuver_model(
      s.force_model, s.before, s.after,
      {truth, impulses({{1000.0, {0, 0.5, 0}}, {2000.0, {0, 0.5, 0.3}}})}, options);
  EXPECT_EQ(choice.chosen().model, ManeuverModel::Impulsive1);
  // The impulse's cross-track part is also spread into long burns (off_track_spread_restarts):
  // the one fitted there is an alternative, as the family of impulse pairs is.
  const auto pair = std::find_if(choice.fits.begin(), choice.fits.end(), [](const ModelFit& f) {
    return f.model == ManeuverModel::Impulsive2;
  });
  ASSERT_NE(pair, choice.fits.end());
  EXPECT_TRUE(pair->refinement.underdetermined);
  const auto alternatives = choice.alternatives();
  EXPECT_TRUE(std::any_of(alternatives.begin(), alternatives.end(),
                          [](const io::ModelAlternative& a) { return a.model == "impulsive-2"; }));
}

// ModelChoiceOptions::radial_thrust_test: a long burn along T over half a revolution, seen by two
// noisy post ODs, leaves its radial part to the noise; the chosen lowthrust-1 fit holds it at
// zero and says so. A burn with a real radial part keeps it. Off, the radial part stays free.
// Whichever of the two fits loses is another minimum the sigmas are widened over.
TEST(ModelChoice, HoldsAnInsignificantRadialThrustAtZero) {
  auto choose = [](const Eigen::Vector3d& accel, bool test, unsigned seed,
                   double radial_thrust_prior_odds = 1.0, double fit_rejection_probability = 0.0) {
    const ManeuverHypothesis truth = finite_burns({{1000.0, 2800.0, accel}});
    std::mt19937_64 rng(seed);
    const Scenario s = make_scenario(orbit_state(6878e3, 0.9), truth, {5000.0, 8000.0},
                                     od_covariance(10.0, 0.01), &rng);
    ModelChoiceOptions options;
    options.refine = options_for(s);
    options.radial_thrust_test = test;
    options.radial_thrust_prior_odds = radial_thrust_prior_odds;
    options.fit_rejection_probability = fit_rejection_probability;
    return choose_maneuver_model(s.force_model, s.before, s.after,
                                 candidate_hypotheses(2400.0, accel * 2800.0, 1400.0), options);
  };
  const auto held_note = [](const ModelChoice& c) {
    const auto& notes = c.chosen().refinement.hypothesis.notes;
    return std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
      return n.find("radial thrust not significant") != n.npos;
    });
  };
  const Eigen::Vector3d along{0.0, 1e-4, 0.0};
  const ModelChoice held = choose(along, true, 11);
  ASSERT_EQ(held.chosen().model, ManeuverModel::LowThrust1);
  const BurnHypothesis& burn = held.chosen().refinement.hypothesis.burns[0];
  EXPECT_EQ(burn.dv_rtn_mps.x(), 0.0);
  EXPECT_TRUE(held_note(held));
  ASSERT_TRUE(held.chosen().refinement.sigmas[0].dv_mps.has_value());
  const double sigma_mps = *held.chosen().refinement.sigmas[0].dv_mps;
  EXPECT_LT(std::abs(burn.dv_rtn_mps.norm() - 0.28), 3.0 * sigma_mps)
      << burn.dv_rtn_mps.transpose() << " sigma " << sigma_mps;

  const ModelChoice free = choose(along, false, 11);
  ASSERT_EQ(free.chosen().model, ManeuverModel::LowThrust1);
  EXPECT_NE(free.chosen().refinement.hypothesis.burns[0].dv_rtn_mps.x(), 0.0);
  EXPECT_FALSE(held_note(free));

  const ModelChoice radial = choose(Eigen::Vector3d{1e-4, 1e-4, 0.0}, true, 11);
  ASSERT_EQ(radial.chosen().model, ManeuverModel::LowThrust1);
  EXPECT_NEAR(radial.chosen().refinement.hypothesis.burns[0].dv_rtn_mps.x(), 0.28, 0.1);
  EXPECT_FALSE(held_note(radial));

  // The other way round: a small radial part (0.056 m/s) that this noise draw makes look large,
  // the free fit 3.8 better in chi-square with 0.46 m/s. The held fit, 0.28 m/s, is not ruled
  // out (BIC weight 0.64): the sigmas cover it, and the note names it.
  const ModelChoice marginal = choose(Eigen::Vector3d{2e-5, 1e-4, 0.0}, true, 3);
  ASSERT_EQ(marginal.chosen().model, ManeuverModel::LowThrust1);
  const RefinementResult& kept = marginal.chosen().refinement;
  EXPECT_GT(kept.hypothesis.burns[0].dv_rtn_mps.x(), 0.1);
  EXPECT_FALSE(held_note(marginal));
  EXPECT_TRUE(std::any_of(kept.hypothesis.notes.begin(), kept.hypothesis.notes.end(),
                          [](const std::string& n) { return n.find("other fits 0.28") != n.npos; }))
      << "the held fit is one of the minima the sigmas cover";
  ASSERT_TRUE(kept.sigmas[0].dv_mps.has_value());
  EXPECT_LT(std::abs(kept.hypothesis.dv_total_mps() - std::hypot(0.056, 0.28)),
            2.0 * *kept.sigmas[0].dv_mps);

  // Under the operators' prior odds of radial thrust (0.01, ModelChoiceOptions::
  // radial_thrust_prior_odds) the same 3.8 of chi-square is under ln n + 2 ln 100 = 12.1: the
  // held fit is reported, and the note says what it was charged.
  const ModelChoice operational = choose(Eigen::Vector3d{2e-5, 1e-4, 0.0}, true, 3, 0.01);
  ASSERT_EQ(operational.chosen().model, ManeuverModel::LowThrust1);
  EXPECT_EQ(operational.chosen().refinement.hypothesis.burns[0].dv_rtn_mps.x(), 0.0);
  const auto& operational_notes = operational.chosen().refinement.hypothesis.notes;
  EXPECT_TRUE(
      std::any_of(operational_notes.begin(), operational_notes.end(), [](const std::string& n) {
        return n.find("radial thrust not significant") != n.npos &&
               n.find("2 ln(1/prior odds) = 12.10") != n.npos;
      }));
  ASSERT_TRUE(operational.chosen().refinement.sigmas[0].dv_mps.has_value());
  EXPECT_LT(std::abs(operational.chosen().refinement.hypothesis.dv_total_mps() - 0.28),
            3.0 * *operational.chosen().refinement.sigmas[0].dv_mps);

  // But not when holding it makes a fit that explains the ODs one that does not
  // (ModelChoiceOptions::fit_rejection_probability): with the rejection probability between the
  // free fit's chi-square tail probability and the held fit's, the free fit stays.
  const RefinementResult& held_fit = operational.chosen().refinement;
  const ModelChoice free_choice = choose(Eigen::Vector3d{2e-5, 1e-4, 0.0}, false, 3, 0.01);
  const RefinementResult& free_fit = free_choice.chosen().refinement;
  const double p_held = chi_square_survival(held_fit.chi2, held_fit.degrees_of_freedom);
  const double p_free = chi_square_survival(free_fit.chi2, free_fit.degrees_of_freedom);
  ASSERT_LT(p_held, p_free) << "held " << held_fit.chi2 << ", free " << free_fit.chi2;
  const ModelChoice demanded =
      choose(Eigen::Vector3d{2e-5, 1e-4, 0.0}, true, 3, 0.01, std::sqrt(p_held * p_free));
  ASSERT_EQ(demanded.chosen().model, ManeuverModel::LowThrust1);
  EXPECT_NE(demanded.chosen().refinement.hypothesis.burns[0].dv_rtn_mps.x(), 0.0);
  EXPECT_FALSE(held_note(demanded));
}

// An OD as argus simulate writes it (km, km/s), with its covariance: diagonal, 10 m and 2 mm/s
// per axis.
OrbitDetermination od(const char* epoch, const Eigen::Vector3d& position_km,
                      const Eigen::Vector3d& velocity_kms) {
  return OrbitDetermination{
      {astro::Epoch::from_utc_iso(epoch), position_km * 1e3, velocity_kms * 1e3},
      od_covariance(10.0, 0.002).diagonal().asDiagonal()};
}

// The pipeline's options for a maneuver with an OD inside: its integrator tolerance, and burns
// allowed up to the second post OD.
ModelChoiceOptions options_with_an_od_inside() {
  ModelChoiceOptions options;
  options.refine.integrator.relative_tolerance = 1e-10;
  options.refine.burns_before_post_od = 2;
  return options;
}

// The fit choose_maneuver_model chooses from `start` alone, which must be lowthrust-2.
RefinementResult chosen_two_arcs(astro::ForceModelPreset preset, const OrbitDetermination& before,
                                 const std::vector<OrbitDetermination>& after,
                                 const ManeuverHypothesis& start,
                                 const ModelChoiceOptions& options) {
  const ModelChoice choice =
      choose_maneuver_model(astro::make_force_model(preset), before, after, {start}, options);
  EXPECT_EQ(choice.chosen().model, ManeuverModel::LowThrust2);
  return choice.chosen().refinement;
}

// Two 2 h arcs 6 h apart in GEO, random directions, the first cut by an OD: argus simulate's
// lowthrust-2 scenario with an OD inside (seed 12, object 90002; 0.583 m/s, 10 m / 2 mm/s ODs),
// the prior OD and the three post ODs as simulate wrote them. Started from arcs near the fit the
// pipeline stopped at (the second lengthened), one refinement ends at its iteration limit at
// chi-square 52; refined again from its own arcs (refit_two_arcs_from_their_fit) it reaches the
// minimum the truth also leads to, 11.4 with 0.589 m/s (against 14.0 with 0.482 m/s where the
// pipeline stopped before).
TEST(ModelChoice, RefinesTwoArcsAgainFromTheirOwnFit) {
  const OrbitDetermination before =
      od("2026-03-01T08:00:00Z", {-33819.43556031689, 25177.327768411626, 32.52589570936556},
         {-1.836244184607613, -2.466431301559714, -0.002155798361318913});
  const std::vector<OrbitDetermination> after = {
      od("2026-03-01T16:00:00Z", {-4656.287274995446, -41909.08099426102, -41.28807582770406},
         {3.0557259858516828, -0.3396296656493837, -0.001033688442609042}),
      od("2026-03-02T00:00:00Z", {38534.1930636429, 17131.121770912483, 7.558524984966643},
         {-1.2489236830844486, 2.8094038724933355, 0.003116956496128497}),
      od("2026-03-02T08:00:00Z", {-34234.08405491546, 24625.141796651867, 33.27580082755491},
         {-1.7954461890270532, -2.495858276712265, -0.00201004101416542})};
  ManeuverHypothesis start;
  start.model = ManeuverModel::LowThrust2;
  start.burns = {
      {astro::Epoch::from_utc_iso("2026-03-01T14:53:12Z"), 5470.0, {0.2327, 0.081, -0.0957}},
      {astro::Epoch::from_utc_iso("2026-03-01T19:58:29Z"), 19320.0, {-0.1012, 0.1914, 0.0216}}};
  start.method = "the arcs the pipeline stopped at, the second lengthened";
  ModelChoiceOptions options = options_with_an_od_inside();
  const auto chosen_arcs = [&](bool refit) {
    options.refit_two_arcs_from_their_fit = refit;
    return chosen_two_arcs(astro::ForceModelPreset::Geo, before, after, start, options);
  };
  const RefinementResult once = chosen_arcs(false);
  const RefinementResult again = chosen_arcs(true);
  std::printf("two GEO arcs: once chi-square %.2f, %.4f m/s; again %.2f, %.4f m/s (truth 0.5830)\n",
              once.chi2, once.hypothesis.dv_total_mps(), again.chi2,
              again.hypothesis.dv_total_mps());
  EXPECT_GT(once.chi2, 20.0) << "52.5 when this was written";
  EXPECT_LT(again.chi2, 12.0) << "11.36 when this was written";
  EXPECT_NEAR(again.hypothesis.dv_total_mps(), 0.583, 0.02 * 0.583);
  EXPECT_EQ(again.status, RefineStatus::Converged) << again.termination;
}

// Two 30 min arcs 90 min apart in LEO, random directions, the second cut by an OD: argus
// simulate's lowthrust-2 scenario with an OD inside (seed 12, object 90014; 3.678 m/s, 10 m /
// 2 mm/s ODs), the prior OD and the three post ODs as simulate wrote them. Started from the arcs
// the pipeline stopped at before (its iteration limit), the first slid from the truth's 1800 s to
// 175 s: the refinement stays at that short, cheap end of the arc's valley, 3.42 m/s, its sigma
// linearised there. The profile of that arc (ModelChoiceOptions::profile_long_arcs) holds it at
// 350, 700 and 1400 s, finds the ODs fitted better along it, and the free fit from the best point
// goes on towards the truth.
TEST(ModelChoice, ProfilesAnArcTheOdsFixLooselyAndGoesOnAlongIt) {
  const OrbitDetermination before =
      od("2026-03-03T14:00:00Z", {4778.925594015689, 2045.5266424998958, 5160.676583567014},
         {-4.846500137786917, 4.952288499245415, 2.525153465103591});
  const std::vector<OrbitDetermination> after = {
      od("2026-03-03T16:00:00Z", {-1249.6587628353655, 5224.008692565837, 4980.159427129628},
         {-6.700807671303867, 1.133555052658503, -2.867100294958377}),
      od("2026-03-03T18:00:00Z", {-6171.689091423119, 3920.857054686836, 475.9006253279616},
         {-2.781978034676584, -3.6757724565789904, -5.761378557491083}),
      od("2026-03-03T20:00:00Z", {-5779.334354495861, -755.6924790145011, -4441.729337088008},
         {3.512144766319135, -5.353469692136036, -3.659196739990804})};
  ManeuverHypothesis start;
  start.model = ManeuverModel::LowThrust2;
  start.burns = {
      {astro::Epoch::from_utc_iso("2026-03-03T14:32:27.947Z"), 175.26, {1.4410, 0.1836, 0.6603}},
      {astro::Epoch::from_utc_iso("2026-03-03T15:49:13.122Z"), 1770.8, {1.0987, 1.4300, -0.2418}}};
  start.method = "the arcs the pipeline stopped at";
  constexpr double kTruthMps = 3.6782;
  ModelChoiceOptions options = options_with_an_od_inside();
  options.radial_thrust_prior_odds = 1.0;  // thrust in any direction, as simulated
  const auto chosen = [&](bool profile) {
    options.profile_long_arcs = profile;
    return chosen_two_arcs(astro::ForceModelPreset::Leo, before, after, start, options);
  };
  const RefinementResult without = chosen(false);
  const RefinementResult with = chosen(true);
  ASSERT_TRUE(without.dv_total_sigma_mps && with.dv_total_sigma_mps);
  std::printf(
      "two LEO arcs: without the profile chi-square %.2f, %.4f +- %.4f m/s; with it %.2f, %.4f "
      "+- %.4f m/s (truth %.4f)\n",
      without.chi2, without.hypothesis.dv_total_mps(), *without.dv_total_sigma_mps, with.chi2,
      with.hypothesis.dv_total_mps(), *with.dv_total_sigma_mps, kTruthMps);
  EXPECT_GT(std::abs(without.hypothesis.dv_total_mps() - kTruthMps),
            3.0 * *without.dv_total_sigma_mps)
      << "6.5 sigma low when this was written";
  EXPECT_LT(with.chi2, without.chi2 - 3.0);
  EXPECT_LT(std::abs(with.hypothesis.dv_total_mps() - kTruthMps), 2.0 * *with.dv_total_sigma_mps);
  EXPECT_LT(std::abs(with.hypothesis.dv_total_mps() - kTruthMps),
            0.5 * std::abs(without.hypothesis.dv_total_mps() - kTruthMps));
  EXPECT_TRUE(std::any_of(with.hypothesis.notes.begin(), with.hypothesis.notes.end(),
                          [](const std::string& n) { return n.find("held longer") != n.npos; }));
}

// The two arcs of lowthrust-2 (seed 001 eq. (13)), along T with an OD between them, in LEO:
// their radial parts trade against the arcs' centres and lengths and only add to |dv| (argus
// simulate's lowthrust-2 with an OD inside: 28 of 29 reports above the truth). Under the
// operators' prior odds both are held at zero, and the note says what that was charged.
TEST(ModelChoice, HoldsTheInsignificantRadialThrustOfTwoArcsAtZero) {
  const Eigen::Vector3d accel{0.0, 5e-4, 0.0};  // 0.9 m/s per 1800 s arc
  const ManeuverHypothesis truth = finite_burns({{4000.0, 1800.0, accel}, {8000.0, 1800.0, accel}});
  std::mt19937_64 rng(5);
  const Scenario s = make_scenario(orbit_state(6878e3, 0.9), truth, {7200.0, 14400.0, 21600.0},
                                   od_covariance(10.0, 0.01), &rng);
  ModelChoiceOptions options;
  options.refine = options_for(s);
  options.refine.burns_before_post_od = 2;
  options.radial_thrust_prior_odds = 0.01;
  // Started with radial parts of a fifth of the thrust.
  const Eigen::Vector3d start_accel{1e-4, 5e-4, 0.0};
  const ModelChoice choice = choose_maneuver_model(
      s.force_model, s.before, s.after,
      {finite_burns({{3800.0, 2000.0, start_accel}, {7900.0, 1600.0, start_accel}})}, options);
  ASSERT_EQ(choice.chosen().model, ManeuverModel::LowThrust2);
  const RefinementResult& r = choice.chosen().refinement;
  for (const BurnHypothesis& burn : r.hypothesis.burns) {
    EXPECT_EQ(burn.dv_rtn_mps.x(), 0.0) << burn.dv_rtn_mps.transpose();
  }
  EXPECT_TRUE(
      std::any_of(r.hypothesis.notes.begin(), r.hypothesis.notes.end(), [](const std::string& n) {
        return n.find("lowthrust-2: radial thrust not significant") != n.npos &&
               n.find("2 ln n + 2 x 2 ln(1/prior odds)") != n.npos;
      }));
  ASSERT_TRUE(r.dv_total_sigma_mps.has_value());
  EXPECT_LT(std::abs(r.hypothesis.dv_total_mps() - 1.8), 3.0 * *r.dv_total_sigma_mps)
      << r.hypothesis.dv_total_mps() << " +- " << *r.dv_total_sigma_mps;
}

TEST(ModelChoice, RefusesPriorOddsThatAreNotAPositiveNumber) {
  ModelChoiceOptions options;
  for (const double odds : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                            std::numeric_limits<double>::infinity()}) {
    options.radial_thrust_prior_odds = odds;
    EXPECT_THROW(choose_maneuver_model(nullptr, OrbitDetermination{}, {}, {}, {}, options),
                 std::invalid_argument)
        << odds;
  }
}

// A long cross-track burn over half a revolution, with a small radial part, whose starting
// impulse lies a revolution later (a cross-track impulse changes the plane the same at any
// revolution, so two ODs do not fix which). Spread into long burns about its own epoch, the
// impulse gives no start near the truth (argus simulate, LEO, random directions: chi-square 35
// against 5.5); about its epoch moved by the revolution, held at each arc and freed from the
// best, it does (ModelChoiceOptions::spread_at_other_revolutions).
TEST(ModelChoice, FindsALongCrossTrackBurnARevolutionFromItsImpulse) {
  const astro::CartesianState prior = orbit_state(6878e3, 0.9);
  const double period_s = astro::period_s(6878e3);
  const Eigen::Vector3d accel = Eigen::Vector3d{0.12, -0.03, -0.85} / (0.5 * period_s);
  const ManeuverHypothesis truth = finite_burns({{200.0, 0.5 * period_s, accel}});
  std::mt19937_64 rng(5);
  const Scenario s =
      make_scenario(prior, truth, {10800.0, 13000.0}, od_covariance(10.0, 0.01), &rng);
  auto choose = [&](bool other_revolutions) {
    ModelChoiceOptions options;
    options.refine = options_for(s);
    options.spread_at_other_revolutions = other_revolutions;
    const double centre_s = 200.0 + 0.25 * period_s + period_s;
    const Eigen::Vector3d impulse_dv = 0.64 * accel * 0.5 * period_s;
    return choose_maneuver_model(s.force_model, s.before, s.after,
                                 {impulses({{centre_s, impulse_dv}}),
                                  finite_burns({{centre_s - 150.0, 300.0, impulse_dv / 300.0}})},
                                 options);
  };
  const ModelChoice found = choose(true);
  ASSERT_EQ(found.chosen().model, ManeuverModel::LowThrust1);
  const RefinementResult& fit = found.chosen().refinement;
  const double true_dv = truth.dv_total_mps();
  ASSERT_TRUE(fit.sigmas[0].dv_mps.has_value());
  EXPECT_LT(std::abs(fit.hypothesis.dv_total_mps() - true_dv), 2.0 * *fit.sigmas[0].dv_mps)
      << fit.hypothesis.dv_total_mps() << " against " << true_dv;
  EXPECT_NEAR(fit.hypothesis.burns[0].start.seconds_since(kT0), 200.0, 0.1 * period_s);
  const ModelChoice own_epoch = choose(false);
  EXPECT_GT(own_epoch.chosen().bic, found.chosen().bic + 2.0)
      << to_string(own_epoch.chosen().model) << " "
      << own_epoch.chosen().refinement.hypothesis.dv_total_mps();
}

// The decision over fitted models (rank_model_fits): of fits the BIC cannot tell apart, the one
// with the fewest parameters, unless it needs more than four times the least dv among them (a
// long burn whose cross-track thrust cancels over a whole revolution, tied with a pair of
// impulses: the LEO scenario's case).
TEST(ModelChoice, RankingPrefersFewerParametersUnlessTheyCostFarMoreDv) {
  const auto fit = [](ManeuverModel model, double bic, double dv_mps) {
    ModelFit f;
    f.model = model;
    f.bic = bic;
    f.refinement.hypothesis =
        model == ManeuverModel::LowThrust1
            ? finite_burns({{1000.0, 5800.0, Eigen::Vector3d{0.0, 0.0, dv_mps / 5800.0}}})
            : impulses({{1000.0, {0.0, dv_mps / 2.0, 0.0}}, {4000.0, {0.0, dv_mps / 2.0, 0.0}}});
    return f;
  };
  ModelChoice cheap;
  cheap.fits = {fit(ManeuverModel::Impulsive2, 37.0, 0.51),
                fit(ManeuverModel::LowThrust1, 38.5, 1.5)};
  rank_model_fits(cheap, {});
  EXPECT_EQ(cheap.chosen().model, ManeuverModel::LowThrust1) << "tied, fewer parameters";
  EXPECT_TRUE(cheap.ambiguous);

  ModelChoice costly;
  costly.fits = {fit(ManeuverModel::LowThrust1, 38.5, 104.0),
                 fit(ManeuverModel::Impulsive2, 37.0, 0.51)};
  rank_model_fits(costly, {});
  EXPECT_EQ(costly.chosen().model, ManeuverModel::Impulsive2) << "tied, 200x the dv";
  EXPECT_TRUE(costly.ambiguous);
  EXPECT_TRUE(std::any_of(costly.notes.begin(), costly.notes.end(),
                          [](const std::string& n) { return n.find("passed over") != n.npos; }));

  ModelChoice clear;
  clear.fits = {fit(ManeuverModel::LowThrust1, 30.0, 104.0),
                fit(ManeuverModel::Impulsive2, 37.0, 0.51)};
  rank_model_fits(clear, {});
  EXPECT_EQ(clear.chosen().model, ManeuverModel::LowThrust1) << "not tied: the BIC decides";
  EXPECT_FALSE(clear.ambiguous);
}

// Restarts (choose_maneuver_model's `restarts`): not refined when one impulse already explains
// the ODs (restart_unless_impulse_p), refined when told never to skip, and the best fit of the
// model over all its starts is kept, saying which start it came from.
TEST(ModelChoice, RestartsRunOnlyWhenNoImpulseExplainsTheOds) {
  const ManeuverHypothesis truth = impulses({{1500.0, {0.0, 1.0, 0.3}}});
  std::mt19937_64 rng(7);
  const Scenario s = make_scenario(orbit_state(6878e3, 0.9), truth, {4000.0, 6500.0},
                                   od_covariance(10.0, 0.01), &rng);
  // A poor lowthrust-1 start (far from any burn that fits), and a restart near the impulse.
  ManeuverHypothesis poor = finite_burns({{100.0, 300.0, {3e-3, 0.0, 0.0}}});
  poor.method = "poor start";
  ManeuverHypothesis restart =
      finite_burns({{1350.0, 300.0, Eigen::Vector3d{0.0, 1.0, 0.3} / 300.0}});
  restart.method = "restart";
  ModelChoiceOptions options;
  options.refine = options_for(s);
  options.refined_long_burn_restarts = false;  // this test is about `restarts` alone
  options.off_track_spread_restarts = false;
  const std::vector<ManeuverHypothesis> initial = {truth, poor};
  const ModelChoice skipped =
      choose_maneuver_model(s.force_model, s.before, s.after, initial, {restart}, options);
  auto low_thrust_fit = [](const ModelChoice& c) {
    for (const ModelFit& f : c.fits) {
      if (f.model == ManeuverModel::LowThrust1) {
        return f;
      }
    }
    return ModelFit{};
  };
  EXPECT_EQ(skipped.chosen().model, ManeuverModel::Impulsive1);
  const ModelFit skipped_fit = low_thrust_fit(skipped);
  // The impulse explains the ODs, so only the converged-or-not poor start was refined.
  EXPECT_EQ(skipped_fit.start_method, "poor start");
  options.restart_unless_impulse_p = 0.0;  // never skip
  const ModelChoice restarted =
      choose_maneuver_model(s.force_model, s.before, s.after, initial, {restart}, options);
  const ModelFit restarted_fit = low_thrust_fit(restarted);
  // The poor start did not reach a determined minimum, so the restart was refined, and its
  // better fit is the one kept.
  EXPECT_FALSE(skipped_fit.refinement.status == RefineStatus::Converged &&
               skipped_fit.refinement.covariance.has_value());
  EXPECT_EQ(restarted_fit.start_method, "restart");
  EXPECT_LT(restarted_fit.bic, skipped_fit.bic);
}

// A refined impulse built by hand: parameters [x0 (6), epoch_s, dv_r, dv_t, dv_n], a diagonal
// covariance with sigma 10 s on the epoch and 1 cm/s on each dv component.
RefinementResult hand_made_impulse(double epoch_s, const Eigen::Vector3d& dv_rtn_mps, double chi2) {
  RefinementResult r;
  r.hypothesis = impulses({{epoch_s, dv_rtn_mps}});
  r.parameters = Eigen::VectorXd::Zero(10);
  r.parameters[6] = epoch_s;
  r.parameters.tail<3>() = dv_rtn_mps;
  Eigen::VectorXd variances = Eigen::VectorXd::Ones(10);
  variances[6] = 100.0;
  variances.tail<3>().setConstant(1e-4);
  r.covariance = Eigen::MatrixXd(variances.asDiagonal());
  r.sigmas = burn_sigmas_from_covariance(r.hypothesis.model, r.parameters, *r.covariance);
  r.dv_total_sigma_mps =
      dv_total_sigma_from_covariance(r.hypothesis.model, r.parameters, *r.covariance);
  r.chi2 = chi2;
  return r;
}

TEST(BurnSigmas, FromACovarianceArePropagatedToEveryReportedQuantity) {
  const RefinementResult r = hand_made_impulse(100.0, {0.0, 3.0, 4.0}, 5.0);
  ASSERT_EQ(r.sigmas.size(), 1U);
  EXPECT_DOUBLE_EQ(*r.sigmas[0].start_s, 10.0);
  EXPECT_NEAR(r.sigmas[0].dv_rtn_mps->y(), 0.01, 1e-15);
  // |dv| = 5 along (0, 0.6, 0.8): sigma^2 = (0.36 + 0.64) * 1e-4.
  EXPECT_NEAR(*r.sigmas[0].dv_mps, 0.01, 1e-15);
  EXPECT_THROW(burn_sigmas_from_covariance(ManeuverModel::Impulsive2, r.parameters, *r.covariance),
               std::invalid_argument);
  // One burn: the total's sigma is the burn's.
  EXPECT_NEAR(*r.dv_total_sigma_mps, *r.sigmas[0].dv_mps, 1e-15);
  EXPECT_THROW(
      dv_total_sigma_from_covariance(ManeuverModel::LowThrust1, r.parameters, *r.covariance),
      std::invalid_argument);
}

// Two arcs that share one orbit change trade dv against each other: with their dv errors
// correlated -0.9, the total is fixed better than the burns' sigmas in quadrature say
// (argus simulate's lowthrust-2 with an OD inside: the quadrature made every sigma look ~2 times
// too wide, rms normalised error 0.47-0.70).
TEST(BurnSigmas, OfTheTotalDvKeepTheBurnsCorrelation) {
  // Two along-track arcs, parameters [x0 (6), start_s, duration_s, a_r, a_t, a_n] per arc:
  // 1000 s at 1 mm/s^2 and 500 s at 2 mm/s^2, 1 m/s each, each arc's |dv| sigma 0.1 m/s.
  Eigen::VectorXd p = Eigen::VectorXd::Zero(16);
  p.segment<5>(6) << 100.0, 1000.0, 0.0, 1e-3, 0.0;
  p.segment<5>(11) << 5000.0, 500.0, 0.0, 2e-3, 0.0;
  Eigen::MatrixXd c = Eigen::MatrixXd::Identity(16, 16);
  const double s1 = 1e-4;  // m/s^2: 0.1 m/s over 1000 s
  const double s2 = 2e-4;  // m/s^2: 0.1 m/s over 500 s
  c(9, 9) = s1 * s1;
  c(14, 14) = s2 * s2;
  c(9, 14) = c(14, 9) = -0.9 * s1 * s2;
  c(7, 7) = c(12, 12) = 0.0;  // the durations held, for a closed form
  const std::vector<BurnSigmas> sigmas =
      burn_sigmas_from_covariance(ManeuverModel::LowThrust2, p, c);
  EXPECT_NEAR(*sigmas[0].dv_mps, 0.1, 1e-12);
  EXPECT_NEAR(*sigmas[1].dv_mps, 0.1, 1e-12);
  // var = 0.01 + 0.01 - 2 * 0.9 * 0.01 = 0.002
  EXPECT_NEAR(dv_total_sigma_from_covariance(ManeuverModel::LowThrust2, p, c), std::sqrt(0.002),
              1e-12);
  // A duration's own error counts through |a|: 10 s on the first arc at 1 mm/s^2 is 1 cm/s.
  c(7, 7) = 100.0;
  EXPECT_NEAR(dv_total_sigma_from_covariance(ManeuverModel::LowThrust2, p, c),
              std::sqrt(0.002 + 1e-4), 1e-12);
}

TEST(BurnSigmas, WidenOverOtherMinimaByTheirLikelihoodRatios) {
  // The reported minimum, and another 100 s earlier with 0.8 m/s of radial dv, 2.6 worse in
  // chi-square (the LEO scenario's case): weight exp(-1.3).
  RefinementResult reported = hand_made_impulse(1000.0, {0.0, 3.9, 0.0}, 5.0);
  const RefinementResult other = hand_made_impulse(900.0, {0.8, 3.9, 0.0}, 7.6);
  widen_over_other_minima(reported, {&other});
  const double w = std::exp(-1.3);
  // Epoch: (100 + w (100 + 100^2)) / (1 + w); radial dv: (1e-4 + w (1e-4 + 0.64)) / (1 + w).
  EXPECT_NEAR(*reported.sigmas[0].start_s, std::sqrt((100.0 + w * 10100.0) / (1.0 + w)), 1e-9);
  EXPECT_NEAR(reported.sigmas[0].dv_rtn_mps->x(), std::sqrt((1e-4 + w * 0.6401) / (1.0 + w)),
              1e-12);
  // Along-track: the two agree, its sigma stays.
  EXPECT_NEAR(reported.sigmas[0].dv_rtn_mps->y(), 0.01, 1e-12);
  // The reported values themselves do not move, and the note names the other minimum.
  EXPECT_DOUBLE_EQ(reported.hypothesis.burns[0].dv_rtn_mps.y(), 3.9);
  ASSERT_FALSE(reported.hypothesis.notes.empty());
  EXPECT_NE(reported.hypothesis.notes.back().find("other fits 3.9812 m/s"), std::string::npos)
      << reported.hypothesis.notes.back();

  // A minimum 10 worse in chi-square (weight 0.7 %) changes nothing.
  RefinementResult clear = hand_made_impulse(1000.0, {0.0, 3.9, 0.0}, 5.0);
  const RefinementResult far = hand_made_impulse(900.0, {0.8, 3.9, 0.0}, 15.0);
  widen_over_other_minima(clear, {&far});
  EXPECT_DOUBLE_EQ(*clear.sigmas[0].start_s, 10.0);
  EXPECT_TRUE(clear.hypothesis.notes.empty());

  // Two others: one mixture, normalised over all three weights.
  RefinementResult both = hand_made_impulse(1000.0, {0.0, 3.9, 0.0}, 5.0);
  const RefinementResult later = hand_made_impulse(1100.0, {-0.8, 3.9, 0.0}, 5.0);
  widen_over_other_minima(both, {&other, &later});
  EXPECT_NEAR(*both.sigmas[0].start_s,
              std::sqrt((100.0 + w * 10100.0 + 1.0 * 10100.0) / (1.0 + w + 1.0)), 1e-9);
  EXPECT_EQ(both.hypothesis.notes.size(), 1U);
}

// A fit with one parameter more than the reported one (a long burn's free radial thrust against
// the reported fit that holds it at zero) carries the BIC's weight, exp(-(dchi2 + ln n) / 2).
TEST(BurnSigmas, WidenWeighsAFitWithMoreParametersByItsBic) {
  RefinementResult reported = hand_made_impulse(1000.0, {0.0, 3.9, 0.0}, 5.0);
  RefinementResult richer = hand_made_impulse(900.0, {0.8, 3.9, 0.0}, 4.0);
  reported.residual_count = richer.residual_count = 18;
  reported.degrees_of_freedom = 8;
  richer.degrees_of_freedom = 7;
  widen_over_other_minima(reported, {&richer});
  const double w = std::exp(-0.5 * (-1.0 + std::log(18.0)));
  EXPECT_NEAR(*reported.sigmas[0].start_s, std::sqrt((100.0 + w * 10100.0) / (1.0 + w)), 1e-9);

  // With prior odds 0.2 against the parameter the reported fit holds (radial_thrust_prior_odds):
  // the charge -2 ln(0.2) joins ln n, and the weight is the prior odds times the BIC's.
  RefinementResult with_prior = hand_made_impulse(1000.0, {0.0, 3.9, 0.0}, 5.0);
  with_prior.residual_count = 18;
  with_prior.degrees_of_freedom = 8;
  widen_over_other_minima(with_prior, {&richer}, -2.0 * std::log(0.2));
  const double w_prior = 0.2 * w;
  EXPECT_NEAR(*with_prior.sigmas[0].start_s,
              std::sqrt((100.0 + w_prior * 10100.0) / (1.0 + w_prior)), 1e-9);
  // At the operators' 0.01 the richer fit's weight falls under kMinOtherMinimumWeight's 0.01:
  // nothing changes.
  RefinementResult operational = hand_made_impulse(1000.0, {0.0, 3.9, 0.0}, 5.0);
  operational.residual_count = 18;
  operational.degrees_of_freedom = 8;
  widen_over_other_minima(operational, {&richer}, -2.0 * std::log(0.01));
  EXPECT_DOUBLE_EQ(*operational.sigmas[0].start_s, 10.0);
  EXPECT_TRUE(operational.hypothesis.notes.empty());
  // Reported the other way round (the free fit kept, the held one the other minimum), the charge
  // raises the held fit's weight by the inverse odds.
  RefinementResult free_kept = hand_made_impulse(900.0, {0.8, 3.9, 0.0}, 4.0);
  RefinementResult held = hand_made_impulse(1000.0, {0.0, 3.9, 0.0}, 12.0);
  free_kept.residual_count = held.residual_count = 18;
  free_kept.degrees_of_freedom = 7;
  held.degrees_of_freedom = 8;
  widen_over_other_minima(free_kept, {&held}, -2.0 * std::log(0.2));
  const double w_held = std::exp(-0.5 * (8.0 - std::log(18.0) + 2.0 * std::log(0.2)));
  EXPECT_NEAR(*free_kept.sigmas[0].start_s, std::sqrt((100.0 + w_held * 10100.0) / (1.0 + w_held)),
              1e-9);
}

// A minimum that differs from the reported one across its dv direction: the reported long burn
// holds its radial thrust at zero, the other has 0.27 m/s of it (argus simulate's case, 0.766
// against 0.812 m/s). The covariance's |dv| sigma, linearised along (0, 1, 0), does not see the
// radial offset; the scalar mixture of the two |dv| does.
TEST(BurnSigmas, WidenCoversTheDvOfAMinimumAcrossTheDvDirection) {
  RefinementResult reported = hand_made_impulse(1000.0, {0.0, 0.766, 0.0}, 5.0);
  const RefinementResult other = hand_made_impulse(1000.0, {0.27, 0.766, 0.0}, 4.6);
  widen_over_other_minima(reported, {&other});
  const double w = std::exp(0.2);
  const double offset = std::hypot(0.27, 0.766) - 0.766;
  ASSERT_TRUE(reported.sigmas[0].dv_mps.has_value());
  EXPECT_NEAR(*reported.sigmas[0].dv_mps,
              std::sqrt((1e-4 + w * (1e-4 + offset * offset)) / (1.0 + w)), 1e-9);
  EXPECT_NEAR(reported.sigmas[0].dv_rtn_mps->y(), 0.01, 1e-12) << "components stay linearised";
}

// widen_dv_over_other_models: the chosen fit's |dv| sigma covers the other models' fits by their
// BIC weights; a family of exact fits, a fit that failed and one of the same dv do not count; a
// weakly determined fit, one at its iteration limit, or one whose sigma exceeds its dv counts with
// the chosen fit's own sigma; a mixture narrower than the chosen fit's own sigma changes nothing.
TEST(ModelChoice, WidensTheDvSigmaOverTheOtherModelsByTheirBicWeights) {
  const auto fit = [](ManeuverModel model, double bic, double dv_mps, double sigma_mps) {
    ModelFit f;
    f.model = model;
    f.bic = bic;
    f.refinement.status = RefineStatus::Converged;
    f.refinement.hypothesis =
        model == ManeuverModel::Impulsive1
            ? impulses({{1000.0, {dv_mps, 0.0, 0.0}}})
            : finite_burns({{1000.0, 2800.0, Eigen::Vector3d{dv_mps / 2800.0, 0.0, 0.0}}});
    BurnSigmas sigma;
    sigma.dv_mps = sigma_mps;
    f.refinement.sigmas = {sigma};
    f.refinement.dv_total_sigma_mps = sigma_mps;
    return f;
  };
  // The LEO scenario's case: an impulse of 0.32 m/s chosen, tied with a 0.5 m/s half-revolution
  // radial burn.
  ModelChoice choice;
  choice.fits = {fit(ManeuverModel::Impulsive1, 37.5, 0.32, 0.01),
                 fit(ManeuverModel::LowThrust1, 38.5, 0.50, 0.02)};
  ModelFit family = fit(ManeuverModel::Impulsive2, 37.0, 0.25, 0.01);
  family.refinement.underdetermined = true;
  ModelFit failed = fit(ManeuverModel::LowThrust2, 37.0, 0.9, 0.01);
  failed.refinement.status = RefineStatus::Failed;
  choice.fits.push_back(family);
  choice.fits.push_back(failed);
  choice.fits.push_back(fit(ManeuverModel::LowThrust2, 37.0, 0.32, 0.01));  // the same dv
  widen_dv_over_other_models(choice);
  const double w = std::exp(-0.5);
  const double expected = std::sqrt((1e-4 + w * (4e-4 + 0.18 * 0.18)) / (1.0 + w));
  const RefinementResult& chosen = choice.chosen().refinement;
  EXPECT_NEAR(*chosen.sigmas[0].dv_mps, expected, 1e-12);
  ASSERT_FALSE(chosen.hypothesis.notes.empty());
  EXPECT_NE(chosen.hypothesis.notes.back().find("lowthrust-1 0.5000 +- 0.0200 m/s"),
            std::string::npos)
      << chosen.hypothesis.notes.back();

  // Weakly determined, at the iteration limit (GEO, two 2 h arcs: the lowthrust-2 fit stopped at
  // chi-square 3.1 against the chosen impulsive-2's 9.2), and a sigma above the dv: the chosen
  // fit's own 0.01 stands in.
  enum class Other { Weak, Stopped, SigmaAboveDv };
  for (const Other kind : {Other::Weak, Other::Stopped, Other::SigmaAboveDv}) {
    ModelChoice flat;
    flat.fits = {
        fit(ManeuverModel::Impulsive1, 37.5, 0.32, 0.01),
        fit(ManeuverModel::LowThrust1, 38.5, 0.50, kind == Other::SigmaAboveDv ? 3e4 : 0.02)};
    flat.fits[1].refinement.weakly_determined = kind == Other::Weak;
    if (kind == Other::Stopped) {
      flat.fits[1].refinement.status = RefineStatus::NoConvergence;
    }
    widen_dv_over_other_models(flat);
    EXPECT_NEAR(*flat.chosen().refinement.sigmas[0].dv_mps,
                std::sqrt((1e-4 + w * (1e-4 + 0.18 * 0.18)) / (1.0 + w)), 1e-12);
  }

  // A close, sharper fit would narrow the mixture: the chosen sigma stays.
  ModelChoice close;
  close.fits = {fit(ManeuverModel::Impulsive1, 37.5, 0.32, 0.01),
                fit(ManeuverModel::LowThrust1, 37.5, 0.321, 0.001)};
  widen_dv_over_other_models(close);
  EXPECT_EQ(*close.chosen().refinement.sigmas[0].dv_mps, 0.01);
  EXPECT_TRUE(close.chosen().refinement.hypothesis.notes.empty());
}

// --- report conversion ----------------------------------------------------------------------

TEST(ReportBurns, CarriesBurnsAndSigmas) {
  ManeuverHypothesis h = finite_burns({{100.0, 50.0, Eigen::Vector3d{0.0, 2e-3, 0.0}}});
  BurnSigmas sigma;
  sigma.start_s = 3.0;
  sigma.duration_s = 4.0;
  sigma.dv_rtn_mps = Eigen::Vector3d{0.01, 0.02, 0.03};
  sigma.accel_mps2 = 1e-5;
  const std::vector<io::Burn> burns = to_report_burns(h, {sigma});
  ASSERT_EQ(burns.size(), 1U);
  EXPECT_EQ(burns[0].start, kT0.plus_seconds(100.0));
  EXPECT_DOUBLE_EQ(burns[0].duration_s, 50.0);
  EXPECT_NEAR(burns[0].dv_rtn_mps.y(), 0.1, 1e-15);
  ASSERT_TRUE(burns[0].accel_mps2.has_value());
  EXPECT_NEAR(*burns[0].accel_mps2, 2e-3, 1e-15);
  EXPECT_EQ(burns[0].sigma.start_s, 3.0);
  EXPECT_EQ(burns[0].sigma.duration_s, 4.0);
  EXPECT_EQ(burns[0].sigma.accel_mps2, 1e-5);
  const std::vector<io::Burn> impulse = to_report_burns(impulses({{5.0, {1, 2, 3}}}), {});
  EXPECT_FALSE(impulse[0].accel_mps2.has_value());
  EXPECT_FALSE(impulse[0].sigma.start_s.has_value());
  EXPECT_THROW(to_report_burns(h, {sigma, sigma}), std::invalid_argument);
}

}  // namespace
}  // namespace argus::maneuver
