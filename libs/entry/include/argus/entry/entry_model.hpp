#pragma once
// The entry problem shared by the numerical reference and the analytic method (seed 000).
//
// Variables are those of seed 000, system (1): speed V relative to the rotating planet, flight
// path angle theta to the local horizon (negative descending), course eps between the
// horizontal velocity and the local parallel (positive toward north), altitude h, and the arcs
// L = R lambda (longitude from the entry point) and Lb = R phi (latitude). For an equatorial
// entry L is the downrange and Lb the cross-range; for inclined entries see reentry_prediction
// for great-circle downrange and cross-range.
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "argus/astro/constants.hpp"
#include "argus/entry/atmosphere.hpp"

namespace argus::entry {

// A spherical rotating planet with a central gravity field. The default radius is the Earth's
// mean radius (IUGG, 6371.0 km), the usual choice for spherical-Earth entry models; mu and
// omega are libs/astro's.
struct Planet {
  double radius_m = 6371000.0;
  double mu_m3s2 = astro::constants::kEarthMu_m3s2;
  double rotation_radps = astro::constants::kEarthRotation_radps;
  // Standard gravity, for loads in g (CGPM 1901).
  double g0_mps2 = 9.80665;
};

// Aerodynamic attitude on one part of the flight: bank angle gamma and lift-to-drag ratio
// K = Cy/Cx (seed 000's K_b). K = 0 is a ballistic body.
struct LiftSetting {
  double bank_rad = 0.0;
  double lift_to_drag = 0.0;
};

// Where a bang-bang schedule switches: crossing an altitude going down, going up, or at the
// ricochet point (theta = 0 after a descent, the bottom of a skip).
enum class SwitchTrigger { DescendingThrough, AscendingThrough, Ricochet };

struct LiftSwitch {
  SwitchTrigger trigger = SwitchTrigger::DescendingThrough;
  double altitude_m = 0.0;  // unused for Ricochet
  LiftSetting after;
};

struct Vehicle {
  // Px = m/(Cx S) [kg/m^2] (seed 000, system (1)).
  double ballistic_coefficient_kgm2 = 250.0;
  LiftSetting initial;
  // Applied in order, each at most once: switch i is armed once switch i-1 has fired.
  std::vector<LiftSwitch> switches;
};

struct EntryState {
  double time_s = 0.0;
  double speed_mps = 0.0;
  double flight_path_rad = 0.0;
  double course_rad = 0.0;
  double altitude_m = 0.0;
  double range_m = 0.0;        // L = R lambda
  double cross_range_m = 0.0;  // Lb = R phi
};

struct EntryProblem {
  Planet planet;
  std::shared_ptr<const EntryAtmosphere> atmosphere;
  Vehicle vehicle;
  EntryState initial;
  // The flight ends descending through end_altitude_m (hk), or ascending through
  // exit_altitude_m (leaving the atmosphere on a skip).
  double end_altitude_m = 15000.0;
  double exit_altitude_m = 120000.0;
  // End at the first ricochet point instead of continuing up the skip.
  bool stop_at_ricochet = false;
};

enum class EntryEnd { EndAltitude, AtmosphereExit, Ricochet, Failed };
std::string_view to_string(EntryEnd end);

struct EntryResult {
  EntryEnd end = EntryEnd::Failed;
  EntryState final_state;
  // The first theta = 0 point after a descent (a skip's bottom), if any.
  std::optional<EntryState> ricochet;
  // The largest aerodynamic load n = rho V^2 sqrt(1 + K^2)/(2 Px g0) [g] and where it occurs.
  double peak_load_g = 0.0;
  double peak_load_altitude_m = 0.0;
  double peak_load_time_s = 0.0;
  double peak_load_speed_mps = 0.0;
  // The trajectory at the integrator's accepted steps (numeric) or at the step ends (analytic),
  // starting with the initial state; for plots.
  std::vector<EntryState> samples;
};

// The aerodynamic load [g] at a state (the quantity whose peak EntryResult reports).
double aerodynamic_load_g(const EntryProblem& problem, const EntryState& state,
                          const LiftSetting& lift);

}  // namespace argus::entry
