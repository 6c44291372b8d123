#include "argus/maneuver/chi_square.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace argus::maneuver {
namespace {

constexpr double kEpsilon = 1e-16;
constexpr int kMaxIterations = 1000;

void check_arguments(double a, double x) {
  if (!(a > 0.0) || !(x >= 0.0) || !std::isfinite(a) || std::isnan(x)) {
    throw std::invalid_argument("regularized gamma: need a > 0 and x >= 0, got a = " +
                                std::to_string(a) + ", x = " + std::to_string(x));
  }
}

// A&S 6.5.29: gamma(a, x) = e^-x x^a sum_n x^n / (a (a+1) ... (a+n)); returns P(a, x).
double gamma_p_series(double a, double x) {
  double term = 1.0 / a;
  double sum = term;
  for (int n = 1; n < kMaxIterations; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * kEpsilon) {
      break;
    }
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// A&S 6.5.31: Gamma(a, x) = e^-x x^a (1/(x+1-a-) 1(1-a)/(x+3-a-) 2(2-a)/(x+5-a-) ...), evaluated
// with the modified Lentz algorithm (Lentz 1976; Thompson & Barnett 1986); returns Q(a, x).
double gamma_q_continued_fraction(double a, double x) {
  constexpr double kTiny = std::numeric_limits<double>::min() / kEpsilon;
  double b = x + 1.0 - a;
  double c = 1.0 / kTiny;
  double d = 1.0 / b;
  double h = d;
  for (int n = 1; n < kMaxIterations; ++n) {
    const double an = -n * (n - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < kTiny) {
      d = kTiny;
    }
    c = b + an / c;
    if (std::abs(c) < kTiny) {
      c = kTiny;
    }
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < kEpsilon) {
      break;
    }
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

}  // namespace

double regularized_gamma_p(double a, double x) {
  check_arguments(a, x);
  if (x == 0.0) {
    return 0.0;
  }
  if (std::isinf(x)) {
    return 1.0;
  }
  return x < a + 1.0 ? gamma_p_series(a, x) : 1.0 - gamma_q_continued_fraction(a, x);
}

double regularized_gamma_q(double a, double x) {
  check_arguments(a, x);
  if (x == 0.0) {
    return 1.0;
  }
  if (std::isinf(x)) {
    return 0.0;
  }
  return x < a + 1.0 ? 1.0 - gamma_p_series(a, x) : gamma_q_continued_fraction(a, x);
}

double chi_square_survival(double x, int dof) {
  if (dof < 1) {
    throw std::invalid_argument("chi-square: dof must be >= 1, got " + std::to_string(dof));
  }
  return x <= 0.0 ? 1.0 : regularized_gamma_q(0.5 * dof, 0.5 * x);
}

double chi_square_quantile_upper(double upper_tail_probability, int dof) {
  const double p = upper_tail_probability;
  if (!(p > 0.0 && p < 1.0)) {
    throw std::invalid_argument("chi-square quantile: probability must be in (0, 1), got " +
                                std::to_string(p));
  }
  if (dof < 1) {
    throw std::invalid_argument("chi-square quantile: dof must be >= 1, got " +
                                std::to_string(dof));
  }
  const double k = dof;
  // Bracket [lo, hi] with Q(lo) >= p >= Q(hi), Q decreasing in x.
  double lo = 0.0;
  double hi = k + 10.0 * std::sqrt(2.0 * k) + 10.0;
  while (chi_square_survival(hi, dof) > p) {
    lo = hi;
    hi *= 2.0;
  }
  // Start from the middle of the bracket; Newton converges in a few steps from there.
  double x = 0.5 * (lo + hi);
  const double log_p = std::log(p);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double q = chi_square_survival(x, dof);
    if (q > p) {
      lo = x;
    } else {
      hi = x;
    }
    // Newton on f(x) = log Q(x) - log p: f' = -pdf(x) / Q(x), with the chi-square density
    // pdf(x) = x^(k/2-1) e^(-x/2) / (2^(k/2) Gamma(k/2)) (A&S 26.4.1).
    const double log_pdf =
        (0.5 * k - 1.0) * std::log(x) - 0.5 * x - 0.5 * k * std::log(2.0) - std::lgamma(0.5 * k);
    const double f = std::log(q) - log_p;
    const double slope = -std::exp(log_pdf - std::log(q));
    double next = x - f / slope;
    if (!(next > lo && next < hi) || !std::isfinite(next)) {
      next = 0.5 * (lo + hi);  // the Newton step left the bracket: bisect
    }
    if (std::abs(next - x) <= 1e-13 * x) {
      return next;
    }
    x = next;
  }
  return x;
}

}  // namespace argus::maneuver
