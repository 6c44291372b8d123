#pragma once
// Two impulses with an OD between them. The pipeline meets them when a jump's next OD continues
// neither the old orbit nor the jump's: the object burned again after the jump OD. Unlike two
// impulses that every post OD follows (whose split the ODs cannot see: refine.hpp,
// RefinementResult::underdetermined), the OD between fixes the orbit after the first impulse, so
// each impulse is observed: the first by the OD gap before it, the second by the gap after.
#include <memory>
#include <vector>

#include "argus/astro/propagator.hpp"
#include "argus/maneuver/refine.hpp"

namespace argus::maneuver {

// Starting points for refining two impulses about the OD `between` (after the first impulse,
// before the second), for choose_maneuver_model with RefineOptions::burns_before_first_post_od
// false and post ODs {between, after}:
// * the analytic pair (first_guess_straddling_impulses: each OD gap's orbit intersection);
// * the pair refined one OD gap at a time: in each gap the intersection impulse, and it moved by
//   half and whole revolutions (impulse_revolution_restarts: a radial or cross-track impulse does
//   the same to the orbit half a revolution on with those parts reversed), each refined as one
//   impulse against the gap's end OD alone, the least chi-square kept. The analytic guess of a
//   mostly radial impulse can sit at the wrong half revolution (argus simulate, LEO, two impulses
//   3 h apart with 3 h ODs, the first 0.70 m/s radial: the joint fit from the analytic pair
//   stopped at chi-square 32 for 4 degrees of freedom).
// `refine` is used for the one-gap fits (burns_before_first_post_od as given). A gap whose
// impulse cannot be refined gives its analytic impulse. Throws std::invalid_argument unless the
// epochs increase.
std::vector<ManeuverHypothesis> straddling_impulse_starts(
    const std::shared_ptr<const astro::ForceModel>& base_model, const astro::Propagator& propagator,
    const OrbitDetermination& before, const OrbitDetermination& between,
    const OrbitDetermination& after, const RefineOptions& refine);

}  // namespace argus::maneuver
