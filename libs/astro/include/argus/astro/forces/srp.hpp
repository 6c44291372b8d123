#pragma once
// Solar radiation pressure on a cannonball (sphere) with the Earth's shadow.
//
// When to use: above ~800 km SRP exceeds drag; at GEO it is ~1e-7 m/s^2 per 0.01 m^2/kg and moves
// the orbit by hundreds of metres per day. The cannonball model is what catalog ODs estimate
// (one Cr A/m); attitude-dependent models are out of scope.
#include <Eigen/Dense>
#include <memory>

#include "argus/astro/force_model.hpp"

namespace argus::astro {

namespace constants {
// Solar radiation pressure at 1 au [N/m^2] (Montenbruck & Gill, Satellite Orbits, eq. 3.69:
// 1367 W/m^2 / c).
inline constexpr double kSolarPressure1Au_Nm2 = 4.56e-6;
}  // namespace constants

enum class ShadowModel { None, Cylindrical, Conical };

// Fraction of the solar disc seen from `position_m` [0 = umbra, 1 = full sunlight], the Earth a
// sphere of radius constants::kEarthRadius_m. Cylindrical: a shadow cylinder behind the Earth
// (Vallado 4th ed., alg. 34, no penumbra; its edge is a 1 km linear ramp so that the force is
// continuous). Conical: umbra and penumbra from the apparent discs of
// Sun and Earth and their overlap (Montenbruck & Gill, sec. 3.4.2, eqs. 3.79-3.87).
double shadow_fraction(const Eigen::Vector3d& position_m, const Eigen::Vector3d& sun_position_m,
                       ShadowModel model);

// a = -nu P_1au Cr A/m (1 au / |s - r|)^2 e_(s - r): away from the Sun (Montenbruck & Gill
// eq. 3.75), with the Sun from sun_position_gcrf().
std::shared_ptr<const ForceModel> make_srp(double srp_m2kg,
                                           ShadowModel shadow = ShadowModel::Conical);

}  // namespace argus::astro
