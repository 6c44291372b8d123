#pragma once
// Refinement of a maneuver hypothesis by nonlinear least squares (Ceres), with the parameter
// covariance, the fit statistics and the caveats a report needs.
//
// Seed 001's analytic formulas (first_guess.hpp) are linearised about a circular orbit; the
// paper's own outlook is "improve accuracy with an iterative procedure". This is that procedure:
// the prior OD is propagated through the candidate burns with the full force model and compared
// with every post-maneuver OD, and the burn parameters are adjusted until the whitened residuals
// are least.
//
// Use it when you have a hypothesis (any model, from any first guess) and want the best burns the
// ODs support, with honest 1-sigma errors. Use choose_maneuver_model (model_choice.hpp) when you
// have hypotheses under several models and must say which one the data prefer.
//
// Formulation (why it is built this way):
// * Unknowns: the prior state x0 (6, constrained by the prior OD) and the burn parameters.
//   Residuals: z = L0^-1 (x0 - x0_OD) for the prior, and W_k (x_k(x0, burns) - y_k) for each post
//   OD k, with W_k = L_k^-1 from the Cholesky factor of the post OD covariance alone. Whitening
//   each residual by "propagated prior + post" covariance instead would be exact for one post OD
//   but double-counts the prior's error with several post ODs (their predictions share it, so
//   their residuals are correlated); carrying x0 as an unknown with its own prior residual block
//   is the exact Gaussian likelihood for any number of independent ODs, and the parameter
//   covariance then includes the prior's uncertainty.
// * Jacobians: analytic through the state transition matrix. An impulse at t_b maps a state
//   deviation by G = I + [0; d(R^T dv)/dx] (the RTN frame turns with the state) and contributes
//   d x_f/d dv = Phi(t_f, t_b) [0; R^T] and d x_f/d t_b = Phi(t_f, t_b) (G f(x-) - f(x+)) (f the
//   state derivative). A finite burn's ignition and cut-off contribute -/+ Phi [0; a_gcrf] (the
//   jump of f there); its RTN acceleration vector contributes the sensitivity integral
//   int Phi(t, tau) [0; R^T(tau)] dtau over the arc, evaluated by composite Gauss-Legendre
//   quadrature on STM segments ending at the nodes. Unit tests check all of it against central
//   differences.
// * Bounds: burn epochs and ignitions in [prior epoch, first post OD epoch], durations in
//   [0, window]; "cut-off before the first post OD" is an exact hinge residual (zero inside the
//   feasible set), since Ceres has box bounds only. Two burns are not ordered by a constraint:
//   the model is symmetric under exchanging them, so the result is simply sorted by epoch.
// * Covariance: ceres::Covariance (dense SVD) of all parameters, mapped to 1-sigma per burn.
//   When the Jacobian is rank deficient (more burn parameters than the ODs can separate) there is
//   no covariance and the result says so instead of inventing one; a burn epoch whose sigma is
//   large is flagged as ambiguous in the hypothesis' notes.
#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "argus/astro/propagator.hpp"
#include "argus/maneuver/maneuver_model.hpp"

namespace argus::maneuver {

// One orbit determination: a GCRF state and the 6x6 covariance of (x, y, z, vx, vy, vz) in SI
// units (m^2, m^2/s, m^2/s^2). The covariance must be symmetric positive definite.
struct OrbitDetermination {
  astro::CartesianState state;
  astro::Matrix6d covariance = astro::Matrix6d::Identity();
};

// Composite Gauss-Legendre quadrature of the finite-burn sensitivity integrals: each thrust arc
// is cut into sub-arcs of at most max_arc_s with `nodes` nodes each. The integrand varies on the
// orbital time scale (1/n ~ 900 s in LEO), so 6 nodes on 900 s arcs leave a relative error far
// below the OD noise (checked against central differences in the unit tests).
struct QuadratureSettings {
  int nodes = 6;
  double max_arc_s = 900.0;
};

struct RefineOptions {
  astro::IntegratorSettings integrator{};
  QuadratureSettings quadrature{};
  int max_iterations = 50;
  // Relative changes of the cost and of the parameters at which Levenberg-Marquardt stops: 1e-8
  // of a chi-square of ~10 is 1e-7, of a burn epoch 1e-4 s, far below any sigma. At 1e-10 the
  // long burns' flat valleys kept it creeping to the iteration limit (argus simulate's LEO long
  // burns: several fits at their final chi-square to 1e-3 still ran 50 iterations), and model
  // selection's p95 in estimation_bench was 151 / 391 ms (J2 / LEO preset) against 121 / 297 ms
  // now. argus simulate's scenarios gave the same figures; model_choice_validation_test's table
  // too but for one trial of the any-direction long burns (91 -> 90 of 120 right).
  double function_tolerance = 1e-8;
  double parameter_tolerance = 1e-8;
  double gradient_tolerance = 1e-14;
  // Jacobians (and so the parameter covariance) from the variational equations of point mass +
  // J2 instead of the full force model (astro::with_approximate_partials); residuals always use
  // the full model, so the fit converges to the same minimum. Saves most of the variational
  // equations' cost under the LEO preset (12x12 field, numerical drag, Sun and Moon partials),
  // which dominates a refinement; what it changes in the results is measured in refine_test.cpp.
  bool approximate_partials = true;
  // A burn epoch (or ignition) whose 1-sigma exceeds this is reported as ambiguous: the data fix
  // the burn's effect but not when it happened (e.g. an along-track impulse from one post OD).
  double ambiguous_epoch_sigma_s = 60.0;
  // Where burns may lie: between the prior OD and post OD number burns_before_post_od (1-based,
  // in time order, clamped to the number of post ODs; burn_window_end). By default the first
  // post OD (the jump the detector saw): then every post OD is after every burn and together they
  // constrain only the post-burn orbit, six numbers, so a two-burn model (8 or 10 parameters) is
  // a 2- or 4-parameter family of equally good fits however many post ODs there are, and the
  // result says so. A later post OD lets burns run past the ones before it, and a post OD that
  // falls inside the maneuver makes its split observable; the post ODs after the window's end
  // then fix the orbit after the maneuver.
  std::size_t burns_before_post_od = 1;
  // A finite burn lasts at most this many revolutions of the prior orbit (0: only the window
  // bounds it). One: seed 001's one-burn model is an arc dphi of at most a revolution (its
  // eqs. (2), (7)), and a thrust fixed in RTN for longer cancels its own radial and cross-track
  // effect, which the ODs then cannot pin: argus simulate, LEO, two impulses of 1.7 m/s in all
  // were reported as a 1.8 h lowthrust-1 burn of 24 m/s, mostly cross-track, beating
  // impulsive-2's 1.76 m/s on BIC. An along-track burn of many revolutions (electric orbit
  // raising) needs a larger value.
  double max_burn_revolutions = 1.0;
  // False: a finite burn's radial acceleration is held at zero, its thrust in the plane of T and
  // N, as in seed 001's one-burn model (thrust along T, yawed out of plane by psi: eqs. (8)-(12)).
  // The fit then has one parameter fewer per burn (degrees_of_freedom counts it) and the
  // covariance gives the radial components zero variance. model_choice.cpp uses it to test
  // whether a long burn's radial thrust is significant.
  bool radial_thrust = true;
  // True: every finite burn's duration stays at its starting value, and the fit has one
  // parameter fewer per burn. A stepping stone, not a result: the covariance is not computed.
  // model_choice.cpp fits a long burn at a given arc this way before freeing the arc: with the
  // arc held, the rest is as well conditioned as an impulse, while a free start far along a
  // long burn's (duration, dv) valley slides back to the impulse (argus simulate, LEO, a
  // 0.86 m/s cross-track burn over half a revolution: from the impulse spread over 0.2-0.5
  // revolution the free fits stopped at 280-360 s and chi-square 35; held at half a revolution,
  // 5.5).
  bool hold_duration = false;
};

// 1-sigma uncertainties of one refined burn; nullopt where the quantity does not apply (an
// impulse has no duration) or could not be estimated (rank-deficient fit).
struct BurnSigmas {
  std::optional<double> start_s;  // epoch of an impulse, ignition of a finite burn
  std::optional<double> duration_s;
  std::optional<Eigen::Vector3d> dv_rtn_mps;
  std::optional<double> dv_mps;  // of |dv|
  std::optional<double> accel_mps2;
  // Thrust direction of a finite burn (see thrust_angles_deg).
  std::optional<double> in_plane_angle_deg;
  std::optional<double> out_of_plane_angle_deg;
};

// Direction angles of an RTN vector: in-plane angle from T towards R (atan2(R, T)) and the
// out-of-plane angle towards N (asin(N / |v|)), in degrees. {0, 0} for a zero vector.
Eigen::Vector2d thrust_angles_deg(const Eigen::Vector3d& rtn);

enum class RefineStatus { Converged, NoConvergence, Failed };
std::string_view to_string(RefineStatus status);

struct RefinementResult {
  ManeuverHypothesis hypothesis;   // the refined burns, in time order; method "ceres"
  std::vector<BurnSigmas> sigmas;  // one per burn, same order
  // 1-sigma of the total |dv| (hypothesis.dv_total_mps()), with the correlations between the
  // burns that the per-burn sigmas lack: two arcs or two impulses that share one orbit change
  // trade dv against each other, so the total is fixed better than the burns' sigmas in
  // quadrature say. Present with the covariance.
  std::optional<double> dv_total_sigma_mps;
  // The estimated parameters and their covariance (when available), named in
  // `parameter_names`: the prior state "x0.x_m" ... "x0.vz_mps" (GCRF), then per burn i
  // (1-based, in time order) "burn<i>.epoch_s" (seconds after the prior OD), and
  // "burn<i>.dv_r_mps", "burn<i>.dv_t_mps", "burn<i>.dv_n_mps" for an impulse, or
  // "burn<i>.duration_s", "burn<i>.accel_r_mps2", "burn<i>.accel_t_mps2", "burn<i>.accel_n_mps2"
  // for a finite burn.
  std::vector<std::string> parameter_names;
  Eigen::VectorXd parameters;
  std::optional<Eigen::MatrixXd> covariance;

  double chi2_initial = 0.0;  // whitened chi-square at the initial hypothesis
  double chi2 = 0.0;          // after: prior block + every post OD block
  int residual_count = 0;     // 6 * (1 + number of post ODs)
  // 6 * post ODs - the burn parameters the data can determine (at most 6 when every post OD
  // follows every burn).
  int degrees_of_freedom = 0;
  bool underdetermined = false;  // more burn parameters than the ODs can separate
  int iterations = 0;
  RefineStatus status = RefineStatus::Failed;
  std::string termination;  // Ceres's message
  // True when some burn parameter is poorly determined (see the hypothesis' notes).
  bool ambiguous = false;
  // The covariance exists only because the second, tolerant pass of ceres::Covariance accepted
  // a near-singular Jacobian (refine.cpp): the fit is not at a well-determined minimum.
  bool weakly_determined = false;
  // The ODs alone left the covariance singular (a finite burn's arc trading against its thrust),
  // and it was computed with each burn's ignition and duration uniform over their bounds
  // (refine.cpp, BoundedParameterPrior): the sigmas of what the ODs fix include the arc's spread.
  bool covariance_from_bounds = false;

  // The refined trajectory at the epoch of the last post OD (after every burn), and its
  // covariance propagated from the parameter covariance: the report's post_state.
  astro::CartesianState post_state;
  std::optional<astro::Matrix6d> post_covariance;
};

// The post OD burns must end by under `options`: number options.burns_before_post_od of
// `after`, in time order (RefineOptions). Throws std::invalid_argument when `after` is empty or
// burns_before_post_od is 0.
const OrbitDetermination& burn_window_end(const std::vector<OrbitDetermination>& after,
                                          const RefineOptions& options);

// The longest finite burn the refinement allows after `before` in a window of window_s seconds:
// max_burn_revolutions of the orbit at `before` (none when 0 or the orbit is not bound), and at
// most the window.
double max_burn_duration_s(const astro::CartesianState& before, double window_s,
                           const RefineOptions& options);

// Refine `initial` (any model; its burns are clamped into [before, first post OD] first) against
// the prior OD `before` and the post-maneuver ODs `after` (at least one, every epoch after
// `before`; any order). `base_model` is the force model without the maneuver. Throws
// std::invalid_argument for bad input (no post OD, a non-positive-definite covariance, a
// hypothesis whose burn count does not match its model).
RefinementResult refine_maneuver(const std::shared_ptr<const astro::ForceModel>& base_model,
                                 const OrbitDetermination& before,
                                 const std::vector<OrbitDetermination>& after,
                                 const ManeuverHypothesis& initial,
                                 const RefineOptions& options = {});

// 1-sigma values of each burn (time order) from a covariance of the parameters of
// RefinementResult::parameters (prior state, then the burns), by first-order propagation. For a
// covariance other than the refinement's own (model_choice.cpp widens it over other minima).
// Throws std::invalid_argument when the sizes do not match the model.
std::vector<BurnSigmas> burn_sigmas_from_covariance(ManeuverModel model,
                                                    const Eigen::VectorXd& parameters,
                                                    const Eigen::MatrixXd& covariance);

// 1-sigma of the total |dv| over the burns from the same covariance, with the burns'
// correlations (RefinementResult::dv_total_sigma_mps). Throws std::invalid_argument as above.
double dv_total_sigma_from_covariance(ManeuverModel model, const Eigen::VectorXd& parameters,
                                      const Eigen::MatrixXd& covariance);

// --- the model the refinement fits, exposed for verification and for other estimators -------

// Burn parameters of a hypothesis as one vector, per burn in order: impulse
// [epoch_s, dv_r, dv_t, dv_n], finite burn [start_s, duration_s, a_r, a_t, a_n] (seconds after
// `origin`, m/s, m/s^2).
Eigen::VectorXd burn_parameters(const ManeuverHypothesis& hypothesis, astro::Epoch origin);
ManeuverHypothesis hypothesis_from_parameters(ManeuverModel model,
                                              const Eigen::VectorXd& parameters,
                                              astro::Epoch origin);

struct PredictionWithPartials {
  std::vector<astro::CartesianState> states;     // at each requested epoch
  std::vector<astro::Matrix6d> d_state_d_prior;  // d state_k / d prior state
  // d state_k / d burn parameters, columns in burn_parameters order (empty without partials).
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> d_state_d_burns;
};

// The prior state propagated through the burns (parameters as in burn_parameters, from
// prior.epoch) to each of `epochs` (all >= prior.epoch), with the partial derivatives when
// `with_partials`. Burns may lie anywhere after prior.epoch; burn arcs may overlap.
PredictionWithPartials predict_with_partials(
    const std::shared_ptr<const astro::ForceModel>& base_model,
    const astro::IntegratorSettings& settings, const QuadratureSettings& quadrature,
    const astro::CartesianState& prior, ManeuverModel model, const Eigen::VectorXd& parameters,
    const std::vector<astro::Epoch>& epochs, bool with_partials);

}  // namespace argus::maneuver
