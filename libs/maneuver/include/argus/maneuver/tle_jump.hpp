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
//
// Per-object noise (TleAdaptiveSettings, on by default): a TLE's errors differ by an order of
// magnitude between objects (tracking, drag, the fit the catalog runs), so fixed sigmas either
// miss the small burns of a quiet object or flag the noise of a rough one. The TLE-detection
// literature therefore lets each object's own history set its threshold: Lemmens & Krag (2014)
// and Kelecy, Hall, Hamada & Stocker ("Satellite Maneuver Detection Using Two-line Element (TLE)
// Data", AMOS 2007) compare each jump with robust statistics of the object's recent element-set
// differences. Here the caller keeps the residuals of the object's last consistent pairs
// (TleResidualSample, a window of window_pairs) and the mean-a and inclination jumps are
// normalised by their median and 1.4826 x MAD (the MAD's consistency factor for a normal
// distribution; Rousseeuw & Croux, JASA 88, 1993), floored so that a window of near-identical
// sets cannot make the threshold vanish, and flagged above threshold_sigma robust sigmas. The
// SGP4-space position residual is still computed and reported, but with per-object statistics
// it only flags at the fixed sigmas' threshold scaled by position_threshold_scale: TLE position
// residuals grow with the gap and with drag in ways a short window does not capture, and on the
// operators' lists (tools/bench/tle_score_bench) they add false alarms, not detections.
#include <Eigen/Dense>
#include <array>
#include <cstddef>
#include <deque>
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

// The residuals of one consistent TLE pair, as the per-object window keeps them.
struct TleResidualSample {
  double gap_days = 0.0;
  double semi_major_axis_jump_m = 0.0;
  double inclination_jump_deg = 0.0;
  Eigen::Vector3d position_residual_rtn_m = Eigen::Vector3d::Zero();
};

// Per-object robust thresholds (see the header comment).
struct TleAdaptiveSettings {
  bool enabled = true;
  // Consistent pairs kept per object: ~a month of daily sets, long enough for a stable MAD,
  // short enough to follow the solar cycle's drag and a change of tracking.
  std::size_t window_pairs = 30;
  // Below this many pairs in the window the fixed sigmas apply (a new track).
  std::size_t min_pairs = 8;
  // |jump - median| / (1.4826 MAD) above this flags, near-Earth (SGP4) and deep-space (SDP4)
  // sets. TLE differences are heavy-tailed (a set fitted across a burn, a re-fit after a
  // tracking gap), so the Gaussian 1e-3 quantile (3.4) would flag weekly. The values are the
  // ones that kept false alarms near 1 per satellite-year on the four benchmark histories
  // (tools/bench/tle_score_bench; tuned there, so optimistic for other objects): in LEO a
  // 0.02 m/s burn moves the mean a by 30-40 m, tens of robust sigmas of a well-tracked object;
  // a GEO set's mean a scatters by ~50 m with km-scale tails, and an east-west station-keeping
  // burn moves it by km.
  double threshold_sigma = 8.0;
  double deep_space_threshold_sigma = 60.0;
  // The robust sigmas grow as (gap / the window's median gap)^gap_exponent for a longer gap.
  // Off by default: on the benchmark histories 0.5 and 1 cut CryoSat-2's false alarms from 22
  // to 18 but lost Jason-2 maneuvers in its campaigns (recall 0.77 -> 0.68 and 0.55).
  double gap_exponent = 0.0;
  // Floors of the robust sigmas, as fractions of the regime's fixed zero-gap sigmas.
  double sigma_floor_fraction = 0.05;
  // With the window, the SGP4-space position test flags only above this multiple of its fixed
  // chi-square threshold (in sigmas).
  double position_threshold_scale = 3.0;
};
inline constexpr std::size_t kMaxTleWindowPairs = 128;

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
  TleAdaptiveSettings adaptive;
  // A jump whose next set continues neither the old orbit nor the jump set's, within this many
  // days of the chain's first jump set, is one maneuver still settling in the catalog's fit,
  // not a second one (0: every such set is a new jump). Why: the catalog fits each set to days of
  // observations, so the first sets after a burn straddle it and the mean elements reach the new
  // orbit over two or three sets (CryoSat-2, 2010-12-17: the mean a rose 4, 8.5, 8 and 2 m in
  // four consecutive pairs); reported pair by pair, such a burn was reported twice, the second
  // time two gaps after it (a false alarm by the literature's rule). The chain's one report spans
  // the pre-jump set to the last set of the chain, and its dv is the whole change. Timed from the
  // first jump set, not from the last set before the jump: the burn lies anywhere in the gap
  // before the jump set, and the fits go on straddling it for days after that set however long
  // the gap was (Fengyun-2F 2015-01-19 -> 22 -> 23: a 3-day gap, then a set still moving, was two
  // reports when the window began at 01-19). Measured on the four histories
  // (tools/bench/tle_score_bench), false alarms per satellite-year CryoSat-2 / Fengyun-2F / SARAL
  // / Jason-2: pair by pair 1.77 / 1.72 / 0.84 / 0.36; 4 days from the pre-jump set 0.80 / 1.40 /
  // 0.95 / 0.36; 4 days from the first jump set 0.80 / 1.29 / 0.84 / 0.36, recall the same in
  // all three; the median |error| of the operator dv over the three IDS satellites 3.1 -> 2.4 %.
  // From the first jump set, 3 days gave 0.80 / 1.29 / 0.95 / 0.36, 5 and 6 days SARAL 0.74 and
  // CryoSat-2 0.72 at 6, but hold a report that much longer. The pending timeout
  // (PipelineConfig::pending_timeout_s) still bounds each link of a chain.
  double settling_days = 4.0;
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
  bool sgp4_failed = false;
  // Pairs of the object's window the sigmas came from (0: the fixed sigmas applied).
  std::size_t window_pairs = 0;
  double semi_major_axis_median_m = 0.0;  // the window's median jumps, subtracted before testing
  double inclination_median_deg = 0.0;    // one of the propagations returned an SGP4 error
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
  // The same with the object's recent consistent pairs (oldest first): with at least
  // adaptive.min_pairs of them (and adaptive.enabled), the mean-element jumps are tested against
  // the window's robust statistics. Allocates nothing.
  TleJumpResult test(const TleSample& previous, const TleSample& next,
                     const std::deque<TleResidualSample>& window) const;
  // Appends the residuals of a pair the caller accepted as consistent, keeping the window at
  // adaptive.window_pairs.
  void remember(const TleJumpResult& consistent, std::deque<TleResidualSample>& window) const;

 private:
  TleJumpSettings settings_;
  double position_threshold_chi2_ = 0.0;
  double element_threshold_sigma_ = 0.0;
};

}  // namespace argus::maneuver
