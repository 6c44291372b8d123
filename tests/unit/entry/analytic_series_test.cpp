// The analytic method's step integrals (seed 000, eqs. 8-10) against direct quadrature: the
// series polynomials in theta that analytic_entry builds (binomial expansion of the Maclaurin
// series of cos and sin of eps = B1 theta + B2 and of the time series, divided by
// theta^2 + A2) must integrate to what the series themselves integrate to.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "argus/entry/analytic.hpp"

namespace argus::entry {
namespace {

// Composite Simpson over [a, b] with n (even) intervals.
double simpson(const std::function<double(double)>& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) {
    sum += f(a + i * h) * (i % 2 == 1 ? 4.0 : 2.0);
  }
  return sum * h / 3.0;
}

// sum_{n < terms} (-1)^n x^(2n + odd)/(2n + odd)!, term by term.
double trig_series(int terms, int odd, double x) {
  double term = odd == 1 ? x : 1.0;
  double sum = 0.0;
  for (int n = 0; n < terms; ++n) {
    sum += term;
    const double m = 2.0 * n + odd;
    term *= -x * x / ((m + 1.0) * (m + 2.0));
  }
  return sum;
}

// first * sum_{i < terms} (q (centre - theta))^i/i!.
double time_series(int terms, double q, double centre, double first, double theta) {
  double term = first;
  double sum = 0.0;
  for (int i = 0; i < terms; ++i) {
    sum += term;
    term *= q * (centre - theta) / (i + 1.0);
  }
  return sum;
}

struct StepCase {
  double a2, theta0, theta1;
};

// Descending and ascending steps, theta^2 + A2 of either sign of A2 but positive on the step
// (it is A1 rho), as in analytic_entry.
constexpr StepCase kSteps[] = {
    {4e-3, -0.30, -0.20}, {-2e-2, -0.30, -0.20}, {1e-2, 0.05, 0.12}, {-1e-3, 0.06, 0.09}};

TEST(AnalyticSeries, StepIntegralsMatchQuadratureOfTheSeries) {
  const double b1 = 0.8, b2 = 0.3, q = 3.0;
  for (const StepCase& st : kSteps) {
    for (const auto& terms : {std::pair{1, 1}, std::pair{2, 4}, std::pair{3, 3}, std::pair{5, 5},
                              std::pair{10, 8}, std::pair{15, 15}}) {
      const int l = terms.first;   // (a structured binding cannot be captured before C++20's
      const int k = terms.second;  // P1091 in every compiler)
      // The refined step's time series (about theta0, first term 1) and the seed's (about 0,
      // first term e^(q theta0)).
      for (const bool about_theta0 : {true, false}) {
        const double centre = about_theta0 ? st.theta0 : 0.0;
        const double first = about_theta0 ? 1.0 : std::exp(q * st.theta0);
        const detail::StepSeriesIntegrals got = detail::step_series_integrals(
            l, k, b1, b2, q, centre, first, st.a2, st.theta0, st.theta1);
        const auto over_quadratic = [&](auto f) {
          return simpson([&](double th) { return f(th) / (th * th + st.a2); }, st.theta0, st.theta1,
                         4000);
        };
        const double want_cos =
            over_quadratic([&](double th) { return trig_series(l, 0, b1 * th + b2); });
        const double want_sin =
            over_quadratic([&](double th) { return trig_series(l, 1, b1 * th + b2); });
        const double want_time =
            over_quadratic([&](double th) { return time_series(k, q, centre, first, th); });
        EXPECT_NEAR(got.cos_eps, want_cos, 1e-11 * std::abs(want_cos))
            << "a2 " << st.a2 << " l " << l;
        EXPECT_NEAR(got.sin_eps, want_sin, 1e-11 * std::abs(want_sin))
            << "a2 " << st.a2 << " l " << l;
        EXPECT_NEAR(got.time, want_time, 1e-11 * std::abs(want_time))
            << "a2 " << st.a2 << " k " << k << " about theta0 " << about_theta0;
      }
    }
  }
}

TEST(AnalyticSeries, ManyTermsConvergeToTheFunctions) {
  // With enough terms the series are cos, sin and the exponential themselves (eq. 7 and the
  // time integral of eq. 10 before expansion).
  const double b1 = -1.5, b2 = 0.2, q = 2.0;
  for (const StepCase& st : kSteps) {
    const detail::StepSeriesIntegrals got = detail::step_series_integrals(
        12, 15, b1, b2, q, st.theta0, 1.0, st.a2, st.theta0, st.theta1);
    const auto over_quadratic = [&](auto f) {
      return simpson([&](double th) { return f(th) / (th * th + st.a2); }, st.theta0, st.theta1,
                     4000);
    };
    const double want_cos = over_quadratic([&](double th) { return std::cos(b1 * th + b2); });
    const double want_sin = over_quadratic([&](double th) { return std::sin(b1 * th + b2); });
    const double want_time =
        over_quadratic([&](double th) { return std::exp(q * (st.theta0 - th)); });
    EXPECT_NEAR(got.cos_eps, want_cos, 1e-11 * std::abs(want_cos)) << "a2 " << st.a2;
    EXPECT_NEAR(got.sin_eps, want_sin, 1e-11 * std::abs(want_sin)) << "a2 " << st.a2;
    EXPECT_NEAR(got.time, want_time, 1e-11 * std::abs(want_time)) << "a2 " << st.a2;
  }
}

TEST(AnalyticSeries, RejectsTermCountsOutsideTheTables) {
  EXPECT_THROW(detail::step_series_integrals(0, 3, 1.0, 0.0, 1.0, 0.0, 1.0, 0.01, 0.1, 0.2),
               std::invalid_argument);
  EXPECT_THROW(detail::step_series_integrals(3, 16, 1.0, 0.0, 1.0, 0.0, 1.0, 0.01, 0.1, 0.2),
               std::invalid_argument);
}

}  // namespace
}  // namespace argus::entry
