#pragma once
// Cartesian states and the reference frames they are expressed in.
#include <Eigen/Dense>
#include <optional>
#include <string_view>

#include "argus/astro/time.hpp"

namespace argus::astro {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Frames a state may arrive in. GCRF is the internal frame; the others are converted on input
// (see frames.hpp).
enum class Frame : std::uint8_t { GCRF, EME2000, TEME, ITRF };

std::string_view to_string(Frame frame);
// "GCRF", "EME2000" (also "J2000"), "TEME", "ITRF" (also "ITRF2014", "ITRF2020"), case-insensitive;
// nullopt for anything else.
std::optional<Frame> parse_frame(std::string_view text);

// Position and velocity at an epoch, SI units. The frame is carried by whoever holds the state
// (an OD record, a report); inside the dynamics everything is GCRF.
struct CartesianState {
  Epoch epoch;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();

  Vector6d as_vector() const {
    Vector6d x;
    x << position_m, velocity_mps;
    return x;
  }
  static CartesianState from_vector(Epoch epoch, const Vector6d& x) {
    return {epoch, x.head<3>(), x.tail<3>()};
  }
};

}  // namespace argus::astro
