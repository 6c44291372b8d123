// Entry atmospheres: published US Standard Atmosphere 1976 values, the seed's models, astro's.
#include "argus/entry/atmosphere.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "argus/astro/forces/drag.hpp"

namespace argus::entry {
namespace {

// U.S. Standard Atmosphere, 1976 (NOAA/NASA/USAF), Table 1: density [kg/m^3] at geometric
// altitude [km]. Below 86 km our values are computed from the defining layers, so these check
// the hydrostatic integration, not a lookup.
TEST(Us76, MatchesPublishedDensitiesBelow86Km) {
  const auto atm = us76_atmosphere();
  const struct {
    double km;
    double rho;
  } table[] = {{0.0, 1.2250},     {1.0, 1.1117},     {5.0, 0.73643},    {10.0, 0.41351},
               {20.0, 0.088910},  {30.0, 0.018410},  {40.0, 0.0039957}, {50.0, 0.0010269},
               {60.0, 3.0968e-4}, {70.0, 8.2829e-5}, {80.0, 1.8458e-5}};
  for (const auto& row : table) {
    EXPECT_NEAR(atm->density_kgm3(row.km * 1e3) / row.rho, 1.0, 5e-4) << row.km << " km";
  }
}

TEST(Us76, ContinuousAt86KmAndFollowsTheUpperTable) {
  const auto atm = us76_atmosphere();
  // The hydrostatic layers end at 86 km where the published table takes over (6.958e-6).
  EXPECT_NEAR(atm->density_kgm3(85999.0) / 6.958e-6, 1.0, 2e-3);
  EXPECT_NEAR(atm->density_kgm3(100e3), 5.604e-7, 1e-12);
  EXPECT_NEAR(atm->density_kgm3(500e3), 5.215e-13, 1e-18);
  // Between table rows: log-linear, so the value lies between its neighbours.
  const double rho_105 = atm->density_kgm3(105e3);
  EXPECT_LT(rho_105, 5.604e-7);
  EXPECT_GT(rho_105, 9.708e-8);
  // Monotonic decrease everywhere 0-1000 km.
  double previous = atm->density_kgm3(0.0);
  for (double h = 1e3; h <= 1000e3; h += 1e3) {
    const double rho = atm->density_kgm3(h);
    ASSERT_LT(rho, previous) << h;
    previous = rho;
  }
}

TEST(SeedAtmospheres, ExponentialModelsOfTheTables) {
  EXPECT_DOUBLE_EQ(seed_nominal_atmosphere()->density_kgm3(0.0), 1.23);
  EXPECT_NEAR(seed_nominal_atmosphere()->density_kgm3(10e3), 1.23 * std::exp(-1.65), 1e-15);
  EXPECT_NEAR(seed_min_atmosphere()->density_kgm3(20e3), 1.17 * std::exp(-3.6), 1e-15);
  EXPECT_NEAR(seed_max_atmosphere()->density_kgm3(20e3), 1.29 * std::exp(-3.0), 1e-15);
  EXPECT_DOUBLE_EQ(seed_nominal_atmosphere()->log_density_slope_per_m(50e3), -0.165e-3);
  EXPECT_DOUBLE_EQ(seed_atmosphere_with_beta(0.16)->beta_per_m(), 0.16e-3);
}

TEST(AstroAtmosphere, IsAstrosDragTable) {
  const auto atm = astro_exponential_atmosphere();
  for (double h : {0.0, 45e3, 110e3, 300e3}) {
    EXPECT_EQ(atm->density_kgm3(h), astro::exponential_atmosphere_density_kgm3(h));
  }
}

TEST(Atmospheres, NumericLogSlopeMatchesTheExactOne) {
  const ExponentialAtmosphere exact("x", 1.2, 1.4e-4);
  struct Plain final : EntryAtmosphere {
    std::string_view name() const override { return "plain"; }
    double density_kgm3(double h) const override { return 1.2 * std::exp(-1.4e-4 * h); }
  } plain;
  EXPECT_NEAR(plain.log_density_slope_per_m(30e3), exact.log_density_slope_per_m(30e3), 1e-12);
}

TEST(Atmospheres, ByName) {
  for (const char* name : {"nominal", "min", "max", "us76", "astro"}) {
    ASSERT_NE(atmosphere_by_name(name), nullptr) << name;
  }
  EXPECT_EQ(atmosphere_by_name("msis"), nullptr);
}

}  // namespace
}  // namespace argus::entry
