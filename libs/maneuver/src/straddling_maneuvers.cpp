// Maneuvers with an OD inside them: starting points (straddling_maneuvers.hpp).
#include "argus/maneuver/straddling_maneuvers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

#include "argus/astro/constants.hpp"
#include "argus/astro/elements.hpp"
#include "argus/maneuver/first_guess.hpp"

namespace argus::maneuver {

namespace {
// Two one-gap fits closer in epoch than this found the same minimum (the revolution restarts
// are half a revolution apart, 45 min in LEO).
constexpr double kSameMinimumS = 60.0;
// A gap's other minimum starts a pair when its one-gap chi-square is within this of the gap's
// best (4 sigma for one degree of freedom: what J2 and drag add to tell two revolutions apart
// from one OD), up to kOtherMinimaPerGap of them: at most 4 more joint fits.
constexpr double kOtherMinimumChi2 = 16.0;
constexpr std::size_t kOtherMinimaPerGap = 2;
}  // namespace

std::vector<ManeuverHypothesis> straddling_impulse_starts(
    const std::shared_ptr<const astro::ForceModel>& base_model, const astro::Propagator& propagator,
    const OrbitDetermination& before, const OrbitDetermination& between,
    const OrbitDetermination& after, const RefineOptions& refine) {
  const ManeuverHypothesis analytic =
      first_guess_straddling_impulses(propagator, before.state, between.state, after.state);
  // One gap's impulse: its analytic guess (the analytic pair's burn `index`) and that guess
  // moved by half and whole revolutions, each refined against the gap's end OD; the refined
  // impulses by chi-square, least first, one per minimum.
  struct GapImpulse {
    double chi2 = 0.0;
    BurnHypothesis burn;
  };
  const auto refined_in_gap = [&](const OrbitDetermination& from, const OrbitDetermination& to,
                                  std::size_t index) {
    ManeuverHypothesis guess;
    guess.model = ManeuverModel::Impulsive1;
    guess.burns = {analytic.burns[index]};
    std::vector<ManeuverHypothesis> starts{guess};
    for (ManeuverHypothesis& moved : impulse_revolution_restarts(guess, from.state, to.state)) {
      starts.push_back(std::move(moved));
    }
    std::vector<GapImpulse> found;
    for (const ManeuverHypothesis& start : starts) {
      try {
        const RefinementResult fit = refine_maneuver(base_model, from, {to}, start, refine);
        if (fit.status == RefineStatus::Failed) {
          continue;
        }
        const BurnHypothesis& burn = fit.hypothesis.burns.front();
        const auto known = std::find_if(found.begin(), found.end(), [&](const GapImpulse& g) {
          return std::abs(g.burn.start.seconds_since(burn.start)) < kSameMinimumS;
        });
        if (known == found.end()) {
          found.push_back({fit.chi2, burn});
        } else if (fit.chi2 < known->chi2) {
          *known = {fit.chi2, burn};  // the same minimum, reached closer
        }
      } catch (const std::exception&) {
        // a start that cannot be refined is no candidate
      }
    }
    std::sort(found.begin(), found.end(),
              [](const GapImpulse& a, const GapImpulse& b) { return a.chi2 < b.chi2; });
    if (found.empty()) {
      found.push_back({0.0, guess.burns.front()});
    }
    return found;
  };
  const std::vector<GapImpulse> first = refined_in_gap(before, between, 0);
  const std::vector<GapImpulse> second = refined_in_gap(between, after, 1);
  ManeuverHypothesis gap_by_gap;
  gap_by_gap.model = ManeuverModel::Impulsive2;
  gap_by_gap.burns = {first.front().burn, second.front().burn};
  gap_by_gap.method = "impulses refined one OD gap at a time, an OD between them";
  std::vector<ManeuverHypothesis> starts{analytic, gap_by_gap};
  // One OD seldom tells an impulse from the same impulse a revolution on (J2 and drag alone
  // differ), but the joint fit may: each gap's other minima close to its best (within
  // kOtherMinimumChi2) start a pair too, with the other gap's best.
  const auto add_other_minima = [&](const std::vector<GapImpulse>& gap, std::size_t index) {
    for (std::size_t k = 1; k < gap.size() && k <= kOtherMinimaPerGap; ++k) {
      if (gap[k].chi2 > gap.front().chi2 + kOtherMinimumChi2) {
        break;
      }
      ManeuverHypothesis pair = gap_by_gap;
      pair.burns[index] = gap[k].burn;
      pair.method = "impulses refined one OD gap at a time, another minimum in one gap";
      starts.push_back(std::move(pair));
    }
  };
  add_other_minima(first, 0);
  add_other_minima(second, 1);
  return starts;
}

StraddlingLongBurnStarts straddling_long_burn_starts(
    const std::vector<ManeuverHypothesis>& impulse_pairs, const astro::CartesianState& before,
    astro::Epoch between, astro::Epoch after) {
  const double between_s = between.seconds_since(before.epoch);
  const double span_s = after.seconds_since(before.epoch);
  StraddlingLongBurnStarts starts;
  const double inverse_a_per_m =
      2.0 / before.position_m.norm() -
      before.velocity_mps.squaredNorm() / astro::constants::kEarthMu_m3s2;
  const double period_s = inverse_a_per_m > 0.0 ? astro::period_s(1.0 / inverse_a_per_m) : 0.0;
  for (const ManeuverHypothesis& pair : impulse_pairs) {
    if (pair.model != ManeuverModel::Impulsive2 || pair.burns.size() != 2) {
      continue;
    }
    const double first_s = pair.burns[0].start.seconds_since(before.epoch);
    const double second_s = pair.burns[1].start.seconds_since(before.epoch);
    if (!(first_s < between_s && between_s < second_s)) {
      continue;
    }
    const double ignition_s = std::max(2.0 * first_s - between_s, 0.0);
    const double cutoff_s = std::min(2.0 * second_s - between_s, span_s);
    const auto add = [&](std::vector<ManeuverHypothesis>& to, double from_s, double to_s,
                         const Eigen::Vector3d& dv_rtn_mps, const std::string& what) {
      if (!(to_s > from_s) || !dv_rtn_mps.allFinite() || dv_rtn_mps.norm() == 0.0) {
        return;
      }
      ManeuverHypothesis burn;
      burn.model = ManeuverModel::LowThrust1;
      burn.burns = {{before.epoch.plus_seconds(from_s), to_s - from_s, dv_rtn_mps}};
      burn.method = what + pair.method;
      to.push_back(std::move(burn));
    };
    add(starts.whole, ignition_s, cutoff_s, pair.burns[0].dv_rtn_mps + pair.burns[1].dv_rtn_mps,
        "one long burn through the OD from ");
    const double overrun_first_s = 0.01 * (span_s - between_s);
    add(starts.one_part, ignition_s, between_s + overrun_first_s,
        pair.burns[0].dv_rtn_mps * (between_s + overrun_first_s - ignition_s) /
            std::max(between_s - ignition_s, 1.0),
        "the first impulse's part through the OD, from ");
    const double overrun_second_s = 0.01 * between_s;
    add(starts.one_part, between_s - overrun_second_s, cutoff_s,
        pair.burns[1].dv_rtn_mps * (cutoff_s - between_s + overrun_second_s) /
            std::max(cutoff_s - between_s, 1.0),
        "the second impulse's part through the OD, from ");
    for (const double revolutions : {0.1, 0.25}) {
      const double width_s = revolutions * period_s;
      // One impulse spread over `width_s` about its epoch, inside [from_s, to_s].
      const auto spread = [&](const BurnHypothesis& impulse, double at_s, double from_s,
                              double to_s) -> std::optional<BurnHypothesis> {
        const double duration_s = std::min(width_s, to_s - from_s);
        if (!(duration_s > 0.0)) {
          return std::nullopt;
        }
        const double start_s = std::clamp(at_s - 0.5 * duration_s, from_s, to_s - duration_s);
        return BurnHypothesis{before.epoch.plus_seconds(start_s), duration_s, impulse.dv_rtn_mps};
      };
      const auto first = spread(pair.burns[0], first_s, 0.0, between_s);
      const auto second = spread(pair.burns[1], second_s, between_s, span_s);
      if (!first || !second || pair.burns[0].dv_rtn_mps.norm() == 0.0 ||
          pair.burns[1].dv_rtn_mps.norm() == 0.0) {
        continue;
      }
      ManeuverHypothesis burns;
      burns.model = ManeuverModel::LowThrust2;
      burns.burns = {*first, *second};
      burns.method =
          fmt::format("each impulse spread over {} revolution, from {}", revolutions, pair.method);
      starts.two_burns.push_back(std::move(burns));
    }
  }
  return starts;
}

}  // namespace argus::maneuver
