// Shared pieces of the entry problem.
#include "argus/entry/entry_model.hpp"

#include <cmath>

namespace argus::entry {

std::string_view to_string(EntryEnd end) {
  switch (end) {
    case EntryEnd::EndAltitude:
      return "end_altitude";
    case EntryEnd::AtmosphereExit:
      return "atmosphere_exit";
    case EntryEnd::Ricochet:
      return "ricochet";
    case EntryEnd::Failed:
      return "failed";
  }
  return "failed";
}

double aerodynamic_load_g(const EntryProblem& problem, const EntryState& state,
                          const LiftSetting& lift) {
  // Drag per unit mass rho V^2/(2 Px); lift adds K times it at right angles.
  const double rho = problem.atmosphere->density_kgm3(state.altitude_m);
  const double drag_mps2 =
      rho * state.speed_mps * state.speed_mps / (2.0 * problem.vehicle.ballistic_coefficient_kgm2);
  return drag_mps2 * std::sqrt(1.0 + lift.lift_to_drag * lift.lift_to_drag) /
         problem.planet.g0_mps2;
}

}  // namespace argus::entry
