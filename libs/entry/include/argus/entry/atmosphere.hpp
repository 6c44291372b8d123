#pragma once
// Atmospheres for entry: density as a function of altitude above a spherical planet.
//
// When to use which: the seed's exponential models (seed 000, notes to Table 1 and Table 2) are
// what the paper's tables were computed with and the only ones for which the analytic method is
// exact in its density law; the US Standard Atmosphere 1976 is the realistic profile below
// 86 km and the default for reentry predictions of real objects; `astro_exponential` is the
// layered table libs/astro's drag uses (Vallado), for predictions consistent with the orbit
// determination that preceded the entry. The analytic method accepts any of them: on each
// altitude step it takes the local exponential through the step's end densities.
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace argus::entry {

class EntryAtmosphere {
 public:
  virtual ~EntryAtmosphere() = default;
  virtual std::string_view name() const = 0;
  // Density [kg/m^3] at `altitude_m` above the reference sphere.
  virtual double density_kgm3(double altitude_m) const = 0;
  // d ln(rho)/dh [1/m] (= -beta of the local exponential). The default differentiates
  // density_kgm3 centrally over +-10 m; exponential models override it exactly.
  virtual double log_density_slope_per_m(double altitude_m) const;
};

// rho = rho0 exp(-beta h), h from sea level (seed 000, "Используемые допущения").
class ExponentialAtmosphere final : public EntryAtmosphere {
 public:
  ExponentialAtmosphere(std::string name, double sea_level_density_kgm3, double beta_per_m);
  std::string_view name() const override { return name_; }
  double density_kgm3(double altitude_m) const override;
  double log_density_slope_per_m(double /*altitude_m*/) const override { return -beta_per_m_; }
  double sea_level_density_kgm3() const { return rho0_kgm3_; }
  double beta_per_m() const { return beta_per_m_; }

 private:
  std::string name_;
  double rho0_kgm3_;
  double beta_per_m_;
};

// Seed 000, note to Table 1: nominal rho0 = 1.23 kg/m^3, beta = 0.165 1/km; min 1.17, 0.18;
// max 1.29, 0.15.
std::shared_ptr<const ExponentialAtmosphere> seed_nominal_atmosphere();
std::shared_ptr<const ExponentialAtmosphere> seed_min_atmosphere();
std::shared_ptr<const ExponentialAtmosphere> seed_max_atmosphere();
// rho0 = 1.23 kg/m^3 with any beta (Table 2 uses 0.16 1/km).
std::shared_ptr<const ExponentialAtmosphere> seed_atmosphere_with_beta(double beta_per_km);

// U.S. Standard Atmosphere, 1976 (NOAA, NASA, USAF, Washington D.C., October 1976): below 86 km
// the seven geopotential layers of its Table 4 (defining lapse rates, M0 = 28.9644, R* =
// 8.31432 J/(mol K), g0 = 9.80665, r0 = 6356.766 km) evaluated exactly; from 86 to 1000 km the
// densities its tables publish (geometric altitude), interpolated log-linearly between them.
// Above 1000 km the last layer's exponential continues; below 0 the troposphere law continues.
std::shared_ptr<const EntryAtmosphere> us76_atmosphere();

// libs/astro's exponential table (argus/astro/forces/drag.hpp, Vallado Table 8-4), the density
// behind astro's "exponential" drag model, as a function of altitude.
std::shared_ptr<const EntryAtmosphere> astro_exponential_atmosphere();

// "nominal", "min", "max" (the seed's), "us76", "astro" (astro's table); nullptr otherwise.
std::shared_ptr<const EntryAtmosphere> atmosphere_by_name(std::string_view name);

}  // namespace argus::entry
