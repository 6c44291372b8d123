// Cannonball solar radiation pressure and the Earth's shadow.
#include "argus/astro/forces/srp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "argus/astro/constants.hpp"
#include "argus/astro/forces/third_body.hpp"
#include "forces/ephemeris_cache.hpp"

namespace argus::astro {

namespace {
constexpr double kCylinderEdge_m = 1000.0;
}  // namespace

double shadow_fraction(const Eigen::Vector3d& r, const Eigen::Vector3d& sun, ShadowModel model) {
  const double earth_radius = constants::kEarthRadius_m;
  switch (model) {
    case ShadowModel::None:
      return 1.0;
    case ShadowModel::Cylindrical: {
      // Behind the Earth (r . e_sun < 0) and within one Earth radius of the Sun-Earth line. The
      // edge is a linear ramp kCylinderEdge_m wide instead of a step, so that the force stays
      // continuous and the propagator can stop at the ramp's ends (a jump would leave the
      // Runge-Kutta stage that lands on it on an arbitrary side).
      const Eigen::Vector3d e_sun = sun.normalized();
      const double along = r.dot(e_sun);
      if (along >= 0.0) return 1.0;
      const double offset = (r - along * e_sun).norm() - earth_radius;
      return std::clamp(offset / kCylinderEdge_m + 0.5, 0.0, 1.0);
    }
    case ShadowModel::Conical: {
      // Apparent radii of Sun (a) and Earth (b) and their separation (c), seen from the object.
      const Eigen::Vector3d to_sun = sun - r;
      const double d_sun = to_sun.norm();
      const double d_earth = r.norm();
      const double a = std::asin(std::min(1.0, constants::kSunRadius_m / d_sun));
      const double b = std::asin(std::min(1.0, earth_radius / d_earth));
      const double c = std::acos(std::clamp(-r.dot(to_sun) / (d_earth * d_sun), -1.0, 1.0));
      if (c >= a + b) return 1.0;                      // no overlap: full sunlight
      if (c <= b - a) return 0.0;                      // Sun disc inside the Earth disc: umbra
      if (c <= a - b) return 1.0 - (b * b) / (a * a);  // annular (impossible near the Earth)
      // Partial overlap of two discs (M&G eqs. 3.85-3.87).
      const double x = (c * c + a * a - b * b) / (2.0 * c);
      const double y = std::sqrt(std::max(0.0, a * a - x * x));
      const double area = a * a * std::acos(std::clamp(x / a, -1.0, 1.0)) +
                          b * b * std::acos(std::clamp((c - x) / b, -1.0, 1.0)) - c * y;
      return 1.0 - area / (constants::kPi * a * a);
    }
  }
  return 1.0;
}

namespace {

class CannonballSrp final : public ForceModel {
 public:
  CannonballSrp(double srp_m2kg, ShadowModel shadow) : srp_m2kg_(srp_m2kg), shadow_(shadow) {}
  std::string_view name() const override { return "srp"; }

  Eigen::Vector3d acceleration(Epoch t, const Eigen::Vector3d& position_m,
                               const Eigen::Vector3d&) const override {
    const Eigen::Vector3d sun = detail::sun_position_fast(t);
    const double nu = shadow_fraction(position_m, sun, shadow_);
    if (nu <= 0.0) return Eigen::Vector3d::Zero();
    const Eigen::Vector3d from_sun = position_m - sun;
    const double d2 = from_sun.squaredNorm();
    const double au2 = constants::kAstronomicalUnit_m * constants::kAstronomicalUnit_m;
    return (nu * constants::kSolarPressure1Au_Nm2 * srp_m2kg_ * au2 / d2) *
           (from_sun / std::sqrt(d2));
  }

  // The shadow's edges, where nu has kinks: conical, c - (a + b) (penumbra entry) and
  // c - (b - a) (umbra entry) in the notation of shadow_fraction(); cylindrical, the two ends of
  // the edge ramp on the night side.
  int switching_function_count() const override { return shadow_ == ShadowModel::None ? 0 : 2; }
  void switching_functions(Epoch t, const Eigen::Vector3d& r, const Eigen::Vector3d&,
                           std::vector<double>& values) const override {
    const Eigen::Vector3d sun = detail::sun_position_fast(t);
    if (shadow_ == ShadowModel::Cylindrical) {
      const Eigen::Vector3d e_sun = sun.normalized();
      const double along = r.dot(e_sun);
      const double offset =
          along >= 0.0 ? r.norm() : (r - along * e_sun).norm() - constants::kEarthRadius_m;
      values.push_back(offset - 0.5 * kCylinderEdge_m);
      values.push_back(offset + 0.5 * kCylinderEdge_m);
      return;
    }
    const Eigen::Vector3d to_sun = sun - r;
    const double d_sun = to_sun.norm();
    const double d_earth = r.norm();
    const double a = std::asin(std::min(1.0, constants::kSunRadius_m / d_sun));
    const double b = std::asin(std::min(1.0, constants::kEarthRadius_m / d_earth));
    const double c = std::acos(std::clamp(-r.dot(to_sun) / (d_earth * d_sun), -1.0, 1.0));
    values.push_back(c - (a + b));
    values.push_back(c - (b - a));
  }

 private:
  double srp_m2kg_;
  ShadowModel shadow_;
};

}  // namespace

std::shared_ptr<const ForceModel> make_srp(double srp_m2kg, ShadowModel shadow) {
  if (!(srp_m2kg >= 0.0)) {
    throw std::invalid_argument("make_srp: srp_m2kg must be >= 0, got " + std::to_string(srp_m2kg));
  }
  return std::make_shared<const CannonballSrp>(srp_m2kg, shadow);
}

}  // namespace argus::astro
