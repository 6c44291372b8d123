#pragma once
// Maneuvers with an OD inside them: two impulses with an OD between them, or one long burn that
// an OD falls in. The pipeline meets them when a jump's next OD continues neither the old orbit
// nor the jump's: the object burned again, or went on burning, after the jump OD. Unlike a
// maneuver that every post OD follows (whose split the ODs cannot see: refine.hpp,
// RefinementResult::underdetermined), the OD inside fixes the orbit part way through, so each
// part is observed: the first by the OD gap before that OD, the rest by the gap after.
#include <memory>
#include <vector>

#include "argus/astro/propagator.hpp"
#include "argus/maneuver/refine.hpp"

namespace argus::maneuver {

// Starting points for refining two impulses about the OD `between` (after the first impulse,
// before the second), for choose_maneuver_model with RefineOptions::burns_before_post_od
// 2 and post ODs {between, after}:
// * the analytic pair (first_guess_straddling_impulses: each OD gap's orbit intersection);
// * the pair refined one OD gap at a time: in each gap the intersection impulse, and it moved by
//   half and whole revolutions (impulse_revolution_restarts: a radial or cross-track impulse does
//   the same to the orbit half a revolution on with those parts reversed), each refined as one
//   impulse against the gap's end OD alone, the least chi-square kept. The analytic guess of a
//   mostly radial impulse can sit at the wrong half revolution (argus simulate, LEO, two impulses
//   3 h apart with 3 h ODs, the first 0.70 m/s radial: the joint fit from the analytic pair
//   stopped at chi-square 32 for 4 degrees of freedom);
// * pairs with one gap's other minima (within a chi-square of 16 of its best, up to two per gap)
//   beside the other gap's best: one OD barely tells a mostly radial impulse from itself a
//   revolution on (J2 and drag alone differ), and the joint fit, which sees the ODs after the
//   second impulse too, may prefer the other (argus simulate, LEO, 3 h ODs, seed 11: the pair a
//   revolution early stopped at chi-square 30.9 with 1.099 m/s, the truth 1.077).
// `refine` is used for the one-gap fits (burns_before_post_od as given). A gap whose
// impulse cannot be refined gives its analytic impulse. Throws std::invalid_argument unless the
// epochs increase.
std::vector<ManeuverHypothesis> straddling_impulse_starts(
    const std::shared_ptr<const astro::ForceModel>& base_model, const astro::Propagator& propagator,
    const OrbitDetermination& before, const OrbitDetermination& between,
    const OrbitDetermination& after, const RefineOptions& refine);

// Starting points for one long burn through the OD at `between` (lowthrust-1, refined as the
// pairs above), from each two-impulse hypothesis in `impulse_pairs` (straddling_impulse_starts'
// output): its impulses read as the two parts of one burn of constant RTN thrust that the OD
// cuts, each at its part's centre. A part over an arc acts on the orbit as an impulse at its
// centre does, to first order (seed 001, eq. (4)), so with the OD at m and the impulses at
// t1 < m < t2 the burn runs from 2 t1 - m to 2 t2 - m. Moved inside [before.epoch, after]; a
// pair that gives no burn there (not two impulses, an impulse on the wrong side of the OD, no
// dv) gives no start.
struct StraddlingLongBurnStarts {
  // The burn from both parts, with the sum of the impulses' dv.
  std::vector<ManeuverHypothesis> whole;
  // Each part alone, carried on past the OD at the same thrust for a hundredth of the other gap:
  // for when one part is short. A part of a few minutes moves the orbit by little more than the
  // OD noise, so its impulse's epoch, and with it the whole start's cutoff or ignition, is poorly
  // fixed (argus simulate, LEO, a 60 min along-track burn that went on 133 s past the OD: that
  // part was a 5.4 sigma jump, and the refinement from the whole start did not reach the burn).
  std::vector<ManeuverHypothesis> one_part;
  // Two long burns (lowthrust-2), each impulse spread over 0.1 and 0.25 revolution of the
  // prior orbit about its epoch, kept in its own OD gap, with its dv: for a fit with a post OD
  // after the maneuver's end as well (two post ODs leave two long burns no degree of freedom).
  std::vector<ManeuverHypothesis> two_burns;
};
StraddlingLongBurnStarts straddling_long_burn_starts(
    const std::vector<ManeuverHypothesis>& impulse_pairs, const astro::CartesianState& before,
    astro::Epoch between, astro::Epoch after);

}  // namespace argus::maneuver
