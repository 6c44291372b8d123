#pragma once
// Bringing an OD record into GCRF, the pipeline's working frame.
#include "argus/io/records.hpp"

namespace argus::pipeline::detail {

// The record with state and covariance in GCRF. The covariance goes through the Jacobian of the
// frame transformation (numerical, central differences): exact for the rotations of EME2000 and
// TEME, and it includes the Earth-rotation coupling of ITRF velocities. Throws what
// astro::to_gcrf throws for a frame it cannot convert.
io::StateRecord record_in_gcrf(const io::StateRecord& record);

}  // namespace argus::pipeline::detail
