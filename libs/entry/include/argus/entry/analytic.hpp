#pragma once
// The analytic method of seed 000: recurrent piecewise-constant steps in altitude with density
// as the independent variable.
//
// When to use: fast estimates (a few microseconds per trajectory) for screening, peak loads,
// first guesses of boundary-value problems and onboard guidance; 2.5-5 % from the numerical
// reference with l = k = 3, dh = 5 km, better with finer settings (seed 000, "Оценка расчетных
// погрешностей"). Its assumptions: small theta, aerodynamic force dominant over gravity,
// centrifugal and Coriolis terms (lumped into M1, M2 held constant on each step). Near the end
// of a ballistic descent (V below ~1 km/s) the aerodynamic force is no longer dominant and
// theta is no longer small: end speeds there are the least accurate output.
#include "argus/entry/entry_model.hpp"

namespace argus::entry {

struct AnalyticSettings {
  int range_terms = 3;     // l: terms of the Maclaurin series of cos(eps), sin(eps)
  int time_terms = 3;      // k: terms of the series of the exponential in the time integral
  double step_m = 5000.0;  // dh
  int max_steps = 100000;
  bool keep_samples = true;
  // Our refinements of the step constants, all within the seed's piecewise constancy (of M1,
  // M2, theta and Lb/R): M1, M2 at the step's logarithmic-mean density instead of its start
  // (they scale as 1/rho, which varies by exp(beta dh) = 2.3 over a 5 km step), and the factors
  // theta/sin(theta), cos(theta), R/r, 1/cos(phi) that system (2) drops (dh/dt = V theta,
  // dL/dt = V cos eps), held at their step values. false: the seed's equations literally.
  bool refined_step_constants = true;
};

// One analytic trajectory (seed 000, eqs. (4)-(10) and the recurrence after (10)); descending
// and, after a ricochet point, ascending (skip) branches.
EntryResult analytic_entry(const EntryProblem& problem, const AnalyticSettings& settings = {});

namespace detail {
// Integral over [theta0, theta1] of p(theta)/(theta^2 + a2) d theta for the polynomial with
// coefficients p[0] + p[1] theta + ..., in closed form: polynomial quotient, a log term and an
// atan/atanh term (seed 000, the general form of J_n); exposed for tests.
double rational_integral(const std::vector<double>& p, double a2, double theta0, double theta1);

// One step's three integrals over [theta0, theta1], built and evaluated as analytic_entry
// does: int C(eps)/(theta^2 + a2), int S(eps)/(theta^2 + a2) with eps = b1 theta + b2 and C, S
// the Maclaurin series of cos and sin to range_terms terms (eqs. 8, 9), and int E/(theta^2 + a2)
// with E = time_first * sum_{i < time_terms} (q (time_centre - theta))^i/i! (eq. 10); exposed
// for tests.
struct StepSeriesIntegrals {
  double cos_eps = 0.0;
  double sin_eps = 0.0;
  double time = 0.0;
};
StepSeriesIntegrals step_series_integrals(int range_terms, int time_terms, double b1, double b2,
                                          double q, double time_centre, double time_first,
                                          double a2, double theta0, double theta1);
}  // namespace detail

}  // namespace argus::entry
