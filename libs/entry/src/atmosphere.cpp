// Entry atmospheres: the seed's exponentials, US Standard Atmosphere 1976, libs/astro's table.
#include "argus/entry/atmosphere.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "argus/astro/forces/drag.hpp"

namespace argus::entry {

double EntryAtmosphere::log_density_slope_per_m(double altitude_m) const {
  constexpr double kHalfStep_m = 10.0;
  const double above = density_kgm3(altitude_m + kHalfStep_m);
  const double below = density_kgm3(altitude_m - kHalfStep_m);
  return std::log(above / below) / (2.0 * kHalfStep_m);
}

ExponentialAtmosphere::ExponentialAtmosphere(std::string name, double sea_level_density_kgm3,
                                             double beta_per_m)
    : name_(std::move(name)), rho0_kgm3_(sea_level_density_kgm3), beta_per_m_(beta_per_m) {
  if (!(sea_level_density_kgm3 > 0.0) || !(beta_per_m > 0.0)) {
    throw std::invalid_argument("ExponentialAtmosphere: rho0 and beta must be > 0");
  }
}

double ExponentialAtmosphere::density_kgm3(double altitude_m) const {
  return rho0_kgm3_ * std::exp(-beta_per_m_ * altitude_m);
}

std::shared_ptr<const ExponentialAtmosphere> seed_nominal_atmosphere() {
  static const auto model =
      std::make_shared<const ExponentialAtmosphere>("nominal", 1.23, 0.165e-3);
  return model;
}
std::shared_ptr<const ExponentialAtmosphere> seed_min_atmosphere() {
  static const auto model = std::make_shared<const ExponentialAtmosphere>("min", 1.17, 0.18e-3);
  return model;
}
std::shared_ptr<const ExponentialAtmosphere> seed_max_atmosphere() {
  static const auto model = std::make_shared<const ExponentialAtmosphere>("max", 1.29, 0.15e-3);
  return model;
}
std::shared_ptr<const ExponentialAtmosphere> seed_atmosphere_with_beta(double beta_per_km) {
  return std::make_shared<const ExponentialAtmosphere>("exponential", 1.23, beta_per_km * 1e-3);
}

namespace {

// US Standard Atmosphere 1976, Table 4: base geopotential altitude [km'] and lapse rate
// [K/km'] of the seven layers below 84.852 km' (86 km geometric).
struct Us76Layer {
  double base_km;
  double lapse_k_per_km;
};
constexpr std::array<Us76Layer, 7> kUs76Layers = {
    {{0.0, -6.5}, {11.0, 0.0}, {20.0, 1.0}, {32.0, 2.8}, {47.0, 0.0}, {51.0, -2.8}, {71.0, -2.0}}};
constexpr double kUs76EarthRadius_km = 6356.766;  // r0, for geopotential altitude
constexpr double kUs76SeaLevelTemperature_k = 288.15;
constexpr double kUs76SeaLevelPressure_pa = 101325.0;
constexpr double kUs76G0 = 9.80665;
constexpr double kUs76GasConstant = 8.31432;   // R* [J/(mol K)]
constexpr double kUs76MolarMass = 28.9644e-3;  // M0 [kg/mol]
// g0 M0 / R* [K/km']: the hydrostatic constant of the lower atmosphere.
constexpr double kUs76Gmr_k_per_km = kUs76G0 * kUs76MolarMass / kUs76GasConstant * 1e3;

// The published densities above 86 km (US Standard Atmosphere 1976, Table 1, geometric
// altitude [km], density [kg/m^3]).
struct Us76Density {
  double altitude_km;
  double density_kgm3;
};
constexpr std::array<Us76Density, 23> kUs76Upper = {
    {{86.0, 6.958e-6},   {90.0, 3.416e-6},   {95.0, 1.393e-6},   {100.0, 5.604e-7},
     {110.0, 9.708e-8},  {120.0, 2.222e-8},  {130.0, 8.152e-9},  {140.0, 3.831e-9},
     {150.0, 2.076e-9},  {160.0, 1.233e-9},  {180.0, 5.194e-10}, {200.0, 2.541e-10},
     {250.0, 6.073e-11}, {300.0, 1.916e-11}, {350.0, 7.014e-12}, {400.0, 2.803e-12},
     {450.0, 1.184e-12}, {500.0, 5.215e-13}, {600.0, 1.137e-13}, {700.0, 3.070e-14},
     {800.0, 1.136e-14}, {900.0, 5.759e-15}, {1000.0, 3.561e-15}}};

double us76_lower_density_kgm3(double altitude_m) {
  const double z_km = altitude_m * 1e-3;
  const double h_km = kUs76EarthRadius_km * z_km / (kUs76EarthRadius_km + z_km);
  double base_t = kUs76SeaLevelTemperature_k;
  double base_p = kUs76SeaLevelPressure_pa;
  double t = base_t;
  double p = base_p;
  for (std::size_t i = 0; i < kUs76Layers.size(); ++i) {
    const Us76Layer& layer = kUs76Layers[i];
    const double top_km = i + 1 < kUs76Layers.size() ? kUs76Layers[i + 1].base_km : 1e9;
    const double dh_km = std::min(h_km, top_km) - layer.base_km;
    const bool last = h_km <= top_km || i + 1 == kUs76Layers.size();
    const double l = layer.lapse_k_per_km;
    if (l == 0.0) {
      t = base_t;
      p = base_p * std::exp(-kUs76Gmr_k_per_km * dh_km / base_t);
    } else {
      t = base_t + l * dh_km;
      p = base_p * std::pow(base_t / t, kUs76Gmr_k_per_km / l);
    }
    if (last) break;
    base_t = t;
    base_p = p;
  }
  // rho = P M0 / (R* T_M), with T_M the molecular-scale temperature (Table 4's definition).
  return p * kUs76MolarMass / (kUs76GasConstant * t);
}

class Us76Atmosphere final : public EntryAtmosphere {
 public:
  std::string_view name() const override { return "us76"; }
  double density_kgm3(double altitude_m) const override {
    const double z_km = altitude_m * 1e-3;
    if (z_km <= kUs76Upper.front().altitude_km) return us76_lower_density_kgm3(altitude_m);
    std::size_t i = 1;
    while (i + 1 < kUs76Upper.size() && z_km > kUs76Upper[i].altitude_km) ++i;
    const Us76Density& a = kUs76Upper[i - 1];
    const Us76Density& b = kUs76Upper[i];
    const double f = (z_km - a.altitude_km) / (b.altitude_km - a.altitude_km);
    return a.density_kgm3 * std::pow(b.density_kgm3 / a.density_kgm3, f);
  }
};

class AstroExponentialAtmosphere final : public EntryAtmosphere {
 public:
  std::string_view name() const override { return "astro"; }
  double density_kgm3(double altitude_m) const override {
    return astro::exponential_atmosphere_density_kgm3(altitude_m);
  }
};

}  // namespace

std::shared_ptr<const EntryAtmosphere> us76_atmosphere() {
  static const auto model = std::make_shared<const Us76Atmosphere>();
  return model;
}

std::shared_ptr<const EntryAtmosphere> astro_exponential_atmosphere() {
  static const auto model = std::make_shared<const AstroExponentialAtmosphere>();
  return model;
}

std::shared_ptr<const EntryAtmosphere> atmosphere_by_name(std::string_view name) {
  if (name == "nominal") return seed_nominal_atmosphere();
  if (name == "min") return seed_min_atmosphere();
  if (name == "max") return seed_max_atmosphere();
  if (name == "us76") return us76_atmosphere();
  if (name == "astro") return astro_exponential_atmosphere();
  return nullptr;
}

}  // namespace argus::entry
