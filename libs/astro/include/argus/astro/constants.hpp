#pragma once
// Physical constants, each with its source.
namespace argus::astro::constants {

// EGM96 / WGS 84 gravitational parameter of the Earth (incl. atmosphere) [m^3/s^2].
inline constexpr double kEarthMu_m3s2 = 3.986004418e14;
// EGM96 reference radius [m].
inline constexpr double kEarthRadius_m = 6378136.3;
// EGM96 unnormalised J2 = -sqrt(5) * C20bar, C20bar = -4.84165371736e-4.
inline constexpr double kEarthJ2 = 1.08262668355e-3;
// WGS 84 equatorial radius [m] and flattening, for geodetic altitude.
inline constexpr double kWgs84Radius_m = 6378137.0;
inline constexpr double kWgs84Flattening = 1.0 / 298.257223563;
// Nominal mean angular velocity of the Earth [rad/s] (IERS Conventions 2010, Table 1.1).
inline constexpr double kEarthRotation_radps = 7.292115e-5;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kSecondsPerDay = 86400.0;

}  // namespace argus::astro::constants
