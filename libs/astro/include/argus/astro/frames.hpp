#pragma once
// Reference frames: conversions to and from GCRF, and the RTN frame of a state.
#include <Eigen/Dense>

#include "argus/astro/earth_orientation.hpp"
#include "argus/astro/state.hpp"

namespace argus::astro {

// Rows are the unit vectors R (radial), T (transverse, completes the triad, along the velocity for
// a circular orbit) and N (orbit normal, r x v) expressed in the state's frame, so that
// `rtn_frame(s) * vector_in_frame` gives RTN components. Throws std::invalid_argument when r and v
// are parallel or zero (no orbit plane).
Eigen::Matrix3d rtn_frame(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_mps);

// The state `state`, given in `from`, expressed in GCRF (and back). Conversions that need Earth
// orientation parameters use the ones loaded by `EarthOrientation` (zero when none are loaded).
CartesianState to_gcrf(const CartesianState& state, Frame from);
CartesianState from_gcrf(const CartesianState& state, Frame to);

// The same with explicit Earth orientation parameters (used only for ITRF).
CartesianState to_gcrf(const CartesianState& state, Frame from,
                       const EarthOrientationParameters& eop);
CartesianState from_gcrf(const CartesianState& state, Frame to,
                         const EarthOrientationParameters& eop);

// --- the individual rotations (r_frame = M * r_gcrf) ---------------------------------------

// Frame bias B from GCRF to the mean equator and equinox of J2000.0 (EME2000): a constant
// rotation of about 23 mas (IERS Conventions 2010, ch. 5: dalpha0 = -14.6 mas,
// xi0 = -16.617 mas, eta0 = -6.8192 mas), from ERFA eraBp06.
Eigen::Matrix3d gcrf_to_eme2000_matrix();

// GCRF to TEME, the "true equator, mean equinox" frame of SGP4 (Vallado, Crawford, Hujsak and
// Kelso, "Revisiting Spacetrack Report #3", AIAA 2006-6753, sect. on TEME): the true-of-date
// frame (bias, IAU 2006 precession and IAU 2000A nutation, ERFA eraPnm06a) rotated about its z
// axis by the equation of the equinoxes (eraEe06a), so that x points to the mean equinox
// projected on the true equator: r_TEME = R3(EqE) * N * P * B * r_GCRF. TEME is treated as
// inertial (its drift, below 1e-11 rad/s, changes velocities by < 1e-4 m/s), as in SGP4 usage.
Eigen::Matrix3d gcrf_to_teme_matrix(Epoch epoch);

// GCRF (= GCRS for Earth orbits) to ITRF through the CIO-based IAU 2006/2000A transformation
// (IERS Conventions 2010, eq. 5.1: [ITRS] = W(t) R(t) Q(t) [GCRS]), with the CIP offsets dX/dY,
// polar motion and UT1 - UTC of `eop`.
Eigen::Matrix3d gcrf_to_itrf_matrix(Epoch epoch, const EarthOrientationParameters& eop);

// The GCRF -> ITRF rotation the force models use at every right-hand-side evaluation:
// gcrf_to_itrf_matrix with the installed EOP (EarthOrientation::installed) at nodes 12 h apart,
// its slow part (precession-nutation, polar motion, UT1 - TAI) interpolated between them and the
// Earth rotation angle applied exactly. Within 1e-9 rad of gcrf_to_itrf_matrix (the tests
// measure it), at about 1/1000 of its cost; nodes are cached per thread.
Eigen::Matrix3d gcrf_to_itrf_matrix_interpolated(Epoch epoch);

}  // namespace argus::astro
