#pragma once
// The Earth's gravity field in spherical harmonics: coefficients and the force term.
//
// When to use: make_spherical_harmonic_gravity adds the non-spherical part of the field (degree
// 2 and up) to make_point_mass_gravity(). For LEO, 8x8 captures the bulk of the tesseral
// effects (metres per day); 20x20 brings the truncation error to the centimetre-per-day level.
// The J2-only term of force_model.hpp is faster and adequate for quick looks; it ignores the
// precession of the pole, which this term handles through the full GCRF -> ITRF rotation.
#include <Eigen/Dense>
#include <memory>
#include <string_view>
#include <vector>

#include "argus/astro/force_model.hpp"

namespace argus::astro {

// Fully normalised coefficients C_nm, S_nm (Kaula normalisation, as EGM96 publishes them) of a
// geopotential U = GM/r sum_n (a/r)^n sum_m P_nm(sin phi) (C_nm cos m lambda + S_nm sin m lambda).
class GravityField {
 public:
  GravityField(double mu_m3s2, double radius_m, int max_degree);

  // EGM96 to degree and order 20 (libs/astro/data/egm96_degree20.inc; Lemoine et al. 1998,
  // NASA/TP-1998-206861), tide-free, GM = 3.986004415e14 m^3/s^2, a = 6378136.3 m.
  static const GravityField& egm96();

  // Rows "n m C S [sigma_C sigma_S]" (the EGM96/EGM2008 distribution format, D exponents
  // accepted; ICGEM "gfc" rows too, with the keyword dropped); blank lines, lines starting with
  // '#' and rows of degree > max_degree are skipped. Throws std::invalid_argument with the line
  // number on a malformed row.
  static GravityField from_text(std::string_view text, double mu_m3s2, double radius_m,
                                int max_degree);

  int max_degree() const { return max_degree_; }
  double mu_m3s2() const { return mu_m3s2_; }
  double radius_m() const { return radius_m_; }
  double c(int n, int m) const { return c_[index(n, m)]; }
  double s(int n, int m) const { return s_[index(n, m)]; }
  void set(int n, int m, double c_nm, double s_nm);

 private:
  static std::size_t index(int n, int m) {
    return static_cast<std::size_t>(n) * static_cast<std::size_t>(n + 1) / 2 +
           static_cast<std::size_t>(m);
  }
  double mu_m3s2_;
  double radius_m_;
  int max_degree_;
  std::vector<double> c_;
  std::vector<double> s_;
};

// Largest degree the recursion accepts: the un-normalised V_nm, W_nm of Cunningham's recursion
// grow like (2n-1)!!, which stays comfortably inside double range and accurate to ~1e-14 up to
// here (Montenbruck & Gill, Satellite Orbits, sec. 3.2.5).
inline constexpr int kMaxSphericalHarmonicDegree = 60;

// Which implementation of the recursion runs. Simd is the AVX2/FMA column-wise kernel on x86-64
// CPUs that have those instructions (checked at run time; the portable one elsewhere); Portable
// is the row-wise recursion; Fastest is the one measured faster for each quantity: Simd for the
// Jacobian (1.6x on the 12x12 field), Portable for the acceleration alone (the SIMD kernel's
// column pairing costs more than it saves there: 12x12 231 ns against 281 ns, 20x20 436 ns
// against 564 ns, on the 2-core AMD EPYC this project's CI runs on; tools/bench/
// propagation_bench prints both). All agree to rounding (~1e-15 relative).
enum class HarmonicKernel { Fastest, Portable, Simd };
// Whether HarmonicKernel::Simd is the SIMD kernel on this CPU.
bool harmonic_simd_kernel_available();

// The acceleration [m/s^2] of the degree 2..`degree`, order 0..`order` part of `field` at the
// Earth-fixed position r_itrf [m], in the same frame (Cunningham's recursion, Montenbruck & Gill
// eqs. 3.29-3.33).
Eigen::Vector3d spherical_harmonic_acceleration(const GravityField& field, int degree, int order,
                                                const Eigen::Vector3d& r_itrf_m,
                                                HarmonicKernel kernel = HarmonicKernel::Fastest);
// Its Jacobian d(acceleration)/d(r_itrf) [1/s^2] (the Hessian of the potential), analytic: the
// derivatives of Cunningham's V_nm, W_nm expressed through the same recursion one degree higher
// (Cunningham 1970; the relations behind Montenbruck & Gill eq. 3.33, applied twice).
// `kernel` picks how the table of V, W is computed (AVX2/FMA column-wise or portable).
Eigen::Matrix3d spherical_harmonic_acceleration_jacobian(
    const GravityField& field, int degree, int order, const Eigen::Vector3d& r_itrf_m,
    HarmonicKernel kernel = HarmonicKernel::Fastest);
// The matching potential [m^2/s^2] (sign convention: acceleration = +grad U).
double spherical_harmonic_potential(const GravityField& field, int degree, int order,
                                    const Eigen::Vector3d& r_itrf_m);

// The force term: the non-spherical part of `field` to `degree` x `order` evaluated in ITRF (GCRF
// -> ITRF with the installed Earth orientation parameters, interpolated between 12-hour nodes;
// see src/forces/earth_rotation_cache.hpp). Add it to make_point_mass_gravity(). Its partials
// (for the STM) are spherical_harmonic_acceleration_jacobian rotated back to GCRF;
// acceleration_and_partials gives both from one recursion (12x12: ~0.25 us for the
// acceleration, ~0.5 us for both; central differences would take six accelerations). Throws
// std::invalid_argument for degree < 2, degree > field.max_degree() or
// kMaxSphericalHarmonicDegree, or order outside [0, degree].
// `kernel` as for spherical_harmonic_acceleration (Portable: for comparisons and benchmarks).
std::shared_ptr<const ForceModel> make_spherical_harmonic_gravity(
    int degree, int order, const GravityField& field = GravityField::egm96(),
    HarmonicKernel kernel = HarmonicKernel::Fastest);

}  // namespace argus::astro
