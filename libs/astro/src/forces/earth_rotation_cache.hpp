#pragma once
// A fast GCRF -> ITRF rotation for force models, which need it at every right-hand-side
// evaluation (~10^4 per propagated day), where the full IAU 2006/2000A matrix of frames.hpp costs
// ~60 us.
//
// r_ITRF = W(t) R3(ERA(t)) Q(t) r_GCRF (IERS Conventions 2010, eq. 5.1). Only the Earth rotation
// angle turns fast, and it is linear in UT1, so we write M(t) = W(t) R3(theta(t)) Q'(t) with
// theta(t) = omega_ERA t (t in TAI seconds since J2000) and Q'(t) = R3(-theta) W^T M(t) holding
// everything slow: precession-nutation, and ERA - theta (i.e. UT1 - TAI). Q' and the polar motion
// W are computed exactly (frames.hpp) at nodes every 12 hours and interpolated (cubic, through
// the four nodes around t); the interpolation error is below 1e-10 rad (measured: 4.6e-11 rad; the
// fastest nutation terms with amplitude > 0.01" have periods of 9 to 14 days). The Earth
// rotation angle theta is exact: cos and sin of the node's angle composed with those of the
// offset (a one-minute table and a short Taylor series, no libm call).
//
// Nodes are cached per thread (so the force models stay const and lock-free) and reused by every
// later propagation over the same days. The installed EOP table is re-read every 1024 calls, so
// that a newly installed table takes effect within a few integration steps.
#include <Eigen/Dense>

#include "argus/astro/time.hpp"

namespace argus::astro::detail {

// The GCRF -> ITRF rotation matrix at `epoch` with the installed Earth orientation parameters.
Eigen::Matrix3d gcrf_to_itrf_fast(Epoch epoch);

}  // namespace argus::astro::detail
