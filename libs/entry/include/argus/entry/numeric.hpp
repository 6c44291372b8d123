#pragma once
// The numerical reference: seed 000's system (1) integrated in time, and an independent
// inertial Cartesian integration of the same physics for cross-checks.
//
// When to use: the truth the analytic method is measured against, and the final word for a
// reentry prediction (about 1-5 ms per trajectory). Ends at the problem's end altitude, at
// atmospheric exit or at the ricochet point (EntryProblem), with lift switches located exactly.
#include "argus/entry/entry_model.hpp"

namespace argus::entry {

struct NumericSettings {
  // Gragg-Bulirsch-Stoer extrapolation (see integrate_entry): local error per step below
  // absolute_tolerance + relative_tolerance |y| in every component (SI units, radians).
  double relative_tolerance = 1e-11;
  double absolute_tolerance = 1e-9;
  double initial_step_s = 1.0;
  double max_step_s = 20.0;
  double max_duration_s = 20000.0;
  long max_steps = 200000;
  bool keep_samples = true;
};

// System (1) in (V, theta, eps, h, L, Lb), exactly as the seed prints it (it is the standard
// spherical rotating-planet set, e.g. Vinh, Busemann & Culp, "Hypersonic and Planetary Entry
// Flight Mechanics", 1980, eqs. 2.17-2.22, with the course measured from the parallel),
// integrated by Gragg-Bulirsch-Stoer extrapolation of the modified midpoint rule (Hairer,
// Norsett & Wanner, Solving ODEs I, sec. II.9) with events located to ~1e-10 s.
EntryResult integrate_entry(const EntryProblem& problem, const NumericSettings& settings = {});

// The same physics in inertial Cartesian coordinates (planet-centred, z on the rotation axis,
// x through the entry meridian at t = 0): central gravity, drag and lift from the velocity
// relative to the co-rotating atmosphere, lift rotated about it by the bank angle, integrated
// by libs/astro's Propagator (DOP853). Returns the same variables, converted back; no samples,
// no peak load. For checks of integrate_entry: both must agree to the integrators' tolerance.
EntryResult integrate_entry_cartesian(const EntryProblem& problem);

}  // namespace argus::entry
