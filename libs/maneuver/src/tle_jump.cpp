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

}  // namespace

TleJumpDetector::TleJumpDetector(TleJumpSettings settings)
    : settings_(settings),
      position_threshold_chi2_(
          chi_square_quantile_upper(settings.false_alarm_probability / 3.0, 3)),
      element_threshold_sigma_(
          std::sqrt(chi_square_quantile_upper(settings.false_alarm_probability / 3.0, 1))) {}

TleJumpResult TleJumpDetector::test(const TleSample& previous, const TleSample& next) const {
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

  const double position_sigmas = std::sqrt(result.position_chi2);
  const double a_sigmas = std::abs(result.semi_major_axis_jump_m) / result.semi_major_axis_sigma_m;
  const double i_sigmas = std::abs(result.inclination_jump_deg) / result.inclination_sigma_deg;
  const bool position_jump = result.position_chi2 > position_threshold_chi2_;
  const bool a_jump = a_sigmas > element_threshold_sigma_;
  const bool i_jump = i_sigmas > element_threshold_sigma_;
  // Report the distance on a common scale: each statistic as a fraction of its own threshold,
  // times the 1-dof threshold, so that "distance > threshold" reads the same for all three.
  result.distance =
      element_threshold_sigma_ *
      std::max({position_sigmas / std::sqrt(position_threshold_chi2_),
                a_sigmas / element_threshold_sigma_, i_sigmas / element_threshold_sigma_});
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
