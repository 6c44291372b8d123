#pragma once
// The seed's two scenarios: a ballistic descent after a de-orbit impulse from a circular orbit
// (Table 1) and a skip entry from an interplanetary trajectory that forms an orbit with a target
// apogee (Table 2), plus the conversions they need.
#include <functional>
#include <optional>

#include "argus/entry/analytic.hpp"
#include "argus/entry/entry_model.hpp"
#include "argus/entry/numeric.hpp"

namespace argus::entry {

// One impulse dv at angle nu between the velocity and the thrust, in the orbit plane (nu = 180
// deg: retro; nu > 180 tilts the thrust toward the radial-outward direction), from a circular
// orbit of altitude h0 and inclination i, applied at the ascending node. The coast to the
// entry interface is Keplerian (central gravity; drag above the interface neglected).
struct DeorbitScenario {
  double orbit_altitude_m = 300e3;
  double dv_mps = 150.0;
  double thrust_angle_rad = astro::constants::kPi;
  double inclination_rad = 0.0;
  double entry_interface_m = 120e3;
};

struct EntryInterface {
  // System (1)'s state at the interface: t = 0 and L = 0 there (the seed's t and L count from
  // the interface), Lb = R * latitude.
  EntryState state;
  double coast_s = 0.0;  // burn to interface
  double inertial_speed_mps = 0.0;
  double inertial_flight_path_rad = 0.0;
  double perigee_altitude_m = 0.0;
};

// nullopt when the post-burn perigee stays above the interface.
std::optional<EntryInterface> deorbit_entry_interface(const DeorbitScenario& scenario,
                                                      const Planet& planet);

// The apogee altitude [m] of the orbit after leaving the atmosphere at `exit` (relative
// velocity converted to inertial with the planet's rotation); +infinity for an escape.
double apogee_altitude_after_exit(const EntryState& exit, const Planet& planet);

// The entry angle theta0 [rad, negative] whose trajectory leaves the atmosphere into an orbit of
// apogee altitude `target_apogee_m`; `problem.initial.flight_path_rad` is ignored. `run` is the
// trajectory model (numeric or analytic). Searches theta0 in [-30, -0.5] deg.
struct SkipSolution {
  bool converged = false;
  double theta0_rad = 0.0;
  double apogee_m = 0.0;
  EntryResult trajectory;
};
using TrajectoryModel = std::function<EntryResult(const EntryProblem&)>;
SkipSolution solve_skip_entry_angle(EntryProblem problem, double target_apogee_m,
                                    const TrajectoryModel& run);

// Exact limits for tests and sanity checks (no gravity, no rotation, exponential atmosphere,
// straight-line ballistic entry at constant gamma_E: Allen & Eggers, NACA Report 1381, 1958):
// V = V_E exp(-rho/(2 Px beta sin|gamma_E|)); the peak deceleration beta V_E^2 sin|gamma_E|/(2e)
// [m/s^2] at the density rho = Px beta sin|gamma_E|.
double allen_eggers_speed_mps(double entry_speed_mps, double flight_path_rad, double density_kgm3,
                              double ballistic_coefficient_kgm2, double beta_per_m);
double allen_eggers_peak_deceleration_mps2(double entry_speed_mps, double flight_path_rad,
                                           double beta_per_m);
double allen_eggers_peak_density_kgm3(double flight_path_rad, double ballistic_coefficient_kgm2,
                                      double beta_per_m);

}  // namespace argus::entry
