// Two impulses with an OD between them: starting points (straddling_impulses.hpp).
#include "argus/maneuver/straddling_impulses.hpp"

#include <limits>
#include <optional>
#include <stdexcept>

#include "argus/maneuver/first_guess.hpp"

namespace argus::maneuver {

std::vector<ManeuverHypothesis> straddling_impulse_starts(
    const std::shared_ptr<const astro::ForceModel>& base_model, const astro::Propagator& propagator,
    const OrbitDetermination& before, const OrbitDetermination& between,
    const OrbitDetermination& after, const RefineOptions& refine) {
  const ManeuverHypothesis analytic =
      first_guess_straddling_impulses(propagator, before.state, between.state, after.state);
  // One gap's impulse: its analytic guess (the analytic pair's burn `index`) and that guess
  // moved by half and whole revolutions, each refined against the gap's end OD, the best kept.
  const auto refined_in_gap = [&](const OrbitDetermination& from, const OrbitDetermination& to,
                                  std::size_t index) {
    ManeuverHypothesis guess;
    guess.model = ManeuverModel::Impulsive1;
    guess.burns = {analytic.burns[index]};
    std::vector<ManeuverHypothesis> starts{guess};
    for (ManeuverHypothesis& moved : impulse_revolution_restarts(guess, from.state, to.state)) {
      starts.push_back(std::move(moved));
    }
    BurnHypothesis best = guess.burns.front();
    double best_chi2 = std::numeric_limits<double>::infinity();
    for (const ManeuverHypothesis& start : starts) {
      try {
        const RefinementResult fit = refine_maneuver(base_model, from, {to}, start, refine);
        if (fit.status != RefineStatus::Failed && fit.chi2 < best_chi2) {
          best_chi2 = fit.chi2;
          best = fit.hypothesis.burns.front();
        }
      } catch (const std::exception&) {
        // a start that cannot be refined is no candidate
      }
    }
    return best;
  };
  ManeuverHypothesis gap_by_gap;
  gap_by_gap.model = ManeuverModel::Impulsive2;
  gap_by_gap.burns = {refined_in_gap(before, between, 0), refined_in_gap(between, after, 1)};
  gap_by_gap.method = "impulses refined one OD gap at a time, an OD between them";
  return {analytic, gap_by_gap};
}

}  // namespace argus::maneuver
