// The numerical reference against an independent Cartesian integration and exact limits; the
// analytic method against both; the scenarios.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "argus/entry/analytic.hpp"
#include "argus/entry/numeric.hpp"
#include "argus/entry/scenarios.hpp"

namespace argus::entry {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

EntryProblem table1_nominal(double entry_interface_m = 120e3) {
  DeorbitScenario sc;
  sc.entry_interface_m = entry_interface_m;
  EntryProblem p;
  p.atmosphere = seed_nominal_atmosphere();
  p.vehicle.ballistic_coefficient_kgm2 = 250.0;
  p.initial = deorbit_entry_interface(sc, p.planet).value().state;
  p.end_altitude_m = 15e3;
  p.exit_altitude_m = entry_interface_m + 1.0;
  return p;
}

// A planet so large it is flat, without gravity or rotation: the exact limits' setting.
Planet flat_planet() {
  Planet pl;
  pl.radius_m = 1e15;
  pl.mu_m3s2 = 0.0;
  pl.rotation_radps = 0.0;
  return pl;
}

void expect_states_agree(const EntryState& a, const EntryState& b, double tol) {
  EXPECT_NEAR(a.time_s, b.time_s, tol * std::abs(b.time_s));
  EXPECT_NEAR(a.speed_mps, b.speed_mps, tol * b.speed_mps);
  EXPECT_NEAR(a.flight_path_rad, b.flight_path_rad, tol * 10.0);
  EXPECT_NEAR(a.course_rad, b.course_rad, tol * 10.0);
  EXPECT_NEAR(a.altitude_m, b.altitude_m, 1e-3);
  EXPECT_NEAR(a.range_m, b.range_m, tol * std::max(1e4, std::abs(b.range_m)));
  EXPECT_NEAR(a.cross_range_m, b.cross_range_m, tol * std::max(1e4, std::abs(b.range_m)));
}

TEST(NumericReference, AgreesWithInertialCartesianBallistic) {
  EntryProblem p = table1_nominal();
  const EntryResult spherical = integrate_entry(p);
  const EntryResult cartesian = integrate_entry_cartesian(p);
  ASSERT_EQ(spherical.end, EntryEnd::EndAltitude);
  ASSERT_EQ(cartesian.end, EntryEnd::EndAltitude);
  expect_states_agree(spherical.final_state, cartesian.final_state, 1e-6);
}

TEST(NumericReference, AgreesWithInertialCartesianInclinedLiftingWithSwitches) {
  // An inclined lifting entry with a bang-bang schedule: bank 30 deg, rolled to -60 deg below
  // 60 km, and full lift up (bank 0) from the ricochet point.
  EntryProblem p;
  p.atmosphere = seed_atmosphere_with_beta(0.16);
  p.vehicle.ballistic_coefficient_kgm2 = 300.0;
  p.vehicle.initial = {30.0 * kDeg, 0.5};
  p.vehicle.switches = {{SwitchTrigger::DescendingThrough, 60e3, {-60.0 * kDeg, 0.5}},
                        {SwitchTrigger::Ricochet, 0.0, {0.0, 0.3}}};
  p.initial = {0.0, 11000.0, -8.0 * kDeg, 40.0 * kDeg, 120e3, 0.0, 6371e3 * 20.0 * kDeg};
  p.end_altitude_m = 5e3;
  p.exit_altitude_m = 120e3;
  const EntryResult spherical = integrate_entry(p);
  const EntryResult cartesian = integrate_entry_cartesian(p);
  ASSERT_NE(spherical.end, EntryEnd::Failed);
  ASSERT_EQ(spherical.end, cartesian.end);
  ASSERT_TRUE(spherical.ricochet && cartesian.ricochet);
  expect_states_agree(*spherical.ricochet, *cartesian.ricochet, 1e-6);
  expect_states_agree(spherical.final_state, cartesian.final_state, 1e-6);
}

TEST(NumericReference, AllenEggersVelocityLawAndPeakDeceleration) {
  EntryProblem p;
  p.planet = flat_planet();
  p.atmosphere = seed_nominal_atmosphere();
  p.vehicle.ballistic_coefficient_kgm2 = 250.0;
  const double gamma = -30.0 * kDeg;
  const double ve = 7000.0;
  p.initial = {0.0, ve, gamma, 0.0, 120e3, 0.0, 0.0};
  p.end_altitude_m = 15e3;
  const EntryResult r = integrate_entry(p);
  ASSERT_EQ(r.end, EntryEnd::EndAltitude);
  const double beta = 0.165e-3;
  const double rho_e = p.atmosphere->density_kgm3(120e3);
  const double rho_k = p.atmosphere->density_kgm3(15e3);
  EXPECT_NEAR(r.final_state.speed_mps,
              allen_eggers_speed_mps(ve, gamma, rho_k - rho_e, 250.0, beta),
              1e-8 * r.final_state.speed_mps);
  EXPECT_NEAR(r.final_state.flight_path_rad, gamma, 1e-9);
  const double peak = allen_eggers_peak_deceleration_mps2(ve, gamma, beta);
  EXPECT_NEAR(r.peak_load_g * p.planet.g0_mps2, peak, 1e-6 * peak);
  const double rho_peak = allen_eggers_peak_density_kgm3(gamma, 250.0, beta);
  const double h_peak = -std::log(rho_peak / 1.23) / beta;
  EXPECT_NEAR(r.peak_load_altitude_m, h_peak, 1.0);

  // The analytic method in the same limit (A1 -> 0: theta constant).
  const EntryResult a = analytic_entry(p);
  ASSERT_EQ(a.end, EntryEnd::EndAltitude);
  EXPECT_NEAR(a.final_state.speed_mps / r.final_state.speed_mps, 1.0, 1e-4);
  EXPECT_NEAR(a.peak_load_g / r.peak_load_g, 1.0, 1e-3);
  EXPECT_NEAR(a.peak_load_altitude_m, h_peak, 50.0);
}

TEST(NumericReference, GravityFreeLiftingSpeedLaw) {
  // Gravity-free, flat, non-rotating, bank 0: dV/V = -dtheta/K, V = V0 exp(-dtheta/K).
  EntryProblem p;
  p.planet = flat_planet();
  p.atmosphere = seed_nominal_atmosphere();
  p.vehicle.ballistic_coefficient_kgm2 = 300.0;
  p.vehicle.initial = {0.0, 0.4};
  p.initial = {0.0, 9000.0, -6.0 * kDeg, 0.0, 120e3, 0.0, 0.0};
  p.end_altitude_m = 0.0;
  p.exit_altitude_m = 120e3;
  const EntryResult r = integrate_entry(p);
  ASSERT_EQ(r.end, EntryEnd::AtmosphereExit);
  ASSERT_TRUE(r.ricochet);
  const auto law = [&](double theta) { return 9000.0 * std::exp(-(theta + 6.0 * kDeg) / 0.4); };
  EXPECT_NEAR(r.final_state.speed_mps, law(r.final_state.flight_path_rad), 1e-7 * 9000.0);
  EXPECT_NEAR(r.ricochet->speed_mps, law(0.0), 1e-7 * 9000.0);
  const EntryResult a = analytic_entry(p);
  ASSERT_EQ(a.end, EntryEnd::AtmosphereExit);
  ASSERT_TRUE(a.ricochet);
  EXPECT_NEAR(a.ricochet->speed_mps / r.ricochet->speed_mps, 1.0, 1e-4);
  EXPECT_NEAR(a.ricochet->altitude_m, r.ricochet->altitude_m, 100.0);
  EXPECT_NEAR(a.final_state.speed_mps / r.final_state.speed_mps, 1.0, 1e-3);
}

TEST(AnalyticIntegrals, RationalIntegralMatchesQuadrature) {
  const std::vector<double> p = {0.7, -1.3, 2.1, 0.4, -0.9, 0.25, 1.1};
  for (double a2 : {0.09, 2.5e-3, -2.5e-3, -0.04, 1e-14}) {
    for (double sign : {-1.0, 1.0}) {
      double theta0 = sign * 0.25;
      double theta1 = sign * 0.4;
      if (a2 < 0.0 && a2 > -0.05) {  // keep theta^2 + a2 of one sign in [theta0, theta1]
        theta0 = sign * 0.3;
      }
      for (std::size_t degree = 0; degree < p.size(); ++degree) {
        const std::vector<double> poly(p.begin(), p.begin() + degree + 1);
        // Composite Simpson with 20000 intervals.
        const int n = 20000;
        double sum = 0.0;
        for (int i = 0; i <= n; ++i) {
          const double th = theta0 + (theta1 - theta0) * i / n;
          double value = 0.0;
          for (std::size_t k = poly.size(); k-- > 0;) value = value * th + poly[k];
          value /= th * th + a2;
          sum += value * (i == 0 || i == n ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0));
        }
        const double quadrature = sum * (theta1 - theta0) / (3.0 * n);
        EXPECT_NEAR(detail::rational_integral(poly, a2, theta0, theta1), quadrature,
                    1e-9 * std::max(1.0, std::abs(quadrature)))
            << "a2 " << a2 << " degree " << degree << " sign " << sign;
      }
    }
  }
}

double relative(double a, double n) {
  return std::abs(a - n) / std::abs(n);
}

TEST(AnalyticMethod, WithinTheSeedsClaimOnTable1NominalAndConverges) {
  const EntryProblem p = table1_nominal();
  NumericSettings ns;
  ns.keep_samples = false;
  const EntryResult n = integrate_entry(p, ns);
  AnalyticSettings coarse;  // l = k = 3, dh = 5 km
  AnalyticSettings fine;
  fine.range_terms = fine.time_terms = 5;
  fine.step_m = 1000.0;
  const EntryResult a3 = analytic_entry(p, coarse);
  const EntryResult a5 = analytic_entry(p, fine);
  ASSERT_EQ(a3.end, EntryEnd::EndAltitude);
  ASSERT_EQ(a5.end, EntryEnd::EndAltitude);
  EXPECT_LT(relative(a3.final_state.time_s, n.final_state.time_s), 0.05);
  EXPECT_LT(relative(a3.final_state.range_m, n.final_state.range_m), 0.05);
  EXPECT_LT(relative(a5.final_state.time_s, n.final_state.time_s), 0.015);
  EXPECT_LT(relative(a5.final_state.range_m, n.final_state.range_m), 0.015);
  EXPECT_LT(relative(a5.peak_load_g, n.peak_load_g), 0.015);
  EXPECT_LT(relative(a5.final_state.time_s, n.final_state.time_s),
            relative(a3.final_state.time_s, n.final_state.time_s));
  // Still finer: the error keeps shrinking.
  AnalyticSettings finest = fine;
  finest.range_terms = finest.time_terms = 8;
  finest.step_m = 250.0;
  const EntryResult a8 = analytic_entry(p, finest);
  EXPECT_LT(relative(a8.final_state.range_m, n.final_state.range_m), 2e-3);
}

TEST(AnalyticMethod, LiteralSeedEquationsRunAndStayClose) {
  const EntryProblem p = table1_nominal();
  AnalyticSettings literal;
  literal.refined_step_constants = false;
  const EntryResult n = integrate_entry(p);
  const EntryResult a = analytic_entry(p, literal);
  ASSERT_EQ(a.end, EntryEnd::EndAltitude);
  EXPECT_LT(relative(a.final_state.range_m, n.final_state.range_m), 0.08);
  EXPECT_LT(relative(a.final_state.time_s, n.final_state.time_s), 0.08);
}

TEST(Deorbit, InterfaceStateConservesEnergyAndMomentum) {
  Planet pl;
  pl.rotation_radps = 0.0;  // the interface state is then inertial
  DeorbitScenario sc;
  const auto ei = deorbit_entry_interface(sc, pl);
  ASSERT_TRUE(ei);
  const double r0 = pl.radius_m + 300e3;
  const double v0 = std::sqrt(pl.mu_m3s2 / r0) - 150.0;
  const double r1 = pl.radius_m + 120e3;
  const double energy0 = 0.5 * v0 * v0 - pl.mu_m3s2 / r0;
  const double v1 = ei->state.speed_mps;
  EXPECT_NEAR(0.5 * v1 * v1 - pl.mu_m3s2 / r1, energy0, 1e-6 * std::abs(energy0));
  EXPECT_NEAR(r1 * v1 * std::cos(ei->state.flight_path_rad), r0 * v0, 1e-9 * r0 * v0);
  EXPECT_LT(ei->state.flight_path_rad, 0.0);
  // Half an orbit minus the part below 120 km: 40-50 min.
  EXPECT_GT(ei->coast_s, 900.0);
  EXPECT_LT(ei->coast_s, 2900.0);
  sc.dv_mps = 20.0;  // perigee ~ 230 km: no entry
  EXPECT_FALSE(deorbit_entry_interface(sc, pl));
}

TEST(SkipEntry, SolvedEntryAngleGivesTheTargetApogee) {
  EntryProblem p;
  p.atmosphere = seed_atmosphere_with_beta(0.16);
  p.vehicle.ballistic_coefficient_kgm2 = 300.0;
  p.vehicle.initial = {30.0 * kDeg, 0.5};
  p.initial.speed_mps = 13000.0;
  p.initial.altitude_m = 106e3;
  p.exit_altitude_m = 106e3;
  p.end_altitude_m = 0.0;
  const SkipSolution n = solve_skip_entry_angle(p, 1000e3, [](const EntryProblem& q) {
    NumericSettings s;
    s.keep_samples = false;
    return integrate_entry(q, s);
  });
  ASSERT_TRUE(n.converged);
  EXPECT_NEAR(n.apogee_m, 1000e3, 100.0);
  ASSERT_TRUE(n.trajectory.ricochet);
  // Seed 000, Table 2, first row: theta0 = -9.77 deg (reproduced with a 106 km interface).
  EXPECT_NEAR(n.theta0_rad / kDeg, -9.77, 0.1);
  const SkipSolution a =
      solve_skip_entry_angle(p, 1000e3, [](const EntryProblem& q) { return analytic_entry(q); });
  ASSERT_TRUE(a.converged);
  EXPECT_NEAR(a.theta0_rad / n.theta0_rad, 1.0, 0.01);
  EXPECT_NEAR(a.trajectory.ricochet->speed_mps / n.trajectory.ricochet->speed_mps, 1.0, 0.025);
  EXPECT_NEAR(a.trajectory.ricochet->altitude_m / n.trajectory.ricochet->altitude_m, 1.0, 0.01);
}

}  // namespace
}  // namespace argus::entry
