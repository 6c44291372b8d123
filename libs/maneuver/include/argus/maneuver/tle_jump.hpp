#pragma once
// Jump detection between two consecutive TLEs of one object, in SGP4 space.
//
// A TLE carries no covariance and its mean elements only mean something through SGP4, so the
// previous element set is propagated with SGP4 to the new set's epoch and compared there with the
// new set's own SGP4 state (never with a numerically propagated osculating state). Two element
// jumps are tested beside it, the ones Lemmens & Krag ("Two-Line-Elements-Based Maneuver
// Detection Methods for Satellites in Low Earth Orbit", J. Guidance, Control, and Dynamics 37(3),
// 2014) found most telling: the mean (Brouwer) semi-major axis, corrected for the drag decay the
// previous set's ndot/2 predicts, and the mean inclination. Each statistic is normalised by a
// sigma that grows with the gap (TLE errors grow mostly along-track), and the three are tested
// against chi-square quantiles at p/3 each (Bonferroni), p the configured false-alarm
// probability per TLE pair.
#include <Eigen/Dense>
#include <array>
#include <string>

#include "argus/astro/sgp4.hpp"

namespace argus::maneuver {

// Sigmas of one regime class, at zero gap plus growth per day of gap.
struct TleRegimeSigmas {
  Eigen::Vector3d position_rtn_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_growth_rtn_m_per_day = Eigen::Vector3d::Zero();
  double semi_major_axis_m = 0.0;
  double semi_major_axis_growth_m_per_day = 0.0;
  double inclination_deg = 0.0;
  double inclination_growth_deg_per_day = 0.0;
};

struct TleJumpSettings {
  double false_alarm_probability = 1e-3;  // per TLE pair, over the three statistics
  // Near-Earth (SGP4 branch, period < 225 min): TLE errors of a well-tracked LEO object are
  // ~100 m radial and cross-track, a few hundred metres along-track at epoch, the along-track
  // error growing ~1 km per day from drag (Vallado & Cefola, "Two-line element sets - practice
  // and use", IAC-12.C1.6.12, 2012; Lemmens & Krag 2014, fig. 2: mean a scatters by ~10-20 m).
  TleRegimeSigmas near_earth{
      {150.0, 400.0, 150.0}, {50.0, 1000.0, 50.0}, 20.0, 10.0, 0.002, 0.0005};
  // Deep space (SDP4 branch: MEO, GEO, HEO): TLE errors of several km, growing by km per day.
  TleRegimeSigmas deep_space{
      {2000.0, 5000.0, 2000.0}, {500.0, 3000.0, 500.0}, 300.0, 100.0, 0.005, 0.002};
};

struct TleJumpResult {
  double gap_days = 0.0;
  Eigen::Vector3d position_residual_rtn_m = Eigen::Vector3d::Zero();  // new - predicted, TEME
  Eigen::Vector3d velocity_residual_rtn_mps = Eigen::Vector3d::Zero();
  double position_chi2 = 0.0;  // 3 dof
  double position_threshold_chi2 = 0.0;
  double semi_major_axis_jump_m = 0.0;  // new mean a - (previous mean a + decay over the gap)
  double semi_major_axis_sigma_m = 0.0;
  double inclination_jump_deg = 0.0;
  double inclination_sigma_deg = 0.0;
  double element_threshold_sigma = 0.0;  // |jump| / sigma above this flags (1 dof quantile)
  // The largest of the three normalised statistics, as a distance in sigmas (sqrt of chi2).
  double distance = 0.0;
  bool is_jump = false;
  bool sgp4_failed = false;  // one of the propagations returned an SGP4 error
  // "position", "semi-major-axis", "inclination" joined by '+', or "none".
  std::string driver = "none";
};

// One element set as the test needs it.
struct TleSample {
  astro::Sgp4 sgp4;
  double mean_motion_dot_revpd2 = 0.0;  // the TLE's ndot/2 [rev/day^2]
};

// Thresholds derived from the settings once (chi-square quantiles), for speed.
class TleJumpDetector {
 public:
  explicit TleJumpDetector(TleJumpSettings settings = {});
  const TleJumpSettings& settings() const { return settings_; }
  // `previous` and `next` of one object, next after previous. Allocates nothing.
  TleJumpResult test(const TleSample& previous, const TleSample& next) const;

 private:
  TleJumpSettings settings_;
  double position_threshold_chi2_ = 0.0;
  double element_threshold_sigma_ = 0.0;
};

}  // namespace argus::maneuver
