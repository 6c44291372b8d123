#pragma once
// The chi-square distribution, for the jump test's threshold: the regularised incomplete gamma
// functions P(a, x) and Q(a, x) = 1 - P(a, x), and the quantile that inverts them.
//
// A chi-square variable with k degrees of freedom has CDF P(k/2, x/2) (Abramowitz & Stegun
// 26.4.19). P is evaluated by its power series below a + 1 and Q by its continued fraction above
// (A&S 6.5.29 and 6.5.31; the split is where each converges fastest, as in Press et al.,
// Numerical Recipes, 3rd ed., sec. 6.2), so that small upper-tail probabilities such as 1e-4 or
// 1e-9 keep their full relative precision instead of being 1 - (1 - p).

namespace argus::maneuver {

// P(a, x) = gamma(a, x) / Gamma(a), for a > 0, x >= 0. Throws std::invalid_argument otherwise.
double regularized_gamma_p(double a, double x);
// Q(a, x) = 1 - P(a, x), computed directly (accurate in the far tail).
double regularized_gamma_q(double a, double x);

// Upper-tail probability of a chi-square variable with `dof` degrees of freedom: Pr(X > x).
double chi_square_survival(double x, int dof);

// The x with Pr(X > x) = upper_tail_probability (0 < p < 1), dof >= 1: the threshold a jump
// statistic must exceed for a false-alarm probability p. Newton's method on log Q, safeguarded
// by bisection; relative accuracy ~1e-12. Throws std::invalid_argument for p outside (0, 1) or
// dof < 1.
double chi_square_quantile_upper(double upper_tail_probability, int dof);

}  // namespace argus::maneuver
