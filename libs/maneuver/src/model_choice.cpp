// Model choice by BIC over refined fits, and the conversion to the report's burns
// (model_choice.hpp).
#include "argus/maneuver/model_choice.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "argus/maneuver/chi_square.hpp"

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

ModelChoice choose_maneuver_model(const std::shared_ptr<const astro::ForceModel>& base_model,
                                  const OrbitDetermination& before,
                                  const std::vector<OrbitDetermination>& after,
                                  const std::vector<ManeuverHypothesis>& initial_hypotheses,
                                  const std::vector<ManeuverHypothesis>& restarts,
                                  const ModelChoiceOptions& options) {
  ModelChoice choice;
  const double n_residuals = 6.0 * (1.0 + static_cast<double>(after.size()));
  std::vector<const ManeuverHypothesis*> starts;
  starts.reserve(initial_hypotheses.size() + restarts.size());
  for (const ManeuverHypothesis& initial : initial_hypotheses) {
    starts.push_back(&initial);
  }
  const std::size_t first_restart = starts.size();
  for (const ManeuverHypothesis& restart : restarts) {
    starts.push_back(&restart);
  }
  for (std::size_t s = 0; s < starts.size(); ++s) {
    const ManeuverHypothesis& initial = *starts[s];
    if (s >= first_restart) {
      const auto fitted = std::find_if(choice.fits.begin(), choice.fits.end(),
                                       [&](const ModelFit& f) { return f.model == initial.model; });
      if (fitted != choice.fits.end() && fitted->refinement.status == RefineStatus::Converged &&
          fitted->refinement.covariance) {
        continue;  // already at a determined minimum
      }
      const bool impulse_explains =
          std::any_of(choice.fits.begin(), choice.fits.end(), [&](const ModelFit& f) {
            const int dof = f.refinement.degrees_of_freedom;
            return f.model == ManeuverModel::Impulsive1 && dof > 0 &&
                   options.restart_unless_impulse_p > 0.0 &&
                   f.refinement.chi2 <=
                       chi_square_quantile_upper(options.restart_unless_impulse_p, dof);
          });
      if (impulse_explains) {
        continue;
      }
    }
    ModelFit fit;
    fit.model = initial.model;
    fit.start_method = initial.method;
    try {
      fit.refinement = refine_maneuver(base_model, before, after, initial, options.refine);
    } catch (const std::exception& error) {
      choice.notes.push_back(fmt::format("{} from {} failed: {}", to_string(initial.model),
                                         initial.method, error.what()));
      continue;
    }
    if (fit.refinement.status == RefineStatus::Failed) {
      choice.notes.push_back(fmt::format("{} from {} failed to converge: {}",
                                         to_string(initial.model), initial.method,
                                         fit.refinement.termination));
      continue;
    }
    // The penalty counts the parameters the data determine (the rank of the fit): a two-burn
    // model whose extra parameters are a flat family of exact fits is not charged for them.
    const int k_burn = fit.refinement.residual_count - 6 - fit.refinement.degrees_of_freedom;
    fit.bic = fit.refinement.chi2 + (6.0 + k_burn) * std::log(n_residuals);
    // One fit per model: the best of its starting points.
    const auto same = std::find_if(choice.fits.begin(), choice.fits.end(),
                                   [&](const ModelFit& f) { return f.model == fit.model; });
    if (same == choice.fits.end()) {
      choice.fits.push_back(std::move(fit));
    } else if (fit.bic < same->bic) {
      *same = std::move(fit);
    }
  }
  if (choice.fits.empty()) {
    throw std::invalid_argument(
        "choose_maneuver_model: no hypothesis could be fitted" +
        (choice.notes.empty() ? std::string() : ": " + choice.notes.back()));
  }
  std::stable_sort(choice.fits.begin(), choice.fits.end(),
                   [](const ModelFit& a, const ModelFit& b) { return a.bic < b.bic; });
  // Underdetermined fits with the same determined parameters (impulsive-2 and lowthrust-2 when
  // every post OD follows both burns) are each exact fits of the post-burn orbit: the same
  // chi-square up to the solver's convergence and the same penalty, so their order would be left
  // to round-off. Of such a tie (within bic_ambiguity, so it is reported as ambiguous anyway) the
  // model with fewer nominal parameters is chosen: impulsive-2 is lowthrust-2's limit of short
  // burns, and when the data cannot tell them apart the simpler (nested) model is the one a
  // reader can act on (parsimony, as behind the BIC itself: Schwarz 1978).
  auto determined = [](const ModelFit& f) {
    return f.refinement.residual_count - 6 - f.refinement.degrees_of_freedom;
  };
  if (choice.fits.front().refinement.underdetermined) {
    auto simplest = choice.fits.begin();
    for (auto it = choice.fits.begin() + 1; it != choice.fits.end(); ++it) {
      if (it->refinement.underdetermined && determined(*it) == determined(choice.fits.front()) &&
          it->bic - choice.fits.front().bic < options.bic_ambiguity &&
          parameter_count(it->model) < parameter_count(simplest->model)) {
        simplest = it;
      }
    }
    std::rotate(choice.fits.begin(), simplest, simplest + 1);
  }
  // A fit whose Jacobian is rank-deficient although the ODs could determine its parameters in
  // number (no covariance, not a flat family) has not shown that the data need its extra
  // parameters: what it gains on chi-square is noise it can follow along a direction the data
  // do not fix (seen with lowthrust-1 from a spread-impulse start, lowthrust1_restarts, against a
  // plain along-track impulse: a radial thrust component and 0.39 of BIC). Within bic_ambiguity
  // of it, a simpler fit with a covariance is chosen instead; the choice stays ambiguous.
  auto rank_deficient = [](const ModelFit& f) {
    return !f.refinement.underdetermined && !f.refinement.covariance;
  };
  if (rank_deficient(choice.fits.front())) {
    for (auto it = choice.fits.begin() + 1; it != choice.fits.end(); ++it) {
      if (it->bic - choice.fits.front().bic < options.bic_ambiguity && !rank_deficient(*it) &&
          !it->refinement.underdetermined &&
          parameter_count(it->model) < parameter_count(choice.fits.front().model)) {
        std::rotate(choice.fits.begin(), it, it + 1);
        break;
      }
    }
  }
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
  return choice;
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
