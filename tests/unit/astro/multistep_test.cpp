// The Adams and Stormer-Cowell coefficients against their published values; the STM's
// lower-order formulas (IntegratorSettings::multistep_stm_order) against DOP853.
#include "argus/astro/multistep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "argus/astro/force_model.hpp"
#include "argus/astro/propagator.hpp"
#include "orbit_test_util.hpp"

namespace argus::astro {
namespace {

void expect_series(MultistepFormula formula, const std::vector<double>& published) {
  const std::vector<double> got =
      backward_difference_coefficients(formula, static_cast<int>(published.size()));
  ASSERT_EQ(got.size(), published.size());
  for (std::size_t j = 0; j < published.size(); ++j) {
    EXPECT_NEAR(got[j], published[j], 1e-15) << "coefficient " << j;
  }
}

// The backward-difference coefficients as fractions, as tabulated in Montenbruck & Gill,
// Satellite Orbits (Springer 2000), sec. 4.2 (Adams-Bashforth gamma_j, Adams-Moulton gamma*_j,
// Stormer sigma_j, Cowell sigma*_j) and in Henrici (1962), ch. 5 and 6.
TEST(MultistepCoefficients, BackwardDifferenceSeriesMatchPublishedTables) {
  expect_series(MultistepFormula::AdamsBashforth,
                {1.0, 1.0 / 2, 5.0 / 12, 3.0 / 8, 251.0 / 720, 95.0 / 288, 19087.0 / 60480,
                 5257.0 / 17280, 1070017.0 / 3628800});
  expect_series(MultistepFormula::AdamsMoulton,
                {1.0, -1.0 / 2, -1.0 / 12, -1.0 / 24, -19.0 / 720, -3.0 / 160, -863.0 / 60480,
                 -275.0 / 24192, -33953.0 / 3628800});
  expect_series(MultistepFormula::Stormer, {1.0, 0.0, 1.0 / 12, 1.0 / 12, 19.0 / 240, 3.0 / 40,
                                            863.0 / 12096, 275.0 / 4032, 33953.0 / 518400});
  expect_series(MultistepFormula::Cowell, {1.0, -1.0, 1.0 / 12, 0.0, -1.0 / 240, -1.0 / 240,
                                           -221.0 / 60480, -19.0 / 6048, -9829.0 / 3628800});
}

// The low orders in ordinate form are the textbook formulas: AB2 (3/2, -1/2), AB3
// (23, -16, 5)/12, the trapezoid AM2 (1/2, 1/2), AM3 (5, 8, -1)/12, Stormer-3
// (13, -2, 1)/12 and Cowell-3 = Numerov's method (1, 10, 1)/12.
TEST(MultistepCoefficients, LowOrdersInOrdinateFormAreTheTextbookFormulas) {
  const MultistepFormulas two = multistep_formulas(2);
  EXPECT_DOUBLE_EQ(two.adams_bashforth[0], 1.5);
  EXPECT_DOUBLE_EQ(two.adams_bashforth[1], -0.5);
  EXPECT_DOUBLE_EQ(two.adams_moulton[0], 0.5);
  EXPECT_DOUBLE_EQ(two.adams_moulton[1], 0.5);
  const MultistepFormulas three = multistep_formulas(3);
  const double ab3[] = {23.0 / 12, -16.0 / 12, 5.0 / 12};
  const double am3[] = {5.0 / 12, 8.0 / 12, -1.0 / 12};
  const double st3[] = {13.0 / 12, -2.0 / 12, 1.0 / 12};
  const double co3[] = {1.0 / 12, 10.0 / 12, 1.0 / 12};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(three.adams_bashforth[i], ab3[i], 1e-15) << i;
    EXPECT_NEAR(three.adams_moulton[i], am3[i], 1e-15) << i;
    EXPECT_NEAR(three.stormer[i], st3[i], 1e-15) << i;
    EXPECT_NEAR(three.cowell[i], co3[i], 1e-15) << i;
  }
}

// Each formula of order k is exact for accelerations that are polynomials of degree < k. With
// h = 1 and t_n = 0: for f = 1, v_{n+1} - v_n = 1 and the second difference of r = t^2 / 2 is 1;
// for f = t, v_{n+1} - v_n = 1/2 and the second difference of r = t^3 / 6 is 0. Tested up to
// the highest order, where cancellation in the ordinate form is worst.
TEST(MultistepCoefficients, WeightsAreExactForConstantsAndLinearTerms) {
  for (int k = 2; k <= kMaxMultistepOrder; ++k) {
    const MultistepFormulas f = multistep_formulas(k);
    double ab = 0.0, am = 0.0, st = 0.0, co = 0.0;
    double ab1 = 0.0, am1 = 0.0, st1 = 0.0, co1 = 0.0;  // f = t, t_n = 0, h = 1
    for (int i = 0; i < k; ++i) {
      const auto iu = static_cast<std::size_t>(i);
      ab += f.adams_bashforth[iu];
      am += f.adams_moulton[iu];
      st += f.stormer[iu];
      co += f.cowell[iu];
      ab1 += f.adams_bashforth[iu] * -i;
      am1 += f.adams_moulton[iu] * (1 - i);
      st1 += f.stormer[iu] * -i;
      co1 += f.cowell[iu] * (1 - i);
    }
    EXPECT_NEAR(ab, 1.0, 1e-11) << k;
    EXPECT_NEAR(am, 1.0, 1e-11) << k;
    EXPECT_NEAR(st, 1.0, 1e-11) << k;
    EXPECT_NEAR(co, 1.0, 1e-11) << k;
    EXPECT_NEAR(ab1, 0.5, 1e-10) << k;
    EXPECT_NEAR(am1, 0.5, 1e-10) << k;
    if (k >= 3) {
      EXPECT_NEAR(st1, 0.0, 1e-10) << k;
      EXPECT_NEAR(co1, 0.0, 1e-10) << k;
    }
    EXPECT_GT(f.velocity_error_factor, 0.0);
    EXPECT_GT(f.position_error_factor, 0.0);
  }
  EXPECT_THROW(multistep_formulas(1), std::invalid_argument);
  EXPECT_THROW(multistep_formulas(kMaxMultistepOrder + 1), std::invalid_argument);
}

// The worst relative error of a position or velocity half of a column of the STM: the columns
// and halves differ by orders of magnitude (and in units), so each is held to its own size.
double worst_column_error(const Matrix6d& stm, const Matrix6d& reference) {
  double worst = 0.0;
  for (int j = 0; j < 6; ++j) {
    for (int half = 0; half < 2; ++half) {
      const Eigen::Vector3d ref = reference.block<3, 1>(3 * half, j);
      worst = std::max(worst, (stm.block<3, 1>(3 * half, j) - ref).norm() / ref.norm());
    }
  }
  return worst;
}

// The STM's columns take the newest multistep_stm_order (default 9) of the state's 14
// accelerations. Over one day of a 400 km orbit with the Leo preset the STM agrees with a tight
// DOP853 run to 1e-7 (measured: 5e-10; order 6 gives 6e-7, order 2 gives 2), and the state is
// bit for bit the one of propagate_to, whatever the STM's order: block 0 is not touched.
TEST(MultistepStm, LowerOrderStmAgreesWithDop853AndLeavesTheStateAlone) {
  const CartesianState leo = test::state_from_elements(
      test::kTestEpoch, test::Elements{6778e3, 0.001, 0.9, 0.3, 0.5, 0.2});
  const Epoch end = test::after(86400.0);
  const auto model = make_force_model(ForceModelPreset::Leo);
  IntegratorSettings tight;
  tight.method = IntegrationMethod::Dop853;
  tight.relative_tolerance = 1e-14;
  tight.absolute_tolerance = 1e-10;
  const StateWithStm reference = Propagator(model, tight).propagate_with_stm(leo, end);

  const IntegratorSettings defaults;
  ASSERT_LT(defaults.multistep_stm_order, defaults.multistep_order);
  const Propagator multistep(model, defaults);
  const CartesianState plain = multistep.propagate_to(leo, end);
  const StateWithStm with_stm = multistep.propagate_with_stm(leo, end);
  EXPECT_LT(worst_column_error(with_stm.stm, reference.stm), 1e-7);
  EXPECT_EQ(with_stm.state.position_m, plain.position_m);
  EXPECT_EQ(with_stm.state.velocity_mps, plain.velocity_mps);

  // The setting is live: order 2 ruins the STM (and nothing else).
  IntegratorSettings second_order;
  second_order.multistep_stm_order = 2;
  const StateWithStm broken = Propagator(model, second_order).propagate_with_stm(leo, end);
  EXPECT_GT(worst_column_error(broken.stm, reference.stm), 1e-3);
  EXPECT_EQ(broken.state.position_m, plain.position_m);
  EXPECT_EQ(broken.state.velocity_mps, plain.velocity_mps);
}

// The corrector's final evaluation linearized from the predicted point (the default) against
// a second force evaluation (PECE), each against a tight DOP853 run: one day of a 400 km orbit
// and of an e = 0.08 orbit with the Leo preset, ten days of MEO with J2. Measured (position
// error of PECE, of the linearized corrector, between the two): 3.9e-4, 3.9e-4, 2e-6 m;
// 0.28, 0.28, 5e-6 m; 1.0e-3, 1.0e-3, 1.6e-5 m. The STM agrees with DOP853's alike (5e-10,
// 4e-8, 3e-9 relative). The bounds are 10x those.
TEST(MultistepCorrector, LinearizedFinalEvaluationIsAsAccurateAsPece) {
  struct Case {
    const char* name;
    CartesianState start;
    double seconds;
    ForceModelPreset preset;
    double error_bound_m;
    double difference_bound_m;
    double stm_bound;
  };
  const Case cases[] = {
      {"leo",
       test::state_from_elements(test::kTestEpoch,
                                 test::Elements{6778e3, 0.001, 0.9, 0.3, 0.5, 0.2}),
       86400.0, ForceModelPreset::Leo, 4e-3, 2e-5, 5e-9},
      {"leo-eccentric",
       test::state_from_elements(test::kTestEpoch,
                                 test::Elements{7500e3, 0.08, 1.7, 0.3, 0.5, 0.2}),
       86400.0, ForceModelPreset::Leo, 3.0, 5e-5, 4e-7},
      {"meo",
       test::state_from_elements(test::kTestEpoch,
                                 test::Elements{26560e3, 0.01, 0.96, 0.3, 0.5, 0.2}),
       10 * 86400.0, ForceModelPreset::J2, 1e-2, 2e-4, 3e-8},
  };
  for (const Case& c : cases) {
    const auto model = make_force_model(c.preset);
    const Epoch end = test::after(c.seconds);
    IntegratorSettings tight;
    tight.method = IntegrationMethod::Dop853;
    tight.relative_tolerance = 1e-14;
    tight.absolute_tolerance = 1e-10;
    const StateWithStm reference = Propagator(model, tight).propagate_with_stm(c.start, end);
    IntegratorSettings pece;
    pece.multistep_linearized_correction = false;
    const IntegratorSettings linearized;
    const StateWithStm a = Propagator(model, pece).propagate_with_stm(c.start, end);
    const StateWithStm b = Propagator(model, linearized).propagate_with_stm(c.start, end);
    const CartesianState plain = Propagator(model, linearized).propagate_to(c.start, end);
    const double pece_error_m = (a.state.position_m - reference.state.position_m).norm();
    const double linearized_error_m = (b.state.position_m - reference.state.position_m).norm();
    std::printf("%s: PECE %.2e m, linearized %.2e m, between %.2e m; STM %.1e, %.1e\n", c.name,
                pece_error_m, linearized_error_m, (a.state.position_m - b.state.position_m).norm(),
                worst_column_error(a.stm, reference.stm), worst_column_error(b.stm, reference.stm));
    EXPECT_LT(linearized_error_m, c.error_bound_m) << c.name;
    EXPECT_LT(pece_error_m, c.error_bound_m) << c.name;
    EXPECT_LT((a.state.position_m - b.state.position_m).norm(), c.difference_bound_m) << c.name;
    EXPECT_LT(worst_column_error(b.stm, reference.stm), c.stm_bound) << c.name;
    // propagate_to linearizes the state as propagate_with_stm does: the same state bit for bit.
    EXPECT_EQ(plain.position_m, b.state.position_m) << c.name;
  }
}
}  // namespace
}  // namespace argus::astro
