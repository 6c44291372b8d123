// A constant-acceleration finite burn, fixed in RTN or inertial.
#include "argus/astro/forces/thrust.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace argus::astro {

Epoch ConstantThrust::end() const {
  return Epoch::from_tai_ns(start.tai_ns() + std::llround(duration_s * 1e9));
}

namespace {

class ConstantThrustForce final : public ForceModel {
 public:
  explicit ConstantThrustForce(const ConstantThrust& thrust)
      : thrust_(thrust), end_(thrust.end()) {}
  std::string_view name() const override { return "thrust"; }

  // On over the closed interval [start, end]; the propagator stops at both ends, so the value
  // exactly at an end only affects a single stage evaluation at the boundary.
  Eigen::Vector3d acceleration(Epoch t, const Eigen::Vector3d& position_m,
                               const Eigen::Vector3d& velocity_mps) const override {
    if (t < thrust_.start || t > end_) return Eigen::Vector3d::Zero();
    if (thrust_.frame == ThrustFrame::Inertial) return thrust_.acceleration_mps2;
    // RTN axes (Vallado 4th ed., sec. 3.3, "RSW"): R = r/|r|, N = (r x v)/|r x v|, T = N x R.
    const Eigen::Vector3d r_hat = position_m.normalized();
    const Eigen::Vector3d n_hat = position_m.cross(velocity_mps).normalized();
    const Eigen::Vector3d t_hat = n_hat.cross(r_hat);
    return thrust_.acceleration_mps2.x() * r_hat + thrust_.acceleration_mps2.y() * t_hat +
           thrust_.acceleration_mps2.z() * n_hat;
  }

  void discontinuities(Epoch from, Epoch to, std::vector<Epoch>& out) const override {
    const Epoch lo = std::min(from, to);
    const Epoch hi = std::max(from, to);
    for (const Epoch e : {thrust_.start, end_}) {
      if (lo < e && e < hi) out.push_back(e);
    }
  }

 private:
  ConstantThrust thrust_;
  Epoch end_;
};

}  // namespace

std::shared_ptr<const ForceModel> make_thrust(const ConstantThrust& thrust) {
  if (!std::isfinite(thrust.duration_s) || thrust.duration_s < 0.0 ||
      !thrust.acceleration_mps2.allFinite()) {
    throw std::invalid_argument("make_thrust: bad duration " + std::to_string(thrust.duration_s) +
                                " s or acceleration");
  }
  return std::make_shared<const ConstantThrustForce>(thrust);
}

}  // namespace argus::astro
