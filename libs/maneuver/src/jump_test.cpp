#include "argus/maneuver/jump_test.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "argus/astro/constants.hpp"
#include "argus/astro/elements.hpp"
#include "argus/astro/frames.hpp"
#include "argus/maneuver/chi_square.hpp"

namespace argus::maneuver {
namespace {

// blockdiag(R, R): a 6-vector (r, v) from GCRF into the RTN axes R (rows = R, T, N).
astro::Matrix6d block_rotation(const Eigen::Matrix3d& rotation) {
  astro::Matrix6d m = astro::Matrix6d::Zero();
  m.topLeftCorner<3, 3>() = rotation;
  m.bottomRightCorner<3, 3>() = rotation;
  return m;
}

// The RTN components that make up `share` of chi2, largest first.
std::string dominant_components(const std::array<double, 6>& contribution, double chi2) {
  std::array<int, 6> order{};
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return contribution[static_cast<std::size_t>(a)] > contribution[static_cast<std::size_t>(b)];
  });
  std::string driver;
  double sum = 0.0;
  for (const int k : order) {
    const double c = contribution[static_cast<std::size_t>(k)];
    if (c <= 0.0) {
      break;
    }
    driver +=
        (driver.empty() ? "" : "+") + std::string(kRtnComponentNames[static_cast<std::size_t>(k)]);
    sum += c;
    if (sum >= 0.8 * chi2) {
      break;
    }
  }
  return driver.empty() ? "none" : driver;
}

// Ballistic coefficients quantised to three significant digits for the propagator cache: a
// 0.1 % change of A/m moves a 12 h LEO prediction by far less than any OD's noise, and it keeps
// the cache small when every OD carries a slightly different estimate.
double quantise(double value) {
  if (!(value > 0.0)) {
    return 0.0;
  }
  const double scale = std::pow(10.0, std::floor(std::log10(value)) - 2.0);
  return std::round(value / scale) * scale;
}

}  // namespace

RtnResidual rtn_residual(const astro::CartesianState& predicted,
                         const astro::CartesianState& observed) {
  const Eigen::Matrix3d to_rtn = astro::rtn_frame(predicted.position_m, predicted.velocity_mps);
  return {to_rtn * (observed.position_m - predicted.position_m),
          to_rtn * (observed.velocity_mps - predicted.velocity_mps)};
}

std::optional<double> residual_chi2(const astro::CartesianState& predicted,
                                    const astro::CartesianState& observed,
                                    const astro::Matrix6d& covariance) {
  const astro::Vector6d residual = observed.as_vector() - predicted.as_vector();
  // LDLT copes with the wide dynamic range of position (m^2) and velocity (m^2/s^2) variances;
  // a non-positive pivot means the covariance carries no information in some direction.
  const Eigen::LDLT<astro::Matrix6d> ldlt(covariance);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive() ||
      (ldlt.vectorD().array() <= 0.0).any()) {
    return std::nullopt;
  }
  return residual.dot(ldlt.solve(residual));
}

JumpTestResult test_jump_fixed_thresholds(const astro::CartesianState& predicted,
                                          const astro::CartesianState& observed,
                                          const astro::Matrix6d& residual_covariance,
                                          const FixedThresholds& thresholds) {
  JumpTestResult result;
  const RtnResidual residual = rtn_residual(predicted, observed);
  result.position_residual_rtn_m = residual.position_m;
  result.velocity_residual_rtn_mps = residual.velocity_mps;
  result.position_residual_m = residual.position_m.norm();
  result.velocity_residual_mps = residual.velocity_mps.norm();
  result.chi2 = residual_chi2(predicted, observed, residual_covariance).value_or(0.0);
  result.distance = std::sqrt(result.chi2);
  const bool position_jump = result.position_residual_m > thresholds.position_m;
  const bool velocity_jump = result.velocity_residual_mps > thresholds.velocity_mps;
  result.is_jump = position_jump || velocity_jump;
  if (position_jump && velocity_jump) {
    result.driver = "position+velocity";
  } else if (position_jump) {
    result.driver = "position";
  } else if (velocity_jump) {
    result.driver = "velocity";
  }
  return result;
}

JumpTestResult test_jump_mahalanobis(const astro::CartesianState& predicted,
                                     const astro::CartesianState& observed,
                                     const astro::Matrix6d& residual_covariance,
                                     double threshold_chi2) {
  JumpTestResult result;
  result.test = "mahalanobis";
  result.threshold_chi2 = threshold_chi2;
  const Eigen::Matrix3d to_rtn = astro::rtn_frame(predicted.position_m, predicted.velocity_mps);
  const astro::Matrix6d rotation = block_rotation(to_rtn);
  const astro::Vector6d residual_rtn = rotation * (observed.as_vector() - predicted.as_vector());
  result.position_residual_rtn_m = residual_rtn.head<3>();
  result.velocity_residual_rtn_mps = residual_rtn.tail<3>();
  result.position_residual_m = result.position_residual_rtn_m.norm();
  result.velocity_residual_mps = result.velocity_residual_rtn_mps.norm();
  // The distance is frame-independent; solving in RTN gives the per-component shares directly.
  // Position and velocity variances differ by ~1e8: scale to unit diagonal before factoring.
  const astro::Matrix6d covariance_rtn = rotation * residual_covariance * rotation.transpose();
  const astro::Vector6d diagonal = covariance_rtn.diagonal();
  if ((diagonal.array() <= 0.0).any() || !diagonal.allFinite() || !residual_rtn.allFinite()) {
    result.chi2 = std::numeric_limits<double>::infinity();
  } else {
    const astro::Vector6d scale = diagonal.cwiseSqrt().cwiseInverse();
    const astro::Matrix6d correlation = scale.asDiagonal() * covariance_rtn * scale.asDiagonal();
    const astro::Vector6d scaled_residual = scale.cwiseProduct(residual_rtn);
    const Eigen::LDLT<astro::Matrix6d> ldlt(correlation);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive() ||
        (ldlt.vectorD().array() <= 1e-14).any()) {
      result.chi2 = std::numeric_limits<double>::infinity();
    } else {
      const astro::Vector6d whitened = ldlt.solve(scaled_residual);
      for (std::size_t i = 0; i < 6; ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        result.chi2_contribution_rtn[i] = scaled_residual(k) * whitened(k);
      }
      result.chi2 = scaled_residual.dot(whitened);
    }
  }
  result.distance = std::sqrt(result.chi2);
  result.is_jump = !(result.chi2 <= threshold_chi2);
  result.driver = std::isfinite(result.chi2)
                      ? dominant_components(result.chi2_contribution_rtn, result.chi2)
                      : "covariance-not-positive-definite";
  return result;
}

std::string_view to_string(OrbitRegime regime) {
  switch (regime) {
    case OrbitRegime::Leo:
      return "leo";
    case OrbitRegime::Meo:
      return "meo";
    case OrbitRegime::Geo:
      return "geo";
    case OrbitRegime::Heo:
      return "heo";
  }
  return "leo";
}

std::optional<OrbitRegime> parse_orbit_regime(std::string_view text) {
  for (const auto regime :
       {OrbitRegime::Leo, OrbitRegime::Meo, OrbitRegime::Geo, OrbitRegime::Heo}) {
    if (text == to_string(regime)) {
      return regime;
    }
  }
  return std::nullopt;
}

OrbitRegime classify_regime(const astro::CartesianState& state_gcrf) {
  constexpr double kLeoLimit_m = astro::constants::kEarthRadius_m + 2000e3;
  constexpr double kGeosynchronousRadius_m = 42164e3;
  const astro::KeplerianElements elements = astro::keplerian_from_cartesian(state_gcrf.as_vector());
  if (!(elements.eccentricity < 0.25) || !(elements.semi_major_axis_m > 0.0)) {
    return OrbitRegime::Heo;
  }
  if (elements.semi_major_axis_m < kLeoLimit_m) {
    return OrbitRegime::Leo;
  }
  if (std::abs(elements.semi_major_axis_m - kGeosynchronousRadius_m) < 2000e3) {
    return OrbitRegime::Geo;
  }
  return OrbitRegime::Meo;
}

astro::ForceModelPreset regime_force_model(OrbitRegime regime) {
  return regime == OrbitRegime::Leo ? astro::ForceModelPreset::Leo : astro::ForceModelPreset::Geo;
}

RegimeNoise default_regime_noise(OrbitRegime regime) {
  RegimeNoise noise;
  switch (regime) {
    case OrbitRegime::Leo:
      noise.od_position_sigma_rtn_m = {30.0, 100.0, 30.0};
      noise.od_velocity_sigma_rtn_mps = {0.1, 0.03, 0.03};
      noise.unmodelled_accel_sigma_rtn_mps2 = {1e-8, 1e-7, 1e-8};
      break;
    case OrbitRegime::Meo:
      noise.od_position_sigma_rtn_m = {20.0, 100.0, 50.0};
      noise.od_velocity_sigma_rtn_mps = {0.02, 0.005, 0.005};
      noise.unmodelled_accel_sigma_rtn_mps2 = Eigen::Vector3d::Constant(5e-9);
      break;
    case OrbitRegime::Geo:
      noise.od_position_sigma_rtn_m = {100.0, 500.0, 200.0};
      noise.od_velocity_sigma_rtn_mps = {0.04, 0.01, 0.015};
      noise.unmodelled_accel_sigma_rtn_mps2 = Eigen::Vector3d::Constant(5e-9);
      break;
    case OrbitRegime::Heo:
      noise.od_position_sigma_rtn_m = {200.0, 1000.0, 200.0};
      noise.od_velocity_sigma_rtn_mps = {0.1, 0.05, 0.05};
      noise.unmodelled_accel_sigma_rtn_mps2 = Eigen::Vector3d::Constant(3e-8);
      break;
  }
  return noise;
}

astro::Matrix6d unmodelled_acceleration_noise(const astro::CartesianState& start,
                                              const astro::CartesianState& end,
                                              const astro::Matrix6d& stm, double gap_s,
                                              const Eigen::Vector3d& accel_sigma_rtn_mps2) {
  // B(tau): RTN acceleration -> d(velocity); the RTN axes turn with the orbit, so B_0 and B_T
  // use the frames at either end.
  Eigen::Matrix<double, 6, 3> b_start = Eigen::Matrix<double, 6, 3>::Zero();
  Eigen::Matrix<double, 6, 3> b_end = Eigen::Matrix<double, 6, 3>::Zero();
  b_start.bottomRows<3>() = astro::rtn_frame(start.position_m, start.velocity_mps).transpose();
  b_end.bottomRows<3>() = astro::rtn_frame(end.position_m, end.velocity_mps).transpose();
  const Eigen::Matrix<double, 6, 3> gamma = 0.5 * std::abs(gap_s) * (stm * b_start + b_end);
  const Eigen::Vector3d variance = accel_sigma_rtn_mps2.cwiseProduct(accel_sigma_rtn_mps2);
  return gamma * variance.asDiagonal() * gamma.transpose();
}

astro::IntegratorSettings approximate_stm_integrator(astro::IntegratorSettings settings) {
  settings.multistep_order = 12;
  settings.multistep_stm_order = 12;
  settings.relative_tolerance = std::max(settings.relative_tolerance, 1e-7);
  return settings;
}

JumpDetector::JumpDetector(StatisticalTestSettings settings, astro::IntegratorSettings integrator)
    : settings_(std::move(settings)),
      integrator_(integrator),
      threshold_chi2_(chi_square_quantile_upper(settings_.false_alarm_probability, 6)),
      stm_propagator_(astro::make_force_model(astro::ForceModelPreset::J2),
                      approximate_stm_integrator(integrator)) {}

bool JumpDetector::approximates_stm(astro::ForceModelPreset preset) const {
  // Two-body and J2 are their own point-mass + J2 approximation.
  return settings_.approximate_stm && preset != astro::ForceModelPreset::TwoBody &&
         preset != astro::ForceModelPreset::J2;
}

astro::Matrix6d JumpDetector::od_covariance(const OdSample& od) const {
  if (od.covariance) {
    return *od.covariance;
  }
  const RegimeNoise& noise = settings_.noise(classify_regime(od.state));
  astro::Vector6d sigma;
  sigma << noise.od_position_sigma_rtn_m, noise.od_velocity_sigma_rtn_mps;
  const astro::Matrix6d from_rtn =
      block_rotation(astro::rtn_frame(od.state.position_m, od.state.velocity_mps)).transpose();
  const astro::Vector6d variance = sigma.cwiseProduct(sigma);
  return from_rtn * variance.asDiagonal() * from_rtn.transpose();
}

const astro::Propagator& JumpDetector::propagator_for(const OdSample& from) const {
  const astro::ForceModelPreset preset =
      settings_.force_model.value_or(regime_force_model(classify_regime(from.state)));
  const astro::ObjectParameters defaults;
  const double drag = quantise(from.drag_m2kg.value_or(defaults.drag_m2kg));
  const double srp = quantise(from.srp_m2kg.value_or(defaults.srp_m2kg));
  const PropagatorKey key{static_cast<int>(preset), drag, srp};
  const std::lock_guard lock(mutex_);
  auto it = propagators_.find(key);
  if (it == propagators_.end()) {
    auto model = astro::make_force_model(preset, astro::ObjectParameters{drag, srp});
    if (approximates_stm(preset)) {
      model = astro::with_approximate_partials(
          std::move(model), astro::make_force_model(astro::ForceModelPreset::J2));
    }
    auto propagator = std::make_unique<astro::Propagator>(std::move(model), integrator_);
    it = propagators_.emplace(key, std::move(propagator)).first;
  }
  return *it->second;  // map nodes are stable; entries are never erased
}

Prediction JumpDetector::predict(const OdSample& from, astro::Epoch to) const {
  Prediction prediction;
  prediction.regime = classify_regime(from.state);
  prediction.force_model = settings_.force_model.value_or(regime_force_model(prediction.regime));
  const astro::Propagator& propagator = propagator_for(from);
  astro::StateWithStm propagated;
  if (approximates_stm(prediction.force_model)) {
    // The state with the full model, the STM from point mass + J2 along its own trajectory:
    // two propagations, of which the STM's is cheap (J2 costs nanoseconds, and its step is the
    // longer one of a degree-8 field), instead of 36 variational equations carried on every
    // step of the full model's (see StatisticalTestSettings::approximate_stm).
    propagated.state = propagator.propagate_to(from.state, to);
    propagated.stm = stm_propagator_.propagate_with_stm(from.state, to).stm;
  } else {
    propagated = propagator.propagate_with_stm(from.state, to);
  }
  prediction.state = propagated.state;
  prediction.stm = propagated.stm;
  prediction.process_noise = unmodelled_acceleration_noise(
      from.state, propagated.state, propagated.stm, to.seconds_since(from.state.epoch),
      settings_.noise(prediction.regime).unmodelled_accel_sigma_rtn_mps2);
  const astro::Matrix6d carried = propagated.stm * od_covariance(from) * propagated.stm.transpose();
  prediction.covariance = carried + prediction.process_noise;
  return prediction;
}

JumpTestResult JumpDetector::test(const Prediction& prediction, const OdSample& to) const {
  return test_jump_mahalanobis(prediction.state, to.state,
                               prediction.covariance + od_covariance(to), threshold_chi2_);
}

JumpTestResult JumpDetector::test(const OdSample& from, const OdSample& to) const {
  return test(predict(from, to.state.epoch), to);
}

}  // namespace argus::maneuver
