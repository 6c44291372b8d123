// The J2 zonal term of the Earth's gravity alone, with analytic partials.
//
// Its symmetry axis is the GCRF z axis. The true pole moves away from it by precession and
// nutation (about 0.15 deg by 2026), which this quick model ignores; the spherical-harmonic
// gravity term (forces/gravity.hpp) rotates into ITRF properly and is what the Leo and Geo
// presets use.
#include <cmath>

#include "argus/astro/constants.hpp"
#include "argus/astro/force_model.hpp"

namespace argus::astro {
namespace {

class J2Gravity final : public ForceModel {
 public:
  std::string_view name() const override { return "j2"; }
  int harmonic_degree() const override { return 2; }
  bool partials_depend_on_velocity() const override { return false; }

  // a = k [x (1/r^5 - 5 z^2/r^7), y (1/r^5 - 5 z^2/r^7), z (3/r^5 - 5 z^2/r^7)],
  // k = -3/2 J2 mu Re^2: the gradient of U = -mu J2 Re^2 / r^3 * P2(z/r)
  // (Vallado, Fundamentals of Astrodynamics, 4th ed., eq. 8-30 in Cartesian form).
  Eigen::Vector3d acceleration(Epoch, const Eigen::Vector3d& position_m,
                               const Eigen::Vector3d&) const override {
    const double r2 = position_m.squaredNorm();
    const double r = std::sqrt(r2);
    const double inv_r5 = 1.0 / (r2 * r2 * r);
    const double z2_r2 = position_m.z() * position_m.z() / r2;
    const double k = kFactor * inv_r5;
    return {k * position_m.x() * (1.0 - 5.0 * z2_r2), k * position_m.y() * (1.0 - 5.0 * z2_r2),
            k * position_m.z() * (3.0 - 5.0 * z2_r2)};
  }

  // Differentiating the expression above: with f = 1/r^5 - 5 z^2/r^7 and g = 3/r^5 - 5 z^2/r^7,
  // df/dx_j = (-5/r^7 + 35 z^2/r^9) x_j - 10 z/r^7 delta_jz,
  // dg/dx_j = (-15/r^7 + 35 z^2/r^9) x_j - 10 z/r^7 delta_jz,
  // d(a_x)/dx_j = k (delta_xj f + x df/dx_j), likewise a_y, and d(a_z)/dx_j = k (delta_zj g +
  // z dg/dx_j).
  void partials(Epoch, const Eigen::Vector3d& position_m, const Eigen::Vector3d&,
                Eigen::Matrix3d& da_dr, Eigen::Matrix3d& da_dv) const override {
    const double x = position_m.x();
    const double y = position_m.y();
    const double z = position_m.z();
    const double r2 = position_m.squaredNorm();
    const double r = std::sqrt(r2);
    const double inv_r2 = 1.0 / r2;
    const double inv_r5 = 1.0 / (r2 * r2 * r);
    const double inv_r7 = inv_r5 * inv_r2;
    const double inv_r9 = inv_r7 * inv_r2;
    const double z2 = z * z;
    const double f = inv_r5 - 5.0 * z2 * inv_r7;
    const double g = 3.0 * inv_r5 - 5.0 * z2 * inv_r7;
    const double df_common = -5.0 * inv_r7 + 35.0 * z2 * inv_r9;
    const double dg_common = -15.0 * inv_r7 + 35.0 * z2 * inv_r9;
    const double dz_extra = -10.0 * z * inv_r7;
    const Eigen::Vector3d df = df_common * position_m + Eigen::Vector3d(0.0, 0.0, dz_extra);
    const Eigen::Vector3d dg = dg_common * position_m + Eigen::Vector3d(0.0, 0.0, dz_extra);
    da_dr.row(0) = kFactor * (x * df.transpose() + Eigen::RowVector3d(f, 0.0, 0.0));
    da_dr.row(1) = kFactor * (y * df.transpose() + Eigen::RowVector3d(0.0, f, 0.0));
    da_dr.row(2) = kFactor * (z * dg.transpose() + Eigen::RowVector3d(0.0, 0.0, g));
    da_dv.setZero();
  }

 private:
  static constexpr double kFactor = -1.5 * constants::kEarthJ2 * constants::kEarthMu_m3s2 *
                                    constants::kEarthRadius_m * constants::kEarthRadius_m;
};

}  // namespace

std::shared_ptr<const ForceModel> make_j2_gravity() {
  static const auto instance = std::make_shared<const J2Gravity>();
  return instance;
}

}  // namespace argus::astro
