#pragma once
// Seed 001's analytic first guesses of a maneuver between two ODs (Karatunov, "A posteriori
// estimation of one- and two-impulse maneuvers performed by high- and low-thrust engines";
// ../shared/docs/seed-001-maneuvers.md). Equation numbers below are the paper's.
//
// The methods linearise the motion about a reference circular orbit of radius r0, speed
// V0 = sqrt(mu / r0), mean motion n = V0 / r0 and centripetal acceleration wc = V0^2 / r0. Every
// delta-v is in units of V0, every acceleration in units of wc, every distance in units of r0,
// and angles along the orbit ("travel angles") are radians of argument of latitude.
//
// How the real states become the paper's quantities (see ReferenceArc):
// * the reference is the prior OD (`before`, at t0) propagated with the caller's force model;
//   r0 is its semi-major axis, so that n = sqrt(mu / r0^3);
// * the deviations of (1) are those of the posterior OD (`after`, at t1) from the reference
//   propagated to t1, in the reference's local frame at t1 (OrbitDeviations);
// * a point on the orbit is named by its travel angle dphi = phi_f - phi >= 0, the angle the
//   reference still travels from that point to t1 (the paper's phi_f - phi_i); the reference arc
//   itself turns travel angles into epochs, so that its real (J2, drag) angular rate is used;
// * directions inside the orbit plane (the eccentricity-vector change of (5), the line where the
//   two planes intersect) are angles alpha measured from the reference's radial direction at t1
//   towards its transverse direction; the reference passed such a direction at the travel
//   angles dphi = -alpha (mod 2 pi).
//
// Domain: near-circular orbits. When the prior or the posterior orbit has e > 0.05
// (FirstGuessOptions::max_eccentricity), every model falls back to a guess built from the
// numerical orbit-intersection impulse (single_impulse.hpp), and says so in its notes.
#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "argus/astro/constants.hpp"
#include "argus/astro/propagator.hpp"
#include "argus/maneuver/maneuver_model.hpp"
#include "argus/maneuver/single_impulse.hpp"

namespace argus::maneuver {

// --- the reference circular orbit ------------------------------------------------------------

struct ReferenceCircularOrbit {
  double radius_m = 0.0;                // r0
  double speed_mps = 0.0;               // V0 = sqrt(mu / r0)
  double mean_motion_radps = 0.0;       // n = V0 / r0
  double centripetal_accel_mps2 = 0.0;  // wc = V0^2 / r0

  static ReferenceCircularOrbit from_radius(double radius_m,
                                            double mu_m3s2 = astro::constants::kEarthMu_m3s2);
};

// Deviations of the final orbit from the reference at t1, dimensionless as in (1) and (2)-(13).
struct OrbitDeviations {
  // Left-hand sides of (1), in the reference's frame at t1 (R = its radial direction, T = its
  // transverse direction, N = its orbit normal):
  double dr = 0.0;   // (|r_f| - |r_ref|) / r0
  double dvr = 0.0;  // (v_f . R_f - v_ref . R_ref) / V0: radial velocity
  double dvt = 0.0;  // (v_f . T_f - v_ref . T_ref) / V0: transverse velocity (T_f = N_f x R_f)
  double du = 0.0;   // atan2(r_f . T, r_f . R): argument-of-latitude lead of the final orbit
  double z = 0.0;    // r_f . N / r0
  double vz = 0.0;   // (v_f - v_ref) . N / V0
  // Element changes, from the six deviations through the first-order relations (1) implies
  // (see orbit_deviations): da = 2 (dr + dVt), de = (dr + 2 dVt, -dVr), dh = (-z, -Vz).
  double da = 0.0;                               // da / r0
  Eigen::Vector2d de = Eigen::Vector2d::Zero();  // eccentricity-vector change, on (R, T)
  Eigen::Vector2d dh = Eigen::Vector2d::Zero();  // turn of the unit angular momentum, on (R, T)
  // The angle between the two orbit planes (from their normals; |dh| to first order): the "di"
  // of (6)-(9).
  double di = 0.0;
  // Classical element changes of the osculating orbits, for the record (not used by the guesses):
  double inclination_change_rad = 0.0;  // i_f - i_ref (classical, for the record)
  double raan_change_rad = 0.0;         // RAAN_f - RAAN_ref, wrapped to (-pi, pi]
};

// `reference` and `final_state` at the same epoch, GCRF. Throws std::invalid_argument if the
// epochs differ.
OrbitDeviations orbit_deviations(const astro::CartesianState& reference,
                                 const astro::CartesianState& final_state,
                                 const ReferenceCircularOrbit& orbit);

// The prior propagated over [t0, t1] with travel angles: the bridge between the paper's angles
// and epochs.
class ReferenceArc {
 public:
  ReferenceArc(const astro::Propagator& propagator, const astro::CartesianState& before,
               astro::Epoch t1);

  const ReferenceCircularOrbit& orbit() const { return orbit_; }
  const astro::CartesianState& at_t1() const { return at_t1_; }
  astro::Epoch t0() const { return t0_; }
  astro::Epoch t1() const { return t1_; }
  // Travel angle from t0 to t1 (the reference's accumulated argument of latitude) [rad].
  double span_rad() const { return travel_.front(); }
  // dphi(t) = angle the reference travels from `t` to t1; t in [t0, t1].
  double travel_angle_at(astro::Epoch t) const;
  // Inverse of travel_angle_at; dphi is clamped to [0, span_rad()].
  astro::Epoch epoch_at_travel_angle(double dphi_rad) const;
  // The reference state at `t` in [t0, t1].
  astro::CartesianState state_at(astro::Epoch t) const { return trajectory_.state_at(t); }

 private:
  astro::Epoch t0_;
  astro::Epoch t1_;
  ReferenceCircularOrbit orbit_;
  astro::CartesianState at_t1_;
  astro::Trajectory trajectory_;
  std::vector<double> sample_s_;  // seconds since t0, increasing
  std::vector<double> travel_;    // travel angle to t1 at each sample, decreasing to 0
};

// --- impulsive burns: the linear system (1) ---------------------------------------------------

// Right-hand side of (1) for impulses dv_i (RTN, units of V0) applied at travel angles dphi_i:
// the predicted deviations (dr, dVr, dVt, du, z, Vz) at t1. With one burn pass dv2 = 0.
Eigen::Matrix<double, 6, 1> linear_deviations_from_impulses(double dphi1_rad,
                                                            const Eigen::Vector3d& dv1,
                                                            double dphi2_rad,
                                                            const Eigen::Vector3d& dv2);

struct ImpulsePair {
  Eigen::Vector3d dv1 = Eigen::Vector3d::Zero();  // RTN, units of V0, at dphi1
  Eigen::Vector3d dv2 = Eigen::Vector3d::Zero();  // RTN, units of V0, at dphi2
  double dv_total() const { return dv1.norm() + dv2.norm(); }
};

// (1) solved for the six impulse components at the trial points dphi1, dphi2 (in-plane 4x4,
// out-of-plane 2x2). nullopt where either block is singular (e.g. burns a multiple of pi apart
// for the out-of-plane block).
std::optional<ImpulsePair> solve_two_impulses(const OrbitDeviations& deviations, double dphi1_rad,
                                              double dphi2_rad);

struct TwoImpulseSweep {
  double dphi1_rad = 0.0;  // the earlier burn (dphi1 > dphi2)
  double dphi2_rad = 0.0;
  ImpulsePair impulses;
};

// The sweep of seed 001: (1) solved over burn points 0 <= dphi2 < dphi1 <= span, keeping the
// least total delta-v. A grid of `step_rad` (at most `max_points` points over the span), then two
// finer grids around the best pair.
std::optional<TwoImpulseSweep> sweep_two_impulses(const OrbitDeviations& deviations,
                                                  double span_rad, double step_rad,
                                                  int max_points = 400);

// --- one long burn, thrust fixed in RTN: (2)-(12) ---------------------------------------------

// (4): the arc dphi in (0, 2 pi) with 2 sin(dphi / 2) / dphi = de / da. Ratios >= 1 give the
// impulsive limit (a tiny arc), ratios <= 0 the full revolution.
double arc_from_eccentricity_ratio(double de_over_da);

struct InPlaneArc {
  double arc_rad = 0.0;           // dphi, from (4)
  double accel_over_wc = 0.0;     // w / wc from (3); negative for a braking burn
  double dv_over_v0 = 0.0;        // dV / V0 = dphi w / wc (signed like w)
  double centre_alpha_rad = 0.0;  // arc centre as a direction angle, from (5)
};
// (2)-(5) for tangential thrust: dphi from (4), w from (3), the centre from (5) (atan2 of the
// eccentricity-vector change, turned by pi for a braking burn, whose de points away from it).
InPlaneArc in_plane_arc(double da, const Eigen::Vector2d& de);

// (7): dphi = 2 asin(di wc / (2 w)) for out-of-plane thrust of known w; nullopt when w is too
// small to turn the plane by di in one revolution.
std::optional<double> out_of_plane_arc(double di, double accel_over_wc);

struct YawedArc {
  double arc_rad = 0.0;               // dphi from (4)
  double tangential_over_wc = 0.0;    // w_t / wc from (8), signed
  double normal_over_wc = 0.0;        // w_z / wc from (9), signed (towards +N positive)
  double yaw_rad = 0.0;               // psi from (10): atan2(w_z, |w_t|)
  double dvt_over_v0 = 0.0;           // (11)
  double dvz_over_v0 = 0.0;           // (12)
  double centre_alpha_rad = 0.0;      // arc centre as a direction angle
  bool centre_on_plane_line = false;  // centre from the planes' intersection, not from (5)
  double accel_over_wc() const { return std::hypot(tangential_over_wc, normal_over_wc); }
  double dv_over_v0() const { return std::hypot(dvt_over_v0, dvz_over_v0); }
};
// (4), (8)-(12): tangential and normal thrust combined by the yaw psi. The centre is the line
// where the two orbit planes intersect (the paper's choice), taking of its two ends the one
// nearer the centre (5) gives, unless the plane change is too small to define the line
// (|psi| < min_yaw_for_plane_line_rad), when (5) is used. The sign of w_z follows from which
// end: at the opposite end the same plane change needs the opposite thrust.
YawedArc yawed_arc(const OrbitDeviations& deviations, double min_yaw_for_plane_line_rad = 0.17);

// Argument-of-latitude lead du at t1 produced by a tangential thrust w / wc on the arc of
// travel angles [dphi_centre - arc/2, dphi_centre + arc/2]: (1)'s du row integrated over the arc,
// -(w/wc) [1.5 phi^2 + 4 cos phi] between the arc's ends. Used to pick the revolution of a burn
// (e and a do not see it; du drifts with the time spent on the new orbit).
double along_track_lead_of_arc(double accel_over_wc, double dphi_centre_rad, double arc_rad);

// --- two long in-plane burns: (13) ------------------------------------------------------------

struct TwoArcs {
  double arc1_rad = 0.0;  // burn centred on the direction of de; negative = braking
  double arc2_rad = 0.0;  // burn centred opposite; negative = braking
};
// (13) for a known w / wc; nullopt when no solution exists (the asin argument exceeds 1).
std::optional<TwoArcs> two_in_plane_arcs(double da, double de_norm, double accel_over_wc);

// --- the entry point ----------------------------------------------------------------------------

struct FirstGuessOptions {
  double max_eccentricity = 0.05;  // the near-circular domain of the paper
  // Acceleration of the engine if known (lowthrust-2 needs w, (13)); otherwise it is fitted to
  // the along-track lead du, see first_guess_lowthrust2.
  std::optional<double> known_accel_mps2;
  // Used only where the data cannot give the arc (a pure plane change, (7) needs w).
  double nominal_accel_mps2 = 1e-3;
  double sweep_step_rad = 3.0 * astro::constants::kPi / 180.0;
  IntersectionSearch intersection;
};

// Each model alone (all need e <= max_eccentricity; first_guesses does the domain check):
// impulsive-1 from the numerical orbit intersection (single_impulse.hpp), no domain limit.
ManeuverHypothesis first_guess_impulsive1(const astro::Propagator& propagator,
                                          const astro::CartesianState& before,
                                          const astro::CartesianState& after,
                                          const FirstGuessOptions& options = {});
// impulsive-2: the sweep of (1).
ManeuverHypothesis first_guess_impulsive2(const ReferenceArc& arc,
                                          const astro::CartesianState& after,
                                          const FirstGuessOptions& options = {});
// lowthrust-1: (4), (8)-(12), its revolution chosen by du; a pure plane change uses (7) with
// nominal_accel_mps2.
ManeuverHypothesis first_guess_lowthrust1(const ReferenceArc& arc,
                                          const astro::CartesianState& after,
                                          const FirstGuessOptions& options = {});
// lowthrust-2: (13) with w = known_accel_mps2, or fitted: among burns in consecutive
// half-orbits on the relative apsidal line, the w and placement whose du matches the observed
// one (w from the lowest acceleration whose arcs fit in their half-orbits up to the impulsive
// limit).
ManeuverHypothesis first_guess_lowthrust2(const ReferenceArc& arc,
                                          const astro::CartesianState& after,
                                          const FirstGuessOptions& options = {});

// One hypothesis per model, in the order impulsive-1, impulsive-2, lowthrust-1, lowthrust-2.
// The long-burn guesses take two more passes: after a first pass on the deviations at t1, the
// deviations are taken again just after the guessed end of the burn(s) (10 % of the burn time
// + 30 s later), with `after` propagated back there. Near the burn the linear relations hold
// far better than after a long coast, over which the along-track drift grows nonlinear and J2
// acts differently on the two orbits (seed 001's phi_f may be any post-burn point); on the
// paper's 50 m/s cases this takes the errors from several % to its level or below.
// `before` at t0, `after` at t1 > t0, GCRF; `propagator` carries the force model the ODs were
// made with. Throws std::invalid_argument if t1 <= t0.
std::vector<ManeuverHypothesis> first_guesses(const astro::Propagator& propagator,
                                              const astro::CartesianState& before,
                                              const astro::CartesianState& after,
                                              const FirstGuessOptions& options = {});

// Two impulses with an OD between them: `between` was made after the first and before the
// second. Each OD pair (before -> between, between -> after) holds one impulse, so each gets its
// own impulsive-1 guess, and the two make one impulsive-2 hypothesis. For a refinement with
// RefineOptions::burns_before_post_od 2, where the OD between the impulses makes their
// split observable (seed 001's two-impulse sweep, eq. (1), assumes it is not). Throws
// std::invalid_argument unless the epochs increase.
ManeuverHypothesis first_guess_straddling_impulses(const astro::Propagator& propagator,
                                                   const astro::CartesianState& before,
                                                   const astro::CartesianState& between,
                                                   const astro::CartesianState& after,
                                                   const FirstGuessOptions& options = {});

// More starting points for the lowthrust-1 refinement, beside seed 001's guess among `guesses`
// (first_guesses' output): the refinement from that guess alone ends in another basin for a
// quarter to a half of simulated long burns (tests/validation/model_choice_validation_test.cpp):
// a burn one revolution off (along-track arcs repeat every revolution), or, for thrust with a
// radial part, which eqs. (8)-(12) do not model, a guess near the impulsive limit. Returned:
// * the impulsive-1 guess spread into burns of a quarter and a half revolution centred on its
//   epoch, its dv direction kept (radial part included);
// * seed 001's lowthrust-1 guess shifted by one revolution either way.
// Each is clamped to [before.epoch, after.epoch] (the refinement's bounds) and skipped when it
// does not fit there. For choose_maneuver_model's `restarts`, which refines them only when
// the lowthrust-1 fit from `guesses` did not converge to a determined solution.
std::vector<ManeuverHypothesis> lowthrust1_restarts(const std::vector<ManeuverHypothesis>& guesses,
                                                    const astro::CartesianState& before,
                                                    const astro::CartesianState& after);

// Starting points from a refined one-impulse fit (`impulse`, impulsive-1), for when that fit does
// not explain the ODs and the lowthrust-1 fit did not converge to a determined solution
// (choose_maneuver_model, ModelChoiceOptions::refined_impulse_restarts). Seen in
// tests/validation/model_choice_validation_test.cpp: a long burn with a radial or cross-track
// part is fitted by an impulse at the wrong half revolution (chi-square in the hundreds), and the
// lowthrust-1 refinement from seed 001's guess collapses to the impulsive limit.
//
// The impulse moved by -1, -1/2, +1/2 and +1 revolution, kept inside [before.epoch,
// after.epoch]. Half a revolution on, the radial and cross-track unit vectors have turned by pi
// against the orbit's fixed directions, so those components change sign: the same change of the
// orbit plane and the same radial part of the eccentricity-vector change (Gauss's equations for
// a near-circular orbit, e.g. Vallado, Fundamentals of Astrodynamics and Applications, 4th ed.,
// sec. 9.3); a whole revolution on, the same impulse (an along-track impulse's epoch is fixed
// only modulo a revolution by two ODs).
std::vector<ManeuverHypothesis> impulse_revolution_restarts(const ManeuverHypothesis& impulse,
                                                            const astro::CartesianState& before,
                                                            const astro::CartesianState& after);

// The impulse spread into lowthrust-1 burns of 0.2, 0.35 and 0.5 revolution centred on its epoch
// (clamped into [before.epoch, after.epoch]), the radial and cross-track components scaled by
// dphi / (2 sin(dphi / 2)), dphi the burn's arc: a burn over an arc changes the eccentricity
// vector and the plane by 2 sin(dphi / 2) / dphi of what the same impulse at its centre does
// (seed 001, eq. (4) for the in-plane part, the same average of cos u and sin u for the
// cross-track part), while its along-track part changes a by all of it, so the start reproduces
// the impulse's effect on the orbit.
std::vector<ManeuverHypothesis> impulse_spread_restarts(const ManeuverHypothesis& impulse,
                                                        const astro::CartesianState& before,
                                                        const astro::CartesianState& after);

// `long_burn` (lowthrust-1 or -2) with its burn number burn_index stretched or shortened to
// `duration_s` about the same centre, moved inside [before.epoch, after.epoch] and cut to that
// span, its radial and cross-track dv scaled by the ratio of the two arcs' sin(x) / x shares (seed
// 001, eq. (4); see refined_long_burn_restarts) so that it changes the orbit about as the burn
// did. The other burn, the method and the notes are the hypothesis' own. None for an impulsive
// model, a burn without duration, or a new arc past the least share (0.2, about 0.8 revolution).
std::optional<ManeuverHypothesis> long_burn_arc_rescaled(const ManeuverHypothesis& long_burn,
                                                         std::size_t burn_index, double duration_s,
                                                         const astro::CartesianState& before,
                                                         const astro::CartesianState& after);

// Starting points from a refined lowthrust-1 fit (`long_burn`) with a radial and cross-track
// part of at least 10 % of its dv, for the other minima of a long burn's valleys
// (choose_maneuver_model, ModelChoiceOptions::refined_long_burn_restarts):
// * its arc shortened and lengthened (x0.75, x1.33) about the same centre, the radial and
//   cross-track dv scaled so that the start keeps the fit's effect on the orbit: a burn over an
//   arc dphi changes the eccentricity vector and the plane by sin(dphi / 2) / (dphi / 2) of what
//   the same dv at its centre does (seed 001, eq. (4); see impulse_spread_restarts), while its
//   along-track part changes a by all of it. Two post ODs fix that effect better than the arc, so
//   the (duration, off-track dv) valley can hold several minima (argus simulate, LEO, thrust in
//   a random direction: a 0.92 m/s mostly radial 49 min burn refined to 1.21 m/s over 58 min,
//   chi-square 9.7 and 6 sigma off, while the minimum near the truth has 8.3). Only arcs whose
//   share stays above 0.2: towards a whole revolution the burn mostly cancels itself and the
//   scaled dv means little;
// * the same burn a revolution earlier and later, inside [before.epoch, after.epoch] (a 1.26 m/s
//   burn refined a revolution early, chi-square 5.16 against 4.99 at the truth's revolution).
// An along-track burn gets none: its arc hardly changes what it does, and in argus simulate's
// along-track scenarios the moved starts found no other minimum while doubling the time.
std::vector<ManeuverHypothesis> refined_long_burn_restarts(const ManeuverHypothesis& long_burn,
                                                           const astro::CartesianState& before,
                                                           const astro::CartesianState& after);

// The refined impulse with its radial part traded for an epoch shift: radial part removed, epoch
// moved by -R / (2 T n) (n the mean motion, R and T the radial and along-track dv), clamped into
// [before.epoch, after.epoch]; none without an along-track part or with a radial part under 1 %
// of |dv|. Why: for a near-circular orbit a radial dv R at argument of latitude u changes the
// eccentricity vector by (R / v)(sin u, -cos u), and moving an along-track dv T by du changes
// its (2 T / v)(cos u, sin u) by -(2 T du / v)(sin u, -cos u) (Gauss's equations, e.g. Vallado,
// 4th ed., sec. 9.3): to first order the two are one. Two ODs after a large along-track burn
// therefore fit a valley of (epoch, R) nearly equally well (argus simulate, LEO, 3 h ODs: a
// 3.92 m/s along-track burn refined to R = -0.82 m/s 105 s early, chi2 5.2, against chi2 7.8 near
// the truth), and the refinement stops at whichever minimum its start leads to; this start
// leads to the other.
std::optional<ManeuverHypothesis> impulse_radial_exchange_restart(
    const ManeuverHypothesis& impulse, const astro::CartesianState& before,
    const astro::CartesianState& after);

}  // namespace argus::maneuver
