#include "argus/maneuver/jump_test.hpp"

#include "argus/astro/frames.hpp"

namespace argus::maneuver {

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

}  // namespace argus::maneuver
