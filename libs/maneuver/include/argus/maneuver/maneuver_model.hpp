#pragma once
// The maneuver models Argus estimates, and one hypothesis of a maneuver under one of them.
//
// This is the common currency of estimation: seed 001's analytic first guesses
// (first_guess.hpp) produce ManeuverHypotheses, the Ceres refinement (refine.hpp) starts from one
// and returns a better one with its covariance, and the pipeline turns the chosen one into the
// burns of a ManeuverReport (DESIGN.md: "impulsive-1" | "impulsive-2" | "lowthrust-1" |
// "lowthrust-2").
#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "argus/astro/propagator.hpp"

namespace argus::maneuver {

enum class ManeuverModel { Impulsive1, Impulsive2, LowThrust1, LowThrust2 };

// "impulsive-1", "impulsive-2", "lowthrust-1", "lowthrust-2": the report's `model` strings.
std::string_view to_string(ManeuverModel model);
std::optional<ManeuverModel> parse_maneuver_model(std::string_view text);
// Number of burns of the model (1 or 2).
int burn_count(ManeuverModel model);
// Number of free parameters the refinement estimates (for the complexity penalty of model
// choice): impulsive 4 per burn (epoch, dv RTN), low thrust 5 per burn (ignition, duration,
// acceleration, two direction angles).
int parameter_count(ManeuverModel model);
bool is_impulsive(ManeuverModel model);

// One burn. An impulse has duration_s == 0. A finite burn has a constant acceleration of
// magnitude |dv_rtn_mps| / duration_s along a direction fixed in the RTN frame of the current
// state (seed 001's thrust "fixed in the orbital frame"), from `start` to start + duration_s.
struct BurnHypothesis {
  astro::Epoch start;  // impulse epoch, or ignition
  double duration_s = 0.0;
  // Impulse: the delta-v in the RTN frame of the pre-burn state at `start`.
  // Finite burn: acceleration * duration along the RTN thrust direction (the characteristic
  // velocity as a vector; its norm is seed 001's dV).
  Eigen::Vector3d dv_rtn_mps = Eigen::Vector3d::Zero();

  bool is_impulsive() const { return duration_s == 0.0; }
  // Thrust acceleration [m/s^2] of a finite burn; nullopt for an impulse.
  std::optional<double> accel_mps2() const;
  astro::Epoch end() const;  // start + duration_s
};

struct ManeuverHypothesis {
  ManeuverModel model = ManeuverModel::Impulsive1;
  std::vector<BurnHypothesis> burns;  // in time order; burn_count(model) of them
  // How it was obtained, for the report's fit.method: e.g. "seed 001 orbit intersection",
  // "seed 001 eq. (1) sweep", "seed 001 eqs. (2)-(5)", "lambert fallback", "ceres".
  std::string method;
  // Caveats a reader of the report needs: "outside the near-circular domain (e = 0.08): general
  // fallback", "epoch not observable from two ODs: ambiguous", ...
  std::vector<std::string> notes;

  double dv_total_mps() const;  // sum of |dv| over the burns
};

// The prior state propagated through the hypothesis' burns to `target` (>= before.epoch) with
// `base_model` plus the burns: impulses are added to the velocity at their epoch (in the RTN frame
// of the state there), finite burns become astro::make_thrust terms (ThrustFrame::Rtn). Burns
// outside [before.epoch, target] are an error (std::invalid_argument).
astro::CartesianState propagate_through_maneuver(
    const std::shared_ptr<const astro::ForceModel>& base_model,
    const astro::IntegratorSettings& settings, const astro::CartesianState& before,
    const ManeuverHypothesis& hypothesis, astro::Epoch target);

}  // namespace argus::maneuver
