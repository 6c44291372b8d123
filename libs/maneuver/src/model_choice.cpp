// Model choice by BIC over refined fits, and the conversion to the report's burns
// (model_choice.hpp).
#include "argus/maneuver/model_choice.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "argus/maneuver/chi_square.hpp"
#include "argus/maneuver/first_guess.hpp"

namespace argus::maneuver {

std::vector<io::ModelAlternative> ModelChoice::alternatives() const {
  std::vector<io::ModelAlternative> out;
  for (std::size_t i = 1; i < fits.size(); ++i) {
    out.push_back({std::string(to_string(fits[i].model)),
                   fits[i].refinement.hypothesis.dv_total_mps(), fits[i].refinement.chi2});
  }
  return out;
}

ModelChoice choose_maneuver_model(const std::shared_ptr<const astro::ForceModel>& base_model,
                                  const OrbitDetermination& before,
                                  const std::vector<OrbitDetermination>& after,
                                  const std::vector<ManeuverHypothesis>& initial_hypotheses,
                                  const ModelChoiceOptions& options) {
  return choose_maneuver_model(base_model, before, after, initial_hypotheses, {}, options);
}

namespace {

// A lowthrust-1 fit worse than the impulsive-1 fit by more than this chi-square (3 sigma of one
// parameter) has lost the impulse it contains as its short-burn limit.
constexpr double kLostLongBurnChi2 = 9.0;

// Of fits the BIC cannot tell apart, one needing more than this multiple of the least dv among
// them is not chosen for its fewer parameters (see the parsimony rule below). Four: a long burn
// pays for its arc (seed 001 eq. (4): the in-plane share sin(dphi/2) / (dphi/2), 0.64 over half a
// revolution) and for thrust off its most efficient direction, which together stay within a
// factor of a few of the least-dv pair of impulses that mimics it.
constexpr double kTiedDvRatio = 4.0;

// The impulse's spread into long burns (spread_the_impulse below): an impulse whose radial and
// cross-track parts together reach this share of its dv is also spread when it explains the ODs
// (ModelChoiceOptions::off_track_spread_restarts); the arcs are held for at most this many
// iterations (stepping stones: 7-10 where they converge, 50 where they wander off); of
// impulse_spread_restarts' arcs (0.2, 0.35, 0.5 revolution) the middle one chooses the centre;
// and the best two held arcs are freed.
constexpr double kOffTrackSpreadShare = 0.1;
constexpr int kHeldArcIterations = 15;
constexpr std::size_t kMiddleArc = 1;
constexpr std::size_t kFreedArcStarts = 2;

// Another minimum carrying less than this share of the likelihood of the reported one
// (exp(-chi2 difference / 2), chi2 difference > 9.2) leaves the sigmas as they are.
constexpr double kMinOtherMinimumWeight = 0.01;

// The profile of a loosely fixed arc (ModelChoiceOptions::profile_long_arcs): at most this many
// points, the arc held longer by 1, 3 and 7 steps.
constexpr int kArcProfileSteps = 3;
// A long burn whose BIC is behind the best fit's by more than this is not profiled: its BIC
// weight is under 0.05, and it is chosen only if the profile gains more than that (it gained 7.3
// of chi-square in the case of profile_arcs below, where the long burn was the best fit). Each
// profile costs up to four refinements; for every fit within 20 of the best, model choice
// validation took 40 % longer, as an impulse truth's long-burn fit is a short arc the ODs fix
// loosely, behind the impulse by about ln n per extra parameter.
constexpr double kArcProfileBicMargin = 6.0;

}  // namespace

ModelChoice choose_maneuver_model(const std::shared_ptr<const astro::ForceModel>& base_model,
                                  const OrbitDetermination& before,
                                  const std::vector<OrbitDetermination>& after,
                                  const std::vector<ManeuverHypothesis>& initial_hypotheses,
                                  const std::vector<ManeuverHypothesis>& restarts,
                                  const ModelChoiceOptions& options) {
  if (!(options.fit_rejection_probability >= 0.0 && options.fit_rejection_probability < 1.0)) {
    throw std::invalid_argument(
        fmt::format("choose_maneuver_model: fit_rejection_probability {} is not in [0, 1)",
                    options.fit_rejection_probability));
  }
  if (!(options.radial_thrust_prior_odds > 0.0) ||
      !std::isfinite(options.radial_thrust_prior_odds)) {
    throw std::invalid_argument(
        fmt::format("choose_maneuver_model: radial_thrust_prior_odds {} is not a positive number",
                    options.radial_thrust_prior_odds));
  }
  if (after.empty()) {
    throw std::invalid_argument("choose_maneuver_model: no post-maneuver OD");
  }
  ModelChoice choice;
  // Where the restarts below may put burns: up to the OD the refinement allows them before
  // (RefineOptions::burns_before_post_od).
  const astro::CartesianState& window_end = burn_window_end(after, options.refine).state;
  const double n_residuals = 6.0 * (1.0 + static_cast<double>(after.size()));
  // The prior odds of radial thrust as a charge on the BIC of a long burn that has it: -2 ln(odds).
  const double radial_prior_charge = -2.0 * std::log(options.radial_thrust_prior_odds);
  std::vector<const ManeuverHypothesis*> starts;
  starts.reserve(initial_hypotheses.size() + restarts.size());
  for (const ManeuverHypothesis& initial : initial_hypotheses) {
    starts.push_back(&initial);
  }
  const std::size_t first_restart = starts.size();
  for (const ManeuverHypothesis& restart : restarts) {
    starts.push_back(&restart);
  }
  // The refined fit of one starting point, scored; none (and a note) when it failed.
  auto refine_and_score = [&](const ManeuverHypothesis& initial,
                              const RefineOptions& refine_options) -> std::optional<ModelFit> {
    ModelFit fit;
    fit.model = initial.model;
    fit.start_method = initial.method;
    fit.start_notes = initial.notes;
    try {
      fit.refinement = refine_maneuver(base_model, before, after, initial, refine_options);
    } catch (const std::exception& error) {
      choice.notes.push_back(fmt::format("{} from {} failed: {}", to_string(initial.model),
                                         initial.method, error.what()));
      return std::nullopt;
    }
    if (fit.refinement.status == RefineStatus::Failed) {
      choice.notes.push_back(fmt::format("{} from {} failed to converge: {}",
                                         to_string(initial.model), initial.method,
                                         fit.refinement.termination));
      return std::nullopt;
    }
    // The penalty counts the parameters the data determine (the rank of the fit): a two-burn
    // model whose extra parameters are a flat family of exact fits is not charged for them.
    const int k_burn = fit.refinement.residual_count - 6 - fit.refinement.degrees_of_freedom;
    fit.bic = fit.refinement.chi2 + (6.0 + k_burn) * std::log(n_residuals);
    return fit;
  };
  auto fit_of = [&choice](ManeuverModel model) {
    return std::find_if(choice.fits.begin(), choice.fits.end(),
                        [model](const ModelFit& f) { return f.model == model; });
  };
  // One fit per model: the best of its starting points. A clearly better BIC wins. Of two
  // distinct minima (total dv 0.1 % apart) that the data cannot tell apart (BIC within
  // bic_ambiguity), the one with the smaller dv is kept, as seed 001 picks the least total dV
  // among solutions that fit equally (eq. (1) swept over burn points): the cheaper maneuver is
  // the one an operator flies. The fits not kept are remembered: after the search the kept fit's
  // sigmas are widened over the distinct converged minima among them (widen_over_other_minima),
  // and a tie is reported as ambiguous. Examples, argus simulate's LEO scenarios: one impulse's
  // (epoch, radial dv) valley (impulse_radial_exchange_restart below); a 49 min, 0.79 m/s
  // along-track burn also fitted by a 2.2 h, 5.4 m/s mostly radial one, whose effect largely
  // cancels over its 1.35 revolutions (seed 13; kept by BIC alone before).
  std::vector<ModelFit> not_kept;
  auto distinct_dv = [](const ModelFit& a, const ModelFit& b) {
    const double a_dv = a.refinement.hypothesis.dv_total_mps();
    return std::abs(b.refinement.hypothesis.dv_total_mps() - a_dv) > 1e-3 * a_dv;
  };
  auto converged = [](const ModelFit& f) { return f.refinement.status == RefineStatus::Converged; };
  auto keep_best = [&](ModelFit fit) {
    const auto same = fit_of(fit.model);
    if (same == choice.fits.end()) {
      choice.fits.push_back(std::move(fit));
      return;
    }
    const double delta_bic = fit.bic - same->bic;
    // Only two minima compete on dv: a refinement that stopped elsewhere (at its iteration
    // limit) is judged by its BIC alone.
    const bool distinct = distinct_dv(*same, fit) && converged(*same) && converged(fit);
    const bool tie = std::abs(delta_bic) < options.bic_ambiguity;
    const bool smaller_dv =
        fit.refinement.hypothesis.dv_total_mps() < same->refinement.hypothesis.dv_total_mps();
    if (delta_bic <= -options.bic_ambiguity || (tie && distinct && smaller_dv) ||
        (tie && !distinct && delta_bic < 0.0)) {
      std::swap(*same, fit);
    }
    not_kept.push_back(std::move(fit));
  };
  auto determined = [&](ManeuverModel model) {
    const auto fitted = fit_of(model);
    return fitted != choice.fits.end() && fitted->refinement.status == RefineStatus::Converged &&
           fitted->refinement.covariance.has_value() && !fitted->refinement.weakly_determined &&
           !fitted->refinement.covariance_from_bounds;
  };
  // Whether the impulsive-1 fit explains the ODs at upper-tail probability p (0: never).
  auto impulse_explains = [&](double p) {
    const auto impulse = fit_of(ManeuverModel::Impulsive1);
    if (impulse == choice.fits.end() || !(p > 0.0)) {
      return false;
    }
    const int dof = impulse->refinement.degrees_of_freedom;
    return dof > 0 && impulse->refinement.chi2 <= chi_square_quantile_upper(p, dof);
  };
  for (std::size_t s = 0; s < starts.size(); ++s) {
    const ManeuverHypothesis& initial = *starts[s];
    if (s >= first_restart &&
        (determined(initial.model) || impulse_explains(options.restart_unless_impulse_p))) {
      continue;  // already at a determined minimum, or one impulse explains the ODs
    }
    if (auto fit = refine_and_score(initial, options.refine)) {
      keep_best(std::move(*fit));
    }
  }
  // A second round from the refined impulse (first_guess.hpp, impulse_revolution_restarts and
  // impulse_spread_restarts), under the restarts' conditions (its own p), judged once before it: a
  // moved impulse that then explains the ODs does not stop the spread starts (in the validation
  // table a long burn was found from them although the moved impulse passed
  // restart_unless_impulse_p). An impulse that explains the ODs does not stop the round when the
  // lowthrust-1 fit is worse than it by more than kLostLongBurnChi2: a long burn contains the
  // impulse as its short-burn limit, so that fit is lost, not a verdict. A long burn a little
  // worse than the impulse is the impulse itself, short of full convergence (running the round
  // for those doubled the time of argus simulate's LEO impulse scenario through argus detect).
  const auto long_burn_short_of_impulse = [&] {
    const auto impulse = fit_of(ManeuverModel::Impulsive1);
    const auto long_burn = fit_of(ManeuverModel::LowThrust1);
    return impulse != choice.fits.end() && long_burn != choice.fits.end() &&
           long_burn->refinement.chi2 > impulse->refinement.chi2 + kLostLongBurnChi2;
  };
  const auto second_round_wanted = [&] {
    return options.refined_impulse_restarts &&
           fit_of(ManeuverModel::Impulsive1) != choice.fits.end() &&
           !determined(ManeuverModel::LowThrust1) &&
           (!impulse_explains(options.refined_impulse_restarts_unless_impulse_p) ||
            long_burn_short_of_impulse());
  };
  // The refined impulse spread into long burns (impulse_spread_restarts), about its own epoch and,
  // with spread_at_other_revolutions, about its epoch moved by half and whole revolutions
  // (impulse_revolution_restarts): a cross-track or radial impulse changes the plane or the
  // eccentricity vector the same at every revolution (a half on, with R and N reversed), so the
  // two ODs do not say which one a long burn centres on, and the impulse's own may not be it
  // (argus simulate, LEO, a 0.86 m/s mostly cross-track burn over half a revolution: the impulse
  // refined a revolution after the burn's centre; spread about it, the long burns reached
  // chi-square 35, about the revolution before, 4.2, at the truth). Each arc is first fitted with
  // its duration held (RefineOptions::hold_duration): freed at once, the same starts slid back
  // along the (duration, dv) valley to 300 s burns, the impulse again. The middle arc is held at
  // every centre, the other two at the centre where it fitted best, and the two best held arcs
  // are freed and kept by the rules of every start. Up to 7 held fits and 2 free ones.
  std::optional<astro::Epoch> spread_from;  // the epoch of the impulse last spread
  const auto spread_the_impulse = [&] {
    const ManeuverHypothesis impulse = fit_of(ManeuverModel::Impulsive1)->refinement.hypothesis;
    spread_from = impulse.burns.front().start;
    std::vector<ManeuverHypothesis> centres{impulse};
    if (options.spread_at_other_revolutions) {
      for (ManeuverHypothesis& moved :
           impulse_revolution_restarts(impulse, before.state, window_end)) {
        centres.push_back(std::move(moved));
      }
    }
    struct HeldArc {
      ManeuverHypothesis start;
      double chi2 = 0.0;
      std::size_t centre = 0;
    };
    std::vector<HeldArc> held_arcs;
    RefineOptions held_arc = options.refine;
    held_arc.hold_duration = true;
    held_arc.max_iterations = kHeldArcIterations;
    std::vector<std::vector<ManeuverHypothesis>> arcs_of_centre;
    for (const ManeuverHypothesis& centre : centres) {
      arcs_of_centre.push_back(impulse_spread_restarts(centre, before.state, window_end));
      for (ManeuverHypothesis& spread : arcs_of_centre.back()) {
        if (centre.method != impulse.method) {
          spread.method = centre.method + ", " + spread.method;
        }
      }
    }
    const auto hold = [&](std::size_t centre, std::size_t arc) {
      if (arc >= arcs_of_centre[centre].size()) {
        return;
      }
      ManeuverHypothesis spread = arcs_of_centre[centre][arc];
      try {
        const RefinementResult held = refine_maneuver(base_model, before, after, spread, held_arc);
        if (held.status != RefineStatus::Failed && std::isfinite(held.chi2)) {
          spread.burns = held.hypothesis.burns;
          held_arcs.push_back({std::move(spread), held.chi2, centre});
        }
      } catch (const std::exception&) {
        // an arc that cannot be fitted is not a start
      }
    };
    for (std::size_t c = 0; c < centres.size(); ++c) {
      hold(c, kMiddleArc);
    }
    if (!held_arcs.empty()) {
      const std::size_t best_centre =
          std::min_element(held_arcs.begin(), held_arcs.end(),
                           [](const HeldArc& a, const HeldArc& b) { return a.chi2 < b.chi2; })
              ->centre;
      for (std::size_t arc = 0; arc < arcs_of_centre[best_centre].size(); ++arc) {
        if (arc != kMiddleArc) {
          hold(best_centre, arc);
        }
      }
    }
    std::stable_sort(held_arcs.begin(), held_arcs.end(),
                     [](const HeldArc& a, const HeldArc& b) { return a.chi2 < b.chi2; });
    for (std::size_t i = 0; i < std::min(held_arcs.size(), kFreedArcStarts); ++i) {
      if (auto fit = refine_and_score(held_arcs[i].start, options.refine)) {
        keep_best(std::move(*fit));
      }
    }
  };
  if (second_round_wanted()) {
    for (const ManeuverHypothesis& moved : impulse_revolution_restarts(
             fit_of(ManeuverModel::Impulsive1)->refinement.hypothesis, before.state, window_end)) {
      if (auto fit = refine_and_score(moved, options.refine)) {
        keep_best(std::move(*fit));
      }
    }
    spread_the_impulse();
  }
  // The other minimum of the (epoch, radial dv) valley of one impulse
  // (impulse_radial_exchange_restart), judged by keep_best like any other start. When it replaces
  // the impulse, the spread starts are tried from it too (argus simulate, LEO, a 0.58 m/s mostly
  // radial 49 min burn: the long burn stopped at a 10 s arc with chi-square 87, as did the
  // impulse; the exchanged impulse reached 17, and spread from it the long burn 10.8, where the
  // report had gone to impulsive-2). Not instead of the round's first spread: from the impulse
  // before the exchange, another scenario's long burn reached 7.0, from the exchanged one 12.9.
  if (fit_of(ManeuverModel::Impulsive1) != choice.fits.end()) {
    const double chi2_before_exchange = fit_of(ManeuverModel::Impulsive1)->refinement.chi2;
    const ManeuverHypothesis current = fit_of(ManeuverModel::Impulsive1)->refinement.hypothesis;
    if (auto exchanged = impulse_radial_exchange_restart(current, before.state, window_end)) {
      if (auto fit = refine_and_score(*exchanged, options.refine)) {
        keep_best(std::move(*fit));
      }
    }
    if (fit_of(ManeuverModel::Impulsive1)->refinement.chi2 != chi2_before_exchange &&
        second_round_wanted()) {
      spread_the_impulse();
    }
  }
  // An impulse with a radial or cross-track part is spread into long burns even when it explains
  // the ODs, unless the long burn already fits better than it by ln n (the BIC price of the
  // burn's duration) or the round above spread this same impulse. Those parts are where an
  // impulse and a long burn look alike: a burn over an arc dphi changes the eccentricity vector
  // and the plane as sin(dphi / 2) / (dphi / 2) of its dv at its centre would (seed 001, eq. (4)),
  // so a radial or cross-track burn over half a revolution is matched by an impulse of 0.64 of
  // its dv, to first order. The impulse then explains the ODs (chi-square 8.4 for 8 degrees of
  // freedom, argus simulate, LEO, random directions, a 0.61 m/s mostly radial burn), the second
  // round is skipped, and the long burn's own fit stops at the impulsive limit; spread, it
  // reached 3.6 with 0.49 m/s. An along-track impulse is not spread: its arc changes a and e
  // differently (all of a, the share of e), which the starts from seed 001's guesses find.
  if (options.off_track_spread_restarts && fit_of(ManeuverModel::Impulsive1) != choice.fits.end()) {
    const auto impulse = fit_of(ManeuverModel::Impulsive1);
    const auto long_burn = fit_of(ManeuverModel::LowThrust1);
    const ManeuverHypothesis& refined_impulse = impulse->refinement.hypothesis;
    const Eigen::Vector3d& dv = refined_impulse.burns.front().dv_rtn_mps;
    const bool off_track = std::hypot(dv.x(), dv.z()) >= kOffTrackSpreadShare * dv.norm();
    const bool long_burn_better =
        long_burn != choice.fits.end() &&
        long_burn->refinement.chi2 <= impulse->refinement.chi2 - std::log(n_residuals);
    const bool spread_already = spread_from && *spread_from == refined_impulse.burns.front().start;
    if (off_track && !long_burn_better && !spread_already) {
      spread_the_impulse();
    }
  }
  // The other minima of a long burn's valleys (refined_long_burn_restarts), from the fit as it
  // stands, under the second round's condition: an impulse that explains the ODs at 1 % leaves
  // little for a better long burn to win (at restart_unless_impulse_p, 0.3, three in ten true
  // impulses paid for these four long-burn refinements).
  if (options.refined_long_burn_restarts &&
      !impulse_explains(options.refined_impulse_restarts_unless_impulse_p)) {
    const auto long_burn = fit_of(ManeuverModel::LowThrust1);
    if (long_burn != choice.fits.end()) {
      const ManeuverHypothesis current = long_burn->refinement.hypothesis;
      for (const ManeuverHypothesis& arc :
           refined_long_burn_restarts(current, before.state, window_end)) {
        if (auto fit = refine_and_score(arc, options.refine)) {
          keep_best(std::move(*fit));
        }
      }
    }
  }
  // The lowthrust-2 fit refined once more from its own arcs when it is not at a determined
  // minimum (stopped at its iteration limit, or weakly determined, or with a covariance from its
  // bounds), kept by the rules of every start. Ten burn parameters that three ODs barely separate
  // make a long, curved valley in which Levenberg-Marquardt's trust region shrinks until a step's
  // relative decrease passes the function tolerance: the fresh start, with the prior state back at
  // its OD, goes on. argus simulate, GEO, two 2 h arcs in random directions with an OD inside
  // (seed 12): a 0.583 m/s maneuver stopped "converged" at chi-square 14.0 with 0.482 m/s, an arc
  // at its bound; from its own arcs the fit reached 11.4 with 0.589 m/s (also from the truth).
  if (options.refit_two_arcs_from_their_fit) {
    const auto arcs = fit_of(ManeuverModel::LowThrust2);
    if (arcs != choice.fits.end() && !determined(ManeuverModel::LowThrust2)) {
      ManeuverHypothesis again = arcs->refinement.hypothesis;
      again.method = "its own refined arcs, from " + arcs->start_method;
      again.notes = arcs->start_notes;
      if (auto fit = refine_and_score(again, options.refine)) {
        keep_best(std::move(*fit));
      }
    }
  }
  // Seed 001's long burn thrusts along T, yawed out of plane (eqs. (8)-(12)): no radial part.
  // The refinement frees it, and where the ODs do not fix it (an arc of half a revolution or more
  // averages a radial thrust's effect on a and e away) the fitted radial dv is noise of either
  // sign that only adds to |dv|: argus simulate, LEO, along-track long burns of 0.05-5 m/s, radial
  // sigmas of 0.1-0.6 m/s, |dv| above the truth in 13 of 16 reports. So the long burn is refitted
  // with the radial thrust held at zero, and that nested fit is kept when the BIC prefers it (its
  // chi-square rises by less than ln n, the price of the parameter it drops): the least-dV
  // member of what the ODs allow, as seed 001 chooses among equal fits. The fit that loses, either
  // way, is one more minimum not kept: when its dv is distinct, the sigmas are widened over it
  // with its BIC weight (exp(-(dchi2 -/+ ln n) / 2)), and within bic_ambiguity it is named as a
  // tie. Kept held, the data do not rule the radial thrust out; kept free, they may not rule out
  // the cheap along-track burn either (seed 13 of that scenario: a mostly radial 0.34 m/s fit at
  // chi-square 3.1 against 8.2 held at zero with 0.068 m/s, the truth; weight 0.32, now covered).
  // Measured on that scenario (seeds 11-13): dv within max(2 sigma, 1 %) 42 -> 46 of 48, rms
  // normalised error 0.56 / 1.49 / 1.31 -> 0.61 / 0.68 / 0.86. The nested fit's own sigmas alone
  // gave 43 of 48 and 1.17 / 0.93 / 1.43 (two reports 2.0 and 2.6 sigmas off at seed 11), widened
  // over the replaced fit whatever its dv 0.47 / 0.55 / 1.11. With thrust in random directions
  // the radial part was significant in every report of those three seeds. On one scenario of 48
  // long burns (seed 11) it is not always: along T 43 -> 47 of 48 within (rms 1.11 -> 0.57), in
  // random directions 42 -> 40 (two burns with a third of their dv radial, unobservable over
  // their half revolution, reported 6 % and 3 % low: what the ODs cannot see, the least-dV rule
  // leaves out). Operators' burns are along T or N; radial thrust is what they avoid. A second
  // held fit from seed 001's own T/N first guess changed no report and was left out. A long burn
  // that stopped at its iteration limit is tested too: freed from a held arc, a 0.23 m/s
  // along-track burn crept along its valley to 0.44 m/s with a radial part (chi-square 4.5);
  // held, it converged to 0.234 m/s. Both comparisons, the test's and the weights of the losing
  // fit, charge the free radial thrust with its prior odds (radial_thrust_prior_odds); at 1, as in
  // those measurements, the BIC alone.
  // The two arcs of lowthrust-2 likewise (seed 001 eq. (13): two in-plane burns along T), each
  // arc's radial thrust one parameter charged as above. Where an OD inside the maneuver lets the
  // arcs' radial parts trade against their centres and lengths, they only add to |dv|: argus
  // simulate, LEO, lowthrust-2 along T with an OD inside (seeds 11-12), 28 of 29 |dv| above the
  // truth, with radial parts up to 1.5 m/s on 2.5 m/s arcs.
  std::vector<ManeuverModel> radial_thrust_held;  // the long burns kept without radial thrust
  const auto radial_thrust_test = [&](ManeuverModel model) {
    const auto long_burn = fit_of(model);
    if (long_burn == choice.fits.end() || long_burn->refinement.status == RefineStatus::Failed) {
      return;
    }
    RefineOptions in_plane_options = options.refine;
    in_plane_options.radial_thrust = false;
    ManeuverHypothesis start = long_burn->refinement.hypothesis;
    start.method = long_burn->start_method;
    start.notes = long_burn->start_notes;
    std::optional<ModelFit> in_plane = refine_and_score(start, in_plane_options);
    const int held = burn_count(model);
    const double charge = held * radial_prior_charge;
    const auto explains_its_ods = [&](const RefinementResult& r) {
      return options.fit_rejection_probability == 0.0 || r.degrees_of_freedom <= 0 ||
             r.chi2 <=
                 chi_square_quantile_upper(options.fit_rejection_probability, r.degrees_of_freedom);
    };
    if (in_plane && in_plane->bic <= long_burn->bic + charge &&
        (explains_its_ods(in_plane->refinement) || !explains_its_ods(long_burn->refinement))) {
      // What the chi-square may rise by: the BIC's ln n for each determined parameter dropped
      // (none when the fit is underdetermined either way) and the prior's charge for each arc.
      const double penalty_drop = (long_burn->bic - long_burn->refinement.chi2) -
                                  (in_plane->bic - in_plane->refinement.chi2);
      const auto dropped = static_cast<int>(std::lround(penalty_drop / std::log(n_residuals)));
      const std::string ln_n = dropped == 1 ? "ln n" : fmt::format("{} ln n", dropped);
      const std::string terms = radial_prior_charge == 0.0 ? ln_n
                                : held == 1
                                    ? ln_n + " + 2 ln(1/prior odds)"
                                    : fmt::format("{} + {} x 2 ln(1/prior odds)", ln_n, held);
      const std::string charge_text = fmt::format("{} = {:.2f}", terms, penalty_drop + charge);
      in_plane->refinement.hypothesis.notes.push_back(fmt::format(
          "{}: radial thrust not significant (chi-square {:+.2f} without it, under {}): held at "
          "zero, thrust along T and N as in seed 001 eqs. (8)-(13); with it {:.4f} m/s",
          to_string(model), in_plane->refinement.chi2 - long_burn->refinement.chi2, charge_text,
          long_burn->refinement.hypothesis.dv_total_mps()));
      not_kept.push_back(std::move(*long_burn));
      *long_burn = std::move(*in_plane);
      radial_thrust_held.push_back(model);
    } else if (in_plane) {
      not_kept.push_back(std::move(*in_plane));
    }
  };
  if (options.radial_thrust_test) {
    radial_thrust_test(ManeuverModel::LowThrust1);
    radial_thrust_test(ManeuverModel::LowThrust2);
  }
  // The profile of each long burn's loosely fixed arcs (ModelChoiceOptions::profile_long_arcs).
  // The ODs fix what an arc does to the orbit better than its length, and a longer arc needs
  // more dv for the same effect: the sin(x)/x loss of seed 001 eq. (4), which grows with the
  // square of the arc. Where the ODs do not pin the length, a fit can stop at the short, cheap
  // end of the valley, where dv hardly changes with it, and the linearised |dv| sigma there does
  // not see how dv grows further along. Each point holds one arc longer (RefineOptions::
  // hold_duration), by doubling steps of the shorter of the arc and twice its sigma, and frees
  // the rest; the profile ends where a point fits worse by a likelihood ratio under 0.01. A
  // point that fits better than the fit is a start: the free refinement from it is kept by the
  // rules of every start. The points are the same model at a given arc, so they weigh by the
  // likelihood ratio alone (widen_over_arc_profile: their degrees of freedom are the fit's, and
  // no BIC charge for the arc they hold). argus simulate, LEO, two 30 min arcs in random
  // directions with an OD inside (seed 12): a 3.68 m/s maneuver stopped at its iteration limit
  // with 3.42 +- 0.04 m/s and chi-square 14.8, its first arc slid from the truth's 1800 s to 175 s;
  // held at 350, 700 and 1400 s, that arc fitted at 14.4, 12.6 and 8.1 with 3.42, 3.45 and 3.55
  // m/s.
  struct ArcProfilePoint {
    ManeuverModel model;
    RefinementResult fit;
    std::string arc;  // "arc 1 at 1400 s"
  };
  std::vector<ArcProfilePoint> arc_profile;
  const auto profile_arcs = [&](ManeuverModel model) {
    const auto kept = fit_of(model);
    const auto best_bic =
        std::min_element(choice.fits.begin(), choice.fits.end(),
                         [](const ModelFit& a, const ModelFit& b) { return a.bic < b.bic; });
    if (kept == choice.fits.end() || kept->bic > best_bic->bic + kArcProfileBicMargin) {
      return;  // a long burn this far behind is neither chosen nor weighed (its BIC weight)
    }
    const RefinementResult& reported = kept->refinement;
    const ManeuverHypothesis& fitted = reported.hypothesis;
    // A fit that stopped at its iteration limit is profiled too: its covariance is taken where
    // it stopped, and in a long valley that is where such fits stop.
    if (reported.status == RefineStatus::Failed || !reported.dv_total_sigma_mps ||
        reported.sigmas.size() != fitted.burns.size()) {
      return;
    }
    RefineOptions free = options.refine;
    free.radial_thrust = std::find(radial_thrust_held.begin(), radial_thrust_held.end(), model) ==
                         radial_thrust_held.end();
    RefineOptions held = free;
    held.hold_duration = true;
    held.max_iterations = kHeldArcIterations;
    const double window_s = window_end.epoch.seconds_since(before.state.epoch);
    const double longest_s = max_burn_duration_s(before.state, window_s, options.refine);
    const double dv_mps = fitted.dv_total_mps();
    const std::size_t first_point = arc_profile.size();
    for (std::size_t b = 0; b < fitted.burns.size(); ++b) {
      const double duration_s = fitted.burns[b].duration_s;
      const std::optional<double> sigma_s = reported.sigmas[b].duration_s;
      if (!sigma_s || !(*sigma_s > 0.0)) {
        continue;
      }
      const auto two_sigma_on = long_burn_arc_rescaled(
          fitted, b, std::min(duration_s + 2.0 * *sigma_s, longest_s), before.state, window_end);
      if (!two_sigma_on ||
          !(two_sigma_on->dv_total_mps() - dv_mps > *reported.dv_total_sigma_mps)) {
        continue;  // the arc is fixed well enough, or its loss is within the sigma
      }
      const double step_s = std::min(duration_s, 2.0 * *sigma_s);
      double last_s = duration_s;
      for (int k = 1; k <= kArcProfileSteps; ++k) {
        const double arc_s = std::min(duration_s + ((1 << k) - 1) * step_s, longest_s);
        if (!(arc_s > last_s + 1.0)) {
          break;
        }
        last_s = arc_s;
        auto start = long_burn_arc_rescaled(fitted, b, arc_s, before.state, window_end);
        if (!start) {
          break;
        }
        RefinementResult point;
        try {
          point = refine_maneuver(base_model, before, after, *start, held);
        } catch (const std::exception&) {
          break;  // an arc that cannot be fitted ends the profile
        }
        // A point that stopped at its iteration limit counts where it stopped: its chi-square
        // bounds the profile's from above.
        if (point.status == RefineStatus::Failed || !std::isfinite(point.chi2) ||
            !(std::exp(-0.5 * (point.chi2 - reported.chi2)) >= kMinOtherMinimumWeight)) {
          break;
        }
        point.degrees_of_freedom = reported.degrees_of_freedom;
        arc_profile.push_back(
            {model, std::move(point), fmt::format("arc {} at {:.0f} s", b + 1, arc_s)});
      }
    }
    const auto best = std::min_element(
        arc_profile.begin() + static_cast<std::ptrdiff_t>(first_point), arc_profile.end(),
        [](const ArcProfilePoint& a, const ArcProfilePoint& b) { return a.fit.chi2 < b.fit.chi2; });
    if (best != arc_profile.end() && best->fit.chi2 < reported.chi2) {
      ManeuverHypothesis restart = best->fit.hypothesis;
      restart.method = fmt::format("{}, {} held first", kept->start_method, best->arc);
      restart.notes = kept->start_notes;
      if (auto fit = refine_and_score(restart, free)) {
        keep_best(std::move(*fit));
      }
    }
  };
  if (options.profile_long_arcs) {
    profile_arcs(ManeuverModel::LowThrust1);
    profile_arcs(ManeuverModel::LowThrust2);
  }
  // The chosen fit's sigmas widened over its model's profile points, by likelihood ratio.
  const auto widen_over_arc_profile = [&](RefinementResult& reported) {
    std::vector<const RefinementResult*> points;
    std::string arcs;
    for (const ArcProfilePoint& point : arc_profile) {
      if (point.model == reported.hypothesis.model) {
        points.push_back(&point.fit);
        arcs += (arcs.empty() ? "" : "; ") + point.arc;
      }
    }
    if (!points.empty()) {
      widen_over_other_minima(reported, points, 0.0,
                              fmt::format("arcs the ODs fix loosely, held longer ({}):", arcs));
    }
  };
  // The minima not kept, per kept fit: distinct ones only (the best fit of each dv), best first.
  std::stable_sort(not_kept.begin(), not_kept.end(),
                   [](const ModelFit& a, const ModelFit& b) { return a.bic < b.bic; });
  for (ModelFit& kept : choice.fits) {
    std::vector<const ModelFit*> others;
    for (const ModelFit& other : not_kept) {
      if (other.model != kept.model || !converged(other) || !distinct_dv(kept, other) ||
          std::any_of(others.begin(), others.end(),
                      [&](const ModelFit* seen) { return !distinct_dv(*seen, other); })) {
        continue;
      }
      others.push_back(&other);
    }
    if (!others.empty() && std::abs(others.front()->bic - kept.bic) < options.bic_ambiguity) {
      const ManeuverHypothesis& tied = others.front()->refinement.hypothesis;
      kept.refinement.ambiguous = true;
      kept.refinement.hypothesis.notes.push_back(fmt::format(
          "{}: another minimum fits as well (BIC difference {:.2f} < {:.1f}): {:.4f} m/s from {} "
          "against {:.4f} m/s; the smaller dv is reported",
          to_string(kept.model), std::abs(others.front()->bic - kept.bic), options.bic_ambiguity,
          tied.dv_total_mps(), tied.burns.front().start.to_utc_iso(3),
          kept.refinement.hypothesis.dv_total_mps()));
    }
    std::vector<const RefinementResult*> other_refinements;
    other_refinements.reserve(others.size());
    for (const ModelFit* other : others) {
      other_refinements.push_back(&other->refinement);
    }
    widen_over_other_minima(kept.refinement, other_refinements, radial_prior_charge);
  }
  if (choice.fits.empty()) {
    throw std::invalid_argument(
        "choose_maneuver_model: no hypothesis could be fitted" +
        (choice.notes.empty() ? std::string() : ": " + choice.notes.back()));
  }
  rank_model_fits(choice, options);
  widen_over_arc_profile(choice.fits.front().refinement);
  if (options.widen_dv_over_models) {
    widen_dv_over_other_models(choice);
  }
  return choice;
}

void rank_model_fits(ModelChoice& choice, const ModelChoiceOptions& options) {
  if (choice.fits.empty()) {
    return;
  }
  std::stable_sort(choice.fits.begin(), choice.fits.end(),
                   [](const ModelFit& a, const ModelFit& b) { return a.bic < b.bic; });
  // Parsimony within the BIC's resolution: of the fits within bic_ambiguity of the least BIC, the
  // model with the fewest parameters is chosen (the least BIC among those), and the choice is
  // reported as ambiguous below. A BIC difference under 2 is "not worth more than a bare mention"
  // (Kass & Raftery 1995), so it cannot justify the richer model; the simpler one is nested in
  // it (an impulse is a long burn's limit of short burns, impulsive-2 lowthrust-2's) and is the
  // one a reader can act on (Schwarz 1978). This covers the two cases seen first: exact fits of
  // the post-burn orbit (impulsive-2 and lowthrust-2 when every post OD follows both burns), whose
  // order was left to round-off, and a rank-deficient richer fit that gained its BIC on noise
  // along a direction the ODs do not fix (lowthrust-1 from a spread-impulse start against a plain
  // along-track impulse: a radial thrust part and 0.39 of BIC). Measured on
  // model_choice_validation_test's table (60 trials per cell, seed 500), right over both
  // settings, before -> after: impulsive-1 0.92 -> 0.98, impulsive-2 0.91 -> 0.91, lowthrust-1
  // with T/N thrust 0.82 -> 0.89, with thrust in any direction 0.69 -> 0.76: the richer models
  // had been winning ties by chance on both sides.
  //   Parsimony passes over a tied fit that needs more than kTiedDvRatio times the least dv of
  // the tied fits: seed 001's least-total-dV rule among equal fits, which outranks the parameter
  // count when the dv differ that much. argus simulate, LEO, two impulses of 0.5 m/s in all: a
  // lowthrust-1 fit of 104 m/s over one whole revolution, its cross-track thrust cancelling
  // (seed 001 eq. (6): di ~ sin(dphi/2), zero at dphi = 2 pi), tied with impulsive-2 on BIC
  // (difference 1.5) and had won on parameter count.
  const auto tied = [&](const ModelFit& f) {
    return f.bic - choice.fits.front().bic < options.bic_ambiguity;
  };
  double least_tied_dv_mps = std::numeric_limits<double>::infinity();
  for (const ModelFit& f : choice.fits) {
    if (tied(f)) {
      least_tied_dv_mps = std::min(least_tied_dv_mps, f.refinement.hypothesis.dv_total_mps());
    }
  }
  auto simplest = choice.fits.end();
  for (auto it = choice.fits.begin(); it != choice.fits.end(); ++it) {
    if (tied(*it) && it->refinement.hypothesis.dv_total_mps() <= kTiedDvRatio * least_tied_dv_mps &&
        (simplest == choice.fits.end() ||
         parameter_count(it->model) < parameter_count(simplest->model))) {
      simplest = it;
    }
  }
  if (simplest == choice.fits.end()) {
    simplest = choice.fits.begin();  // only when a dv is not a number
  }
  for (const ModelFit& f : choice.fits) {
    if (tied(f) && parameter_count(f.model) < parameter_count(simplest->model)) {
      choice.notes.push_back(fmt::format(
          "{} fits as well with fewer parameters but needs {:.4f} m/s, more than {:.0f}x the "
          "least dv of the fits the BIC cannot tell apart ({:.4f} m/s): passed over, as seed 001 "
          "keeps the least total dV among equal fits",
          to_string(f.model), f.refinement.hypothesis.dv_total_mps(), kTiedDvRatio,
          least_tied_dv_mps));
    }
  }
  std::rotate(choice.fits.begin(), simplest, simplest + 1);
  const ModelFit& best = choice.fits.front();
  choice.ambiguous = best.refinement.ambiguous;
  for (std::size_t i = 1; i < choice.fits.size(); ++i) {
    const double delta = std::abs(choice.fits[i].bic - best.bic);
    if (delta < options.bic_ambiguity) {
      choice.ambiguous = true;
      choice.notes.push_back(fmt::format(
          "{} and {} fit the ODs equally well (BIC difference {:.2f} < {:.1f}): the data cannot "
          "tell them apart",
          to_string(best.model), to_string(choice.fits[i].model), delta, options.bic_ambiguity));
    }
  }
}

namespace {

// The |dv| sigma another fit brings into a mixture: its own, unless it is weakly determined or
// larger than its dv (then the linearisation's flat direction: argus simulate, LEO, a 0.17 m/s
// long burn of 40 s at +- 3e4 m/s, not flagged by the condition number), when the reported fit's
// own spread `fallback_mps` stands in and only where the other fit lies counts. So too for a fit
// that stopped at its iteration limit: its covariance is taken where it stopped, not at a minimum.
double mixture_dv_sigma_mps(const RefinementResult& other, double fallback_mps) {
  const std::optional<double> sigma = other.dv_total_sigma_mps;
  if (!sigma || other.weakly_determined || other.status != RefineStatus::Converged ||
      !(*sigma <= other.hypothesis.dv_total_mps())) {
    return fallback_mps;
  }
  return *sigma;
}

// One other fit's total dv, its |dv| sigma and its weight against the reported fit.
struct WeightedDv {
  double dv_mps = 0.0;
  double sigma_mps = 0.0;
  double weight = 0.0;
};

// The root mean square deviation of the total dv from the reported fit's `dv0_mps` under the
// mixture of the reported fit (sigma0_mps, weight 1) and `others` (model_choice.hpp,
// widen_dv_over_other_models).
double mixture_dv_spread_mps(double dv0_mps, double sigma0_mps,
                             const std::vector<WeightedDv>& others) {
  double sum = sigma0_mps * sigma0_mps;
  double total_weight = 1.0;
  for (const WeightedDv& other : others) {
    const double offset = other.dv_mps - dv0_mps;
    sum += other.weight * (other.sigma_mps * other.sigma_mps + offset * offset);
    total_weight += other.weight;
  }
  return std::sqrt(sum / total_weight);
}

// Widens the total |dv| sigma of `reported` to `target_mps`, when that is wider than it is now,
// and every burn's |dv| sigma in the same ratio; returns whether it did.
bool widen_total_dv_sigma(RefinementResult& reported, double target_mps) {
  const std::optional<double> now = reported.dv_total_sigma_mps;
  if (!now || !(*now > 0.0) || !(target_mps > *now)) {
    return false;
  }
  for (BurnSigmas& burn : reported.sigmas) {
    if (burn.dv_mps) {
      *burn.dv_mps *= target_mps / *now;
    }
  }
  reported.dv_total_sigma_mps = target_mps;
  return true;
}

}  // namespace

// Why (model_choice.hpp has the formula): the linearised covariance of one minimum does not see
// the others. On argus simulate's LEO scenario a 3.9 m/s along-track burn was refined 105 s
// early with 0.82 m/s of radial dv, 6 of its sigmas from the truth, while the minimum near the
// truth fitted the ODs worse by only 2.6 of chi-square (weight 0.27). The volume factor of the
// Laplace approximation (the ratio of the covariances' determinants) is left out: along the
// epoch's near-flat direction it says how flat each minimum is, not which one the data favour.
void widen_over_other_minima(RefinementResult& reported,
                             const std::vector<const RefinementResult*>& others,
                             double prior_charge_per_parameter, std::string_view what) {
  if (!reported.covariance) {
    return;
  }
  Eigen::MatrixXd sum = *reported.covariance;
  double total_weight = 1.0;
  std::vector<std::string> named;
  const double dv0_mps = reported.hypothesis.dv_total_mps();
  const std::optional<double> sigma0_mps = reported.dv_total_sigma_mps;
  std::vector<WeightedDv> dv_mixture;
  for (const RefinementResult* other : others) {
    if (other == nullptr || other->parameters.size() != reported.parameters.size()) {
      continue;
    }
    // BIC weights (model_choice.hpp): the chi-square's likelihood ratio, and a factor
    // n^(-1/2) per parameter the other fit has beyond the reported one (the radial thrust of a
    // long burn that the reported fit holds at zero).
    const int extra_parameters = reported.degrees_of_freedom - other->degrees_of_freedom;
    const double penalty =
        extra_parameters == 0
            ? 0.0
            : extra_parameters * (std::log(static_cast<double>(reported.residual_count)) +
                                  prior_charge_per_parameter);
    const double weight = std::exp(-0.5 * (other->chi2 - reported.chi2 + penalty));
    if (!(weight >= kMinOtherMinimumWeight)) {
      continue;
    }
    const Eigen::VectorXd offset = other->parameters - reported.parameters;
    const Eigen::MatrixXd& other_covariance =
        other->covariance ? *other->covariance : *reported.covariance;
    sum += weight * (other_covariance + offset * offset.transpose());
    total_weight += weight;
    if (sigma0_mps) {
      dv_mixture.push_back(
          {other->hypothesis.dv_total_mps(), mixture_dv_sigma_mps(*other, *sigma0_mps), weight});
    }
    named.push_back(fmt::format(
        "{:.4f} m/s from {} (chi-square {:+.2f}, weight {:.2f})", other->hypothesis.dv_total_mps(),
        other->hypothesis.burns.front().start.to_utc_iso(3), other->chi2 - reported.chi2, weight));
  }
  if (named.empty()) {
    return;
  }
  const Eigen::MatrixXd widened = sum / total_weight;
  reported.covariance = widened;
  reported.sigmas =
      burn_sigmas_from_covariance(reported.hypothesis.model, reported.parameters, widened);
  reported.dv_total_sigma_mps =
      dv_total_sigma_from_covariance(reported.hypothesis.model, reported.parameters, widened);
  // The covariance's |dv| sigma is linearised at the reported burn: a minimum that differs from
  // it across the dv direction (the radial thrust of the free fit against the fit that holds it
  // at zero) changes |dv| through the square of that difference, which the projection does not
  // see. argus simulate, LEO, random directions: a long burn held at 0.766 m/s, sigma 5.5 mm/s,
  // against the free fit's 0.812 m/s at weight 0.29. So |dv| also gets the scalar mixture's spread
  // when that is wider.
  if (sigma0_mps) {
    widen_total_dv_sigma(reported, mixture_dv_spread_mps(dv0_mps, *sigma0_mps, dv_mixture));
  }
  std::string list;
  for (const std::string& one : named) {
    list += (list.empty() ? "" : "; ") + one;
  }
  reported.hypothesis.notes.push_back(fmt::format(
      "{}: {} {}; the sigmas cover them", to_string(reported.hypothesis.model), what, list));
}

void widen_dv_over_other_models(ModelChoice& choice) {
  if (choice.fits.size() < 2) {
    return;
  }
  ModelFit& chosen = choice.fits.front();
  RefinementResult& reported = chosen.refinement;
  const std::optional<double> sigma0_mps = reported.dv_total_sigma_mps;
  if (!sigma0_mps || !(*sigma0_mps > 0.0)) {
    return;
  }
  const double dv0_mps = reported.hypothesis.dv_total_mps();
  std::vector<WeightedDv> mixture;
  std::string named;
  for (std::size_t i = 1; i < choice.fits.size(); ++i) {
    const ModelFit& other = choice.fits[i];
    const double dv_mps = other.refinement.hypothesis.dv_total_mps();
    const double weight = std::exp(-0.5 * (other.bic - chosen.bic));
    // A fit at its iteration limit counts where it stopped (mixture_dv_sigma_mps): its chi-square
    // there bounds its minimum's, so its weight is if anything too small. Left out, it took a
    // lowthrust-2 fit at chi-square 3.1 against the chosen impulsive-2's 9.2 out of the sigma
    // (argus simulate, GEO, two 2 h arcs in random directions, a 0.68 m/s maneuver reported as
    // 0.670 +- 0.004 m/s).
    if (other.refinement.status == RefineStatus::Failed || other.refinement.underdetermined ||
        !(std::abs(dv_mps - dv0_mps) > 1e-3 * dv0_mps) || !(weight >= kMinOtherMinimumWeight)) {
      continue;
    }
    const double sigma_mps = mixture_dv_sigma_mps(other.refinement, *sigma0_mps);
    mixture.push_back({dv_mps, sigma_mps, weight});
    named += fmt::format("{}{} {:.4f} +- {:.4f} m/s (BIC {:+.2f}, weight {:.2f})",
                         named.empty() ? "" : "; ", to_string(other.model), dv_mps, sigma_mps,
                         other.bic - chosen.bic, weight);
  }
  const double widened_mps = mixture_dv_spread_mps(dv0_mps, *sigma0_mps, mixture);
  if (!mixture.empty() && widen_total_dv_sigma(reported, widened_mps)) {
    reported.hypothesis.notes.push_back(
        fmt::format("{}: |dv| sigma {:.4f} -> {:.4f} m/s over the other models' fits, by BIC "
                    "weight: {}",
                    to_string(chosen.model), *sigma0_mps, widened_mps, named));
  }
}

std::vector<io::Burn> to_report_burns(const ManeuverHypothesis& hypothesis,
                                      const std::vector<BurnSigmas>& sigmas) {
  if (!sigmas.empty() && sigmas.size() != hypothesis.burns.size()) {
    throw std::invalid_argument(fmt::format("to_report_burns: {} burns but {} sigma entries",
                                            hypothesis.burns.size(), sigmas.size()));
  }
  std::vector<io::Burn> burns;
  for (std::size_t i = 0; i < hypothesis.burns.size(); ++i) {
    const BurnHypothesis& burn = hypothesis.burns[i];
    io::Burn out;
    out.start = burn.start;
    out.duration_s = burn.duration_s;
    out.dv_rtn_mps = burn.dv_rtn_mps;
    out.accel_mps2 = burn.accel_mps2();
    if (!sigmas.empty()) {
      const BurnSigmas& s = sigmas[i];
      out.sigma.start_s = s.start_s;
      out.sigma.dv_rtn_mps = s.dv_rtn_mps;
      out.sigma.dv_mps = s.dv_mps;
      if (!burn.is_impulsive()) {
        out.sigma.duration_s = s.duration_s;
        out.sigma.accel_mps2 = s.accel_mps2;
      }
    }
    burns.push_back(out);
  }
  return burns;
}

}  // namespace argus::maneuver
