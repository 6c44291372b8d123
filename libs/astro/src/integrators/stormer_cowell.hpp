#pragma once
// A fixed-step Stormer-Cowell / Adams predictor-corrector (PECE) for y = (r, v) blocks, the
// multistep family that space-surveillance propagators have long used for catalog work
// (Gauss-Jackson is its summed form; Berry & Healy, "Implementation of Gauss-Jackson
// integration for orbit propagation", J. Astronaut. Sci. 52, 2004).
//
// Why here: on a near-circular orbit the steps of an adaptive Runge-Kutta method stay the same
// size anyway, and DOP853 pays 12 force evaluations per step where this pays 2 (one predicted,
// one corrected), for steps about as long at the same local accuracy.
//
// The state vector is made of 6-component blocks (position-like, velocity-like): (r, v) and,
// for the variational equations, each column of the STM. The right-hand side returns, in the
// velocity-like half of each block, the second derivative of its position-like half. Per step:
//   predict  r (Stormer), v (Adams-Bashforth) from the last k accelerations,
//   evaluate a at the prediction,
//   correct  r (Cowell), v (Adams-Moulton) with it,
//   evaluate a at the corrected point (the history the next step uses).
// The position is carried as r_n plus the increment d_n = r_n - r_{n-1}, so that the second
// difference of r is never formed from two large numbers (round-off grows like the number of
// steps, not its square). The corrector-predictor difference estimates the local error (Milne's
// device, multistep.hpp); the caller restarts with a shorter step when it exceeds the tolerance.
#include <Eigen/Dense>
#include <array>
#include <cmath>

#include "argus/astro/multistep.hpp"
#include "integrators/dop853.hpp"

namespace argus::astro::detail {

template <int N>
struct MultistepBlocks {
  static_assert(N % 6 == 0, "the multistep stepper integrates (r, v) blocks of 6");
  static constexpr int kHalf = N / 2;
  using Vec = Eigen::Matrix<double, N, 1>;
  using Half = Eigen::Matrix<double, kHalf, 1>;

  static Half position_part(const Vec& y) {
    Half h;
    for (int b = 0; b < N / 6; ++b) h.template segment<3>(3 * b) = y.template segment<3>(6 * b);
    return h;
  }
  static Half velocity_part(const Vec& y) {
    Half h;
    for (int b = 0; b < N / 6; ++b) {
      h.template segment<3>(3 * b) = y.template segment<3>(6 * b + 3);
    }
    return h;
  }
  static Vec join(const Half& position, const Half& velocity) {
    Vec y;
    for (int b = 0; b < N / 6; ++b) {
      y.template segment<3>(6 * b) = position.template segment<3>(3 * b);
      y.template segment<3>(6 * b + 3) = velocity.template segment<3>(3 * b);
    }
    return y;
  }
};

enum class MultistepOutcome {
  Stepped,        // one more step taken
  ErrorTooLarge,  // the step was not taken: restart with a shorter one
  NotFinite,      // the dynamics returned a non-finite value: hand over to DOP853
};

template <int N, typename Rhs>
class StormerCowellStepper {
 public:
  using Blocks = MultistepBlocks<N>;
  using Vec = typename Blocks::Vec;
  using Half = typename Blocks::Half;

  // `history` holds the k starting points t0 + i h, i = 0 .. k - 1, oldest first, with the
  // accelerations there (the velocity-like halves of the right-hand side).
  StormerCowellStepper(Rhs& rhs, const MultistepFormulas& formulas, double h, double t_last,
                       const std::array<Half, kMaxMultistepOrder>& accelerations_oldest_first,
                       const Half& position_before_last, const Vec& y_last, StepControl control)
      : rhs_(rhs), formulas_(formulas), h_(h), t_(t_last), control_(control) {
    const int k = formulas_.order;
    for (int i = 0; i < k; ++i)
      history_[static_cast<std::size_t>(i)] =
          accelerations_oldest_first[static_cast<std::size_t>(k - 1 - i)];
    position_ = Blocks::position_part(y_last);
    velocity_ = Blocks::velocity_part(y_last);
    increment_ = position_ - position_before_last;
    if (control_.controlled_components <= 0 || control_.controlled_components > N) {
      control_.controlled_components = N;
    }
  }

  double t() const { return t_; }
  Vec y() const { return Blocks::join(position_, velocity_); }
  // The scaled local error of the last attempted step (1 = the tolerance).
  double last_error() const { return last_error_; }

  MultistepOutcome step() {
    const int k = formulas_.order;
    const double h2 = h_ * h_;
    // history_[i] = f_{n-i}.
    Half stormer_sum = formulas_.stormer[0] * history_[0];
    Half bashforth_sum = formulas_.adams_bashforth[0] * history_[0];
    for (int i = 1; i < k; ++i) {
      const auto iu = static_cast<std::size_t>(i);
      stormer_sum += formulas_.stormer[iu] * history_[iu];
      bashforth_sum += formulas_.adams_bashforth[iu] * history_[iu];
    }
    const Half predicted_increment = increment_ + h2 * stormer_sum;
    const Half predicted_position = position_ + predicted_increment;
    const Half predicted_velocity = velocity_ + h_ * bashforth_sum;
    const double t_new = t_ + h_;
    rhs_(t_new, Blocks::join(predicted_position, predicted_velocity), dydt_);
    const Half predicted_acceleration = Blocks::velocity_part(dydt_);
    if (!predicted_acceleration.allFinite()) return MultistepOutcome::NotFinite;

    Half cowell_sum = formulas_.cowell[0] * predicted_acceleration;
    Half moulton_sum = formulas_.adams_moulton[0] * predicted_acceleration;
    for (int i = 1; i < k; ++i) {
      const auto iu = static_cast<std::size_t>(i);
      cowell_sum += formulas_.cowell[iu] * history_[iu - 1];
      moulton_sum += formulas_.adams_moulton[iu] * history_[iu - 1];
    }
    const Half corrected_increment = increment_ + h2 * cowell_sum;
    const Half corrected_position = position_ + corrected_increment;
    const Half corrected_velocity = velocity_ + h_ * moulton_sum;

    // The local error, scaled like DOP853's (abs + rel |y| per controlled component, RMS), read
    // from the halves: component c of y is block c / 6, position-like for c % 6 < 3.
    double sum_sq = 0.0;
    const int n = control_.controlled_components;
    for (int c = 0; c < n; ++c) {
      const bool is_position = (c % 6) < 3;
      const int i = 3 * (c / 6) + c % 3;
      const Half& old_half = is_position ? position_ : velocity_;
      const Half& corrected_half = is_position ? corrected_position : corrected_velocity;
      const Half& predicted_half = is_position ? predicted_position : predicted_velocity;
      const double factor =
          is_position ? formulas_.position_error_factor : formulas_.velocity_error_factor;
      const double scale = control_.absolute_tolerance +
                           control_.relative_tolerance *
                               std::max(std::abs(old_half[i]), std::abs(corrected_half[i]));
      const double e = factor * (corrected_half[i] - predicted_half[i]) / scale;
      sum_sq += e * e;
    }
    last_error_ = std::sqrt(sum_sq / n);
    if (!std::isfinite(last_error_)) return MultistepOutcome::NotFinite;
    if (last_error_ > 1.0) return MultistepOutcome::ErrorTooLarge;

    rhs_(t_new, Blocks::join(corrected_position, corrected_velocity), dydt_);
    const Half acceleration = Blocks::velocity_part(dydt_);
    if (!acceleration.allFinite()) return MultistepOutcome::NotFinite;
    for (int i = k - 1; i > 0; --i) {
      history_[static_cast<std::size_t>(i)] = history_[static_cast<std::size_t>(i - 1)];
    }
    history_[0] = acceleration;
    increment_ = corrected_increment;
    position_ = corrected_position;
    velocity_ = corrected_velocity;
    t_ = t_new;
    return MultistepOutcome::Stepped;
  }

 private:
  Rhs& rhs_;
  const MultistepFormulas& formulas_;
  double h_;
  double t_;
  StepControl control_;
  std::array<Half, kMaxMultistepOrder> history_;
  Half position_;
  Half velocity_;
  Half increment_;
  Vec dydt_;
  double last_error_ = 0.0;
};

}  // namespace argus::astro::detail
