// Tests of the skeleton's fixed-threshold jump test and the velocity-difference impulse.
#include "argus/maneuver/jump_test.hpp"

#include <gtest/gtest.h>

namespace argus::maneuver {
namespace {

// A circular equatorial state: R along +x, T along +y, N along +z.
astro::CartesianState equatorial_state() {
  return {astro::Epoch::from_tai_ns(0), {7000e3, 0.0, 0.0}, {0.0, 7546.05, 0.0}};
}

TEST(RtnResidual, ComponentsFollowTheRtnAxesOfThePrediction) {
  const auto predicted = equatorial_state();
  auto observed = predicted;
  observed.position_m += Eigen::Vector3d(10.0, 20.0, 30.0);
  observed.velocity_mps += Eigen::Vector3d(0.1, 0.2, 0.3);
  const auto residual = rtn_residual(predicted, observed);
  EXPECT_NEAR(residual.position_m.x(), 10.0, 1e-9);
  EXPECT_NEAR(residual.position_m.y(), 20.0, 1e-9);
  EXPECT_NEAR(residual.position_m.z(), 30.0, 1e-9);
  EXPECT_NEAR(residual.velocity_mps.y(), 0.2, 1e-12);
}

TEST(RtnResidual, RotatedOrbitGivesTheSameComponents) {
  // The same geometry rotated 90 deg about z: R is now +y, T is -x.
  astro::CartesianState predicted{
      astro::Epoch::from_tai_ns(0), {0.0, 7000e3, 0.0}, {-7546.05, 0.0, 0.0}};
  auto observed = predicted;
  observed.position_m += Eigen::Vector3d(-20.0, 10.0, 30.0);
  const auto residual = rtn_residual(predicted, observed);
  EXPECT_NEAR(residual.position_m.x(), 10.0, 1e-9);
  EXPECT_NEAR(residual.position_m.y(), 20.0, 1e-9);
  EXPECT_NEAR(residual.position_m.z(), 30.0, 1e-9);
}

TEST(ResidualChi2, IsTheSumOfSquaresOfWhitenedComponents) {
  const auto predicted = equatorial_state();
  auto observed = predicted;
  observed.position_m += Eigen::Vector3d(30.0, 0.0, 40.0);   // 3 sigma and 4 sigma at 10 m
  observed.velocity_mps += Eigen::Vector3d(0.0, 0.02, 0.0);  // 2 sigma at 0.01 m/s
  astro::Matrix6d covariance = astro::Matrix6d::Zero();
  covariance.diagonal() << 100.0, 100.0, 100.0, 1e-4, 1e-4, 1e-4;
  const auto chi2 = residual_chi2(predicted, observed, covariance);
  ASSERT_TRUE(chi2.has_value());
  EXPECT_NEAR(*chi2, 9.0 + 16.0 + 4.0, 1e-9);
}

TEST(ResidualChi2, RejectsASingularCovariance) {
  const auto s = equatorial_state();
  astro::Matrix6d covariance = astro::Matrix6d::Identity();
  covariance(4, 4) = 0.0;
  EXPECT_FALSE(residual_chi2(s, s, covariance).has_value());
}

TEST(FixedThresholds, NamesWhatDroveTheVerdict) {
  const auto predicted = equatorial_state();
  const astro::Matrix6d covariance = astro::Matrix6d::Identity();
  const FixedThresholds thresholds{1000.0, 0.5};

  auto quiet = predicted;
  quiet.position_m.x() += 999.0;
  quiet.velocity_mps.y() += 0.49;
  const auto quiet_result = test_jump_fixed_thresholds(predicted, quiet, covariance, thresholds);
  EXPECT_FALSE(quiet_result.is_jump);
  EXPECT_EQ(quiet_result.driver, "none");

  auto position_only = predicted;
  position_only.position_m.y() += 1500.0;
  const auto p = test_jump_fixed_thresholds(predicted, position_only, covariance, thresholds);
  EXPECT_TRUE(p.is_jump);
  EXPECT_EQ(p.driver, "position");
  EXPECT_NEAR(p.position_residual_m, 1500.0, 1e-9);

  auto both = position_only;
  both.velocity_mps.z() -= 0.7;
  const auto b = test_jump_fixed_thresholds(predicted, both, covariance, thresholds);
  EXPECT_EQ(b.driver, "position+velocity");
  EXPECT_NEAR(b.velocity_residual_rtn_mps.z(), -0.7, 1e-12);
}

}  // namespace
}  // namespace argus::maneuver
