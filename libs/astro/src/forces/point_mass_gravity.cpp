// Point-mass (central) Earth gravity with its analytic partials.
#include <cmath>

#include "argus/astro/constants.hpp"
#include "argus/astro/force_model.hpp"

namespace argus::astro {
namespace {

class PointMassGravity final : public ForceModel {
 public:
  std::string_view name() const override { return "point-mass"; }
  bool partials_depend_on_velocity() const override { return false; }

  // a = -mu r / |r|^3 (Montenbruck & Gill, Satellite Orbits, eq. 3.2 for a single body).
  Eigen::Vector3d acceleration(Epoch, const Eigen::Vector3d& position_m,
                               const Eigen::Vector3d&) const override {
    const double r2 = position_m.squaredNorm();
    const double r = std::sqrt(r2);
    return (-constants::kEarthMu_m3s2 / (r2 * r)) * position_m;
  }

  // da/dr = -mu / r^3 (I - 3 r r^T / r^2) (Montenbruck & Gill, eq. 7.56); da/dv = 0.
  void partials(Epoch, const Eigen::Vector3d& position_m, const Eigen::Vector3d&,
                Eigen::Matrix3d& da_dr, Eigen::Matrix3d& da_dv) const override {
    const double r2 = position_m.squaredNorm();
    const double r = std::sqrt(r2);
    const double mu_r3 = constants::kEarthMu_m3s2 / (r2 * r);
    da_dr =
        -mu_r3 * (Eigen::Matrix3d::Identity() - (3.0 / r2) * position_m * position_m.transpose());
    da_dv.setZero();
  }
};

}  // namespace

std::shared_ptr<const ForceModel> make_point_mass_gravity() {
  static const auto instance = std::make_shared<const PointMassGravity>();
  return instance;
}

}  // namespace argus::astro
