// The statistical jump test: Mahalanobis distance, its RTN decomposition, regimes, process noise
// and the detector's prediction.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "argus/astro/elements.hpp"
#include "argus/astro/frames.hpp"
#include "argus/maneuver/chi_square.hpp"
#include "argus/maneuver/jump_test.hpp"

namespace argus::maneuver {
namespace {

constexpr double kPi = 3.14159265358979323846;

astro::CartesianState circular(double radius_m, double inclination_deg, double u_deg = 0.0,
                               double eccentricity = 0.0) {
  astro::KeplerianElements e;
  e.semi_major_axis_m = radius_m;
  e.eccentricity = eccentricity;
  e.inclination_rad = inclination_deg * kPi / 180.0;
  e.raan_rad = 0.4;
  e.true_anomaly_rad = u_deg * kPi / 180.0;
  return astro::CartesianState::from_vector(astro::Epoch::from_utc_iso("2026-03-01T00:00:00Z"),
                                            astro::cartesian_from_keplerian(e));
}

TEST(MahalanobisTest, DiagonalCovarianceGivesSumOfSquaresAndNamesTheDrivers) {
  const auto predicted = circular(7000e3, 51.6, 20.0);
  const Eigen::Matrix3d from_rtn =
      astro::rtn_frame(predicted.position_m, predicted.velocity_mps).transpose();
  auto observed = predicted;
  observed.position_m += from_rtn * Eigen::Vector3d(10.0, 80.0, 0.0);   // 1 and 8 sigma
  observed.velocity_mps += from_rtn * Eigen::Vector3d(0.0, 0.0, 0.03);  // 3 sigma
  astro::Matrix6d covariance = astro::Matrix6d::Zero();
  covariance.diagonal() << 100.0, 100.0, 100.0, 1e-4, 1e-4, 1e-4;  // isotropic: any frame
  const auto result = test_jump_mahalanobis(predicted, observed, covariance, 27.856);
  EXPECT_EQ(result.test, "mahalanobis");
  EXPECT_NEAR(result.chi2, 1.0 + 64.0 + 9.0, 1e-6);
  EXPECT_NEAR(result.distance, std::sqrt(74.0), 1e-6);
  EXPECT_TRUE(result.is_jump);
  EXPECT_NEAR(result.chi2_contribution_rtn[1], 64.0, 1e-6);
  EXPECT_NEAR(result.chi2_contribution_rtn[5], 9.0, 1e-6);
  // 64 of 74 is 86 %: along-track alone drives it.
  EXPECT_EQ(result.driver, "along-track");
  EXPECT_NEAR(result.position_residual_rtn_m.y(), 80.0, 1e-6);
  EXPECT_NEAR(result.velocity_residual_rtn_mps.z(), 0.03, 1e-9);
  EXPECT_FALSE(test_jump_mahalanobis(predicted, observed, covariance, 80.0).is_jump);
}

TEST(MahalanobisTest, CorrelatedGaussianResidualsAreChiSquareDistributed) {
  // Residuals drawn from a correlated covariance: the distances must follow chi-square(6):
  // mean 6 and 1 % above the 1 % quantile (binomial 1-sigma of 4000 draws: 0.16 %).
  const auto predicted = circular(7000e3, 98.0);
  astro::Matrix6d a = astro::Matrix6d::Random();
  astro::Matrix6d covariance = a * a.transpose() + astro::Matrix6d::Identity() * 0.1;
  covariance.topLeftCorner<3, 3>() *= 1e4;  // metres vs m/s scales
  covariance.bottomRightCorner<3, 3>() *= 1e-4;
  const astro::Matrix6d factor = covariance.llt().matrixL();
  std::mt19937_64 rng(42);
  std::normal_distribution<double> normal;
  const double threshold = chi_square_quantile_upper(0.01, 6);
  int exceed = 0;
  double sum = 0.0;
  constexpr int kDraws = 4000;
  for (int k = 0; k < kDraws; ++k) {
    astro::Vector6d z;
    for (int i = 0; i < 6; ++i) {
      z(i) = normal(rng);
    }
    const auto observed =
        astro::CartesianState::from_vector(predicted.epoch, predicted.as_vector() + factor * z);
    const auto result = test_jump_mahalanobis(predicted, observed, covariance, threshold);
    double contributions = 0.0;
    for (const double c : result.chi2_contribution_rtn) {
      contributions += c;
    }
    ASSERT_NEAR(contributions, result.chi2, 1e-8 * (1.0 + result.chi2));
    sum += result.chi2;
    exceed += result.is_jump ? 1 : 0;
  }
  EXPECT_NEAR(sum / kDraws, 6.0, 0.25);  // sd of the mean: sqrt(12/4000) = 0.055
  EXPECT_NEAR(static_cast<double>(exceed) / kDraws, 0.01, 0.005);
}

TEST(MahalanobisTest, SingularCovarianceIsAJumpThatSaysWhy) {
  const auto s = circular(7000e3, 51.6);
  astro::Matrix6d covariance = astro::Matrix6d::Identity();
  covariance(4, 4) = 0.0;
  const auto result = test_jump_mahalanobis(s, s, covariance, 27.0);
  EXPECT_TRUE(result.is_jump);
  EXPECT_EQ(result.driver, "covariance-not-positive-definite");
}

TEST(OrbitRegimes, ClassifiesTheUsualOrbits) {
  EXPECT_EQ(classify_regime(circular(7000e3, 51.6)), OrbitRegime::Leo);
  EXPECT_EQ(classify_regime(circular(26560e3, 55.0)), OrbitRegime::Meo);  // GPS
  EXPECT_EQ(classify_regime(circular(42164e3, 0.05)), OrbitRegime::Geo);
  EXPECT_EQ(classify_regime(circular(26600e3, 63.4, 0.0, 0.72)), OrbitRegime::Heo);  // Molniya
  EXPECT_EQ(regime_force_model(OrbitRegime::Leo), astro::ForceModelPreset::Leo);
  EXPECT_EQ(regime_force_model(OrbitRegime::Heo), astro::ForceModelPreset::Geo);
  EXPECT_EQ(parse_orbit_regime("geo"), OrbitRegime::Geo);
  EXPECT_FALSE(parse_orbit_regime("lunar").has_value());
}

TEST(ProcessNoise, AlongTrackAccelerationGivesTheClohessyWiltshireDrift) {
  // A constant along-track acceleration f drifts a circular orbit by -3/2 f T^2 along-track
  // after whole revolutions (Clohessy-Wiltshire); the along-track sigma must be 1.5 sigma_f T^2.
  const astro::Propagator two_body(astro::make_force_model(astro::ForceModelPreset::TwoBody));
  const auto start = circular(7000e3, 51.6);
  const double period_s = 2.0 * kPi * std::sqrt(std::pow(7000e3, 3) / 3.986004418e14);
  const double gap_s = 8.0 * period_s;
  const auto end = two_body.propagate_with_stm(start, start.epoch.plus_seconds(gap_s));
  const double sigma_f = 1e-7;
  const astro::Matrix6d q = unmodelled_acceleration_noise(start, end.state, end.stm, gap_s,
                                                          Eigen::Vector3d(0.0, sigma_f, 0.0));
  const Eigen::Matrix3d to_rtn = astro::rtn_frame(end.state.position_m, end.state.velocity_mps);
  const Eigen::Matrix3d q_rtn = to_rtn * q.topLeftCorner<3, 3>() * to_rtn.transpose();
  EXPECT_NEAR(std::sqrt(q_rtn(1, 1)) / (1.5 * sigma_f * gap_s * gap_s), 1.0, 0.02);
  // An in-plane acceleration leaves the cross-track direction alone.
  EXPECT_LT(q_rtn(2, 2), 1e-6 * q_rtn(1, 1));
}

TEST(JumpDetector, QuietPairIsConsistentAndABurnIsAnInPlaneJump) {
  StatisticalTestSettings settings;
  settings.force_model = astro::ForceModelPreset::J2;
  const JumpDetector detector(settings);
  EXPECT_NEAR(detector.threshold_chi2(), 27.856, 1e-3);
  const astro::Propagator truth(astro::make_force_model(astro::ForceModelPreset::J2));
  const auto start = circular(7000e3, 51.6);
  astro::Matrix6d covariance = astro::Matrix6d::Zero();
  covariance.diagonal() << 100.0, 100.0, 100.0, 1e-6, 1e-6, 1e-6;
  const OdSample first{start, covariance, {}, {}};
  const auto later = truth.propagate_to(start, start.epoch.plus_seconds(6 * 3600.0));
  const auto quiet = detector.test(first, OdSample{later, covariance, {}, {}});
  EXPECT_FALSE(quiet.is_jump);
  EXPECT_LT(quiet.chi2, 1e-6);

  auto at_burn = truth.propagate_to(start, start.epoch.plus_seconds(2 * 3600.0));
  const Eigen::Matrix3d to_rtn = astro::rtn_frame(at_burn.position_m, at_burn.velocity_mps);
  at_burn.velocity_mps += to_rtn.transpose() * Eigen::Vector3d(0.0, 0.1, 0.0);
  const auto burned = truth.propagate_to(at_burn, later.epoch);
  const auto jump = detector.test(first, OdSample{burned, covariance, {}, {}});
  EXPECT_TRUE(jump.is_jump);
  // The driver names the components that carry 80 % of chi2: in-plane ones for an in-plane burn.
  EXPECT_EQ(jump.driver.find("cross-track"), std::string::npos) << jump.driver;
  EXPECT_GT(jump.chi2_contribution_rtn[0] + jump.chi2_contribution_rtn[1] +
                jump.chi2_contribution_rtn[3] + jump.chi2_contribution_rtn[4],
            0.99 * jump.chi2);
  // 0.1 m/s along-track, 4 h before: a drift of ~3 dv t = 4.3 km along-track.
  EXPECT_NEAR(-jump.position_residual_rtn_m.y(), 3.0 * 0.1 * 4 * 3600.0, 800.0);
}

TEST(JumpDetector, ApproximateStmChangesTheLeoPredictionNegligibly) {
  // StatisticalTestSettings::approximate_stm (the default): under the Leo preset the predicted
  // state is the full model's, bit for bit; the point-mass + J2 STM, integrated along its own
  // trajectory, differs from the full STM after 6 h by 1.2e-4, the covariance it carries by
  // 2.1e-4, and a 3-sigma distance by 5e-5 (J2 partials along the full trajectory, before:
  // 1.2e-3, 2.4e-3, 6e-6). The bounds are those of the earlier approximation.
  StatisticalTestSettings approximate;
  approximate.force_model = astro::ForceModelPreset::Leo;
  StatisticalTestSettings exact = approximate;
  exact.approximate_stm = false;
  const auto start = circular(6878e3, 51.6);
  astro::Matrix6d covariance = astro::Matrix6d::Zero();
  covariance.diagonal() << 100.0, 100.0, 100.0, 1e-4, 1e-4, 1e-4;
  const OdSample from{start, covariance, {}, {}};
  const auto to = start.epoch.plus_seconds(6 * 3600.0);
  const JumpDetector approximate_detector(approximate);
  const JumpDetector exact_detector(exact);
  const Prediction a = approximate_detector.predict(from, to);
  const Prediction e = exact_detector.predict(from, to);
  EXPECT_EQ(a.state.position_m, e.state.position_m);
  EXPECT_EQ(a.state.velocity_mps, e.state.velocity_mps);
  std::printf("approximate STM: %.1e of the STM, %.1e of the covariance\n",
              (a.stm - e.stm).norm() / e.stm.norm(),
              (a.covariance - e.covariance).norm() / e.covariance.norm());
  EXPECT_LT((a.stm - e.stm).norm() / e.stm.norm(), 3e-3);
  EXPECT_LT((a.covariance - e.covariance).norm() / e.covariance.norm(), 0.02);
  // A new OD 3 sigma off along-track: the two tests' distances agree to 1 %.
  auto observed = e.state;
  const Eigen::Matrix3d from_rtn =
      astro::rtn_frame(observed.position_m, observed.velocity_mps).transpose();
  observed.position_m += from_rtn * Eigen::Vector3d(0.0, 3.0 * std::sqrt(e.covariance(1, 1)), 0.0);
  const OdSample new_od{observed, covariance, {}, {}};
  const double da = approximate_detector.test(a, new_od).distance;
  const double de = exact_detector.test(e, new_od).distance;
  std::printf("distances: %.4f approximate, %.4f exact\n", da, de);
  EXPECT_NEAR(da, de, 0.01 * de);
}

TEST(JumpDetector, OdWithoutCovarianceGetsTheRegimeSigmasInRtn) {
  const JumpDetector detector(StatisticalTestSettings{});
  const auto state = circular(7000e3, 51.6, 33.0);
  const astro::Matrix6d c = detector.od_covariance(OdSample{state, std::nullopt, {}, {}});
  const Eigen::Matrix3d to_rtn = astro::rtn_frame(state.position_m, state.velocity_mps);
  const Eigen::Matrix3d position_rtn = to_rtn * c.topLeftCorner<3, 3>() * to_rtn.transpose();
  const auto& leo = default_regime_noise(OrbitRegime::Leo);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(std::sqrt(position_rtn(i, i)), leo.od_position_sigma_rtn_m(i), 1e-6);
  }
  EXPECT_NEAR(position_rtn(0, 1), 0.0, 1e-6);
}

}  // namespace
}  // namespace argus::maneuver
