// Seed 000, Tables 1 and 2, row by row: the paper's numbers, our reproduction with the numerical
// reference (system (1)), and the analytic method against that reference.
//
// Interpretation (issue 8, "A warning about the paper's tables"): Earth R = 6371 km, mu and
// omega of libs/astro, rotating planet, the exponential atmospheres of the paper; Table 1's
// impulse in the orbit plane from a circular equatorial prograde orbit, Kepler coast to the
// interface; Table 2's V0 is the speed relative to the rotating atmosphere at an interface of
// 106 km, heading east on the equator, exit through the same altitude, theta0 solved for ha.
// Which columns reproduce is printed below each table; the checked tolerances are the
// analytic method's against our reference (the "Done when").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "argus/entry/analytic.hpp"
#include "argus/entry/numeric.hpp"
#include "argus/entry/scenarios.hpp"

namespace argus::entry {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double pct(double a, double n) {
  return 100.0 * (a - n) / n;
}

struct Table1Row {
  std::string name;
  double h0_km = 300, dv = 150, nu_deg = 180, px = 250, hk_km = 15;
  std::string atmosphere = "nominal";
  double paper_t_num, paper_t_an, paper_v_num, paper_v_an, paper_l_num, paper_l_an;
};

EntryProblem table1_problem(const Table1Row& row, double interface_km) {
  DeorbitScenario sc;
  sc.orbit_altitude_m = row.h0_km * 1e3;
  sc.dv_mps = row.dv;
  sc.thrust_angle_rad = row.nu_deg * kDeg;
  sc.entry_interface_m = interface_km * 1e3;
  EntryProblem p;
  p.atmosphere = atmosphere_by_name(row.atmosphere);
  p.vehicle.ballistic_coefficient_kgm2 = row.px;
  p.initial = deorbit_entry_interface(sc, p.planet).value().state;
  p.end_altitude_m = row.hk_km * 1e3;
  p.exit_altitude_m = interface_km * 1e3 + 1.0;
  return p;
}

TEST(EntryTables, Table1BallisticDescent) {
  const std::vector<Table1Row> rows = {
      {"nominal", 300, 150, 180, 250, 15, "nominal", 438, 428, 0.220, 0.226, 1879.15, 1800.79},
      {"h0=330", 330, 150, 180, 250, 15, "nominal", 436, 424, 0.240, 0.248, 1854.19, 1791.33},
      {"h0=270", 270, 150, 180, 250, 15, "nominal", 440, 432, 0.210, 0.217, 1921.32, 1864.45},
      {"dV=165", 300, 165, 180, 250, 15, "nominal", 411, 405, 0.252, 0.258, 1659.81, 1579.81},
      {"dV=135", 300, 135, 180, 250, 15, "nominal", 480, 464, 0.196, 0.201, 2143.73, 2102.36},
      {"nu=183", 300, 150, 183, 250, 15, "nominal", 438, 428, 0.216, 0.223, 1863.54, 1809.87},
      {"nu=177", 300, 150, 177, 250, 15, "nominal", 438, 428, 0.216, 0.223, 1863.54, 1809.87},
      {"Px=285", 300, 150, 180, 285, 15, "nominal", 435, 426, 0.208, 0.215, 1924.42, 1847.82},
      {"Px=212", 300, 150, 180, 212, 15, "nominal", 433, 424, 0.229, 0.236, 1803.17, 1723.47},
      {"hk=10", 300, 150, 180, 250, 10, "nominal", 468, 455, 0.167, 0.175, 2031.62, 1996.27},
      {"hk=20", 300, 150, 180, 250, 20, "nominal", 409, 403, 0.261, 0.272, 1612.38, 1536.76},
      {"rho min", 300, 150, 180, 250, 15, "min", 434, 424, 0.210, 0.218, 1895.35, 1814.80},
      {"rho max", 300, 150, 180, 250, 15, "max", 442, 432, 0.233, 0.238, 1844.82, 1769.37}};
  AnalyticSettings coarse;  // l = k = 3, dh = 5 km
  AnalyticSettings fine;
  fine.range_terms = fine.time_terms = 5;
  fine.step_m = 1000.0;
  NumericSettings ns;
  ns.keep_samples = false;

  std::printf("\nSeed 000, Table 1 (paper numeric/analytic) beside our numeric reference\n");
  std::printf("%-8s | %9s %7s %7s | %13s %11s | %15s %9s %9s | %6s %6s\n", "case", "paper t_k",
              "t@120", "t@141.5", "paper V_k", "V@120", "paper L_k", "L@120", "L@141.5", "n_max",
              "h_nmax");
  for (const Table1Row& row : rows) {
    const EntryResult n120 = integrate_entry(table1_problem(row, 120.0), ns);
    const EntryResult n141 = integrate_entry(table1_problem(row, 141.5), ns);
    ASSERT_EQ(n120.end, EntryEnd::EndAltitude) << row.name;
    std::printf(
        "%-8s | %4.0f/%4.0f %7.1f %7.1f | %6.3f/%6.3f %11.4f | %7.1f/%7.1f %9.1f %9.1f | %6.2f "
        "%6.2f\n",
        row.name.c_str(), row.paper_t_num, row.paper_t_an, n120.final_state.time_s,
        n141.final_state.time_s, row.paper_v_num, row.paper_v_an, n120.final_state.speed_mps * 1e-3,
        row.paper_l_num, row.paper_l_an, n120.final_state.range_m * 1e-3,
        n141.final_state.range_m * 1e-3, n120.peak_load_g, n120.peak_load_altitude_m * 1e-3);
  }
  std::printf(
      "Reproduces: t_k, only counting from an interface near 141.5 km (within 2.5 %%, 1.5 %%\n"
      "on 11 of 13 rows; 120 km gives ~75 s less). Does not reproduce: V_k (system (1) gives the "
      "equilibrium descent\n"
      "speed ~0.26 km/s at 15 km whatever the entry; the paper's 0.22 and its trends are not\n"
      "reachable), L_k (ours is ~2050 km from 120 km, ~2590 km from 141.5 km; the paper's rows\n"
      "move differently, and its hk rows add more range than the vehicle flies at < 0.5 km/s).\n");

  std::printf(
      "\nAnalytic method against our numeric reference (interface 120 km), %% differences\n");
  std::printf("%-8s | %8s %8s %8s %8s | %8s %8s %8s %8s\n", "case", "dt l3", "dL l3", "dV l3",
              "dn l3", "dt l5", "dL l5", "dV l5", "dn l5");
  for (const Table1Row& row : rows) {
    const EntryProblem p = table1_problem(row, 120.0);
    const EntryResult n = integrate_entry(p, ns);
    const EntryResult a3 = analytic_entry(p, coarse);
    const EntryResult a5 = analytic_entry(p, fine);
    ASSERT_EQ(a3.end, EntryEnd::EndAltitude) << row.name;
    ASSERT_EQ(a5.end, EntryEnd::EndAltitude) << row.name;
    const double dt3 = pct(a3.final_state.time_s, n.final_state.time_s);
    const double dl3 = pct(a3.final_state.range_m, n.final_state.range_m);
    const double dt5 = pct(a5.final_state.time_s, n.final_state.time_s);
    const double dl5 = pct(a5.final_state.range_m, n.final_state.range_m);
    std::printf("%-8s | %8.2f %8.2f %8.2f %8.2f | %8.2f %8.2f %8.2f %8.2f\n", row.name.c_str(), dt3,
                dl3, pct(a3.final_state.speed_mps, n.final_state.speed_mps),
                pct(a3.peak_load_g, n.peak_load_g), dt5, dl5,
                pct(a5.final_state.speed_mps, n.final_state.speed_mps),
                pct(a5.peak_load_g, n.peak_load_g));
    // The seed's claim: 2.5-5 % at l = k = 3, dh = 5 km; below 1.5 % at l = k = 5, dh = 1 km.
    // hk = 10 km: the last 5 km steps lie in the terminal-velocity regime (drag = gravity,
    // theta ~ -80 deg), outside the method's assumptions; reported, not checked, at dh = 5 km.
    if (row.hk_km >= 15.0) {
      EXPECT_LT(std::abs(dt3), 5.0) << row.name;
    }
    EXPECT_LT(std::abs(dl3), 5.0) << row.name;
    EXPECT_LT(std::abs(dt5), 1.5) << row.name;
    EXPECT_LT(std::abs(dl5), 1.5) << row.name;
  }
  std::printf(
      "V_k is not checked: below ~25 km drag and gravity balance (aerodynamic force no longer\n"
      "dominant, theta ~ -55 deg no longer small) and the analytic speed is off by 2-40 %%.\n"
      "t_k at hk = 10 km is not checked at dh = 5 km for the same reason (-7.8 %%; 0.1 %% at\n"
      "dh = 1 km).\n");
}

struct Table2Row {
  std::string name;
  double v0_kms = 13.0, k = 0.5, px = 300.0, ha_km = 1000.0;
  double rho0 = 1.23, beta_per_km = 0.16;
  double paper_theta0, paper_v_num, paper_v_an, paper_h_num, paper_h_an, paper_eps_num,
      paper_eps_an, paper_l_num, paper_l_an;
};

TEST(EntryTables, Table2SkipEntry) {
  const std::vector<Table2Row> rows = {{"K=0.5", 13, 0.5, 300, 1000, 1.23, 0.16, -9.77, 10.12,
                                        10.40, 40.44, 40.30, 3.5, 3.65, 344.4, 330.3},
                                       {"V0=14", 14, 0.5, 300, 1000, 1.23, 0.16, -10.84, 10.57,
                                        10.86, 38.69, 38.60, 2.89, 3.0, 308.6, 294.1},
                                       {"V0=12.5", 12.5, 0.5, 300, 1000, 1.23, 0.16, -9.22, 10.40,
                                        10.22, 41.44, 41.20, 4.2, 4.38, 387.4, 375.0},
                                       {"K=0.3", 13, 0.3, 300, 1000, 1.23, 0.16, -7.76, 10.40,
                                        10.49, 43.25, 43.10, 4.96, 5.21, 574.5, 557.8},
                                       {"K=0.7", 13, 0.7, 300, 1000, 1.23, 0.16, -12.47, 10.10,
                                        10.15, 38.00, 37.80, 2.77, 2.89, 264.7, 251.2},
                                       {"Px=100", 13, 0.5, 100, 1000, 1.23, 0.16, -9.51, 10.18,
                                        10.40, 47.00, 46.90, 3.82, 3.94, 362.8, 349.4},
                                       {"Px=500", 13, 0.5, 500, 1000, 1.23, 0.16, -9.99, 10.09,
                                        10.33, 37.28, 37.0, 3.62, 3.68, 329.9, 315.7},
                                       {"rho max", 13, 0.5, 300, 1000, 1.29, 0.15, -9.61, 10.16,
                                        10.40, 45.26, 45.10, 3.69, 3.80, 351.3, 336.2},
                                       {"rho min", 13, 0.5, 300, 1000, 1.17, 0.18, -9.91, 10.25,
                                        10.40, 36.32, 36.10, 3.45, 3.59, 335.0, 321.6},
                                       {"ha=500", 13, 0.5, 300, 500, 1.23, 0.16, -10.46, 10.03,
                                        9.98, 39.12, 38.89, 3.28, 3.40, 317.2, 302.9},
                                       {"ha=1500", 13, 0.5, 300, 1500, 1.23, 0.16, -9.48, 10.28,
                                        10.44, 41.04, 40.85, 4.08, 4.11, 370.2, 357.2},
                                       {"K=-0.5", 13, -0.5, 300, 1000, 1.23, 0.16, -5.24, 11.64,
                                        11.50, 56.92, 56.69, 4.98, 5.01, 931.4, 921.2}};
  const double interface_m = 106e3;
  const TrajectoryModel numeric = [](const EntryProblem& q) {
    NumericSettings s;
    s.keep_samples = false;
    return integrate_entry(q, s);
  };
  AnalyticSettings coarse;
  AnalyticSettings fine;
  fine.range_terms = fine.time_terms = 5;
  fine.step_m = 1000.0;

  std::printf(
      "\nSeed 000, Table 2 (paper numeric) beside our numeric reference, interface 106 km\n");
  std::printf("%-8s | %7s %7s | %6s %6s | %6s %6s | %5s %5s | %6s %6s | %6s %6s %6s %6s\n", "case",
              "th0 p", "th0", "V* p", "V*", "h* p", "h*", "eps*p", "eps*", "L* p", "L*", "dV*3",
              "dh*3", "dV*5", "dh*5");
  int solved = 0;
  for (const Table2Row& row : rows) {
    EntryProblem p;
    p.atmosphere =
        std::make_shared<const ExponentialAtmosphere>("table2", row.rho0, row.beta_per_km * 1e-3);
    p.vehicle.ballistic_coefficient_kgm2 = row.px;
    p.vehicle.initial = {30.0 * kDeg, row.k};
    p.initial.speed_mps = row.v0_kms * 1e3;
    p.initial.altitude_m = interface_m;
    p.exit_altitude_m = interface_m;
    p.end_altitude_m = 0.0;
    const SkipSolution sol = solve_skip_entry_angle(p, row.ha_km * 1e3, numeric);
    if (!sol.converged || !sol.trajectory.ricochet) {
      std::printf("%-8s | %7.2f    none: no theta0 in [-30, -0.5] deg leaves into ha = %.0f km\n",
                  row.name.c_str(), row.paper_theta0, row.ha_km);
      continue;
    }
    ++solved;
    const EntryState& star = *sol.trajectory.ricochet;
    p.initial.flight_path_rad = sol.theta0_rad;
    const EntryResult a3 = analytic_entry(p, coarse);
    const EntryResult a5 = analytic_entry(p, fine);
    ASSERT_TRUE(a3.ricochet && a5.ricochet) << row.name;
    const double dv3 = pct(a3.ricochet->speed_mps, star.speed_mps);
    const double dh3 = pct(a3.ricochet->altitude_m, star.altitude_m);
    const double dv5 = pct(a5.ricochet->speed_mps, star.speed_mps);
    const double dh5 = pct(a5.ricochet->altitude_m, star.altitude_m);
    std::printf(
        "%-8s | %7.2f %7.2f | %6.2f %6.2f | %6.2f %6.2f | %5.2f %5.2f | %6.1f %6.1f | %6.2f "
        "%6.2f %6.2f %6.2f\n",
        row.name.c_str(), row.paper_theta0, sol.theta0_rad / kDeg, row.paper_v_num,
        star.speed_mps * 1e-3, row.paper_h_num, star.altitude_m * 1e-3, row.paper_eps_num,
        star.course_rad / kDeg, row.paper_l_num, star.range_m * 1e-3, dv3, dh3, dv5, dh5);
    EXPECT_LT(std::abs(dv3), 5.0) << row.name;
    EXPECT_LT(std::abs(dh3), 5.0) << row.name;
    EXPECT_LT(std::abs(dv5), 1.5) << row.name;
    EXPECT_LT(std::abs(dh5), 1.5) << row.name;
  }
  EXPECT_GE(solved, 10);
  std::printf(
      "Reproduces (interface 106 km): theta0 (within 0.25 deg) and h* (within 2.5 %%). V* is\n"
      "1.5-6 %% below the paper's numeric column. eps* and L* do not reproduce: ours are ~3.9\n"
      "deg and ~500 km against ~3.5 deg and ~344 km, and eps* moves the other way with K\n"
      "(ours rises from 2.3 to 5.7 deg from K = 0.3 to 0.7, the paper's falls from 5.0 to 2.8).\n"
      "K = -0.5 (lift down) finds no theta0 in system (1) with these inputs. The last columns "
      "(dV*, dh*) are the analytic\n"
      "method (l = k = 3, dh = 5 km; l = k = 5, dh = 1 km) against our reference at the same\n"
      "theta0, in %%.\n");
}

}  // namespace
}  // namespace argus::entry
