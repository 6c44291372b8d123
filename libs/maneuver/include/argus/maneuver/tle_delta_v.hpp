#pragma once
// The delta-v of a maneuver seen between two TLEs, from the change of their mean elements.
//
// Two TLEs of a LEO object disagree in position by hundreds of metres even without a maneuver,
// so the impulse that makes their SGP4 orbits intersect (orbit intersection, seed 001) is mostly
// TLE noise for the centimetre-per-second burns operators fly: on CryoSat-2's July 2020 burns it
// gives ~0.4 m/s against the operator's 0.03-0.055 m/s. The mean elements average that noise
// out, and for a near-circular orbit Gauss's variational equations tie their change to the burn
// (e.g. Vallado, Fundamentals of Astrodynamics and Applications, 4th ed., sec. 9.3; Lemmens &
// Krag 2014 use the same relations to size the maneuvers they detect):
//   da/a = 2 dv_T / v                       (tangential part)
//   di   = dv_N cos(u) / v                  (normal part, at argument of latitude u)
// so dv_T = (v / 2) da / a, and |dv_N| >= v |di| (equal for a burn at a node). Both are lower
// bounds of the dv that produced the element change, reached by the cheapest maneuver (a
// tangential burn, a normal burn at a node); a radial component changes neither a nor i and is
// not seen. The semi-major-axis change is the drag-corrected mean-a jump of the TLE test.
#include <Eigen/Dense>

namespace argus::maneuver {

// The fit.method of a report whose dv comes from tle_delta_v.
inline constexpr const char* kTleMeanElementMethod =
    "mean-element change (Gauss), burn epoch from orbit intersection";

struct TleDeltaV {
  double tangential_mps = 0.0;  // signed: > 0 raises the orbit
  double normal_mps = 0.0;      // signed like di (the sign of cos(u) is not known: |dv_N| >= this)
  Eigen::Vector3d dv_rtn_mps() const { return {0.0, tangential_mps, normal_mps}; }
  double dv_mps() const { return dv_rtn_mps().norm(); }
};

// From the mean semi-major axis before the burn [m], its drag-corrected jump across the burn
// [m], and the mean inclination jump [deg]. Circular speed sqrt(mu/a) with WGS-72's mu (SGP4's
// constants, in which the TLE's mean elements are defined).
TleDeltaV tle_delta_v(double mean_semi_major_axis_m, double semi_major_axis_jump_m,
                      double inclination_jump_deg);

}  // namespace argus::maneuver
