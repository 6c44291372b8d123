#pragma once
// A finite burn: a constant acceleration over an interval, for maneuver estimation.
//
// The acceleration direction is fixed either in the inertial frame (GCRF) or in the rotating RTN
// frame of the current state (DESIGN.md: low-thrust burns are reported that way). Outside
// [start, start + duration] the term is zero; the propagator ends steps exactly at both ends
// (ForceModel::discontinuities), so that the integration stays accurate.
#include <Eigen/Dense>
#include <memory>
#include <string>

#include "argus/astro/force_model.hpp"

namespace argus::astro {

enum class ThrustFrame { Rtn, Inertial };

struct ConstantThrust {
  Epoch start;
  double duration_s = 0.0;
  // Acceleration vector [m/s^2] in `frame`: RTN components, or GCRF components.
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();
  ThrustFrame frame = ThrustFrame::Rtn;

  Epoch end() const;
  // The burn's whole delta-v [m/s] in `frame` (acceleration times duration).
  Eigen::Vector3d delta_v_mps() const { return acceleration_mps2 * duration_s; }
};

// Throws std::invalid_argument for a negative or non-finite duration.
std::shared_ptr<const ForceModel> make_thrust(const ConstantThrust& thrust);

}  // namespace argus::astro
