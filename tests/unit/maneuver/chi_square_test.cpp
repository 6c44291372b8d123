// The chi-square quantile against published tables, and the incomplete gamma functions against
// their closed forms.
#include "argus/maneuver/chi_square.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace argus::maneuver {
namespace {

struct TableValue {
  int dof;
  double upper_tail;
  double quantile;  // as published, to 3 decimals
};

// Upper critical values of the chi-square distribution: NIST/SEMATECH e-Handbook of Statistical
// Methods, sec. 1.3.6.7.4 (also Abramowitz & Stegun, Table 26.8), three decimals.
constexpr TableValue kPublished[] = {
    {1, 0.05, 3.841},   {1, 0.01, 6.635},    {1, 0.001, 10.828},   {3, 0.05, 7.815},
    {3, 0.01, 11.345},  {3, 0.001, 16.266},  {6, 0.10, 10.645},    {6, 0.05, 12.592},
    {6, 0.025, 14.449}, {6, 0.01, 16.812},   {6, 0.001, 22.458},   {10, 0.05, 18.307},
    {10, 0.01, 23.209}, {10, 0.001, 29.588}, {100, 0.05, 124.342}, {100, 0.01, 135.807},
};

TEST(ChiSquareQuantile, MatchesThePublishedTable) {
  for (const auto& row : kPublished) {
    EXPECT_NEAR(chi_square_quantile_upper(row.upper_tail, row.dof), row.quantile, 6e-4)
        << row.dof << " dof, p = " << row.upper_tail;
  }
}

TEST(ChiSquareQuantile, SixDofAtTheDefaultFalseAlarmProbability) {
  // 6 dof, p = 1e-4: 27.856 (e.g. R's qchisq(1e-4, 6, lower.tail = FALSE) = 27.85634).
  EXPECT_NEAR(chi_square_quantile_upper(1e-4, 6), 27.8563, 1e-3);
}

TEST(ChiSquareQuantile, InvertsTheSurvivalFunctionDeepInTheTail) {
  for (const int dof : {1, 2, 3, 6, 12, 40}) {
    for (const double p : {0.5, 0.1, 1e-3, 1e-6, 1e-9, 1e-12}) {
      const double x = chi_square_quantile_upper(p, dof);
      EXPECT_NEAR(chi_square_survival(x, dof) / p, 1.0, 1e-9) << dof << " dof, p = " << p;
    }
  }
}

TEST(ChiSquareQuantile, TwoDofHasAClosedForm) {
  // 2 dof: Q = exp(-x/2), so x = -2 ln p.
  for (const double p : {0.3, 1e-4, 1e-10}) {
    EXPECT_NEAR(chi_square_quantile_upper(p, 2), -2.0 * std::log(p), 1e-9 * -std::log(p));
  }
}

TEST(RegularizedGamma, MatchesClosedFormsOnBothSidesOfTheSeriesSplit) {
  // a = 1: P = 1 - e^-x. a = 1/2: P = erf(sqrt(x)).
  for (const double x : {0.01, 0.5, 1.9, 2.1, 10.0, 50.0}) {
    EXPECT_NEAR(regularized_gamma_p(1.0, x), -std::expm1(-x), 1e-14);
    EXPECT_NEAR(regularized_gamma_q(1.0, x) / std::exp(-x), 1.0, 1e-12);
    EXPECT_NEAR(regularized_gamma_p(0.5, x), std::erf(std::sqrt(x)), 1e-14);
    EXPECT_NEAR(regularized_gamma_q(0.5, x) / std::erfc(std::sqrt(x)), 1.0, 1e-10);
  }
  EXPECT_EQ(regularized_gamma_p(3.0, 0.0), 0.0);
  EXPECT_EQ(regularized_gamma_q(3.0, 0.0), 1.0);
}

TEST(ChiSquareQuantile, RejectsImpossibleArguments) {
  EXPECT_THROW(chi_square_quantile_upper(0.0, 6), std::invalid_argument);
  EXPECT_THROW(chi_square_quantile_upper(1.0, 6), std::invalid_argument);
  EXPECT_THROW(chi_square_quantile_upper(0.1, 0), std::invalid_argument);
  EXPECT_THROW(regularized_gamma_p(-1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(regularized_gamma_q(1.0, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace argus::maneuver
