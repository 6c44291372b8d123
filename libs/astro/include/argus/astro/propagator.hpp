#pragma once
// Numerical orbit propagation over a composable force model: an adaptive embedded Runge-Kutta
// integrator (DOP853), and on long near-circular arcs a fixed-step Stormer-Cowell multistep
// method; the state transition matrix from the variational equations.
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "argus/astro/force_model.hpp"
#include "argus/astro/multistep.hpp"
#include "argus/astro/state.hpp"

namespace argus::astro {

// Automatic: propagate_to and propagate_with_stm integrate each force-model segment without
// switching functions (shadow edges, table layers) on a near-circular orbit (e <= 0.1) that is
// long enough (at least 3 * multistep_order steps) with the fixed-step Stormer-Cowell / Adams
// predictor-corrector (integrators/stormer_cowell.hpp), and everything else with DOP853; the
// dense-output and event entry points always use DOP853. Dop853: DOP853 everywhere.
enum class IntegrationMethod { Automatic, Dop853 };

struct IntegratorSettings {
  IntegrationMethod method = IntegrationMethod::Automatic;
  int multistep_order = 14;  // k: accelerations per formula, in [2, kMaxMultistepOrder]
  // The order of the multistep formulas for the STM's columns in propagate_with_stm: the newest
  // min(this, multistep_order) of the same accelerations, on the same steps; in
  // [2, kMaxMultistepOrder]. The state keeps multistep_order and comes out bit for bit the same.
  // Why lower: the STM carries covariances and Jacobians and needs ~1e-6 relative where the
  // state needs mm, and the history sums for its 18 acceleration-like components are most of
  // the stepper's own cost. Measured (Leo preset, 400-500 km, against DOP853 at rel 1e-14; the
  // worst 3x3 block, relative): order 6 6e-7 over one day, 6e-5 over 10 days (the pipeline's
  // longest prediction gap); 7 1e-8, 3e-7; 8 2e-9, 1e-7; 9 1e-9, 4e-9; 14 4e-10, 4e-9. Order 9
  // is the lowest that stays below 1e-7 over 10 days, also at rel 1e-10 (3e-8, where 8 gives
  // 2e-6). Together with the register-blocked sums (integrators/stormer_cowell.hpp) it takes 3 %
  // off the instructions of a day of propagate_with_stm with the Leo preset, whose force
  // partials are most of the rest, and 15 % with J2 (callgrind, tools/bench/propagation_bench);
  // 5.8 % off `argus detect` on 400 ODs of quiet LEO objects (approximate partials), with the
  // same reports byte for byte.
  int multistep_stm_order = 9;
  // The Stormer-Cowell corrector's final evaluation: true, its first-order Taylor term from the
  // predicted point (one force evaluation per step); false, a second force evaluation (PECE).
  // Why: the corrector moves the point by a tenth of a millimetre at most, over which the
  // acceleration is linear to far below the integration error (integrators/stormer_cowell.hpp).
  bool multistep_linearized_correction = true;
  double relative_tolerance = 1e-12;
  double absolute_tolerance = 1e-6;  // [m] and [m/s] alike, per component
  double initial_step_s = 60.0;
  double max_step_s = 3600.0;
  double min_step_s = 1e-6;
  long max_steps = 5'000'000;  // a guard against a stuck integration; exceeded -> PropagationError
};

class PropagationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StateWithStm {
  CartesianState state;
  Matrix6d stm = Matrix6d::Identity();  // d(state at target)/d(state at start)
};

// A propagated arc that can be evaluated at any epoch inside it: the accepted DOP853 steps, each
// with its 7th-order continuous extension (Hairer, Norsett & Wanner, Solving ODEs I, sec. II.6),
// so that an ephemeris at any spacing costs no more integration than the arc itself and is as
// accurate as the steps (use it for OEM output, plots, or many look-ups into one arc).
class Trajectory {
 public:
  Epoch start_epoch() const { return start_; }
  Epoch end_epoch() const { return end_; }
  std::size_t step_count() const { return steps_.size(); }
  // GCRF state at `t`, which must lie in [start, end] (either order); throws std::out_of_range.
  CartesianState state_at(Epoch t) const;

 private:
  friend class Propagator;
  struct Step {
    double t_old_s = 0.0;  // seconds from start_
    double h_s = 0.0;
    Vector6d y_old;
    std::array<Vector6d, 7> coefficients;
  };
  Epoch start_;
  Epoch end_;
  std::vector<Step> steps_;
};

// Event location: the propagator watches g(state) along the arc and finds its zeros on the dense
// output (to 1 microsecond), such as crossing an altitude or the equator.
enum class EventDirection { Increasing, Decreasing, Both };

struct EventDetector {
  std::string name;
  std::function<double(const CartesianState&)> g;  // an event where g crosses zero
  EventDirection direction = EventDirection::Both;
  bool stop = false;  // end the propagation at the first such event
};

struct EventOccurrence {
  std::string name;
  CartesianState state;
  bool increasing = true;  // g went from negative to positive
};

struct PropagationWithEvents {
  CartesianState final_state;           // at the target, or at the stopping event
  std::vector<EventOccurrence> events;  // in the order they happened
  bool stopped = false;
};

// Geodetic altitude (WGS 84) crossing `altitude_m`; Decreasing means descending through it.
EventDetector altitude_crossing(double altitude_m, EventDirection direction = EventDirection::Both,
                                bool stop = false);
// Crossing the GCRF equatorial plane: Increasing is the ascending node.
EventDetector node_crossing(EventDirection direction = EventDirection::Both, bool stop = false);

class Propagator {
 public:
  explicit Propagator(std::shared_ptr<const ForceModel> force_model,
                      IntegratorSettings settings = {});

  // GCRF state at `target` (forward or backward in time).
  CartesianState propagate_to(const CartesianState& initial, Epoch target) const;
  // The same, with the 6x6 state transition matrix.
  StateWithStm propagate_with_stm(const CartesianState& initial, Epoch target) const;
  // The whole arc with dense output.
  Trajectory propagate_dense(const CartesianState& initial, Epoch target) const;
  // Propagation that locates the zeros of each detector's g along the way.
  PropagationWithEvents propagate_with_events(const CartesianState& initial, Epoch target,
                                              const std::vector<EventDetector>& detectors) const;
  // P(target) = Phi P Phi^T.
  Matrix6d propagate_covariance(const Matrix6d& covariance, const Matrix6d& stm) const {
    return stm * covariance * stm.transpose();
  }

  const ForceModel& force_model() const { return *force_model_; }
  // The same model, shared: for estimators that build their own propagations on it.
  const std::shared_ptr<const ForceModel>& shared_force_model() const { return force_model_; }
  const IntegratorSettings& settings() const { return settings_; }

 private:
  std::shared_ptr<const ForceModel> force_model_;
  IntegratorSettings settings_;
};

}  // namespace argus::astro
