// Coefficients of the Adams and Stormer-Cowell formulas (see argus/astro/multistep.hpp).
#include "argus/astro/multistep.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace argus::astro {

namespace {

using Series = std::vector<long double>;

// 1 / s for a power series with s_0 != 0, to `count` terms.
Series reciprocal(const Series& s, int count) {
  Series r(static_cast<std::size_t>(count), 0.0L);
  r[0] = 1.0L / s[0];
  for (int j = 1; j < count; ++j) {
    long double sum = 0.0L;
    for (int i = 1; i <= j; ++i)
      sum += s[static_cast<std::size_t>(i)] * r[static_cast<std::size_t>(j - i)];
    r[static_cast<std::size_t>(j)] = -sum / s[0];
  }
  return r;
}

Series product(const Series& a, const Series& b, int count) {
  Series p(static_cast<std::size_t>(count), 0.0L);
  for (int j = 0; j < count; ++j) {
    for (int i = 0; i <= j; ++i) {
      p[static_cast<std::size_t>(j)] +=
          a[static_cast<std::size_t>(i)] * b[static_cast<std::size_t>(j - i)];
    }
  }
  return p;
}

// Partial sums: the series times 1 / (1 - t).
Series cumulative(Series s) {
  for (std::size_t j = 1; j < s.size(); ++j) s[j] += s[j - 1];
  return s;
}

Series series_of(MultistepFormula formula, int count) {
  Series log_ratio(static_cast<std::size_t>(count));  // L(t) = -ln(1 - t) / t
  for (int j = 0; j < count; ++j) log_ratio[static_cast<std::size_t>(j)] = 1.0L / (j + 1);
  Series inverse = reciprocal(log_ratio, count);  // gamma*(t) = 1 / L
  switch (formula) {
    case MultistepFormula::AdamsMoulton:
      return inverse;
    case MultistepFormula::AdamsBashforth:
      return cumulative(inverse);
    case MultistepFormula::Cowell:
      return product(inverse, inverse, count);
    case MultistepFormula::Stormer:
      return cumulative(product(inverse, inverse, count));
  }
  return inverse;
}

// sum_{j<k} c_j nabla^j f_m = sum_{i<k} w_i f_{m-i}, with nabla^j f_m = sum_i (-1)^i C(j, i)
// f_{m-i}.
std::array<double, kMaxMultistepOrder> ordinate_form(const Series& c, int k) {
  std::array<double, kMaxMultistepOrder> w{};
  for (int i = 0; i < k; ++i) {
    long double sum = 0.0L;
    long double binomial = 1.0L;  // C(j, i), starting at j = i
    for (int j = i; j < k; ++j) {
      sum += c[static_cast<std::size_t>(j)] * binomial;
      binomial = binomial * (j + 1) / (j + 1 - i);
    }
    w[static_cast<std::size_t>(i)] = static_cast<double>(i % 2 == 0 ? sum : -sum);
  }
  return w;
}

}  // namespace

std::vector<double> backward_difference_coefficients(MultistepFormula formula, int count) {
  if (count < 1) return {};
  const Series s = series_of(formula, count);
  return {s.begin(), s.end()};
}

MultistepFormulas multistep_formulas(int order) {
  if (order < 2 || order > kMaxMultistepOrder) {
    throw std::invalid_argument("multistep order " + std::to_string(order) + " outside [2, " +
                                std::to_string(kMaxMultistepOrder) + "]");
  }
  const int k = order;
  const Series ab = series_of(MultistepFormula::AdamsBashforth, k + 1);
  const Series am = series_of(MultistepFormula::AdamsMoulton, k + 1);
  const Series st = series_of(MultistepFormula::Stormer, k + 1);
  const Series co = series_of(MultistepFormula::Cowell, k + 1);
  MultistepFormulas f;
  f.order = k;
  f.adams_bashforth = ordinate_form(ab, k);
  f.adams_moulton = ordinate_form(am, k);
  f.stormer = ordinate_form(st, k);
  f.cowell = ordinate_form(co, k);
  const auto ku = static_cast<std::size_t>(k);
  f.velocity_error_factor = static_cast<double>(std::fabs(am[ku] / (ab[ku] - am[ku])));
  f.position_error_factor = static_cast<double>(std::fabs(co[ku] / (st[ku] - co[ku])));
  return f;
}

}  // namespace argus::astro
