#pragma once
// Interpolated Sun and Moon positions for the force models, which evaluate them at every
// right-hand-side call (~10^4 per propagated day; the Moon's series costs ~0.3 us).
//
// The series of third_body.hpp is evaluated at nodes one hour apart and interpolated
// quadratically through the three nearest: the interpolation error, (omega h)^3 / 15.6 times the
// distance, is ~20 m for the Moon and ~1 m for the Sun, five orders of magnitude below the
// series' own accuracy (arcminutes, ~100 km for the Moon). Nodes are cached per thread.
#include <Eigen/Dense>

#include "argus/astro/time.hpp"

namespace argus::astro::detail {

Eigen::Vector3d sun_position_fast(Epoch epoch);
Eigen::Vector3d moon_position_fast(Epoch epoch);

// The interpolated position and s / |s|^3 (the indirect term of a third body's perturbation,
// the same for every orbit at that epoch), kept for the last epoch asked for.
struct EphemerisPoint {
  Eigen::Vector3d position_m;
  Eigen::Vector3d position_over_cube_m2;  // s / |s|^3 [1/m^2]
};
const EphemerisPoint& sun_point_fast(Epoch epoch);
const EphemerisPoint& moon_point_fast(Epoch epoch);

}  // namespace argus::astro::detail
