#pragma once
// The coefficients of the fixed-step multistep formulas the propagator uses for long arcs of
// near-circular orbits: Adams-Bashforth and Adams-Moulton for the velocity, Stormer and Cowell
// for the position of the second-order equation r'' = a(t, r, v).
//
// With f_n = a(t_n, r_n, v_n), the backward differences nabla^j f_n and a fixed step h:
//   Adams-Bashforth  v_{n+1} - v_n = h sum_j gamma_j nabla^j f_n
//   Adams-Moulton    v_{n+1} - v_n = h sum_j gamma*_j nabla^j f_{n+1}
//   Stormer          r_{n+1} - 2 r_n + r_{n-1} = h^2 sum_j sigma_j nabla^j f_n
//   Cowell           r_{n+1} - 2 r_n + r_{n-1} = h^2 sum_j sigma*_j nabla^j f_{n+1}
// The series come from the operator identity h D = -ln(1 - nabla) (Henrici, Discrete Variable
// Methods in ODEs, 1962, ch. 5 and 6; Montenbruck & Gill, Satellite Orbits, 2000, sec. 4.2.2 and
// 4.2.6, whose tables of gamma, gamma*, sigma, sigma* the unit test checks): with
// L(t) = -ln(1 - t) / t = sum t^j / (j + 1), their generating functions are
//   gamma(t) = 1 / ((1 - t) L(t)),   gamma*(t) = 1 / L(t),
//   sigma(t) = 1 / ((1 - t) L(t)^2), sigma*(t) = 1 / L(t)^2.
#include <array>
#include <vector>

namespace argus::astro {

inline constexpr int kMaxMultistepOrder = 16;

enum class MultistepFormula { AdamsBashforth, AdamsMoulton, Stormer, Cowell };

// The first `count` coefficients (j = 0 .. count - 1) of the backward-difference series.
std::vector<double> backward_difference_coefficients(MultistepFormula formula, int count);

// The formulas of order k in ordinate form, which is how the stepper evaluates them:
//   predictor: sum_{i<k} p_i f_{n-i},  corrector: sum_{i<k} c_i f_{n+1-i}
// (both use k accelerations: equal orders, so that the difference between corrector and
// predictor estimates the corrector's local error, Milne's device).
struct MultistepFormulas {
  int order = 0;
  std::array<double, kMaxMultistepOrder> adams_bashforth{};
  std::array<double, kMaxMultistepOrder> adams_moulton{};
  std::array<double, kMaxMultistepOrder> stormer{};
  std::array<double, kMaxMultistepOrder> cowell{};
  // The corrector's local error is about factor * (corrected - predicted): with the leading
  // truncation terms c_k h^k f^(k) of each formula, factor = |c*_k / (c_k - c*_k)|.
  double velocity_error_factor = 0.0;
  double position_error_factor = 0.0;
};

// Order k in [2, kMaxMultistepOrder]; throws std::invalid_argument outside.
MultistepFormulas multistep_formulas(int order);

}  // namespace argus::astro
