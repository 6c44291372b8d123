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
#include <optional>

namespace argus::maneuver {

// The fit.method of a report whose dv comes from tle_delta_v.
inline constexpr const char* kTleMeanElementMethod =
    "mean-element change (Gauss), burn epoch from orbit intersection";
// ... of a report with two burns from tle_tangential_pair.
inline constexpr const char* kTleTangentialPairMethod =
    "mean-element change (Gauss), two tangential burns half a revolution apart placed by the "
    "eccentricity change, near the orbit-intersection epoch";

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

// Two tangential burns half a revolution apart, when the change of the mean eccentricity vector
// disagrees with the one a single tangential burn makes. Gauss's equations for a near-circular
// orbit (same references): a tangential dv at argument of latitude u changes
//   (e cos w, e sin w) by (2 dv / v) (cos u, sin u)   and   a by 2 a dv / v,
// so one burn moves the eccentricity vector by exactly |da| / a, in the direction of u. Two
// burns dv1 at u1 and dv2 at u1 + pi give da / a = 2 (dv1 + dv2) / v and
// de = (2 / v) (dv1 - dv2) (cos u1, sin u1): dv1 + dv2 = (v / 2) da / a and
// dv1 - dv2 = (v / 2) |de|, u1 the direction of de. For |de| < |da| / a that is a Hohmann-like
// pair of burns of one sign, which cost what the one burn would: the usual way operators change
// a while keeping a frozen orbit's eccentricity (Jason-2's 2016-10 and 2017-07 campaigns: equal
// along-track burns 1.5 revolutions apart, |de| ~ 0 where one burn would give 1.3e-3).
//
// Returned only when the shortfall |da| / a - |de| exceeds both `min_mismatch` (the element
// sets' own noise: the eccentricity vector of consecutive TLEs of a well-tracked LEO object
// scatters by 1e-6..5e-6, 99 % within 3.5e-5, tools/bench/tle_score_bench's three DORIS
// satellites; the apsidal rotation of an orbit that is not frozen, e dw/dt < 5e-5 a day for
// e < 1e-3, stays below the default over a gap of up to two days) and `min_fraction` of |da| / a;
// else one burn explains the sets as well (tle_delta_v). A |de| larger than one burn's (opposite
// burns) is not split: it is also what the noise of a new object's sets looks like.
struct TleTangentialPair {
  double first_mps = 0.0;   // signed, at argument of latitude u1: the algebraically larger
  double second_mps = 0.0;  // signed, at u1 + pi
  double first_argument_of_latitude_rad = 0.0;
};
std::optional<TleTangentialPair> tle_tangential_pair(double mean_semi_major_axis_m,
                                                     double semi_major_axis_jump_m,
                                                     const Eigen::Vector2d& eccentricity_jump,
                                                     double min_mismatch = 1e-4,
                                                     double min_fraction = 0.5);

}  // namespace argus::maneuver
