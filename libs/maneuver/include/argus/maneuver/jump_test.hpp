#pragma once
// Jump detection between a prediction and a new orbit determination.
//
// Two tests share one result type:
//  * the skeleton's fixed thresholds on |dr| and |dv| (kept for comparison and for callers that
//    want a plain geometric gate);
//  * the statistical test of issue 4: the new OD is predicted from the previous one with the
//    orbit regime's force model, the previous OD's covariance is carried through the state
//    transition matrix and grown by a process-noise term for the forces the model gets wrong,
//    and the residual's squared Mahalanobis distance against (predicted + new) covariance is
//    compared with the chi-square quantile (6 degrees of freedom) of a configured false-alarm
//    probability. Under the no-maneuver hypothesis and Gaussian OD errors that distance is
//    chi-square distributed with 6 dof (Bar-Shalom, Li & Kirubarajan, "Estimation with
//    Applications to Tracking and Navigation", 2001, sec. 5.4: normalised innovation squared).
#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>

#include "argus/astro/force_model.hpp"
#include "argus/astro/propagator.hpp"
#include "argus/astro/state.hpp"

namespace argus::maneuver {

struct FixedThresholds {
  double position_m = 5000.0;  // |dr| above this is a jump
  double velocity_mps = 5.0;   // |dv| above this is a jump
};

// The six residual components in RTN, in this order, as the test names them.
inline constexpr std::array<std::string_view, 6> kRtnComponentNames = {
    "radial",          "along-track",          "cross-track",
    "radial-velocity", "along-track-velocity", "cross-track-velocity"};

struct JumpTestResult {
  std::string test = "fixed-thresholds";  // "fixed-thresholds" | "mahalanobis"
  Eigen::Vector3d position_residual_rtn_m = Eigen::Vector3d::Zero();  // observed - predicted
  Eigen::Vector3d velocity_residual_rtn_mps = Eigen::Vector3d::Zero();
  double position_residual_m = 0.0;
  double velocity_residual_mps = 0.0;
  // Squared Mahalanobis distance r^T C^-1 r of the 6-vector residual (see residual_chi2); the
  // statistic the report's fit.chi2_before carries.
  double chi2 = 0.0;
  double distance = 0.0;        // sqrt(chi2), in "sigmas"
  double threshold_chi2 = 0.0;  // the chi-square quantile chi2 was compared with (mahalanobis)
  // Each RTN component's share of chi2: r_i (C^-1 r)_i in RTN (they sum to chi2; correlations
  // can make one slightly negative), in kRtnComponentNames order.
  std::array<double, 6> chi2_contribution_rtn{};
  bool is_jump = false;
  // What drove the distance: fixed thresholds: "position", "velocity", "position+velocity" or
  // "none"; mahalanobis: the RTN components that make up 80 % of chi2, largest first, joined by
  // '+' (e.g. "along-track+radial-velocity").
  std::string driver = "none";
};

// Residual of `observed` against `predicted` (same epoch, same frame), expressed in the RTN
// frame of `predicted`.
struct RtnResidual {
  Eigen::Vector3d position_m;
  Eigen::Vector3d velocity_mps;
};
RtnResidual rtn_residual(const astro::CartesianState& predicted,
                         const astro::CartesianState& observed);

// r^T C^-1 r of the inertial 6-vector residual (observed - predicted) against covariance C
// (the sum of predicted and observed covariances). C must be symmetric positive definite;
// returns nullopt when it is not (numerically singular).
std::optional<double> residual_chi2(const astro::CartesianState& predicted,
                                    const astro::CartesianState& observed,
                                    const astro::Matrix6d& covariance);

JumpTestResult test_jump_fixed_thresholds(const astro::CartesianState& predicted,
                                          const astro::CartesianState& observed,
                                          const astro::Matrix6d& residual_covariance,
                                          const FixedThresholds& thresholds);

// The statistical test on a given prediction: residual_covariance is the inertial (GCRF)
// covariance of the residual (predicted + new). A jump when chi2 > threshold_chi2. A covariance
// that is not positive definite gives chi2 = +infinity (a jump): the test cannot vouch for the
// pair, and an operator should look at it.
JumpTestResult test_jump_mahalanobis(const astro::CartesianState& predicted,
                                     const astro::CartesianState& observed,
                                     const astro::Matrix6d& residual_covariance,
                                     double threshold_chi2);

// Orbit regimes, each with its own dynamics and default uncertainties.
enum class OrbitRegime : std::uint8_t { Leo, Meo, Geo, Heo };
std::string_view to_string(OrbitRegime regime);
std::optional<OrbitRegime> parse_orbit_regime(std::string_view text);
// From the osculating elements of a GCRF state: HEO when e >= 0.25; otherwise LEO when the
// semi-major axis is below R_E + 2000 km, GEO within 2000 km of the geosynchronous radius
// (42164 km), MEO in between and beyond (the usual catalog convention, e.g. ESA's Space
// Environment Report orbit classes).
OrbitRegime classify_regime(const astro::CartesianState& state_gcrf);
// The force model preset a regime is predicted with: LEO -> Leo (EGM96 12x12, drag, Sun, Moon);
// MEO, GEO, HEO -> Geo (EGM96 8x8, Sun, Moon, SRP).
astro::ForceModelPreset regime_force_model(OrbitRegime regime);

// Per-regime uncertainties.
struct RegimeNoise {
  // 1-sigma OD errors in the RTN frame of the OD, used when an OD carries no covariance.
  Eigen::Vector3d od_position_sigma_rtn_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d od_velocity_sigma_rtn_mps = Eigen::Vector3d::Zero();
  // 1-sigma of an unmodelled acceleration (drag and SRP mismodelling, truncated gravity),
  // constant in RTN over one prediction gap: the process noise.
  Eigen::Vector3d unmodelled_accel_sigma_rtn_mps2 = Eigen::Vector3d::Zero();
};
// The defaults, and why:
//  LEO  OD 30/100/30 m, 0.1/0.03/0.03 m/s RTN: typical of a radar OD of a LEO object (along-
//       track worst, coupled to radial velocity). Unmodelled along-track 1e-7 m/s^2: Harris-
//       Priester has no solar-flux input, and its density is off by ~30 % against real
//       thermospheres (Vallado & Finkleman 2014, Acta Astronautica 95); drag on 0.01 m^2/kg at
//       450 km is ~3e-7 m/s^2. Radial and cross-track 1e-8 m/s^2: the 12x12 truncation and
//       unmodelled tides.
//  MEO  OD 20/100/50 m, 0.02/0.005/0.005 m/s; unmodelled 5e-9 m/s^2: 10 % of the SRP on
//       0.01 m^2/kg (4.6e-8 m/s^2 at 1 AU), the cannonball model's usual error.
//  GEO  OD 100/500/200 m, 0.04/0.01/0.015 m/s (a GEO OD's along-track error dominates, coupled
//       to radial velocity through n = 7.3e-5 rad/s); unmodelled 5e-9 m/s^2 (SRP, as MEO).
//  HEO  OD 200/1000/200 m, 0.1/0.05/0.05 m/s; unmodelled 3e-8 m/s^2: drag at perigee on top of
//       SRP.
RegimeNoise default_regime_noise(OrbitRegime regime);

struct StatisticalTestSettings {
  // Probability that a quiet OD pair is flagged (per pair); sets the chi-square quantile.
  double false_alarm_probability = 1e-4;
  // The dynamics of the prediction; nullopt: the regime's (regime_force_model).
  std::optional<astro::ForceModelPreset> force_model;
  // The STM that carries the covariance: true, that of point mass + J2, integrated along its
  // own trajectory from the prior OD (approximate_stm_integrator), beside the full model's
  // propagation of the state (which the predicted state always is); false, the full model's
  // variational equations. The full model's partials cost most of a LEO prediction (the 12x12
  // field's, numerically differentiated drag, Sun and Moon), and even J2 partials carried on
  // every step of the full model's propagation cost a fifth of it, while the J2 STM is within
  // 1.2e-4 of the full one after 6 h at 500 km, its predicted covariance within 2.1e-4, and a
  // 3-sigma Mahalanobis distance moves by 5e-5 (jump_test_statistical_test.cpp measures it; J2
  // partials along the full model's trajectory, the previous approximation: 1.2e-3, 2.4e-3 and
  // 6e-6).
  bool approximate_stm = true;
  std::array<RegimeNoise, 4> regimes = {
      default_regime_noise(OrbitRegime::Leo), default_regime_noise(OrbitRegime::Meo),
      default_regime_noise(OrbitRegime::Geo), default_regime_noise(OrbitRegime::Heo)};
  const RegimeNoise& noise(OrbitRegime regime) const {
    return regimes[static_cast<std::size_t>(regime)];
  }
  RegimeNoise& noise(OrbitRegime regime) { return regimes[static_cast<std::size_t>(regime)]; }
};

// One OD as the test sees it: GCRF state, covariance if the OD gave one, and the object's
// ballistic coefficients if it gave them (else the force model's defaults).
struct OdSample {
  astro::CartesianState state;
  std::optional<astro::Matrix6d> covariance;
  std::optional<double> drag_m2kg;
  std::optional<double> srp_m2kg;
};

struct Prediction {
  astro::CartesianState state;
  astro::Matrix6d covariance = astro::Matrix6d::Zero();  // Phi P Phi^T + process noise
  astro::Matrix6d process_noise = astro::Matrix6d::Zero();
  astro::Matrix6d stm = astro::Matrix6d::Identity();
  OrbitRegime regime = OrbitRegime::Leo;
  astro::ForceModelPreset force_model = astro::ForceModelPreset::Leo;
};

// Process noise of a constant unmodelled acceleration a (1-sigma per RTN axis of the state at
// the start, `accel_sigma_rtn_mps2`) over a gap of `gap_s`: Q = G S G^T with
// G = int_0^T Phi(T, tau) B(tau) dtau approximated by the trapezoid rule on its end points,
// G ~ |T|/2 (Phi(T, 0) B_0 + B_T), B = [0; R_rtn^T] (acceleration into velocity). The rule is
// exact for the secular part of the integrand, which is linear in tau: an along-track
// acceleration a gives the along-track drift -3/2 a T^2 of Clohessy-Wiltshire theory.
astro::Matrix6d unmodelled_acceleration_noise(const astro::CartesianState& start,
                                              const astro::CartesianState& end,
                                              const astro::Matrix6d& stm, double gap_s,
                                              const Eigen::Vector3d& accel_sigma_rtn_mps2);

// The integrator of the approximate STM (StatisticalTestSettings::approximate_stm): `settings`
// (the detector's) with multistep order 12 for the state and the STM and a relative tolerance of
// at least 1e-7. Why: the point-mass + J2 STM is itself 1e-4 from the full model's after 6 h in
// LEO, so its integration need only be well below that, and at 1e-7 the Stormer-Cowell step is
// ~2.4x the one at 1e-12 (tolerance^(1/13)): the J2 propagation with its STM then costs a
// third of the full model's propagation of the state (callgrind, `argus detect`, LEO). Measured
// on a 400 km orbit against DOP853 at 1e-14 (largest element, relative):
// 1e-6 over a day, 2e-5 over the 10-day longest gap (10 days at order 10 and 1e-8: 5e-5; at
// order 12 and 1e-6: 1.2e-4).
astro::IntegratorSettings approximate_stm_integrator(astro::IntegratorSettings settings);

// The statistical test with its own prediction. Thread-safe: propagators are built per
// (force model, ballistic coefficients) once and cached behind a mutex.
class JumpDetector {
 public:
  explicit JumpDetector(StatisticalTestSettings settings,
                        astro::IntegratorSettings integrator = {});

  const StatisticalTestSettings& settings() const { return settings_; }
  // chi-square quantile, 6 dof, at settings().false_alarm_probability.
  double threshold_chi2() const { return threshold_chi2_; }
  // The OD's covariance, or the regime's default RTN sigmas rotated into GCRF.
  astro::Matrix6d od_covariance(const OdSample& od) const;
  // `from` predicted to `to` with the regime's dynamics; covariance through the STM plus the
  // regime's process noise.
  Prediction predict(const OdSample& from, astro::Epoch to) const;
  // Predict `from` to `to`'s epoch and test.
  JumpTestResult test(const OdSample& from, const OdSample& to) const;
  JumpTestResult test(const Prediction& prediction, const OdSample& to) const;
  // The propagator predict() uses for `from` (for estimators that must use the same dynamics).
  const astro::Propagator& propagator_for(const OdSample& from) const;

 private:
  using PropagatorKey = std::tuple<int, double, double>;  // preset, drag, srp
  // Whether predictions under `preset` take the point-mass + J2 STM (settings_.approximate_stm).
  bool approximates_stm(astro::ForceModelPreset preset) const;
  StatisticalTestSettings settings_;
  astro::IntegratorSettings integrator_;
  double threshold_chi2_ = 0.0;
  mutable std::mutex mutex_;
  mutable std::map<PropagatorKey, std::unique_ptr<astro::Propagator>> propagators_;
  astro::Propagator stm_propagator_;  // point mass + J2: the approximate STM
};

}  // namespace argus::maneuver
