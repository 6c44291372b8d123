#include "argus/maneuver/tle_jump.hpp"

#include <algorithm>
#include <cmath>

#include "argus/astro/frames.hpp"
#include "argus/maneuver/chi_square.hpp"

namespace argus::maneuver {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMinutesPerDay = 1440.0;

// Brouwer mean semi-major axis [m] of an element set (SGP4's un-Kozai'd a, WGS-72 radii).
double mean_semi_major_axis_m(const astro::Sgp4& sgp4) {
  return sgp4.semi_major_axis_er() * astro::sgp4_wgs72::kEarthRadius_km * 1e3;
}

// Median of values[0, count) (reorders them).
double median_of(std::array<double, kMaxTleWindowPairs>& values, std::size_t count) {
  const auto begin = values.begin();
  const auto mid = begin + static_cast<std::ptrdiff_t>(count / 2);
  std::nth_element(begin, mid, begin + static_cast<std::ptrdiff_t>(count));
  if (count % 2 == 1) {
    return *mid;
  }
  return 0.5 * (*mid + *std::max_element(begin, mid));
}

// Median and 1.4826 x MAD of one statistic over the window (Rousseeuw & Croux 1993).
struct RobustScale {
  double median = 0.0;
  double sigma = 0.0;
};

template <typename Get>
RobustScale robust_scale(const std::deque<TleResidualSample>& window, std::size_t count, Get get) {
  std::array<double, kMaxTleWindowPairs> values{};
  const std::size_t first = window.size() - count;
  for (std::size_t k = 0; k < count; ++k) {
    values[k] = get(window[first + k]);
  }
  RobustScale scale;
  scale.median = median_of(values, count);
  for (std::size_t k = 0; k < count; ++k) {
    values[k] = std::abs(get(window[first + k]) - scale.median);
  }
  scale.sigma = 1.4826 * median_of(values, count);
  return scale;
}

}  // namespace

TleJumpDetector::TleJumpDetector(TleJumpSettings settings)
    : settings_(settings),
      position_threshold_chi2_(
          chi_square_quantile_upper(settings.false_alarm_probability / 3.0, 3)),
      element_threshold_sigma_(
          std::sqrt(chi_square_quantile_upper(settings.false_alarm_probability / 3.0, 1))) {}

TleJumpResult TleJumpDetector::test(const TleSample& previous, const TleSample& next) const {
  static const std::deque<TleResidualSample> kNoWindow;
  return test(previous, next, kNoWindow);
}

void TleJumpDetector::remember(const TleJumpResult& consistent,
                               std::deque<TleResidualSample>& window) const {
  if (consistent.sgp4_failed) {
    return;
  }
  window.push_back({consistent.gap_days, consistent.semi_major_axis_jump_m,
                    consistent.inclination_jump_deg, consistent.position_residual_rtn_m});
  const std::size_t keep = std::min(settings_.adaptive.window_pairs, kMaxTleWindowPairs);
  while (window.size() > keep) {
    window.pop_front();
  }
}

TleJumpResult TleJumpDetector::test(const TleSample& previous, const TleSample& next,
                                    const std::deque<TleResidualSample>& window) const {
  TleJumpResult result;
  result.position_threshold_chi2 = position_threshold_chi2_;
  result.element_threshold_sigma = element_threshold_sigma_;
  const double gap_days =
      next.sgp4.elements().epoch_days_since_1950 - previous.sgp4.elements().epoch_days_since_1950;
  result.gap_days = gap_days;
  const double gap = std::abs(gap_days);
  const TleRegimeSigmas& sigmas =
      previous.sgp4.is_deep_space() ? settings_.deep_space : settings_.near_earth;

  // SGP4 space: the previous set at the new epoch against the new set at its own epoch.
  const astro::Sgp4State predicted = previous.sgp4.propagate(gap_days * kMinutesPerDay);
  const astro::Sgp4State observed = next.sgp4.propagate(0.0);
  if (!predicted.ok() || !observed.ok()) {
    // A set that SGP4 cannot propagate to the next epoch (decayed, eccentricity out of range)
    // says the orbit changed beyond the theory: flag it for a person to look at.
    result.sgp4_failed = true;
    result.is_jump = true;
    result.driver = "sgp4-error";
    return result;
  }
  const Eigen::Vector3d predicted_r_m = predicted.position_km * 1e3;
  const Eigen::Vector3d predicted_v_mps = predicted.velocity_kms * 1e3;
  const Eigen::Matrix3d to_rtn = astro::rtn_frame(predicted_r_m, predicted_v_mps);
  result.position_residual_rtn_m = to_rtn * (observed.position_km * 1e3 - predicted_r_m);
  result.velocity_residual_rtn_mps = to_rtn * (observed.velocity_kms * 1e3 - predicted_v_mps);
  const Eigen::Vector3d position_sigma =
      sigmas.position_rtn_m + gap * sigmas.position_growth_rtn_m_per_day;
  result.position_chi2 = result.position_residual_rtn_m.cwiseQuotient(position_sigma).squaredNorm();

  // Mean semi-major axis, with the decay the previous set's ndot predicts:
  // a = (mu/n^2)^(1/3) -> da/dt = -(2/3) a ndot / n (ndot = 2 x the TLE's ndot/2 field).
  const double a_previous_m = mean_semi_major_axis_m(previous.sgp4);
  const double n_revpd = previous.sgp4.elements().mean_motion_radpmin * kMinutesPerDay / (2 * kPi);
  const double decay_m =
      -(2.0 / 3.0) * a_previous_m * (2.0 * previous.mean_motion_dot_revpd2) / n_revpd * gap_days;
  result.semi_major_axis_jump_m = mean_semi_major_axis_m(next.sgp4) - (a_previous_m + decay_m);
  result.semi_major_axis_sigma_m =
      sigmas.semi_major_axis_m + gap * sigmas.semi_major_axis_growth_m_per_day;
  result.inclination_jump_deg =
      (next.sgp4.elements().inclination_rad - previous.sgp4.elements().inclination_rad) * 180.0 /
      kPi;
  result.inclination_sigma_deg =
      sigmas.inclination_deg + gap * sigmas.inclination_growth_deg_per_day;

  const TleAdaptiveSettings& adaptive = settings_.adaptive;
  const std::size_t count = std::min({window.size(), adaptive.window_pairs, kMaxTleWindowPairs});
  double element_threshold_sigma = element_threshold_sigma_;
  double position_threshold_chi2 = position_threshold_chi2_;
  if (adaptive.enabled && count >= std::max<std::size_t>(adaptive.min_pairs, 2)) {
    // The object's own noise: robust centre and scale of its recent consistent jumps.
    const RobustScale a = robust_scale(
        window, count, [](const TleResidualSample& r) { return r.semi_major_axis_jump_m; });
    const RobustScale i = robust_scale(
        window, count, [](const TleResidualSample& r) { return r.inclination_jump_deg; });
    result.window_pairs = count;
    result.semi_major_axis_median_m = a.median;
    result.inclination_median_deg = i.median;
    // A gap longer than the window's usual one carries more unmodelled drag and a worse
    // extrapolation: the sigmas grow in proportion (never shrink for a short gap).
    double gap_factor = 1.0;
    if (adaptive.gap_exponent > 0.0) {
      const RobustScale gaps = robust_scale(
          window, count, [](const TleResidualSample& r) { return std::abs(r.gap_days); });
      if (gaps.median > 0.0) {
        gap_factor = std::max(1.0, std::pow(gap / gaps.median, adaptive.gap_exponent));
      }
    }
    result.semi_major_axis_sigma_m =
        gap_factor * std::max(a.sigma, adaptive.sigma_floor_fraction * sigmas.semi_major_axis_m);
    result.inclination_sigma_deg =
        gap_factor * std::max(i.sigma, adaptive.sigma_floor_fraction * sigmas.inclination_deg);
    element_threshold_sigma = previous.sgp4.is_deep_space() ? adaptive.deep_space_threshold_sigma
                                                            : adaptive.threshold_sigma;
    position_threshold_chi2 = position_threshold_chi2_ * adaptive.position_threshold_scale *
                              adaptive.position_threshold_scale;
    result.position_threshold_chi2 = position_threshold_chi2;
    result.element_threshold_sigma = element_threshold_sigma;
  }

  const double position_sigmas = std::sqrt(result.position_chi2);
  const double a_sigmas =
      std::abs(result.semi_major_axis_jump_m - result.semi_major_axis_median_m) /
      result.semi_major_axis_sigma_m;
  const double i_sigmas = std::abs(result.inclination_jump_deg - result.inclination_median_deg) /
                          result.inclination_sigma_deg;
  const bool position_jump = result.position_chi2 > position_threshold_chi2;
  const bool a_jump = a_sigmas > element_threshold_sigma;
  const bool i_jump = i_sigmas > element_threshold_sigma;
  // Report the distance on a common scale: each statistic as a fraction of its own threshold,
  // times the 1-dof threshold, so that "distance > threshold" reads the same for all three.
  result.distance =
      element_threshold_sigma *
      std::max({position_sigmas / std::sqrt(position_threshold_chi2),
                a_sigmas / element_threshold_sigma, i_sigmas / element_threshold_sigma});
  result.is_jump = position_jump || a_jump || i_jump;
  std::string driver;
  auto add = [&driver](bool flag, const char* name) {
    if (flag) {
      driver += (driver.empty() ? "" : "+") + std::string(name);
    }
  };
  add(position_jump, "position");
  add(a_jump, "semi-major-axis");
  add(i_jump, "inclination");
  result.driver = driver.empty() ? "none" : driver;
  return result;
}

}  // namespace argus::maneuver
