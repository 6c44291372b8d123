#pragma once
// A fixed-step Stormer-Cowell / Adams predictor-corrector (PECE, or PEC with a linearized final
// evaluation: see below) for y = (r, v) blocks, the multistep family that space-surveillance
// propagators have long used for catalog work (Gauss-Jackson is its summed form; Berry & Healy,
// "Implementation of Gauss-Jackson integration for orbit propagation", J. Astronaut. Sci. 52,
// 2004).
//
// Why here: on a near-circular orbit the steps of an adaptive Runge-Kutta method stay the same
// size anyway, and DOP853 pays 12 force evaluations per step where this pays 1 (at the
// predicted point; the corrected point's is linearized from it, see below) for steps half as
// long at the same local accuracy.
//
// The state vector is made of 6-component blocks (position-like, velocity-like): (r, v) and,
// for the variational equations, each column of the STM. The right-hand side returns, in the
// velocity-like half of each block, the second derivative of its position-like half. Per step:
//   predict  r (Stormer), v (Adams-Bashforth) from the last k accelerations,
//   evaluate a at the prediction,
//   correct  r (Cowell), v (Adams-Moulton) with it,
//   evaluate a at the corrected point (the history the next step uses).
// That last evaluation costs as much as the first, yet the point has moved by only the
// corrector-predictor difference dr (below a tenth of a millimetre in LEO at the default
// tolerance). With IntegratorSettings::multistep_linearized_correction (the default) it is
// replaced by its first-order Taylor term from the predicted point, a(r_p + dr) ~ a(r_p) +
// G dr, G the point-mass gradient (the STM's columns take the partials of the predicted
// point): one force evaluation per step instead of two. What the history then misses is the
// rest of the gradient times dr, 1e-3 of G dr in LEO (J2): ~1e-13 m/s^2 where PEC, which
// keeps a(r_p) itself, misses 1e-10 and loses the corrector's stability; PECE's stability is
// kept because the dominant coupling is in G. (Measured in tests/unit/astro/multistep_test.cpp.)
// The position is carried as r_n plus the increment d_n = r_n - r_{n-1}, so that the second
// difference of r is never formed from two large numbers (round-off grows like the number of
// steps, not its square). The corrector-predictor difference estimates the local error (Milne's
// device, multistep.hpp); the caller restarts with a shorter step when it exceeds the tolerance.
//
// Blocks 1 .. N/6 - 1 (the STM's columns) may use formulas of a lower order than block 0 (the
// state), on the same step and grid: the newest `variational.order` accelerations of the same
// history. The variational equations need far less accuracy than the state (IntegratorSettings::
// multistep_stm_order), and the sums over the history are most of the stepper's own cost.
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
  // accelerations there (the velocity-like halves of the right-hand side). `formulas` (order k)
  // integrate block 0, `variational` (order <= k) the other blocks. `linearized_correction`:
  // PEC with the final evaluation linearized (rhs.linearized, see the file comment) instead
  // of PECE.
  StormerCowellStepper(Rhs& rhs, const MultistepFormulas& formulas,
                       const MultistepFormulas& variational, double h, double t_last,
                       const std::array<Half, kMaxMultistepOrder>& accelerations_oldest_first,
                       const Half& position_before_last, const Vec& y_last, StepControl control,
                       bool linearized_correction)
      : rhs_(rhs),
        formulas_(formulas),
        variational_(variational.order <= formulas.order ? variational : formulas),
        h_(h),
        t_(t_last),
        control_(control),
        linearized_correction_(linearized_correction) {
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
    const double h2 = h_ * h_;
    // history_[i] = f_{n-i}: the first `order` entries are the newest, which the lower-order
    // formulas of the variational blocks take. In the halves, block 0 is components 0 .. 2.
    Half stormer_sum;
    Half bashforth_sum;
    weighted_sums<0, 3, 3>(formulas_.stormer, formulas_.adams_bashforth, formulas_.order,
                           history_[0], &history_[1], stormer_sum, bashforth_sum);
    if constexpr (kVariational > 0) {
      weighted_sums<3, kVariational, kChunk>(variational_.stormer, variational_.adams_bashforth,
                                             variational_.order, history_[0], &history_[1],
                                             stormer_sum, bashforth_sum);
    }
    const Half predicted_increment = increment_ + h2 * stormer_sum;
    const Half predicted_position = position_ + predicted_increment;
    const Half predicted_velocity = velocity_ + h_ * bashforth_sum;
    const double t_new = t_ + h_;
    const Vec predicted_y = Blocks::join(predicted_position, predicted_velocity);
    rhs_(t_new, predicted_y, dydt_);
    const Half predicted_acceleration = Blocks::velocity_part(dydt_);
    if (!predicted_acceleration.allFinite()) return MultistepOutcome::NotFinite;

    Half cowell_sum;
    Half moulton_sum;
    weighted_sums<0, 3, 3>(formulas_.cowell, formulas_.adams_moulton, formulas_.order,
                           predicted_acceleration, &history_[0], cowell_sum, moulton_sum);
    if constexpr (kVariational > 0) {
      weighted_sums<3, kVariational, kChunk>(variational_.cowell, variational_.adams_moulton,
                                             variational_.order, predicted_acceleration,
                                             &history_[0], cowell_sum, moulton_sum);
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
      const MultistepFormulas& f = c < 6 ? formulas_ : variational_;
      const double factor = is_position ? f.position_error_factor : f.velocity_error_factor;
      const double scale = control_.absolute_tolerance +
                           control_.relative_tolerance *
                               std::max(std::abs(old_half[i]), std::abs(corrected_half[i]));
      const double e = factor * (corrected_half[i] - predicted_half[i]) / scale;
      sum_sq += e * e;
    }
    last_error_ = std::sqrt(sum_sq / n);
    if (!std::isfinite(last_error_)) return MultistepOutcome::NotFinite;
    if (last_error_ > 1.0) return MultistepOutcome::ErrorTooLarge;

    const Vec corrected_y = Blocks::join(corrected_position, corrected_velocity);
    if (linearized_correction_) {
      rhs_.linearized(predicted_y, dydt_, corrected_y, corrected_dydt_);
    } else {
      rhs_(t_new, corrected_y, corrected_dydt_);
    }
    const Half acceleration = Blocks::velocity_part(corrected_dydt_);
    if (!acceleration.allFinite()) return MultistepOutcome::NotFinite;
    // The variational blocks of entries at or past their order are never read again.
    const int k = formulas_.order;
    for (int i = k - 1; i > 0; --i) {
      const auto iu = static_cast<std::size_t>(i);
      if (i < variational_.order) {
        history_[iu] = history_[iu - 1];
      } else {
        history_[iu].template head<3>() = history_[iu - 1].template head<3>();
      }
    }
    history_[0] = acceleration;
    increment_ = corrected_increment;
    position_ = corrected_position;
    velocity_ = corrected_velocity;
    t_ = t_new;
    return MultistepOutcome::Stepped;
  }

 private:
  // The components of the halves past block 0's three, summed 6 at a time where they come in
  // sixes (3 packets of 2 for each of the two sums: 12 of the 16 SSE registers), else 3.
  static constexpr int kVariational = Blocks::kHalf - 3;
  static constexpr int kChunk = kVariational % 6 == 0 ? 6 : 3;

  // Components [First, First + Size) of the two sums sum_{i<order} w_i x_i and u_i x_i, with
  // x_0 = `newest` and x_i = older[i - 1]: the predictor's (x_i = f_{n-i}) or the corrector's
  // (x_0 = the predicted f_{n+1}, x_i = f_{n+1-i}). Chunk by chunk, so that both partial sums
  // stay in registers while the terms go by (one vector expression per term stores and reloads
  // the whole sums at every term); each component still adds its terms in the order
  // i = 0, 1, ... with the same operations, so with the same rounding.
  template <int First, int Size, int Chunk>
  static void weighted_sums(const std::array<double, kMaxMultistepOrder>& w,
                            const std::array<double, kMaxMultistepOrder>& u, int order,
                            const Half& newest, const Half* older, Half& w_sum, Half& u_sum) {
    static_assert(Size % Chunk == 0, "whole chunks");
    using Part = Eigen::Matrix<double, Chunk, 1>;
    for (int j = First; j < First + Size; j += Chunk) {
      Part w_part = w[0] * newest.template segment<Chunk>(j);
      Part u_part = u[0] * newest.template segment<Chunk>(j);
      for (int i = 1; i < order; ++i) {
        const auto iu = static_cast<std::size_t>(i);
        const Part x = older[i - 1].template segment<Chunk>(j);
        w_part += w[iu] * x;
        u_part += u[iu] * x;
      }
      w_sum.template segment<Chunk>(j) = w_part;
      u_sum.template segment<Chunk>(j) = u_part;
    }
  }

  Rhs& rhs_;
  const MultistepFormulas& formulas_;
  const MultistepFormulas& variational_;
  double h_;
  double t_;
  StepControl control_;
  std::array<Half, kMaxMultistepOrder> history_;
  Half position_;
  Half velocity_;
  Half increment_;
  bool linearized_correction_;
  Vec dydt_;
  Vec corrected_dydt_;
  double last_error_ = 0.0;
};

}  // namespace argus::astro::detail
