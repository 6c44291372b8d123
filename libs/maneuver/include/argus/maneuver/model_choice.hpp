#pragma once
// Model choice: refine a hypothesis under every candidate model and keep the one the data prefer,
// with a complexity penalty, reporting the alternatives and saying when the data cannot tell the
// models apart. Also the conversion of a refined hypothesis to the report's burns.
//
// Criterion: the Bayesian information criterion of the whitened fit,
//   BIC = chi2 + k ln(n),
// with n = 6 (1 + post ODs) whitened residuals and k = 6 + the burn parameters the data determine
// (Schwarz 1978; for Gaussian errors with known covariance -2 ln L = chi2 + const). Post ODs that
// all follow the burns fix only the post-burn orbit, so a two-burn model has at most 6
// determined parameters (RefinementResult::underdetermined); it wins only when one burn cannot
// explain the jump, and its burns are then reported as one member of a family (ambiguous). Two
// models whose BIC differ by less than ModelChoiceOptions::bic_ambiguity are reported as not
// distinguishable (Kass & Raftery 1995: a difference below 2 is "not worth more than a bare
// mention"), and of such models the one with the fewest parameters is chosen (parsimony: the
// richer model has not shown that the data need it), unless it needs more than four times the
// least dv among them (seed 001's least total dV among equal fits). Within lowthrust-1 the same
// criterion decides whether the long burn has a radial thrust at all (radial_thrust_test).
#include <string>
#include <string_view>
#include <vector>

#include "argus/io/records.hpp"
#include "argus/maneuver/refine.hpp"

namespace argus::maneuver {

struct ModelChoiceOptions {
  RefineOptions refine{};
  double bic_ambiguity = 2.0;
  // Restarts (choose_maneuver_model's `restarts`) are skipped when one impulse already explains
  // the ODs: its fit's chi-square has an upper-tail probability above this for its degrees of
  // freedom. A richer model can then win the BIC only by a small margin, and each restart costs
  // a refinement that mostly ends at the iteration limit: on the e2e bench's maneuvers (1 m/s
  // impulses, Leo preset) the restarts took the report latency from p50 0.37 s to 1.5 s, and
  // with this at 0.3 back to 0.39 s, while model_choice_validation_test's table stayed the same
  // (at 0.01 it lost 1-2 trials in three of its rows). 0: never skip.
  double restart_unless_impulse_p = 0.3;
  // After the starts and restarts, when the lowthrust-1 fit is still not at a determined minimum
  // and no impulse explains the ODs: the refined impulse moved by half and whole revolutions
  // (impulse_revolution_restarts, the best impulse kept), then spread into long burns
  // (impulse_spread_restarts). Measured on model_choice_validation_test's table (60 trials per
  // setting, seeds 500 and 900): impulsive-1 truths right in 3-5 % more of the trials in all four
  // cells (an impulse fit stuck at the wrong half revolution, chi-square in the hundreds, now
  // found); low-thrust truths within two trials either way per cell (the four cells' fractions
  // summed: T/N -0.05, any direction +0.04; without the spread starts -0.11 and -0.12: the better
  // impulse fits alone tie more long burns). Up to seven more refinements, only for maneuvers
  // that no impulse explains.
  bool refined_impulse_restarts = true;
  // ... skipped when one impulse explains the ODs at this upper-tail probability (as
  // restart_unless_impulse_p, stricter: the round costs up to seven refinements, three of them
  // long burns, ~1.5 s under the LEO preset, and what it found in the table were fits that one
  // impulse clearly did not explain). 0: never skip.
  double refined_impulse_restarts_unless_impulse_p = 0.01;
  // Last, unless one impulse explains the ODs (refined_impulse_restarts_unless_impulse_p): the
  // lowthrust-1 fit restarted with its arc shortened and lengthened and a revolution either way
  // (refined_long_burn_restarts), each kept by the rules of every start. Up to four more
  // refinements. Measured in the commit that added them (argus simulate, LEO, long burns in random
  // directions, seeds 11-13): dv within max(2 sigma, 1 %) 41 -> 44 of 48, with the second round's
  // new conditions and the hinge-free covariance; estimation_bench's full selection p95 185 ->
  // 391 ms (LEO preset) in that commit.
  bool refined_long_burn_restarts = true;
  // Then the lowthrust-2 fit, unless at a determined minimum, refined again from its own arcs
  // (model_choice.cpp has the case): one more refinement, for two-arc fits only.
  bool refit_two_arcs_from_their_fit = true;
  // Then, for each long-burn fit within 6 of the best BIC: a profile of each arc the ODs fix
  // loosely. Loosely means: within 2 sigma of its length, the sin(x)/x loss of seed 001 eq. (4)
  // would change |dv| by more than its sigma. The arc is refitted with its length held longer,
  // in 1, 3 and 7 steps of the shorter of the arc and twice its sigma, while the fit stays within
  // a likelihood ratio of 0.01. A point that fits better than the fit is a start, refined freely
  // and kept by the rules of every start. The points widen the chosen fit's sigmas by their
  // likelihood ratio: the linearised sigma at the fitted arc cannot see how dv grows along the
  // arc (model_choice.cpp has the case). Up to three held refinements per arc and one free one
  // per model; none for an arc the ODs fix.
  bool profile_long_arcs = true;
  // Last of the search: the lowthrust-1 and lowthrust-2 fits are refitted with their radial
  // thrust held at zero (RefineOptions::radial_thrust), and that fit replaces each when its BIC
  // is no worse (and it still explains the ODs, fit_rejection_probability).
  bool radial_thrust_test = true;
  // Prior odds that a long burn thrusts radially at all, against thrust along T and N only (seed
  // 001's long burns, eqs. (2)-(12)). 1: no preference, the BIC alone decides (the prior for
  // thrust in any direction). Below 1, a long-burn fit with free radial thrust is charged
  // 2 ln(1/odds) beyond the BIC's ln n for that parameter, in radial_thrust_test and in its
  // minimum's weight in the sigmas (widen_over_other_minima): Bayes' rule with a point prior at
  // zero radial thrust. Why it matters: over an arc of half a revolution a radial thrust trades
  // against the arc's centre and length (model_choice.cpp), so along-track burns have minima with
  // a radial part and 10 % more |dv| at chi-square +1, and the BIC alone keeps them at weights of
  // 0.1-0.4. The operators' records in shared/data/tle-maneuvers (CryoSat-2, Jason-2, SARAL, 313
  // burns of at least 0.01 m/s, dv in radial, along-track, cross-track) have none with more than
  // 1.2 % of its dv radial (CryoSat-2 1.15 % median, its thrusters' alignment; Jason-2 and SARAL
  // 0): for operated satellites the odds are at most 3/313 ~ 0.01 (the rule of three's 95 %
  // bound on an event not seen in 313 trials), PipelineConfig's default.
  double radial_thrust_prior_odds = 1.0;
  // The upper-tail probability of the chi-square under which a fit does not explain its ODs (the
  // pipeline's jump-test false-alarm probability); 0: not checked. radial_thrust_test does not
  // hold the radial thrust at zero when that makes a fit that explains the ODs one that does not:
  // then the ODs demand the radial thrust, whatever the BIC says. argus simulate, LEO, lowthrust-2
  // along T with an OD inside, seed 11: held, one burn's fit rose from chi-square 22 (8 degrees of
  // freedom) past the test, and the pipeline made its ODs a cross-tag.
  double fit_rejection_probability = 0.0;
  // The refined impulse is spread into long burns (impulse_spread_restarts: arcs of 0.2-0.5
  // revolution, each held at its duration first, the best two then freed) also when it explains
  // the ODs, if its radial and cross-track parts reach 10 % of its dv and the long burn's fit is
  // not already better than it by ln n: over an arc those parts act as a smaller impulse at its
  // centre would (seed 001, eq. (4)), so the impulse explains a long burn's jump and the long
  // burn's own fit stops at the impulsive limit (model_choice.cpp has the case).
  bool off_track_spread_restarts = true;
  // The spread about the impulse's epoch moved by half and whole revolutions too (where the
  // interval has them), not only about its own: a cross-track or radial impulse does the same at
  // every revolution, and the long burn may centre on another one.
  bool spread_at_other_revolutions = true;
  // Measured, both together, with the held arcs and radial_thrust_test for long burns that
  // stopped at their iteration limit (argus simulate, LEO, long burns in random directions, one
  // scenario of 48 burns, seed 11): dv within max(2 sigma, 1 %) 41 -> 42 of 48, right model 43 ->
  // 44, rms normalised error 2.82 -> 1.01 (a 0.86 m/s cross-track burn reported as two impulses
  // is now the long burn, 0.845 +- 0.037 m/s; a 0.61 m/s radial burn reported as a 0.33 m/s
  // impulse 18 sigma off is 2.1 sigma off); seeds 11-13 of the 16-burn scenario: rms 1.15 / 0.93
  // / 3.90 -> 1.15 / 0.93 / 1.17. model_choice_validation_test's table, both settings:
  // lowthrust-1 T/N 0.92 -> 0.95, any direction 0.75 -> 0.80, impulsive-1 0.98, impulsive-2 0.91
  // -> 0.90. estimation_bench's full selection for an impulse with off-track parts (the path's
  // costliest case, Leo preset): p95 413 ms.
  // After the choice: the chosen fit's |dv| sigmas widened over the other models' fits by their
  // BIC weights (widen_dv_over_other_models). The chosen fit's covariance knows nothing of the
  // models the BIC could not rule out: a 0.70 m/s mostly radial burn over half a revolution was
  // reported as a 0.49 m/s impulse, +- 4 mm/s (55 sigma off), tied with a 0.67 m/s long burn at
  // BIC weight 0.62; widened, +- 0.11 m/s.
  bool widen_dv_over_models = true;
};

struct ModelFit {
  ManeuverModel model = ManeuverModel::Impulsive1;
  RefinementResult refinement;
  double bic = 0.0;
  // The method of the starting point this fit was refined from (ManeuverHypothesis::method):
  // a model may have several (first_guess.hpp, lowthrust1_restarts); the best one is kept.
  std::string start_method;
  // That starting point's notes (the refinement's own follow them in refinement.hypothesis).
  std::vector<std::string> start_notes;
};

struct ModelChoice {
  // Every model that was fitted; the chosen one is fits.front(): of the fits within
  // bic_ambiguity of the least BIC, the one with the fewest parameters (then ambiguous). The
  // others follow by BIC.
  std::vector<ModelFit> fits;
  // True when the runner-up is within bic_ambiguity of the chosen model, or the chosen fit itself
  // is ambiguous (a poorly observable epoch, a rank-deficient fit).
  bool ambiguous = false;
  // Why: models that failed, indistinguishable pairs.
  std::vector<std::string> notes;

  const ModelFit& chosen() const { return fits.front(); }
  // The report's alternatives: every fitted model but the chosen one, best first.
  std::vector<io::ModelAlternative> alternatives() const;
};

// Refine each initial hypothesis (any number per model; the best fit of a model is kept) and
// choose. From the refined impulse, more starts follow: the second round of
// ModelChoiceOptions::refined_impulse_restarts, and impulse_radial_exchange_restart, whose fit
// replaces the impulse when clearly better, or when it fits as well with a smaller dv (then
// ambiguous, the other named in the notes); from the refined long burn, refined_long_burn_restarts
// (ModelChoiceOptions::refined_long_burn_restarts); from an impulse with radial or cross-track
// parts, long burns over arcs about it (ModelChoiceOptions::off_track_spread_restarts).
// Hypotheses whose refinement throws are skipped with a note. Of distinct minima of one model
// within bic_ambiguity the smaller dv is kept, every kept fit's sigmas are widened over the other
// minima its starts found (widen_over_other_minima), and the chosen fit's |dv| sigmas over the
// other models' fits (widen_dv_over_other_models). Throws std::invalid_argument when no hypothesis
// could be fitted.
ModelChoice choose_maneuver_model(const std::shared_ptr<const astro::ForceModel>& base_model,
                                  const OrbitDetermination& before,
                                  const std::vector<OrbitDetermination>& after,
                                  const std::vector<ManeuverHypothesis>& initial_hypotheses,
                                  const ModelChoiceOptions& options = {});
// The same, then each of `restarts` (e.g. lowthrust1_restarts) refined only when the best fit of
// its model so far did not converge to a determined solution (status other than Converged, no
// covariance, or a weakly determined one), and no one-impulse fit already explains the ODs
// (restart_unless_impulse_p): a refinement that converged with a covariance is at a well-determined
// minimum, and the restarts, which cost a refinement each, are for those that stopped elsewhere.
// What the pipeline runs (CatalogPipeline::refine_estimate).
ModelChoice choose_maneuver_model(const std::shared_ptr<const astro::ForceModel>& base_model,
                                  const OrbitDetermination& before,
                                  const std::vector<OrbitDetermination>& after,
                                  const std::vector<ManeuverHypothesis>& initial_hypotheses,
                                  const std::vector<ManeuverHypothesis>& restarts,
                                  const ModelChoiceOptions& options);

// The decision over fitted models, the last step of choose_maneuver_model: orders choice.fits by
// BIC, moves the chosen fit to the front (parsimony and least dv among the fits within
// bic_ambiguity of the least BIC, model_choice.cpp), sets choice.ambiguous and appends a note per
// indistinguishable pair. Nothing happens to an empty choice.
void rank_model_fits(ModelChoice& choice, const ModelChoiceOptions& options);

// Widens the covariance and burn sigmas of `reported` over `others`, other minima of the same
// model, with a note naming them: the mean squared deviation from the reported parameters under
// the mixture of their Laplace approximations, each weighted by its BIC weight
// w_i = exp(-(chi2_i - chi2_reported) / 2) n^(-dk_i / 2), with n = reported.residual_count and
// dk_i the parameters fit i determines beyond the reported one (from degrees_of_freedom; zero but
// for a long burn's free radial thrust against the reported fit that holds it at zero),
//   C = (C_reported + sum_i w_i (C_i + d_i d_i^T)) / (1 + sum_i w_i),   d_i = p_i - p_reported
// (C_i = C_reported when minimum i has none), and then each burn's |dv| sigma scaled up to the
// scalar mixture's spread of the total dv when that is wider (as in widen_dv_over_other_models,
// with the same weights): the projection of C onto |dv| is linearised at the reported burn and
// misses a minimum that differs from it across the dv direction. Minima with w_i < 0.01
// (chi-square difference above 9.2) or another parameter vector size are left out; nothing
// changes when none is left or `reported` has no covariance. Each minimum should appear once.
// `prior_charge_per_parameter`, -2 ln of the prior odds of a parameter the reported fit holds
// (ModelChoiceOptions::radial_thrust_prior_odds), is added to ln n per extra parameter dk_i (and
// taken off per parameter fewer). The note it adds names the minima after `what`.
void widen_over_other_minima(RefinementResult& reported,
                             const std::vector<const RefinementResult*>& others,
                             double prior_charge_per_parameter = 0.0,
                             std::string_view what = "other fits");

// Widens the chosen fit's |dv| sigmas (choice.fits.front()) over the other models' fits, the last
// step of choose_maneuver_model, after rank_model_fits: the root mean square deviation of the
// total dv from the chosen one under the BIC-weighted mixture of the models' fits (Bayesian model
// averaging with BIC weights, Raftery 1995),
//   s^2 = (s_0^2 + sum_j w_j (s_j^2 + (dv_j - dv_0)^2)) / (1 + sum_j w_j),
//   w_j = exp(-(BIC_j - BIC_0) / 2),
// s_j the fit's total |dv| sigma (the burns' in quadrature). Each burn's |dv| sigma is scaled by
// s / s_0, with a note naming the fits; the RTN components and the covariance are the chosen
// model's own. Left out: fits that failed, underdetermined ones (a family of exact fits has no dv
// of its own, its least-dv member is a bound), fits of the same total dv (0.1 %), and weights
// under 0.01. A weakly determined fit, one at its iteration limit, or one without a |dv| sigma or
// with one larger than its dv, counts with s_0 in place of its own s_j: its linearised sigma is
// the flat direction's (3e4 m/s seen for a short long burn, the impulse at the end of its valley)
// or taken away from a minimum, and only where it lies is known; a fit at its iteration limit
// counts by its chi-square where it stopped, an upper bound on its minimum's. Nothing changes when
// none is left, when the chosen fit has no |dv| sigmas, or when s would be narrower than s_0.
void widen_dv_over_other_models(ModelChoice& choice);

// The report's burns (DESIGN.md): start, duration_s, dv_rtn_mps (a finite burn's whole delta-v
// along its RTN thrust direction), accel_mps2 and the 1-sigma block. `sigmas` may be empty (no
// sigmas) or have one entry per burn.
std::vector<io::Burn> to_report_burns(const ManeuverHypothesis& hypothesis,
                                      const std::vector<BurnSigmas>& sigmas);

}  // namespace argus::maneuver
