#pragma once
// Sun and Moon: low-precision analytic ephemerides and their point-mass perturbations.
//
// When to use: above ~1000 km lunisolar gravity dominates the non-spherical Earth's tesseral
// terms (at GEO it is ~5e-6 m/s^2, kilometres per day). The analytic series (Montenbruck & Gill,
// Satellite Orbits, sec. 3.3.2) are good to ~0.1-1 arcmin for the Sun and a few arcmin for the
// Moon, which puts the error of the perturbation near 1e-3 of itself: ample for catalog
// maintenance, not for precise orbit determination (use a JPL ephemeris for that).
#include <Eigen/Dense>
#include <memory>

#include "argus/astro/force_model.hpp"

namespace argus::astro {

namespace constants {
// Gravitational parameters [m^3/s^2] (DE430, Folkner et al. 2014, IPN PR 42-196, Table 8).
inline constexpr double kSunMu_m3s2 = 1.32712440041939e20;
inline constexpr double kMoonMu_m3s2 = 4.902800066e12;
// Astronomical unit [m] (IAU 2012 Resolution B2) and solar radius [m] (IAU 2015 B3 nominal).
inline constexpr double kAstronomicalUnit_m = 149597870700.0;
inline constexpr double kSunRadius_m = 6.957e8;
}  // namespace constants

// Geocentric position [m] of the Sun and of the Moon, referred to the mean equator and equinox
// of J2000 (taken as GCRF: the 23 mas frame bias is far below the series' accuracy).
// Montenbruck & Gill eqs. 3.43-3.47 (Sun) and 3.48-3.51 (Moon).
Eigen::Vector3d sun_position_gcrf(Epoch epoch);
Eigen::Vector3d moon_position_gcrf(Epoch epoch);

// Point-mass third-body perturbation of the geocentric orbit (Montenbruck & Gill eq. 3.37):
// a = mu_b ((s - r)/|s - r|^3 - s/|s|^3), s the body's geocentric position. Analytic partials.
std::shared_ptr<const ForceModel> make_sun_gravity();
std::shared_ptr<const ForceModel> make_moon_gravity();

}  // namespace argus::astro
