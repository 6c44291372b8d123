#pragma once
// Internals shared by the propagator's entry points: the right-hand sides of the equations of
// motion and of the variational equations, and conversions between settings.
#include <Eigen/Dense>
#include <algorithm>
#include <cstdint>

#include "argus/astro/constants.hpp"
#include "argus/astro/force_model.hpp"
#include "argus/astro/propagator.hpp"
#include "integrators/dop853.hpp"

namespace argus::astro::detail {

using Vector42d = Eigen::Matrix<double, 42, 1>;

// `origin` shifted by `offset_s` SI seconds, rounded to the nanosecond.
Epoch epoch_at(Epoch origin, double offset_s);
StepControl step_control(const IntegratorSettings& settings, int controlled_components);
void check_initial_state(const CartesianState& initial);
void throw_on_failure(StepFailure failure, const CartesianState& initial, double reached_s,
                      double target_s);

// The epochs of the right-hand side's evaluations, confined to the open interval of the current
// segment: at a segment end that is a discontinuity (a thrust switching), the force is evaluated
// 1 ns inside, so that a step ending there sees the force of its own side only. (A stage at
// c = 1 lands on the segment end; 1 ns is below any force's time scale.)
struct SegmentClock {
  Epoch origin;
  std::int64_t lo_ns = INT64_MIN;
  std::int64_t hi_ns = INT64_MAX;
  void set_segment(Epoch a, Epoch b) {
    lo_ns = std::min(a.tai_ns(), b.tai_ns());
    hi_ns = std::max(a.tai_ns(), b.tai_ns());
    if (hi_ns - lo_ns > 2) {
      ++lo_ns;
      --hi_ns;
    }
  }
  Epoch at(double t) const {
    return Epoch::from_tai_ns(std::clamp(epoch_at(origin, t).tai_ns(), lo_ns, hi_ns));
  }
};

// The point-mass part of d(a)/d(r) at r, applied to dr: -mu / |r|^3 (dr - 3 u (u . dr)),
// u = r / |r| (Montenbruck & Gill, Satellite Orbits, eq. 7.56).
inline Eigen::Vector3d point_mass_gradient_times(const Eigen::Vector3d& r,
                                                 const Eigen::Vector3d& dr) {
  const double radius = r.norm();
  const Eigen::Vector3d u = r / radius;
  return -constants::kEarthMu_m3s2 / (radius * radius * radius) * (dr - 3.0 * u.dot(dr) * u);
}

// d/dt (r, v) = (v, a(t, r, v)); t counts seconds from `clock.origin`.
//
// linearized(): the right-hand side at y from the evaluation at a nearby y_evaluated, to first
// order, for the multistep corrector's last "evaluation" (stormer_cowell.hpp). The state's
// acceleration is a(y_evaluated) + G (r - r_evaluated) with G the point-mass gradient; both
// right-hand sides below linearize the state alike, so that propagate_to and propagate_with_stm
// give the same state bit for bit.
struct StateRhs {
  const ForceModel& force_model;
  SegmentClock clock;
  StateRhs(const ForceModel& model, Epoch origin) : force_model(model), clock{origin} {}
  void operator()(double t, const Vector6d& y, Vector6d& dydt) const {
    dydt.head<3>() = y.tail<3>();
    dydt.tail<3>() = force_model.acceleration(clock.at(t), y.head<3>(), y.tail<3>());
  }
  void linearized(const Vector6d& y_evaluated, const Vector6d& dydt_evaluated, const Vector6d& y,
                  Vector6d& dydt) const {
    dydt.head<3>() = y.tail<3>();
    dydt.tail<3>() =
        dydt_evaluated.tail<3>() +
        point_mass_gradient_times(y_evaluated.head<3>(), y.head<3>() - y_evaluated.head<3>());
  }
};

// The state and its 6x6 STM (column-major after the state): 42 equations. The variational
// equations dPhi/dt = A Phi with A = [[0, I], [da/dr, da/dv]] (Montenbruck & Gill, Satellite
// Orbits, eq. 7.42).
inline Vector42d pack_state_stm(const Vector6d& state, const Matrix6d& stm) {
  Vector42d y;
  y.head<6>() = state;
  Eigen::Map<Matrix6d>(y.data() + 6) = stm;
  return y;
}
inline Matrix6d unpack_stm(const Vector42d& y) {
  return Eigen::Map<const Matrix6d>(y.data() + 6);
}

// linearized(): the state as StateRhs's; the STM's columns with the partials of the last
// evaluation (a change of them over the corrector's distance is ~1e-11 of them).
struct StateStmRhs {
  const ForceModel& force_model;
  SegmentClock clock;
  StateStmRhs(const ForceModel& model, Epoch origin)
      : force_model(model),
        clock{origin},
        velocity_partials_(model.partials_depend_on_velocity()) {}
  void operator()(double t, const Vector42d& y, Vector42d& dydt) {
    const Epoch epoch = clock.at(t);
    const Eigen::Vector3d r = y.segment<3>(0);
    const Eigen::Vector3d v = y.segment<3>(3);
    dydt.segment<3>(0) = v;
    Eigen::Vector3d a;
    force_model.acceleration_and_partials(epoch, r, v, a, da_dr_, da_dv_);
    dydt.segment<3>(3) = a;
    variational_part(y, dydt);
  }
  void linearized(const Vector42d& y_evaluated, const Vector42d& dydt_evaluated, const Vector42d& y,
                  Vector42d& dydt) const {
    dydt.segment<3>(0) = y.segment<3>(3);
    dydt.segment<3>(3) = dydt_evaluated.segment<3>(3) +
                         point_mass_gradient_times(y_evaluated.segment<3>(0),
                                                   y.segment<3>(0) - y_evaluated.segment<3>(0));
    variational_part(y, dydt);
  }

 private:
  void variational_part(const Vector42d& y, Vector42d& dydt) const {
    const Eigen::Map<const Matrix6d> phi(y.data() + 6);
    Eigen::Map<Matrix6d> dphi(dydt.data() + 6);
    dphi.topRows<3>() = phi.bottomRows<3>();
    if (velocity_partials_) {
      dphi.bottomRows<3>() = da_dr_ * phi.topRows<3>() + da_dv_ * phi.bottomRows<3>();
    } else {
      dphi.bottomRows<3>() = da_dr_ * phi.topRows<3>();  // da/dv = 0: gravity alone
    }
  }
  bool velocity_partials_;  // ForceModel::partials_depend_on_velocity
  // The partials of the last evaluation.
  Eigen::Matrix3d da_dr_ = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d da_dv_ = Eigen::Matrix3d::Zero();
};

}  // namespace argus::astro::detail
