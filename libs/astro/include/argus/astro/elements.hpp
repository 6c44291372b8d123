#pragma once
// Orbital elements: Cartesian <-> Keplerian <-> equinoctial, anomalies and Kepler's equation.
//
// When to use which: Keplerian elements are what people read, but they are singular for
// circular (e = 0: no periapsis) and equatorial (i = 0: no node) orbits, where Argus puts the
// undefined angles to zero and carries the position in the remaining angle (see
// KeplerianElements). Equinoctial elements have no such singularity for e < 1 and i < 180 deg,
// and are the ones to difference, fit or interpolate. All functions take SI units and radians;
// `mu_m3s2` defaults to the Earth's (constants.hpp).
#include <Eigen/Dense>
#include <stdexcept>

#include "argus/astro/constants.hpp"
#include "argus/astro/state.hpp"

namespace argus::astro {

// Thrown for states or elements that have no conic (zero angular momentum, parabolic where a
// semi-major axis is needed, e < 0, a hyperbola in equinoctial elements, ...).
class ElementsError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Classical elements (Vallado 4th ed., sect. 2.4). Special cases, as in Vallado's RV2COE:
// * circular inclined (e = 0): arg_periapsis = 0, true_anomaly = argument of latitude u;
// * elliptic equatorial (i = 0 or 180 deg): raan = 0, arg_periapsis = longitude of periapsis;
// * circular equatorial: raan = arg_periapsis = 0, true_anomaly = true longitude.
// Angles are measured in the sense of the motion; each lies in [0, 2 pi).
struct KeplerianElements {
  double semi_major_axis_m = 0.0;  // negative for a hyperbola
  double eccentricity = 0.0;
  double inclination_rad = 0.0;
  double raan_rad = 0.0;
  double arg_periapsis_rad = 0.0;
  double true_anomaly_rad = 0.0;
};

// Equinoctial elements with the prograde convention (Broucke and Cefola, "On the equinoctial
// orbit elements", Celestial Mechanics 5, 1972): ex + i ey = e exp(i (omega + Omega)),
// hx + i hy = tan(i/2) exp(i Omega), mean longitude lambda = M + omega + Omega. Elliptic orbits
// only; singular only for i = 180 deg.
struct EquinoctialElements {
  double semi_major_axis_m = 0.0;
  double ex = 0.0;
  double ey = 0.0;
  double hx = 0.0;
  double hy = 0.0;
  double mean_longitude_rad = 0.0;
};

// --- conversions (position and velocity as a 6-vector, like CartesianState::as_vector) ------

KeplerianElements keplerian_from_cartesian(const Vector6d& position_velocity,
                                           double mu_m3s2 = constants::kEarthMu_m3s2);
Vector6d cartesian_from_keplerian(const KeplerianElements& elements,
                                  double mu_m3s2 = constants::kEarthMu_m3s2);

// Directly from the state, without passing through the singular Keplerian angles.
EquinoctialElements equinoctial_from_cartesian(const Vector6d& position_velocity,
                                               double mu_m3s2 = constants::kEarthMu_m3s2);
Vector6d cartesian_from_equinoctial(const EquinoctialElements& elements,
                                    double mu_m3s2 = constants::kEarthMu_m3s2);

EquinoctialElements equinoctial_from_keplerian(const KeplerianElements& elements);
KeplerianElements keplerian_from_equinoctial(const EquinoctialElements& elements);

// --- anomalies (Vallado 4th ed., sect. 2.2-2.3, algorithms 2-6) ------------------------------
// Elliptic (0 <= e < 1): eccentric anomaly E, M = E - e sin E.
double eccentric_from_true_anomaly(double true_anomaly_rad, double eccentricity);
double true_from_eccentric_anomaly(double eccentric_anomaly_rad, double eccentricity);
double mean_from_eccentric_anomaly(double eccentric_anomaly_rad, double eccentricity);
// Solves Kepler's equation by Newton's method (Danby's starting value); the result is on the
// same revolution as `mean_anomaly_rad`.
double eccentric_from_mean_anomaly(double mean_anomaly_rad, double eccentricity);

// Hyperbolic (e > 1): hyperbolic anomaly H, tanh(H/2) = sqrt((e-1)/(e+1)) tan(nu/2),
// M = e sinh H - H.
double hyperbolic_from_true_anomaly(double true_anomaly_rad, double eccentricity);
double true_from_hyperbolic_anomaly(double hyperbolic_anomaly_rad, double eccentricity);
double mean_from_hyperbolic_anomaly(double hyperbolic_anomaly_rad, double eccentricity);
double hyperbolic_from_mean_anomaly(double mean_anomaly_rad, double eccentricity);

// Parabolic (e = 1): parabolic anomaly B = tan(nu/2); Barker's equation M = B + B^3/3, where
// M = n_p (t - T) with n_p = 2 sqrt(mu / p^3) (Vallado 4th ed., sect. 2.2, alg. 3). The inverse
// is the closed-form root of the cubic.
double parabolic_from_true_anomaly(double true_anomaly_rad);
double true_from_parabolic_anomaly(double parabolic_anomaly);
double mean_from_parabolic_anomaly(double parabolic_anomaly);
double parabolic_from_mean_anomaly(double mean_anomaly);

// Any conic, chosen by `eccentricity` (< 1 elliptic, == 1 parabolic, > 1 hyperbolic), with the
// mean anomaly of the matching Kepler equation. The true anomaly returned is in (-pi, pi] for
// open orbits and on the revolution of the mean anomaly for ellipses.
double mean_from_true_anomaly(double true_anomaly_rad, double eccentricity);
double true_from_mean_anomaly(double mean_anomaly_rad, double eccentricity);

// --- orbit size and timing ------------------------------------------------------------------
// sqrt(mu / |a|^3): the mean motion of an ellipse, and of the hyperbolic mean anomaly.
double mean_motion_radps(double semi_major_axis_m, double mu_m3s2 = constants::kEarthMu_m3s2);
// 2 pi sqrt(a^3 / mu); throws ElementsError unless a > 0.
double period_s(double semi_major_axis_m, double mu_m3s2 = constants::kEarthMu_m3s2);
// a (1 - e): valid for ellipses and hyperbolas (a < 0, e > 1).
double periapsis_radius_m(double semi_major_axis_m, double eccentricity);
// a (1 + e) for an ellipse; +infinity for an open orbit.
double apoapsis_radius_m(double semi_major_axis_m, double eccentricity);

}  // namespace argus::astro
