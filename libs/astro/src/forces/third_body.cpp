// Sun and Moon ephemerides (Montenbruck & Gill, Satellite Orbits, 2000, sec. 3.3.2) and their
// point-mass perturbations.
#include "argus/astro/forces/third_body.hpp"

#include <cmath>
#include <string_view>

#include "argus/astro/constants.hpp"
#include "forces/ephemeris_cache.hpp"

namespace argus::astro {
namespace {

constexpr double kDeg = constants::kPi / 180.0;
constexpr double kArcsec = kDeg / 3600.0;
// Obliquity of the ecliptic at J2000 (Montenbruck & Gill, eq. 3.44): 23.43929111 deg.
constexpr double kObliquity_rad = 23.43929111 * kDeg;

double julian_centuries_tt(Epoch epoch) {
  return epoch.tt_seconds_since_j2000() / (36525.0 * constants::kSecondsPerDay);
}

// Ecliptic (J2000) to equatorial: r_eq = R_x(-epsilon) r_ecl.
Eigen::Vector3d ecliptic_to_equatorial(double x, double y, double z) {
  const double c = std::cos(kObliquity_rad);
  const double s = std::sin(kObliquity_rad);
  return {x, c * y - s * z, s * y + c * z};
}

// Fractional part of a number of revolutions, times 2 pi, for the mean arguments in degrees.
double radians_mod(double degrees) {
  return std::fmod(degrees, 360.0) * kDeg;
}

class ThirdBodyGravity final : public ForceModel {
 public:
  using Ephemeris = const detail::EphemerisPoint& (*)(Epoch);
  ThirdBodyGravity(std::string_view name, double mu, Ephemeris ephemeris)
      : name_(name), mu_(mu), ephemeris_(ephemeris) {}
  std::string_view name() const override { return name_; }
  bool partials_depend_on_velocity() const override { return false; }
  // The indirect term s/|s|^3 comes with the interpolated ephemeris, computed once per epoch.
  Eigen::Vector3d acceleration(Epoch t, const Eigen::Vector3d& position_m,
                               const Eigen::Vector3d&) const override {
    const detail::EphemerisPoint& body = ephemeris_(t);
    const Eigen::Vector3d d = body.position_m - position_m;
    const double d_norm = d.norm();
    // Written as the indirect term is (ephemeris_cache.cpp), so that the two cancel exactly at
    // the geocentre.
    return mu_ * (d / (d_norm * d_norm * d_norm) - body.position_over_cube_m2);
  }
  // d/dr of mu (s - r)/|s - r|^3 = -mu/|d|^3 (I - 3 d d^T/|d|^2), d = s - r (Montenbruck & Gill,
  // eq. 7.75); the indirect term does not depend on r.
  void partials(Epoch t, const Eigen::Vector3d& position_m, const Eigen::Vector3d&,
                Eigen::Matrix3d& da_dr, Eigen::Matrix3d& da_dv) const override {
    const Eigen::Vector3d d = ephemeris_(t).position_m - position_m;
    const double d2 = d.squaredNorm();
    const double d_norm = std::sqrt(d2);
    da_dr = -mu_ / (d2 * d_norm) * (Eigen::Matrix3d::Identity() - (3.0 / d2) * d * d.transpose());
    da_dv.setZero();
  }
  void acceleration_and_partials(Epoch t, const Eigen::Vector3d& position_m, const Eigen::Vector3d&,
                                 Eigen::Vector3d& acceleration_mps2, Eigen::Matrix3d& da_dr,
                                 Eigen::Matrix3d& da_dv) const override {
    const detail::EphemerisPoint& body = ephemeris_(t);
    const Eigen::Vector3d d = body.position_m - position_m;
    const double d_norm = d.norm();
    const double d2 = d_norm * d_norm;
    // The same expression as acceleration(): the direct and indirect terms cancel to ~1e-4.
    acceleration_mps2 = mu_ * (d / (d_norm * d_norm * d_norm) - body.position_over_cube_m2);
    da_dr = -mu_ / (d2 * d_norm) * (Eigen::Matrix3d::Identity() - (3.0 / d2) * d * d.transpose());
    da_dv.setZero();
  }

 private:
  std::string_view name_;
  double mu_;
  Ephemeris ephemeris_;
};

}  // namespace

Eigen::Vector3d sun_position_gcrf(Epoch epoch) {
  const double t = julian_centuries_tt(epoch);
  // Mean anomaly and ecliptic longitude (Montenbruck & Gill, eqs. 3.43 and 3.45).
  const double mean_anomaly = radians_mod(357.5256 + 35999.049 * t);
  const double longitude =
      radians_mod(282.9400) + mean_anomaly +
      (6892.0 * std::sin(mean_anomaly) + 72.0 * std::sin(2.0 * mean_anomaly)) * kArcsec;
  const double distance_m =
      (149.619 - 2.499 * std::cos(mean_anomaly) - 0.021 * std::cos(2.0 * mean_anomaly)) * 1e9;
  return ecliptic_to_equatorial(distance_m * std::cos(longitude), distance_m * std::sin(longitude),
                                0.0);
}

Eigen::Vector3d moon_position_gcrf(Epoch epoch) {
  const double t = julian_centuries_tt(epoch);
  // Mean arguments (Montenbruck & Gill, eq. 3.47): mean longitude referred to the J2000 equinox
  // (the -1.3972 deg T term removes the precession), mean anomalies of Moon and Sun, argument
  // of latitude, mean elongation.
  const double l0 = radians_mod(218.31617 + 481267.88088 * t - 1.3972 * t);
  const double l = radians_mod(134.96292 + 477198.86753 * t);
  const double lp = radians_mod(357.52543 + 35999.04944 * t);
  const double f = radians_mod(93.27283 + 483202.01873 * t);
  const double d = radians_mod(297.85027 + 445267.11135 * t);
  // Longitude and latitude (eq. 3.48, 3.49), arcseconds.
  const double longitude =
      l0 + kArcsec *
               (22640.0 * std::sin(l) + 769.0 * std::sin(2.0 * l) - 4586.0 * std::sin(l - 2.0 * d) +
                2370.0 * std::sin(2.0 * d) - 668.0 * std::sin(lp) - 412.0 * std::sin(2.0 * f) -
                212.0 * std::sin(2.0 * l - 2.0 * d) - 206.0 * std::sin(l + lp - 2.0 * d) +
                192.0 * std::sin(l + 2.0 * d) - 165.0 * std::sin(lp - 2.0 * d) +
                148.0 * std::sin(l - lp) - 125.0 * std::sin(d) - 110.0 * std::sin(l + lp) -
                55.0 * std::sin(2.0 * f - 2.0 * d));
  const double latitude =
      kArcsec * (18520.0 * std::sin(f + longitude - l0 +
                                    kArcsec * (412.0 * std::sin(2.0 * f) + 541.0 * std::sin(lp))) -
                 526.0 * std::sin(f - 2.0 * d) + 44.0 * std::sin(l + f - 2.0 * d) -
                 31.0 * std::sin(-l + f - 2.0 * d) - 25.0 * std::sin(-2.0 * l + f) -
                 23.0 * std::sin(lp + f - 2.0 * d) + 21.0 * std::sin(-l + f) +
                 11.0 * std::sin(-lp + f - 2.0 * d));
  // Distance (eq. 3.50), km.
  const double distance_m =
      1e3 * (385000.0 - 20905.0 * std::cos(l) - 3699.0 * std::cos(2.0 * d - l) -
             2956.0 * std::cos(2.0 * d) - 570.0 * std::cos(2.0 * l) +
             246.0 * std::cos(2.0 * l - 2.0 * d) - 205.0 * std::cos(lp - 2.0 * d) -
             171.0 * std::cos(l + 2.0 * d) - 152.0 * std::cos(l + lp - 2.0 * d));
  const double cos_lat = std::cos(latitude);
  return ecliptic_to_equatorial(distance_m * std::cos(longitude) * cos_lat,
                                distance_m * std::sin(longitude) * cos_lat,
                                distance_m * std::sin(latitude));
}

// The force terms read the interpolated ephemerides (forces/ephemeris_cache.hpp).
std::shared_ptr<const ForceModel> make_sun_gravity() {
  static const auto instance = std::make_shared<const ThirdBodyGravity>(
      "sun", constants::kSunMu_m3s2, &detail::sun_point_fast);
  return instance;
}

std::shared_ptr<const ForceModel> make_moon_gravity() {
  static const auto instance = std::make_shared<const ThirdBodyGravity>(
      "moon", constants::kMoonMu_m3s2, &detail::moon_point_fast);
  return instance;
}

}  // namespace argus::astro
