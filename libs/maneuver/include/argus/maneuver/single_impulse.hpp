#pragma once
// One impulsive burn between two ODs, seed 001's first method: find where the orbit before the
// burn and the orbit after it intersect, and take the difference of their velocities there
// (Karatunov, "A posteriori estimation of one- and two-impulse maneuvers...", section on
// impulsive burns; ../shared/docs/seed-001-maneuvers.md).
//
// The paper intersects osculating orbits analytically on near-circular orbits. Here both orbits
// are propagated numerically with the full force model — the prior OD forward, the posterior OD
// backward — and the intersection is the epoch of their closest approach between the two ODs.
// That keeps the method's idea, drops its near-circular restriction, and gives the same answer
// where the paper's applies. With noisy ODs the orbits do not intersect exactly; the miss
// distance at the closest approach says how well one impulse explains the pair.
#include <Eigen/Dense>

#include "argus/astro/propagator.hpp"

namespace argus::maneuver {

inline constexpr const char* kOrbitIntersectionMethod = "orbit-intersection (seed 001)";

struct ImpulseEstimate {
  astro::Epoch epoch;                                    // burn epoch
  Eigen::Vector3d dv_rtn_mps = Eigen::Vector3d::Zero();  // RTN of the pre-burn state at `epoch`
  double miss_distance_m = 0.0;                          // orbits' separation at `epoch`
  astro::CartesianState pre_burn;                        // prior orbit at `epoch`
  astro::CartesianState post_burn;                       // posterior orbit at `epoch`
  double dv_mps() const { return dv_rtn_mps.norm(); }
};

struct IntersectionSearch {
  // Coarse scan step; the scan is refined by golden-section search around its best sample.
  double scan_step_s = 60.0;
  double epoch_tolerance_s = 1e-3;
};

// `before` at t0 and `after` at t1 > t0, both GCRF. Throws std::invalid_argument if t1 <= t0.
ImpulseEstimate estimate_impulse_at_orbit_intersection(const astro::Propagator& propagator,
                                                       const astro::CartesianState& before,
                                                       const astro::CartesianState& after,
                                                       const IntersectionSearch& search = {});

// The prior orbit through the impulse, propagated to `target`: what the estimate predicts the
// posterior OD should be.
astro::CartesianState apply_impulse(const astro::Propagator& propagator,
                                    const ImpulseEstimate& impulse, astro::Epoch target);

}  // namespace argus::maneuver
