// The per-object robust thresholds of the TLE test (TleAdaptiveSettings): the object's own
// window of consistent pairs sets the mean-element sigmas (median and 1.4826 MAD).
#include <gtest/gtest.h>

#include <cmath>

#include "argus/maneuver/tle_jump.hpp"

namespace argus::maneuver {
namespace {

constexpr double kPi = 3.14159265358979323846;

astro::Sgp4Elements leo_elements() {
  astro::Sgp4Elements e;
  e.epoch_days_since_1950 = 27450.25;
  e.eccentricity = 0.0011;
  e.inclination_rad = 92.0 * kPi / 180.0;
  e.raan_rad = 1.2;
  e.arg_perigee_rad = 0.7;
  e.mean_anomaly_rad = 2.1;
  e.mean_motion_radpmin = 14.52 * 2.0 * kPi / 1440.0;
  return e;
}

// The same set with its mean semi-major axis raised by da_m (n scales as a^-3/2).
astro::Sgp4Elements raised(const astro::Sgp4Elements& e, double da_m) {
  const astro::Sgp4 sgp4(e);
  const double a_m = sgp4.semi_major_axis_er() * astro::sgp4_wgs72::kEarthRadius_km * 1e3;
  astro::Sgp4Elements out = e;
  out.mean_motion_radpmin *= std::pow(1.0 + da_m / a_m, -1.5);
  return out;
}

// A quiet object: 30 pairs whose mean-a jumps scatter by about a metre around +0.5 m.
std::deque<TleResidualSample> quiet_window() {
  std::deque<TleResidualSample> window;
  for (int k = 0; k < 30; ++k) {
    window.push_back({1.0, 0.5 + std::sin(1.7 * k), 1e-5 * std::cos(2.3 * k), {10.0, 50.0, 10.0}});
  }
  return window;
}

TEST(TleAdaptive, TheObjectsOwnScatterSetsTheMeanElementSigmas) {
  const TleJumpDetector detector;
  const auto before = leo_elements();
  const TleSample previous{astro::Sgp4(before), 0.0};
  const TleSample next{astro::Sgp4(raised(before, 15.0)), 0.0};
  // With the fixed sigmas (20 m at zero gap) a 15 m raise is within the noise.
  const auto fixed = detector.test(previous, next);
  EXPECT_FALSE(fixed.is_jump);
  EXPECT_EQ(fixed.window_pairs, 0u);
  EXPECT_NEAR(fixed.semi_major_axis_jump_m, 15.0, 0.2);
  // Against a window scattering by ~1 m it is a jump, driven by the mean semi-major axis.
  const auto window = quiet_window();
  const auto adaptive = detector.test(previous, next, window);
  EXPECT_EQ(adaptive.window_pairs, 30u);
  EXPECT_TRUE(adaptive.is_jump);
  EXPECT_EQ(adaptive.driver, "semi-major-axis");
  EXPECT_NEAR(adaptive.semi_major_axis_median_m, 0.5, 0.2);
  // 1.4826 MAD of 0.5 + sin(1.7 k): a sine's MAD is sin(pi/4) ~ 0.71 -> ~1.05 m.
  EXPECT_GT(adaptive.semi_major_axis_sigma_m, 0.8);
  EXPECT_LT(adaptive.semi_major_axis_sigma_m, 1.3);
  EXPECT_DOUBLE_EQ(adaptive.element_threshold_sigma, detector.settings().adaptive.threshold_sigma);
  // A 5 m raise is 4 robust sigmas from the median: below the threshold of 8.
  const auto small = detector.test(previous, {astro::Sgp4(raised(before, 5.0)), 0.0}, window);
  EXPECT_FALSE(small.is_jump);
}

TEST(TleAdaptive, ShortWindowsAndFloorsKeepTheFixedBehaviour) {
  TleJumpSettings settings;
  const TleJumpDetector detector(settings);
  const auto before = leo_elements();
  const TleSample previous{astro::Sgp4(before), 0.0};
  const TleSample next{astro::Sgp4(raised(before, 15.0)), 0.0};
  // Fewer pairs than min_pairs: the fixed sigmas.
  auto window = quiet_window();
  window.resize(settings.adaptive.min_pairs - 1);
  EXPECT_EQ(detector.test(previous, next, window).window_pairs, 0u);
  EXPECT_FALSE(detector.test(previous, next, window).is_jump);
  // Identical sets (MAD 0): the sigma is floored at 5% of the fixed 20 m, not zero.
  std::deque<TleResidualSample> flat(20, TleResidualSample{1.0, 0.0, 0.0, {0.0, 0.0, 0.0}});
  const auto floored = detector.test(previous, {astro::Sgp4(raised(before, 0.5)), 0.0}, flat);
  EXPECT_DOUBLE_EQ(floored.semi_major_axis_sigma_m, 0.05 * settings.near_earth.semi_major_axis_m);
  EXPECT_FALSE(floored.is_jump);
  // Disabled: the window is ignored.
  settings.adaptive.enabled = false;
  EXPECT_FALSE(TleJumpDetector(settings).test(previous, next, quiet_window()).is_jump);
}

TEST(TleAdaptive, RememberKeepsTheLastWindowPairs) {
  TleJumpSettings settings;
  settings.adaptive.window_pairs = 5;
  const TleJumpDetector detector(settings);
  std::deque<TleResidualSample> window;
  for (int k = 0; k < 8; ++k) {
    TleJumpResult result;
    result.gap_days = k;
    result.semi_major_axis_jump_m = 2.0 * k;
    detector.remember(result, window);
  }
  ASSERT_EQ(window.size(), 5u);
  EXPECT_DOUBLE_EQ(window.front().gap_days, 3.0);
  EXPECT_DOUBLE_EQ(window.back().semi_major_axis_jump_m, 14.0);
  TleJumpResult failed;
  failed.sgp4_failed = true;
  detector.remember(failed, window);
  EXPECT_EQ(window.size(), 5u);
}

}  // namespace
}  // namespace argus::maneuver
