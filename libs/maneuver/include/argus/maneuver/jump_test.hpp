#pragma once
// Jump detection between a prediction and a new orbit determination.
//
// The walking skeleton's test compares the RTN residual of the new OD against the prior OD
// propagated to its epoch with fixed thresholds (position and velocity). The statistical test
// (Mahalanobis distance against a chi-square quantile, issue 4) will sit beside it with the same
// result type.
#include <Eigen/Dense>
#include <optional>
#include <string>

#include "argus/astro/state.hpp"

namespace argus::maneuver {

struct FixedThresholds {
  double position_m = 5000.0;  // |dr| above this is a jump
  double velocity_mps = 5.0;   // |dv| above this is a jump
};

struct JumpTestResult {
  Eigen::Vector3d position_residual_rtn_m = Eigen::Vector3d::Zero();  // observed - predicted
  Eigen::Vector3d velocity_residual_rtn_mps = Eigen::Vector3d::Zero();
  double position_residual_m = 0.0;
  double velocity_residual_mps = 0.0;
  // Whitened chi-square of the 6-vector residual (see residual_chi2); the statistic the
  // report's fit.chi2_before carries.
  double chi2 = 0.0;
  bool is_jump = false;
  // What drove the verdict: "position", "velocity", "position+velocity" or "none".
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

}  // namespace argus::maneuver
