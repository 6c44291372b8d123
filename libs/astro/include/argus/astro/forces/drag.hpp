#pragma once
// Atmospheric drag with a co-rotating atmosphere, and two atmosphere density models.
//
// When to use: below ~800 km drag is the largest non-gravitational force and the most uncertain
// (density errors of 10-30 % are normal with static models). The exponential table needs
// nothing but altitude; Harris-Priester adds the diurnal bulge (a factor ~3 day/night at 500 km)
// and is the better default for LEO. Neither models solar-cycle or geomagnetic variation: they
// are for consistency checks between ODs over a few days, with the ballistic coefficient the OD
// estimated absorbing the mean level.
#include <Eigen/Dense>
#include <memory>
#include <string_view>
#include <vector>

#include "argus/astro/force_model.hpp"

namespace argus::astro {

// Density [kg/m^3] at a GCRF position and epoch.
class Atmosphere {
 public:
  virtual ~Atmosphere() = default;
  virtual std::string_view name() const = 0;
  virtual double density_kgm3(Epoch t, const Eigen::Vector3d& position_gcrf_m) const = 0;
  // The density and its gradient d(rho)/d(r) [kg/m^4] in GCRF, for the drag partials of the
  // variational equations. Default: central differences of density_kgm3 along the radius only
  // (the vertical gradient dominates, by ~1e3 at 400 km); the two atmospheres below override
  // it with their exact gradients.
  virtual double density_and_gradient(Epoch t, const Eigen::Vector3d& position_gcrf_m,
                                      Eigen::Vector3d& gradient_kgm4) const;
  // Functions whose zeros are where the density jumps (a table's layer boundaries), passed on
  // as the drag term's ForceModel::switching_functions. Default: none.
  virtual int boundary_count() const { return 0; }
  virtual void boundaries(Epoch t, const Eigen::Vector3d& position_gcrf_m,
                          std::vector<double>& values) const {
    (void)t;
    (void)position_gcrf_m;
    (void)values;
  }
};

// Height above the WGS 84 ellipsoid [m] of an Earth-fixed position (Bowring's iteration;
// Vallado 4th ed., alg. 12), accurate to well below a millimetre.
double geodetic_altitude_m(const Eigen::Vector3d& position_itrf_m);
// The same for a GCRF position at `t` (rotated to ITRF with the installed EOP).
double geodetic_altitude_gcrf_m(Epoch t, const Eigen::Vector3d& position_gcrf_m);

// The exponential atmosphere of Vallado, Fundamentals of Astrodynamics and Applications, 4th
// ed., Table 8-4 (CIRA-72 based): rho = rho0 exp(-(h - h0)/H) in 28 layers from 0 to 1000+ km.
std::shared_ptr<const Atmosphere> make_exponential_atmosphere();
double exponential_atmosphere_density_kgm3(double altitude_m);

// Harris-Priester (Montenbruck & Gill, Satellite Orbits, sec. 3.5.2, Table 3.8, mean solar
// activity): min/max density profiles 100-1000 km blended by the angle from the diurnal bulge,
// which lags the sub-solar point by 30 deg; `cos_exponent` n is 2 for low-inclination and 6 for
// polar orbits. Zero above 1000 km; below 100 km the 100-120 km profile is extended.
std::shared_ptr<const Atmosphere> make_harris_priester_atmosphere(int cos_exponent = 4);

// Drag a = -1/2 rho (Cd A/m) |v_r| v_r with v_r = v - omega_E x r, the velocity relative to an
// atmosphere co-rotating with the Earth (Montenbruck & Gill eq. 3.97, 3.98). Analytic partials,
// with the atmosphere's density_and_gradient.
std::shared_ptr<const ForceModel> make_drag(std::shared_ptr<const Atmosphere> atmosphere,
                                            double drag_m2kg);

}  // namespace argus::astro
