#pragma once
// SGP4/SDP4: the analytic propagator that Two-Line Element sets are fitted to.
//
// A TLE is not an osculating state: it holds mean elements that only mean something through this
// exact theory. This is the theory as published in Hoots & Roehrich, "Spacetrack Report #3"
// (1980), with the corrections of Vallado, Crawford, Hujsak & Kelso, "Revisiting Spacetrack
// Report #3", AIAA 2006-6753 (the "improved" operation mode: modern sidereal time and no AFSPC
// quadrant fixes), WGS-72 constants, near-Earth (SGP4) and deep-space (SDP4: lunar-solar
// periodics and 12 h / 24 h geopotential resonance) branches. Output is the TEME (true equator,
// mean equinox of date) frame in km and km/s, as the reference implementation prints it; use
// frames.hpp (Frame::TEME) to reach GCRF.
//
// Use: build one `Sgp4` per element set (cheap: a few hundred nanoseconds for a near-Earth
// orbit, every epoch-dependent term is computed once here), then call propagate() as often as
// needed. propagate() is const, allocates nothing and is safe to call from several threads.
#include <Eigen/Dense>
#include <cstdint>
#include <string_view>

namespace argus::astro {

// The error codes of the reference implementation (Vallado et al. 2006, sgp4 and sgp4init), with
// the same numbers so that results can be compared with other SGP4 implementations.
enum class Sgp4Error : std::uint8_t {
  None = 0,
  MeanEccentricity = 1,       // mean eccentricity outside [-0.001, 1) after drag
  MeanMotion = 2,             // mean motion <= 0
  PerturbedEccentricity = 3,  // deep space: eccentricity outside [0, 1] after lunar-solar terms
  SemiLatusRectum = 4,        // semi-latus rectum < 0
  SubOrbitalEpoch = 5,        // epoch elements sub-orbital (kept for numbering; never raised)
  Decayed = 6,                // radius below one Earth radius: the object has decayed
};

// Stable short name, e.g. "decayed", for logs and metrics.
std::string_view to_string(Sgp4Error error);
// One sentence, for people.
std::string_view describe(Sgp4Error error);

// WGS-72 constants, the ones every published TLE is fitted with (Vallado 2006, getgravconst
// "wgs72"). Using WGS-84 here would make every propagation wrong by kilometres' worth of fit.
namespace sgp4_wgs72 {
inline constexpr double kMu_km3s2 = 398600.8;
inline constexpr double kEarthRadius_km = 6378.135;
inline constexpr double kJ2 = 0.001082616;
inline constexpr double kJ3 = -0.00000253881;
inline constexpr double kJ4 = -0.00000165597;
}  // namespace sgp4_wgs72

// The mean elements of one element set, in the units SGP4 works in. TLE text -> these values is
// argus::io::to_sgp4_elements (tle.hpp).
struct Sgp4Elements {
  // Epoch as UTC days since 1949-12-31T00:00Z (JD 2433281.5), the count sgp4init takes. Only the
  // deep-space terms (sidereal time, Sun and Moon positions) read it.
  double epoch_days_since_1950 = 0.0;
  double bstar_per_earth_radii = 0.0;  // B* drag term [1/Earth radii]
  double eccentricity = 0.0;
  double inclination_rad = 0.0;
  double raan_rad = 0.0;  // right ascension of the ascending node
  double arg_perigee_rad = 0.0;
  double mean_anomaly_rad = 0.0;
  double mean_motion_radpmin = 0.0;  // Kozai mean motion as the TLE gives it [rad/min]
};

// A TEME state in km and km/s, or the reference implementation's error code. When `error` is
// Decayed the position and velocity are still the computed (sub-surface) values, as in the
// reference; for the other errors they are NaN.
struct Sgp4State {
  Sgp4Error error = Sgp4Error::None;
  Eigen::Vector3d position_km;
  Eigen::Vector3d velocity_kms;
  bool ok() const { return error == Sgp4Error::None; }
};

// The state of the deep-space resonance integrator (12 h and 24 h orbits) between calls, owned
// by the caller: Sgp4::propagate(t) integrates from the epoch in 720 min steps on every call;
// propagate(t, cache) resumes from the last step boundary reached, as the reference's satrec
// (and satellite.js) do, with bit-identical results. One cache per thread and object; a cache
// last used with other mean elements (or never) is simply ignored and overwritten. It is keyed
// on the elements, not on the object's address, so a new object at a reused address is safe.
struct Sgp4ResonanceCache {
  bool valid = false;
  Sgp4Elements elements;        // of the object that filled it
  double atime_min = 0.0;       // the step boundary [min since epoch]
  double xli = 0.0, xni = 0.0;  // resonance longitude [rad] and mean motion [rad/min] there
  double xndt = 0.0, xldot = 0.0, xnddt = 0.0;  // their rates there
};

class Sgp4 {
 public:
  // Precomputes every term that does not depend on time (Vallado 2006, sgp4init). Never throws:
  // an element set that cannot be propagated reports its error code from propagate(), exactly
  // where the reference implementation reports it (some only at later times).
  explicit Sgp4(const Sgp4Elements& elements);

  // State at `minutes_since_epoch` (negative: before the epoch).
  Sgp4State propagate(double minutes_since_epoch) const;
  // The same state (bit for bit), with the resonance integration resumed from `cache` (see
  // Sgp4ResonanceCache): faster for resonant deep-space orbits propagated forward in time.
  Sgp4State propagate(double minutes_since_epoch, Sgp4ResonanceCache& cache) const;

  // True for the SDP4 branch (orbital period >= 225 min).
  bool is_deep_space() const { return deep_space_; }
  const Sgp4Elements& elements() const { return elements_; }
  // Un-Kozai'd ("Brouwer") mean motion [rad/min] and semi-major axis [Earth radii].
  double brouwer_mean_motion_radpmin() const { return no_unkozai_; }
  double semi_major_axis_er() const { return ao_; }
  // Greenwich mean sidereal time at epoch [rad] (IAU 1982, Vallado's gstime).
  double gmst_at_epoch_rad() const { return gsto_; }

 private:
  // Vallado 2006 dscom + dsinit: the lunar-solar and resonance terms at epoch.
  void init_deep_space(double eccsq, double xpidot);
  // Vallado 2006 dspace: secular lunar-solar rates and resonance integration.
  void deep_space_secular(double t_min, double& em, double& argpm, double& inclm, double& mm,
                          double& nodem, double& nm, Sgp4ResonanceCache* cache) const;
  Sgp4State propagate(double minutes_since_epoch, Sgp4ResonanceCache* cache) const;
  // Vallado 2006 dpper: lunar-solar long-period periodics. Also returns sin and cos of the
  // perturbed inclination and, when the Lyddane branch computed them, of the perturbed node.
  void deep_space_periodic(double t_min, double& ep, double& inclp, double& nodep, double& argpp,
                           double& mp, double& sinip, double& cosip, double& sin_node,
                           double& cos_node, bool& node_sincos_known) const;

  Sgp4Elements elements_;
  bool deep_space_ = false;
  bool simplified_drag_ = false;
  Sgp4Error init_error_ = Sgp4Error::None;  // elements outside the theory's domain  // perigee <
                                            // 220 km (or deep space): drop higher drag terms

  // Near-Earth terms (Hoots & Roehrich 1980, SGP4 initialisation; names follow Vallado 2006).
  double no_unkozai_ = 0.0, ao_ = 0.0, gsto_ = 0.0;
  double con41_ = 0.0, x1mth2_ = 0.0, x7thm1_ = 0.0, cosio_ = 0.0, sinio_ = 0.0;
  double eta_ = 0.0, cc1_ = 0.0, cc4_ = 0.0, cc5_ = 0.0;
  double d2_ = 0.0, d3_ = 0.0, d4_ = 0.0, delmo_ = 0.0, sinmao_ = 0.0;
  double mdot_ = 0.0, argpdot_ = 0.0, nodedot_ = 0.0, nodecf_ = 0.0, omgcof_ = 0.0, xmcof_ = 0.0;
  double t2cof_ = 0.0, t3cof_ = 0.0, t4cof_ = 0.0, t5cof_ = 0.0, xlcof_ = 0.0, aycof_ = 0.0;

  // Deep-space terms, inline (no allocation, trivially copyable).
  struct DeepSpaceTerms {
    // lunar-solar periodics (dscom outputs)
    double e3, ee2, se2, se3, sgh2, sgh3, sgh4, sh2, sh3, si2, si3, sl2, sl3, sl4;
    double xgh2, xgh3, xgh4, xh2, xh3, xi2, xi3, xl2, xl3, xl4, zmol, zmos;
    // secular lunar-solar rates (dsinit)
    double dedt, didt, dmdt, dnodt, domdt;
    // resonance (dsinit)
    int resonance;  // 0 none, 1 synchronous (24 h), 2 half-day (12 h, e >= 0.5)
    double d2201, d2211, d3210, d3222, d4410, d4422, d5220, d5232, d5421, d5433;
    double del1, del2, del3, xfact, xlamo;
  };
  DeepSpaceTerms ds_{};
};

}  // namespace argus::astro
