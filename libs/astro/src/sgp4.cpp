// SGP4/SDP4 (see sgp4.hpp). Equations: Hoots & Roehrich, Spacetrack Report #3 (1980), sections
// 6 (SGP4) and 10 (SDP4, the DEEP subroutine); with the corrections of Vallado, Crawford, Hujsak
// & Kelso, "Revisiting Spacetrack Report #3", AIAA 2006-6753 (cited below as "V2006"), whose
// variable names are kept so that each line can be checked against the paper.
#include "argus/astro/sgp4.hpp"

#include <cmath>
#include <limits>

namespace argus::astro {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kTwoThirds = 2.0 / 3.0;

// WGS-72 derived constants (V2006, getgravconst).
constexpr double kRe_km = sgp4_wgs72::kEarthRadius_km;
constexpr double kJ2 = sgp4_wgs72::kJ2;
constexpr double kJ4 = sgp4_wgs72::kJ4;
constexpr double kJ3OverJ2 = sgp4_wgs72::kJ3 / sgp4_wgs72::kJ2;
// sqrt(mu) in Earth radii^1.5 per minute: xke = 60 / sqrt(Re^3 / mu).
const double kXke = 60.0 / std::sqrt(kRe_km * kRe_km * kRe_km / sgp4_wgs72::kMu_km3s2);
const double kVelocityKmps = kRe_km * kXke / 60.0;  // Earth radii per minute -> km/s

// Guard for the 1/(1 + cos i) singularity of the long-period term at i = 180 deg (V2006).
constexpr double kTemp4 = 1.5e-12;

// Deep-space constants (Spacetrack Report #3, DEEP).
constexpr double kZns = 1.19459e-5;                // solar mean motion [rad/min]
constexpr double kZes = 0.01675;                   // solar eccentricity
constexpr double kZnl = 1.5835218e-4;              // lunar mean motion [rad/min]
constexpr double kZel = 0.05490;                   // lunar eccentricity
constexpr double kRptim = 4.37526908801129966e-3;  // Earth rotation [rad/min]

// (x)^(2/3) through cbrt: faster than pow, same value to the last bit or two.
inline double pow_two_thirds(double x) {
  const double c = std::cbrt(x);
  return c * c;
}

// std::fmod(x, 2 pi), bit for bit, without the library call for the angles already inside
// (-2 pi, 2 pi), where fmod returns x itself (C11 7.12.10.1).
inline double fmod_two_pi(double x) {
  return std::fabs(x) < kTwoPi ? x : std::fmod(x, kTwoPi);
}

// Exact equality of every mean element (what the resonance cache is keyed on).
inline bool same_elements(const Sgp4Elements& a, const Sgp4Elements& b) {
  return a.epoch_days_since_1950 == b.epoch_days_since_1950 &&
         a.bstar_per_earth_radii == b.bstar_per_earth_radii && a.eccentricity == b.eccentricity &&
         a.inclination_rad == b.inclination_rad && a.raan_rad == b.raan_rad &&
         a.arg_perigee_rad == b.arg_perigee_rad && a.mean_anomaly_rad == b.mean_anomaly_rad &&
         a.mean_motion_radpmin == b.mean_motion_radpmin;
}

// The sine and cosine of one angle.
struct SinCos {
  double s, c;
};

// sin and cos of `angle` = a + delta, given those of a. A delta under 0.125 rad (the
// short-period corrections, the drag term of M, the equation-of-centre terms of the Sun's and
// Moon's anomalies, the later Newton steps of Kepler's equation) is applied by the angle-addition
// formulas with Taylor series of sin(delta) to delta^11 and cos(delta) - 1 to delta^10
// (truncation error below 0.125^12 / 12! < 1.4e-20), saving a sincos call; larger ones call sin
// and cos of `angle`. The result differs from std::sin/std::cos(angle) by a few units in the
// last place.
// `angle` is a callable, so that the fallback's argument (an atan2 for u) is only computed when
// needed. The series use reciprocals of the factorial ratios (multiplications, not divisions).
template <typename Angle>
inline SinCos rotated(SinCos a, double delta, Angle&& angle) {
  if (std::fabs(delta) < 0.125) {
    // Horner forms: term ratios -d^2 / ((2k)(2k+1)) for sin, -d^2 / ((2k-1)(2k)) for cos.
    constexpr double k1_6 = 1.0 / 6.0, k1_20 = 1.0 / 20.0, k1_42 = 1.0 / 42.0, k1_72 = 1.0 / 72.0;
    constexpr double k1_110 = 1.0 / 110.0;
    constexpr double k1_12 = 1.0 / 12.0, k1_30 = 1.0 / 30.0, k1_56 = 1.0 / 56.0, k1_90 = 1.0 / 90.0;
    const double d2 = delta * delta;
    const double sin_d =
        delta *
        (1.0 -
         d2 * k1_6 *
             (1.0 - d2 * k1_20 * (1.0 - d2 * k1_42 * (1.0 - d2 * k1_72 * (1.0 - d2 * k1_110)))));
    const double cos_d_minus_1 =
        -0.5 * d2 *
        (1.0 - d2 * k1_12 * (1.0 - d2 * k1_30 * (1.0 - d2 * k1_56 * (1.0 - d2 * k1_90))));
    return {a.s + (a.s * cos_d_minus_1 + a.c * sin_d), a.c + (a.c * cos_d_minus_1 - a.s * sin_d)};
  }
  const double x = angle();
  return {std::sin(x), std::cos(x)};
}

// Greenwich mean sidereal time, IAU 1982 (V2006 gstime; Vallado 4th ed., eq. 3-47), of a UT1
// Julian date [rad, 0..2pi).
double gmst_iau1982_rad(double jd_ut1) {
  const double tut1 = (jd_ut1 - 2451545.0) / 36525.0;
  double seconds = -6.2e-6 * tut1 * tut1 * tut1 + 0.093104 * tut1 * tut1 +
                   (876600.0 * 3600.0 + 8640184.812866) * tut1 + 67310.54841;
  double angle = std::fmod(seconds * (kPi / 180.0) / 240.0, kTwoPi);  // 240 s of time per degree
  if (angle < 0.0) angle += kTwoPi;
  return angle;
}

}  // namespace

std::string_view to_string(Sgp4Error error) {
  switch (error) {
    case Sgp4Error::None:
      return "ok";
    case Sgp4Error::MeanEccentricity:
      return "mean-eccentricity";
    case Sgp4Error::MeanMotion:
      return "mean-motion";
    case Sgp4Error::PerturbedEccentricity:
      return "perturbed-eccentricity";
    case Sgp4Error::SemiLatusRectum:
      return "semi-latus-rectum";
    case Sgp4Error::SubOrbitalEpoch:
      return "sub-orbital-epoch";
    case Sgp4Error::Decayed:
      return "decayed";
  }
  return "unknown";
}

std::string_view describe(Sgp4Error error) {
  switch (error) {
    case Sgp4Error::None:
      return "no error";
    case Sgp4Error::MeanEccentricity:
      return "mean eccentricity not within [-0.001, 1)";
    case Sgp4Error::MeanMotion:
      return "mean motion is not positive";
    case Sgp4Error::PerturbedEccentricity:
      return "perturbed eccentricity not within [0, 1] after the lunar-solar terms";
    case Sgp4Error::SemiLatusRectum:
      return "semi-latus rectum is negative";
    case Sgp4Error::SubOrbitalEpoch:
      return "epoch elements are sub-orbital";
    case Sgp4Error::Decayed:
      return "orbit radius below one Earth radius: the object has decayed";
  }
  return "unknown SGP4 error";
}

Sgp4::Sgp4(const Sgp4Elements& elements) : elements_(elements) {
  const double ecco = elements.eccentricity;
  const double inclo = elements.inclination_rad;
  const double argpo = elements.arg_perigee_rad;
  const double mo = elements.mean_anomaly_rad;
  const double bstar = elements.bstar_per_earth_radii;
  const double no_kozai = elements.mean_motion_radpmin;
  // Elements no TLE can hold (the TLE field gives 0 <= e < 1): the theory is undefined there, so
  // say which code the reference would end with instead of propagating NaN.
  if (!(ecco >= 0.0 && ecco < 1.0)) {
    init_error_ = Sgp4Error::MeanEccentricity;
    return;
  }
  if (!(no_kozai > 0.0) || !std::isfinite(no_kozai)) {
    init_error_ = Sgp4Error::MeanMotion;
    return;
  }

  // --- initl: recover the Brouwer mean motion from the Kozai one (STR#3 eq. in sec. 6; V2006).
  const double eccsq = ecco * ecco;
  const double omeosq = 1.0 - eccsq;
  const double rteosq = std::sqrt(omeosq);
  cosio_ = std::cos(inclo);
  const double cosio2 = cosio_ * cosio_;
  const double ak = pow_two_thirds(kXke / no_kozai);
  const double d1 = 0.75 * kJ2 * (3.0 * cosio2 - 1.0) / (rteosq * omeosq);
  double del = d1 / (ak * ak);
  const double adel = ak * (1.0 - del * del - del * (1.0 / 3.0 + 134.0 * del * del / 81.0));
  del = d1 / (adel * adel);
  no_unkozai_ = no_kozai / (1.0 + del);
  const double no = no_unkozai_;
  ao_ = pow_two_thirds(kXke / no);
  sinio_ = std::sin(inclo);
  const double po = ao_ * omeosq;
  const double con42 = 1.0 - 5.0 * cosio2;
  con41_ = -con42 - cosio2 - cosio2;  // 3 cos^2 i - 1
  const double posq = po * po;
  const double rp = ao_ * (1.0 - ecco);
  // "Improved" mode: IAU 1982 GMST of the epoch (UT1 taken as UTC, as the reference does).
  gsto_ = gmst_iau1982_rad(elements.epoch_days_since_1950 + 2433281.5);

  // --- sgp4init (STR#3 sec. 6; V2006).
  // Perigee below 220 km: the simplified drag model (no d2..d4, t3..t5 terms).
  simplified_drag_ = rp < 220.0 / kRe_km + 1.0;
  // The atmospheric density parameter s and q0 - s (STR#3: s = 78 km above the surface, lowered
  // for low perigees).
  double sfour = 78.0 / kRe_km + 1.0;
  double qzms24 = std::pow((120.0 - 78.0) / kRe_km, 4.0);
  const double perigee_km = (rp - 1.0) * kRe_km;
  if (perigee_km < 156.0) {
    sfour = perigee_km - 78.0;
    if (perigee_km < 98.0) sfour = 20.0;
    const double q = (120.0 - sfour) / kRe_km;
    qzms24 = q * q * q * q;
    sfour = sfour / kRe_km + 1.0;
  }
  const double pinvsq = 1.0 / posq;
  const double tsi = 1.0 / (ao_ - sfour);
  eta_ = ao_ * ecco * tsi;
  const double etasq = eta_ * eta_;
  const double eeta = ecco * eta_;
  const double psisq = std::fabs(1.0 - etasq);
  const double tsi2 = tsi * tsi;
  const double coef = qzms24 * tsi2 * tsi2;
  const double coef1 = coef / std::pow(psisq, 3.5);
  const double cc2 = coef1 * no *
                     (ao_ * (1.0 + 1.5 * etasq + eeta * (4.0 + etasq)) +
                      0.375 * kJ2 * tsi / psisq * con41_ * (8.0 + 3.0 * etasq * (8.0 + etasq)));
  cc1_ = bstar * cc2;
  double cc3 = 0.0;
  if (ecco > 1.0e-4) cc3 = -2.0 * coef * tsi * kJ3OverJ2 * no * sinio_ / ecco;
  x1mth2_ = 1.0 - cosio2;
  cc4_ = 2.0 * no * coef1 * ao_ * omeosq *
         (eta_ * (2.0 + 0.5 * etasq) + ecco * (0.5 + 2.0 * etasq) -
          kJ2 * tsi / (ao_ * psisq) *
              (-3.0 * con41_ * (1.0 - 2.0 * eeta + etasq * (1.5 - 0.5 * eeta)) +
               0.75 * x1mth2_ * (2.0 * etasq - eeta * (1.0 + etasq)) * std::cos(2.0 * argpo)));
  cc5_ = 2.0 * coef1 * ao_ * omeosq * (1.0 + 2.75 * (etasq + eeta) + eeta * etasq);
  const double cosio4 = cosio2 * cosio2;
  const double temp1 = 1.5 * kJ2 * pinvsq * no;
  const double temp2 = 0.5 * temp1 * kJ2 * pinvsq;
  const double temp3 = -0.46875 * kJ4 * pinvsq * pinvsq * no;
  // Secular rates of M, omega and Omega from J2 (second order) and J4.
  mdot_ = no + 0.5 * temp1 * rteosq * con41_ +
          0.0625 * temp2 * rteosq * (13.0 - 78.0 * cosio2 + 137.0 * cosio4);
  argpdot_ = -0.5 * temp1 * con42 + 0.0625 * temp2 * (7.0 - 114.0 * cosio2 + 395.0 * cosio4) +
             temp3 * (3.0 - 36.0 * cosio2 + 49.0 * cosio4);
  const double xhdot1 = -temp1 * cosio_;
  nodedot_ =
      xhdot1 + (0.5 * temp2 * (4.0 - 19.0 * cosio2) + 2.0 * temp3 * (3.0 - 7.0 * cosio2)) * cosio_;
  const double xpidot = argpdot_ + nodedot_;
  omgcof_ = bstar * cc3 * std::cos(argpo);
  xmcof_ = 0.0;
  if (ecco > 1.0e-4) xmcof_ = -kTwoThirds * coef * bstar / eeta;
  nodecf_ = 3.5 * omeosq * xhdot1 * cc1_;
  t2cof_ = 1.5 * cc1_;
  // Long-period periodic coefficients (J3); V2006 guards the division at i = 180 deg.
  const double one_plus_cos = std::fabs(cosio_ + 1.0) > kTemp4 ? 1.0 + cosio_ : kTemp4;
  xlcof_ = -0.25 * kJ3OverJ2 * sinio_ * (3.0 + 5.0 * cosio_) / one_plus_cos;
  aycof_ = -0.5 * kJ3OverJ2 * sinio_;
  const double delmo_root = 1.0 + eta_ * std::cos(mo);
  delmo_ = delmo_root * delmo_root * delmo_root;
  sinmao_ = std::sin(mo);
  x7thm1_ = 7.0 * cosio2 - 1.0;

  // Deep space: period of 225 minutes or more (STR#3 sec. 10).
  if (kTwoPi / no >= 225.0) {
    deep_space_ = true;
    simplified_drag_ = true;
    init_deep_space(eccsq, xpidot);
  }

  if (!simplified_drag_) {
    const double cc1sq = cc1_ * cc1_;
    d2_ = 4.0 * ao_ * tsi * cc1sq;
    const double temp = d2_ * tsi * cc1_ / 3.0;
    d3_ = (17.0 * ao_ + sfour) * temp;
    d4_ = 0.5 * temp * ao_ * tsi * (221.0 * ao_ + 31.0 * sfour) * cc1_;
    t3cof_ = d2_ + 2.0 * cc1sq;
    t4cof_ = 0.25 * (3.0 * d3_ + cc1_ * (12.0 * d2_ + 10.0 * cc1sq));
    t5cof_ = 0.2 *
             (3.0 * d4_ + 12.0 * cc1_ * d3_ + 6.0 * d2_ * d2_ + 15.0 * cc1sq * (2.0 * d2_ + cc1sq));
  }
}

void Sgp4::init_deep_space(double eccsq, double xpidot) {
  const double ecco = elements_.eccentricity;
  const double inclo = elements_.inclination_rad;
  const double nodeo = elements_.raan_rad;
  const double argpo = elements_.arg_perigee_rad;
  const double mo = elements_.mean_anomaly_rad;
  const double no = no_unkozai_;
  DeepSpaceTerms& d = ds_;

  // --- dscom (V2006): lunar and solar perturbation coefficients at epoch (tc = 0).
  constexpr double c1ss = 2.9864797e-6;
  constexpr double c1l = 4.7968065e-7;
  constexpr double zsinis = 0.39785416;  // sin and cos of the ecliptic obliquity
  constexpr double zcosis = 0.91744867;
  constexpr double zcosgs = 0.1945905;  // solar argument of perigee
  constexpr double zsings = -0.98088458;

  const double nm = no;
  const double em = ecco;
  const double snodm = std::sin(nodeo);
  const double cnodm = std::cos(nodeo);
  const double sinomm = std::sin(argpo);
  const double cosomm = std::cos(argpo);
  const double sinim = std::sin(inclo);
  const double cosim = std::cos(inclo);
  const double emsq = em * em;
  const double betasq = 1.0 - emsq;
  const double rtemsq = std::sqrt(betasq);

  // Days since 1900 Jan 0.5 and the Moon's node and orbit orientation at epoch.
  const double day = elements_.epoch_days_since_1950 + 18261.5;
  const double xnodce = std::fmod(4.5236020 - 9.2422029e-4 * day, kTwoPi);
  const double stem = std::sin(xnodce);
  const double ctem = std::cos(xnodce);
  const double zcosil = 0.91375164 - 0.03568096 * ctem;
  const double zsinil = std::sqrt(1.0 - zcosil * zcosil);
  const double zsinhl = 0.089683511 * stem / zsinil;
  const double zcoshl = std::sqrt(1.0 - zsinhl * zsinhl);
  const double gam = 5.8351514 + 0.0019443680 * day;
  double zx = 0.39785416 * stem / zsinil;
  const double zy = zcoshl * ctem + 0.91744867 * zsinhl * stem;
  zx = std::atan2(zx, zy);
  zx = gam + zx - xnodce;
  const double zcosgl = std::cos(zx);
  const double zsingl = std::sin(zx);

  // The same coefficient set for the Sun (pass 0) then the Moon (pass 1).
  struct ThirdBody {
    double s1, s2, s3, s4, s5, s6, s7;
    double z1, z2, z3, z11, z12, z13, z21, z22, z23, z31, z32, z33;
  };
  auto coefficients = [&](double zcosg, double zsing, double zcosi, double zsini, double zcosh,
                          double zsinh, double cc) {
    ThirdBody b{};
    const double xnoi = 1.0 / nm;
    const double a1 = zcosg * zcosh + zsing * zcosi * zsinh;
    const double a3 = -zsing * zcosh + zcosg * zcosi * zsinh;
    const double a7 = -zcosg * zsinh + zsing * zcosi * zcosh;
    const double a8 = zsing * zsini;
    const double a9 = zsing * zsinh + zcosg * zcosi * zcosh;
    const double a10 = zcosg * zsini;
    const double a2 = cosim * a7 + sinim * a8;
    const double a4 = cosim * a9 + sinim * a10;
    const double a5 = -sinim * a7 + cosim * a8;
    const double a6 = -sinim * a9 + cosim * a10;
    const double x1 = a1 * cosomm + a2 * sinomm;
    const double x2 = a3 * cosomm + a4 * sinomm;
    const double x3 = -a1 * sinomm + a2 * cosomm;
    const double x4 = -a3 * sinomm + a4 * cosomm;
    const double x5 = a5 * sinomm;
    const double x6 = a6 * sinomm;
    const double x7 = a5 * cosomm;
    const double x8 = a6 * cosomm;
    b.z31 = 12.0 * x1 * x1 - 3.0 * x3 * x3;
    b.z32 = 24.0 * x1 * x2 - 6.0 * x3 * x4;
    b.z33 = 12.0 * x2 * x2 - 3.0 * x4 * x4;
    b.z1 = 3.0 * (a1 * a1 + a2 * a2) + b.z31 * emsq;
    b.z2 = 6.0 * (a1 * a3 + a2 * a4) + b.z32 * emsq;
    b.z3 = 3.0 * (a3 * a3 + a4 * a4) + b.z33 * emsq;
    b.z11 = -6.0 * a1 * a5 + emsq * (-24.0 * x1 * x7 - 6.0 * x3 * x5);
    b.z12 = -6.0 * (a1 * a6 + a3 * a5) +
            emsq * (-24.0 * (x2 * x7 + x1 * x8) - 6.0 * (x3 * x6 + x4 * x5));
    b.z13 = -6.0 * a3 * a6 + emsq * (-24.0 * x2 * x8 - 6.0 * x4 * x6);
    b.z21 = 6.0 * a2 * a5 + emsq * (24.0 * x1 * x5 - 6.0 * x3 * x7);
    b.z22 =
        6.0 * (a4 * a5 + a2 * a6) + emsq * (24.0 * (x2 * x5 + x1 * x6) - 6.0 * (x4 * x7 + x3 * x8));
    b.z23 = 6.0 * a4 * a6 + emsq * (24.0 * x2 * x6 - 6.0 * x4 * x8);
    b.z1 = b.z1 + b.z1 + betasq * b.z31;
    b.z2 = b.z2 + b.z2 + betasq * b.z32;
    b.z3 = b.z3 + b.z3 + betasq * b.z33;
    b.s3 = cc * xnoi;
    b.s2 = -0.5 * b.s3 / rtemsq;
    b.s4 = b.s3 * rtemsq;
    b.s1 = -15.0 * em * b.s4;
    b.s5 = x1 * x3 + x2 * x4;
    b.s6 = x2 * x3 + x1 * x4;
    b.s7 = x2 * x4 - x1 * x3;
    return b;
  };
  const ThirdBody sun = coefficients(zcosgs, zsings, zcosis, zsinis, cnodm, snodm, c1ss);
  const ThirdBody moon =
      coefficients(zcosgl, zsingl, zcosil, zsinil, zcoshl * cnodm + zsinhl * snodm,
                   snodm * zcoshl - cnodm * zsinhl, c1l);

  d.zmol = std::fmod(4.7199672 + 0.22997150 * day - gam, kTwoPi);  // lunar mean anomaly
  d.zmos = std::fmod(6.2565837 + 0.017201977 * day, kTwoPi);       // solar mean anomaly

  // Long-period periodic amplitudes, solar then lunar.
  d.se2 = 2.0 * sun.s1 * sun.s6;
  d.se3 = 2.0 * sun.s1 * sun.s7;
  d.si2 = 2.0 * sun.s2 * sun.z12;
  d.si3 = 2.0 * sun.s2 * (sun.z13 - sun.z11);
  d.sl2 = -2.0 * sun.s3 * sun.z2;
  d.sl3 = -2.0 * sun.s3 * (sun.z3 - sun.z1);
  d.sl4 = -2.0 * sun.s3 * (-21.0 - 9.0 * emsq) * kZes;
  d.sgh2 = 2.0 * sun.s4 * sun.z32;
  d.sgh3 = 2.0 * sun.s4 * (sun.z33 - sun.z31);
  d.sgh4 = -18.0 * sun.s4 * kZes;
  d.sh2 = -2.0 * sun.s2 * sun.z22;
  d.sh3 = -2.0 * sun.s2 * (sun.z23 - sun.z21);
  d.ee2 = 2.0 * moon.s1 * moon.s6;
  d.e3 = 2.0 * moon.s1 * moon.s7;
  d.xi2 = 2.0 * moon.s2 * moon.z12;
  d.xi3 = 2.0 * moon.s2 * (moon.z13 - moon.z11);
  d.xl2 = -2.0 * moon.s3 * moon.z2;
  d.xl3 = -2.0 * moon.s3 * (moon.z3 - moon.z1);
  d.xl4 = -2.0 * moon.s3 * (-21.0 - 9.0 * emsq) * kZel;
  d.xgh2 = 2.0 * moon.s4 * moon.z32;
  d.xgh3 = 2.0 * moon.s4 * (moon.z33 - moon.z31);
  d.xgh4 = -18.0 * moon.s4 * kZel;
  d.xh2 = -2.0 * moon.s2 * moon.z22;
  d.xh3 = -2.0 * moon.s2 * (moon.z23 - moon.z21);

  // --- dsinit (V2006): secular lunar-solar rates and the resonance terms.
  constexpr double q22 = 1.7891679e-6;
  constexpr double q31 = 2.1460748e-6;
  constexpr double q33 = 2.2123015e-7;
  constexpr double root22 = 1.7891679e-6;
  constexpr double root44 = 7.3636953e-9;
  constexpr double root54 = 2.1765803e-9;
  constexpr double root32 = 3.7393792e-7;
  constexpr double root52 = 1.1428639e-7;

  // Resonance classes: 24 h (n between 0.0034906585 and 0.0052359877 rad/min) and 12 h with
  // e >= 0.5 (n between 8.26e-3 and 9.24e-3 rad/min).
  d.resonance = 0;
  if (nm < 0.0052359877 && nm > 0.0034906585) d.resonance = 1;
  if (nm >= 8.26e-3 && nm <= 9.24e-3 && em >= 0.5) d.resonance = 2;

  const double ses = sun.s1 * kZns * sun.s5;
  const double sis = sun.s2 * kZns * (sun.z11 + sun.z13);
  const double sls = -kZns * sun.s3 * (sun.z1 + sun.z3 - 14.0 - 6.0 * emsq);
  const double sghs = sun.s4 * kZns * (sun.z31 + sun.z33 - 6.0);
  double shs = -kZns * sun.s2 * (sun.z21 + sun.z23);
  // V2006: no node rate from the node term at inclinations within 3 deg of 0 or 180.
  const bool near_equatorial = inclo < 5.2359877e-2 || inclo > kPi - 5.2359877e-2;
  if (near_equatorial) shs = 0.0;
  if (sinim != 0.0) shs = shs / sinim;
  const double sgs = sghs - cosim * shs;

  d.dedt = ses + moon.s1 * kZnl * moon.s5;
  d.didt = sis + moon.s2 * kZnl * (moon.z11 + moon.z13);
  d.dmdt = sls - kZnl * moon.s3 * (moon.z1 + moon.z3 - 14.0 - 6.0 * emsq);
  const double sghl = moon.s4 * kZnl * (moon.z31 + moon.z33 - 6.0);
  double shll = -kZnl * moon.s2 * (moon.z21 + moon.z23);
  if (near_equatorial) shll = 0.0;
  d.domdt = sgs + sghl;
  d.dnodt = shs;
  if (sinim != 0.0) {
    d.domdt = d.domdt - cosim / sinim * shll;
    d.dnodt = d.dnodt + shll / sinim;
  }

  if (d.resonance == 0) return;
  const double theta = std::fmod(gsto_, kTwoPi);
  const double aonv = pow_two_thirds(nm / kXke);

  if (d.resonance == 2) {
    // Half-day resonance: Hansen-coefficient polynomials in e (STR#3 DEEP, G-functions).
    const double cosisq = cosim * cosim;
    const double e = ecco;
    const double e2 = eccsq;
    const double e3 = e * e2;
    double g211, g310, g322, g410, g422, g520, g533, g521, g532;
    const double g201 = -0.306 - (e - 0.64) * 0.440;
    if (e <= 0.65) {
      g211 = 3.616 - 13.2470 * e + 16.2900 * e2;
      g310 = -19.302 + 117.3900 * e - 228.4190 * e2 + 156.5910 * e3;
      g322 = -18.9068 + 109.7927 * e - 214.6334 * e2 + 146.5816 * e3;
      g410 = -41.122 + 242.6940 * e - 471.0940 * e2 + 313.9530 * e3;
      g422 = -146.407 + 841.8800 * e - 1629.014 * e2 + 1083.4350 * e3;
      g520 = -532.114 + 3017.977 * e - 5740.032 * e2 + 3708.2760 * e3;
    } else {
      g211 = -72.099 + 331.819 * e - 508.738 * e2 + 266.724 * e3;
      g310 = -346.844 + 1582.851 * e - 2415.925 * e2 + 1246.113 * e3;
      g322 = -342.585 + 1554.908 * e - 2366.899 * e2 + 1215.972 * e3;
      g410 = -1052.797 + 4758.686 * e - 7193.992 * e2 + 3651.957 * e3;
      g422 = -3581.690 + 16178.110 * e - 24462.770 * e2 + 12422.520 * e3;
      if (e > 0.715) {
        g520 = -5149.66 + 29936.92 * e - 54087.36 * e2 + 31324.56 * e3;
      } else {
        g520 = 1464.74 - 4664.75 * e + 3763.64 * e2;
      }
    }
    if (e < 0.7) {
      g533 = -919.22770 + 4988.6100 * e - 9064.7700 * e2 + 5542.21 * e3;
      g521 = -822.71072 + 4568.6173 * e - 8491.4146 * e2 + 5337.524 * e3;
      g532 = -853.66600 + 4690.2500 * e - 8624.7700 * e2 + 5341.4 * e3;
    } else {
      g533 = -37995.780 + 161616.52 * e - 229838.20 * e2 + 109377.94 * e3;
      g521 = -51752.104 + 218913.95 * e - 309468.16 * e2 + 146349.42 * e3;
      g532 = -40023.880 + 170470.89 * e - 242699.48 * e2 + 115605.82 * e3;
    }
    // Inclination functions F(l,m,p).
    const double sini2 = sinim * sinim;
    const double f220 = 0.75 * (1.0 + 2.0 * cosim + cosisq);
    const double f221 = 1.5 * sini2;
    const double f321 = 1.875 * sinim * (1.0 - 2.0 * cosim - 3.0 * cosisq);
    const double f322 = -1.875 * sinim * (1.0 + 2.0 * cosim - 3.0 * cosisq);
    const double f441 = 35.0 * sini2 * f220;
    const double f442 = 39.3750 * sini2 * sini2;
    const double f522 = 9.84375 * sinim *
                        (sini2 * (1.0 - 2.0 * cosim - 5.0 * cosisq) +
                         0.33333333 * (-2.0 + 4.0 * cosim + 6.0 * cosisq));
    const double f523 = sinim * (4.92187512 * sini2 * (-2.0 - 4.0 * cosim + 10.0 * cosisq) +
                                 6.56250012 * (1.0 + 2.0 * cosim - 3.0 * cosisq));
    const double f542 =
        29.53125 * sinim * (2.0 - 8.0 * cosim + cosisq * (-12.0 + 8.0 * cosim + 10.0 * cosisq));
    const double f543 =
        29.53125 * sinim * (-2.0 - 8.0 * cosim + cosisq * (12.0 + 8.0 * cosim - 10.0 * cosisq));
    const double xno2 = nm * nm;
    const double ainv2 = aonv * aonv;
    double temp1 = 3.0 * xno2 * ainv2;
    double temp = temp1 * root22;
    d.d2201 = temp * f220 * g201;
    d.d2211 = temp * f221 * g211;
    temp1 = temp1 * aonv;
    temp = temp1 * root32;
    d.d3210 = temp * f321 * g310;
    d.d3222 = temp * f322 * g322;
    temp1 = temp1 * aonv;
    temp = 2.0 * temp1 * root44;
    d.d4410 = temp * f441 * g410;
    d.d4422 = temp * f442 * g422;
    temp1 = temp1 * aonv;
    temp = temp1 * root52;
    d.d5220 = temp * f522 * g520;
    d.d5232 = temp * f523 * g532;
    temp = 2.0 * temp1 * root54;
    d.d5421 = temp * f542 * g521;
    d.d5433 = temp * f543 * g533;
    d.xlamo = std::fmod(mo + nodeo + nodeo - theta - theta, kTwoPi);
    d.xfact = mdot_ + d.dmdt + 2.0 * (nodedot_ + d.dnodt - kRptim) - no;
  } else {
    // Synchronous resonance.
    const double g200 = 1.0 + emsq * (-2.5 + 0.8125 * emsq);
    const double g310 = 1.0 + 2.0 * emsq;
    const double g300 = 1.0 + emsq * (-6.0 + 6.60937 * emsq);
    const double f220 = 0.75 * (1.0 + cosim) * (1.0 + cosim);
    const double f311 = 0.9375 * sinim * sinim * (1.0 + 3.0 * cosim) - 0.75 * (1.0 + cosim);
    double f330 = 1.0 + cosim;
    f330 = 1.875 * f330 * f330 * f330;
    double del1 = 3.0 * nm * nm * aonv * aonv;
    d.del2 = 2.0 * del1 * f220 * g200 * q22;
    d.del3 = 3.0 * del1 * f330 * g300 * q33 * aonv;
    d.del1 = del1 * f311 * g310 * q31 * aonv;
    d.xlamo = std::fmod(mo + nodeo + argpo - theta, kTwoPi);
    d.xfact = mdot_ + xpidot - kRptim + d.dmdt + d.domdt + d.dnodt - no;
  }
}

void Sgp4::deep_space_secular(double t, double& em, double& argpm, double& inclm, double& mm,
                              double& nodem, double& nm, Sgp4ResonanceCache* cache) const {
  // V2006 dspace: the resonance is integrated with a fixed 720 min Euler-Maclaurin step from the
  // epoch (STR#3 DEEP, "DOT terms"); the result depends only on t. Without a cache every call
  // integrates from the epoch, so propagate() stays const; with the caller's cache it resumes
  // from the last step boundary, as the reference's satrec does.
  constexpr double fasx2 = 0.13130908;
  constexpr double fasx4 = 2.8843198;
  constexpr double fasx6 = 0.37448087;
  constexpr double g22 = 5.7686396;
  constexpr double g32 = 0.95240898;
  constexpr double g44 = 1.8014998;
  constexpr double g52 = 1.0508330;
  constexpr double g54 = 4.4108898;
  constexpr double stepp = 720.0;
  constexpr double step2 = 259200.0;  // stepp^2 / 2
  const DeepSpaceTerms& d = ds_;
  const double no = no_unkozai_;

  em = em + d.dedt * t;
  inclm = inclm + d.didt * t;
  argpm = argpm + d.domdt * t;
  nodem = nodem + d.dnodt * t;
  mm = mm + d.dmdt * t;
  if (d.resonance == 0) return;

  const double theta = fmod_two_pi(gsto_ + t * kRptim);
  const double delt = t > 0.0 ? stepp : -stepp;
  double atime = 0.0;
  double xni = no;
  double xli = d.xlamo;
  double xndt = 0.0, xldot = 0.0, xnddt = 0.0, ft = 0.0;
  // A caller's cache holds the integrator at a step boundary together with its rates there.
  // Resuming from it is only done when integrating from the epoch would pass through that
  // boundary (same direction, t not before it), so the arithmetic, and the result, are exactly
  // those of the integration from the epoch.
  bool have_rates = false;
  if (cache != nullptr && cache->valid && same_elements(cache->elements, elements_) &&
      (cache->atime_min == 0.0 || (delt > 0.0 ? cache->atime_min > 0.0 && t >= cache->atime_min
                                              : cache->atime_min < 0.0 && t <= cache->atime_min))) {
    atime = cache->atime_min;
    xli = cache->xli;
    xni = cache->xni;
    xndt = cache->xndt;
    xldot = cache->xldot;
    xnddt = cache->xnddt;
    have_rates = true;
  }
  const double argpo = elements_.arg_perigee_rad;
  // The dot terms are sums of sin/cos of (j*omega + k*lambda - g) for a few (j, k): expanded by
  // the angle-addition formulas from one sincos of lambda and one of omega (the constant phases'
  // sines and cosines are computed once), instead of twenty sin/cos calls per evaluation.
  struct Phase {
    double s, c;
  };
  static const Phase p22{std::sin(g22), std::cos(g22)}, p32{std::sin(g32), std::cos(g32)},
      p44{std::sin(g44), std::cos(g44)}, p52{std::sin(g52), std::cos(g52)},
      p54{std::sin(g54), std::cos(g54)}, px2{std::sin(fasx2), std::cos(fasx2)},
      px4{std::sin(2.0 * fasx4), std::cos(2.0 * fasx4)},
      px6{std::sin(3.0 * fasx6), std::cos(3.0 * fasx6)};
  // sin and cos of (angle - phase), the angle given by its sine and cosine.
  auto sin_minus = [](double sa, double ca, const Phase& p) { return sa * p.c - ca * p.s; };
  auto cos_minus = [](double sa, double ca, const Phase& p) { return ca * p.c + sa * p.s; };
  for (;; have_rates = false) {
    if (!have_rates) {
      const double sl = std::sin(xli);
      const double cl = std::cos(xli);
      const double s2l = 2.0 * sl * cl;
      const double c2l = cl * cl - sl * sl;
      if (d.resonance != 2) {
        // Synchronous: lambda - fasx2, 2 (lambda - fasx4), 3 (lambda - fasx6).
        const double s3l = sl * (3.0 - 4.0 * sl * sl);
        const double c3l = cl * (4.0 * cl * cl - 3.0);
        xndt = d.del1 * sin_minus(sl, cl, px2) + d.del2 * sin_minus(s2l, c2l, px4) +
               d.del3 * sin_minus(s3l, c3l, px6);
        xldot = xni + d.xfact;
        xnddt = d.del1 * cos_minus(sl, cl, px2) + 2.0 * d.del2 * cos_minus(s2l, c2l, px4) +
                3.0 * d.del3 * cos_minus(s3l, c3l, px6);
        xnddt = xnddt * xldot;
      } else {
        const double xomi = argpo + argpdot_ * atime;
        const double so = std::sin(xomi);
        const double co = std::cos(xomi);
        const double s2o = 2.0 * so * co;
        const double c2o = co * co - so * so;
        // The angle combinations of the half-day terms.
        const double s_2o_l = s2o * cl + c2o * sl, c_2o_l = c2o * cl - s2o * sl;        // 2w + l
        const double s_o_l = so * cl + co * sl, c_o_l = co * cl - so * sl;              // w + l
        const double s_l_o = sl * co - cl * so, c_l_o = cl * co + sl * so;              // l - w
        const double s_2o_2l = s2o * c2l + c2o * s2l, c_2o_2l = c2o * c2l - s2o * s2l;  // 2w + 2l
        const double s_o_2l = so * c2l + co * s2l, c_o_2l = co * c2l - so * s2l;        // w + 2l
        const double s_2l_o = s2l * co - c2l * so, c_2l_o = c2l * co + s2l * so;        // 2l - w
        xndt = d.d2201 * sin_minus(s_2o_l, c_2o_l, p22) + d.d2211 * sin_minus(sl, cl, p22) +
               d.d3210 * sin_minus(s_o_l, c_o_l, p32) + d.d3222 * sin_minus(s_l_o, c_l_o, p32) +
               d.d4410 * sin_minus(s_2o_2l, c_2o_2l, p44) + d.d4422 * sin_minus(s2l, c2l, p44) +
               d.d5220 * sin_minus(s_o_l, c_o_l, p52) + d.d5232 * sin_minus(s_l_o, c_l_o, p52) +
               d.d5421 * sin_minus(s_o_2l, c_o_2l, p54) + d.d5433 * sin_minus(s_2l_o, c_2l_o, p54);
        xldot = xni + d.xfact;
        xnddt =
            d.d2201 * cos_minus(s_2o_l, c_2o_l, p22) + d.d2211 * cos_minus(sl, cl, p22) +
            d.d3210 * cos_minus(s_o_l, c_o_l, p32) + d.d3222 * cos_minus(s_l_o, c_l_o, p32) +
            d.d5220 * cos_minus(s_o_l, c_o_l, p52) + d.d5232 * cos_minus(s_l_o, c_l_o, p52) +
            2.0 * (d.d4410 * cos_minus(s_2o_2l, c_2o_2l, p44) + d.d4422 * cos_minus(s2l, c2l, p44) +
                   d.d5421 * cos_minus(s_o_2l, c_o_2l, p54) +
                   d.d5433 * cos_minus(s_2l_o, c_2l_o, p54));
        xnddt = xnddt * xldot;
      }
    }
    if (std::fabs(t - atime) < stepp) {
      ft = t - atime;
      break;
    }
    xli = xli + xldot * delt + xndt * step2;
    xni = xni + xndt * delt + xnddt * step2;
    atime = atime + delt;
  }
  if (cache != nullptr) *cache = {true, elements_, atime, xli, xni, xndt, xldot, xnddt};
  nm = xni + xndt * ft + xnddt * ft * ft * 0.5;
  const double xl = xli + xldot * ft + xndt * ft * ft * 0.5;
  if (d.resonance != 1) {
    mm = xl - 2.0 * nodem + 2.0 * theta;
  } else {
    mm = xl - nodem - argpm + theta;
  }
  // V2006: nm = no + dndt with dndt = nm - no, i.e. nm itself.
}

void Sgp4::deep_space_periodic(double t, double& ep, double& inclp, double& nodep, double& argpp,
                               double& mp, double& sinip_out, double& cosip_out, double& sin_node,
                               double& cos_node, bool& node_sincos_known) const {
  // V2006 dpper (STR#3 DEEP, "DPPER"): lunar-solar long-period periodics at time t.
  const DeepSpaceTerms& d = ds_;
  double zm = d.zmos + kZns * t;
  SinCos sc_zm = SinCos{std::sin(zm), std::cos(zm)};
  // zf = zm + 2 e sin(zm) (equation of centre to first order): its sine and cosine by
  // rotated() from those of zm.
  double zf = zm + 2.0 * kZes * sc_zm.s;
  SinCos sc_zf = rotated(sc_zm, 2.0 * kZes * sc_zm.s, [&] { return zf; });
  double sinzf = sc_zf.s;
  double f2 = 0.5 * sinzf * sinzf - 0.25;
  double f3 = -0.5 * sinzf * sc_zf.c;
  const double ses = d.se2 * f2 + d.se3 * f3;
  const double sis = d.si2 * f2 + d.si3 * f3;
  const double sls = d.sl2 * f2 + d.sl3 * f3 + d.sl4 * sinzf;
  const double sghs = d.sgh2 * f2 + d.sgh3 * f3 + d.sgh4 * sinzf;
  const double shs = d.sh2 * f2 + d.sh3 * f3;
  zm = d.zmol + kZnl * t;
  sc_zm = SinCos{std::sin(zm), std::cos(zm)};
  zf = zm + 2.0 * kZel * sc_zm.s;
  sc_zf = rotated(sc_zm, 2.0 * kZel * sc_zm.s, [&] { return zf; });
  sinzf = sc_zf.s;
  f2 = 0.5 * sinzf * sinzf - 0.25;
  f3 = -0.5 * sinzf * sc_zf.c;
  const double sel = d.ee2 * f2 + d.e3 * f3;
  const double sil = d.xi2 * f2 + d.xi3 * f3;
  const double sll = d.xl2 * f2 + d.xl3 * f3 + d.xl4 * sinzf;
  const double sghl = d.xgh2 * f2 + d.xgh3 * f3 + d.xgh4 * sinzf;
  const double shll = d.xh2 * f2 + d.xh3 * f3;
  // V2006 keeps the periodics at epoch (peo, pinco, ...) at zero, so nothing is subtracted.
  const double pe = ses + sel;
  const double pinc = sis + sil;
  const double pl = sls + sll;
  double pgh = sghs + sghl;
  double ph = shs + shll;

  inclp = inclp + pinc;
  ep = ep + pe;
  // sin and cos of the perturbed inclination from those of the epoch one (the secular drift and
  // the periodics are small angles).
  const SinCos sc_inclp =
      rotated({sinio_, cosio_}, inclp - elements_.inclination_rad, [&] { return inclp; });
  const double sinip = sc_inclp.s;
  const double cosip = sc_inclp.c;
  sinip_out = sinip;
  cosip_out = cosip;
  node_sincos_known = false;
  // V2006: the choice between direct application and Lyddane's modification is made on the
  // perturbed inclination (0.2 rad = 11.46 deg), as GSFC does.
  if (inclp >= 0.2) {
    ph = ph / sinip;
    pgh = pgh - cosip * ph;
    argpp = argpp + pgh;
    nodep = nodep + ph;
    mp = mp + pl;
  } else {
    // Lyddane's modification for small inclinations: apply the node and inclination
    // perturbations to (sin i sin Omega, sin i cos Omega).
    const double sinop = std::sin(nodep);
    const double cosop = std::cos(nodep);
    double alfdp = sinip * sinop;
    double betdp = sinip * cosop;
    const double dalf = ph * cosop + pinc * cosip * sinop;
    const double dbet = -ph * sinop + pinc * cosip * cosop;
    alfdp = alfdp + dalf;
    betdp = betdp + dbet;
    nodep = fmod_two_pi(nodep);  // improved mode: no AFSPC shift of a negative node
    double xls = mp + argpp + cosip * nodep;
    const double dls = pl + pgh - pinc * nodep * sinip;
    xls = xls + dls;
    const double xnoh = nodep;
    nodep = std::atan2(alfdp, betdp);
    // Its sine and cosine, for the short-period terms (unchanged by the 2 pi shifts below).
    const double alf_bet_norm = std::sqrt(alfdp * alfdp + betdp * betdp);
    if (alf_bet_norm > 0.0) {
      sin_node = alfdp / alf_bet_norm;
      cos_node = betdp / alf_bet_norm;
      node_sincos_known = true;
    }
    // Keep the node on the branch of the unperturbed one (V2006 quadrant fix).
    if (std::fabs(xnoh - nodep) > kPi) {
      if (nodep < xnoh) {
        nodep = nodep + kTwoPi;
      } else {
        nodep = nodep - kTwoPi;
      }
    }
    mp = mp + pl;
    argpp = xls - mp - cosip * nodep;
  }
}

Sgp4State Sgp4::propagate(double t) const {
  return propagate(t, nullptr);
}

Sgp4State Sgp4::propagate(double t, Sgp4ResonanceCache& cache) const {
  return propagate(t, &cache);
}

Sgp4State Sgp4::propagate(double t, Sgp4ResonanceCache* cache) const {
  Sgp4State out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto fail = [&](Sgp4Error error) {
    out.error = error;
    out.position_km.setConstant(nan);
    out.velocity_kms.setConstant(nan);
    return out;
  };
  const Sgp4Elements& el = elements_;
  const double bstar = el.bstar_per_earth_radii;

  // Secular gravity and atmospheric drag (STR#3 sec. 6; V2006 sgp4).
  const double xmdf = el.mean_anomaly_rad + mdot_ * t;
  const double argpdf = el.arg_perigee_rad + argpdot_ * t;
  const double nodedf = el.raan_rad + nodedot_ * t;
  double argpm = argpdf;
  double mm = xmdf;
  const double t2 = t * t;
  double nodem = nodedf + nodecf_ * t2;
  double tempa = 1.0 - cc1_ * t;
  double tempe = bstar * cc4_ * t;
  double templ = t2cof_ * t2;
  // Near Earth, sin and cos of M at time t (found from these by rotated()) also give the first
  // iterate of Kepler's equation below.
  SinCos sc_xmdf{0.0, 1.0};
  if (!deep_space_) sc_xmdf = {std::sin(xmdf), std::cos(xmdf)};
  if (!simplified_drag_) {
    const double delomg = omgcof_ * t;
    const double delmtemp = 1.0 + eta_ * sc_xmdf.c;
    const double delm = xmcof_ * (delmtemp * delmtemp * delmtemp - delmo_);
    const double temp = delomg + delm;
    mm = xmdf + temp;
    // sin(mm) from the sincos of xmdf: the drag correction `temp` is small.
    const double sin_mm = rotated(sc_xmdf, temp, [&] { return mm; }).s;
    argpm = argpdf - temp;
    const double t3 = t2 * t;
    const double t4 = t3 * t;
    tempa = tempa - d2_ * t2 - d3_ * t3 - d4_ * t4;
    tempe = tempe + bstar * cc5_ * (sin_mm - sinmao_);
    templ = templ + t3cof_ * t3 + t4 * (t4cof_ + t * t5cof_);
  }
  double nm = no_unkozai_;
  double em = el.eccentricity;
  double inclm = el.inclination_rad;
  if (deep_space_) deep_space_secular(t, em, argpm, inclm, mm, nodem, nm, cache);

  if (init_error_ != Sgp4Error::None) return fail(init_error_);
  if (!(nm > 0.0)) return fail(Sgp4Error::MeanMotion);  // written to catch NaN too
  // Without resonance nm is still no_unkozai_, whose (xke / n)^(2/3) is ao_: skip the cube root.
  const double am =
      (deep_space_ && ds_.resonance != 0 ? pow_two_thirds(kXke / nm) : ao_) * tempa * tempa;
  nm = kXke / (am * std::sqrt(am));
  em = em - tempe;
  if (!(em < 1.0 && em >= -0.001)) return fail(Sgp4Error::MeanEccentricity);
  if (em < 1.0e-6) em = 1.0e-6;
  mm = mm + no_unkozai_ * templ;
  const double mm_before_wrap = mm;
  double xlm = mm + argpm + nodem;
  nodem = fmod_two_pi(nodem);
  argpm = fmod_two_pi(argpm);
  xlm = fmod_two_pi(xlm);
  mm = fmod_two_pi(xlm - argpm - nodem);

  double ep = em;
  double xincp = inclm;
  double argpp = argpm;
  double nodep = nodem;
  double mp = mm;
  double sinip = sinio_;
  double cosip = cosio_;
  double con41 = con41_;
  double x1mth2 = x1mth2_;
  double x7thm1 = x7thm1_;
  double xlcof = xlcof_;
  double aycof = aycof_;
  // sin and cos of the node, when the Lyddane branch of the lunar-solar periodics has them.
  SinCos sc_node{0.0, 1.0};
  bool node_sincos_known = false;
  if (deep_space_) {
    // The periodics return sin and cos of the perturbed inclination (and of the node in the
    // Lyddane branch), which are reused below instead of being computed again.
    deep_space_periodic(t, ep, xincp, nodep, argpp, mp, sinip, cosip, sc_node.s, sc_node.c,
                        node_sincos_known);
    if (xincp < 0.0) {  // V2006: a negative inclination flips the node and perigee
      xincp = -xincp;
      sinip = -sinip;  // sin(-i) = -sin(i) exactly; cos(-i) = cos(i)
      nodep = nodep + kPi;
      sc_node = {-sc_node.s, -sc_node.c};  // node + pi
      argpp = argpp - kPi;
    }
    if (!(ep >= 0.0 && ep <= 1.0)) return fail(Sgp4Error::PerturbedEccentricity);
    // The long-period and short-period coefficients follow the perturbed inclination.
    aycof = -0.5 * kJ3OverJ2 * sinip;
    const double one_plus_cos = std::fabs(cosip + 1.0) > kTemp4 ? 1.0 + cosip : kTemp4;
    xlcof = -0.25 * kJ3OverJ2 * sinip * (3.0 + 5.0 * cosip) / one_plus_cos;
    const double cosisq = cosip * cosip;
    con41 = 3.0 * cosisq - 1.0;
    x1mth2 = 1.0 - cosisq;
    x7thm1 = 7.0 * cosisq - 1.0;
  }

  // Long-period periodics (J3), in (a_xN, a_yN) = e (cos, sin) of the argument of perigee.
  const SinCos sc_argpp{std::sin(argpp), std::cos(argpp)};
  const double axnl = ep * sc_argpp.c;
  double temp = 1.0 / (am * (1.0 - ep * ep));
  const double aynl = ep * sc_argpp.s + temp * aycof;
  const double delta_xl = temp * xlcof * axnl;
  const double xl = mp + argpp + nodep + delta_xl;

  // Kepler's equation for E + omega (STR#3), Newton steps clamped to 0.95 rad, at most 10.
  const double u = fmod_two_pi(xl - nodep);
  // The first iterate is u = M + omega + delta_xl (mod 2 pi). Near Earth its sine and cosine
  // follow from those of M (rotated by the drag terms since xmdf) and of omega by the
  // angle-addition formulas, then rotated by the small long-period term delta_xl; deep space,
  // where the lunar-solar terms moved M and omega, calls sin and cos.
  SinCos sc_u_first{0.0, 1.0};
  if (!deep_space_) {
    const SinCos sc_mp = rotated(sc_xmdf, mm_before_wrap - xmdf, [&] { return mp; });
    const SinCos sc_m_plus_w{sc_mp.s * sc_argpp.c + sc_mp.c * sc_argpp.s,
                             sc_mp.c * sc_argpp.c - sc_mp.s * sc_argpp.s};
    sc_u_first = rotated(sc_m_plus_w, delta_xl, [&] { return u; });
  } else {
    sc_u_first = {std::sin(u), std::cos(u)};
  }
  // The sine and cosine of each new iterate come from the previous ones by rotated(): the steps
  // shrink quadratically, so after the first one or two they are small and no sincos is needed.
  // As in the reference, the loop ends with the sine and cosine of the last iterate that was
  // tested (or, stopping early, of one the reference would only confirm).
  double eo1 = u;
  SinCos sc_eo1 = sc_u_first;
  for (int iteration = 1;; ++iteration) {
    double tem5 = 1.0 - sc_eo1.c * axnl - sc_eo1.s * aynl;
    tem5 = (u - aynl * sc_eo1.c + axnl * sc_eo1.s - eo1) / tem5;
    if (std::fabs(tem5) >= 0.95) tem5 = tem5 > 0.0 ? 0.95 : -0.95;
    eo1 = eo1 + tem5;
    if (!(std::fabs(tem5) >= 1.0e-12) || iteration >= 10) break;
    sc_eo1 = rotated(sc_eo1, tem5, [&] { return eo1; });
    // Newton's next step is about f''/(2 f') tem5^2 with |f''| <= e and f' >= 1 - e: when that
    // is 20 times below the 1e-12 tolerance, the reference's next pass would only confirm
    // convergence, leaving these sine and cosine as they are, so stop here.
    if (iteration < 9 && tem5 * tem5 * ep < 1.0e-13 * (1.0 - ep)) break;
  }
  const double sineo1 = sc_eo1.s;
  const double coseo1 = sc_eo1.c;

  // Short-period preliminary quantities.
  const double ecose = axnl * coseo1 + aynl * sineo1;
  const double esine = axnl * sineo1 - aynl * coseo1;
  const double el2 = axnl * axnl + aynl * aynl;
  const double pl = am * (1.0 - el2);
  if (!(pl >= 0.0)) return fail(Sgp4Error::SemiLatusRectum);
  const double rl = am * (1.0 - ecose);
  const double rdotl = std::sqrt(am) * esine / rl;
  const double rvdotl = std::sqrt(pl) / rl;
  const double betal = std::sqrt(1.0 - el2);
  temp = esine / (1.0 + betal);
  const double sinu = am / rl * (sineo1 - aynl - axnl * temp);
  const double cosu = am / rl * (coseo1 - axnl + aynl * temp);
  const double sin2u = (cosu + cosu) * sinu;
  const double cos2u = 1.0 - 2.0 * sinu * sinu;
  temp = 1.0 / pl;
  const double temp1 = 0.5 * kJ2 * temp;
  const double temp2 = temp1 * temp;

  // Short-period periodics (J2).
  const double mrt = rl * (1.0 - 1.5 * temp2 * betal * con41) + 0.5 * temp1 * x1mth2 * cos2u;
  const double delta_su = -0.25 * temp2 * x7thm1 * sin2u;
  const double delta_node = 1.5 * temp2 * cosip * sin2u;
  const double delta_inc = 1.5 * temp2 * cosip * sinip * cos2u;
  const double xnode = nodep + delta_node;
  const double xinc = xincp + delta_inc;
  const double mvt = rdotl - nm * temp1 * x1mth2 * sin2u / kXke;
  const double rvdot = rvdotl + nm * temp1 * (x1mth2 * cos2u + 1.5 * con41) / kXke;

  // Orientation vectors: U along the position, V along the transverse direction.
  // The short-period corrections are small angles: sin and cos of u, the node and the
  // inclination follow from those of the uncorrected angles by rotated(), where the reference
  // takes u = atan2(sinu, cosu) and calls sin and cos of each corrected angle.
  const double sinu_norm = std::sqrt(sinu * sinu + cosu * cosu);
  const SinCos sc_u =
      sinu_norm > 0.0 ? SinCos{sinu / sinu_norm, cosu / sinu_norm} : SinCos{0.0, 1.0};
  const SinCos sc_su = rotated(sc_u, delta_su, [&] { return std::atan2(sinu, cosu) + delta_su; });
  const SinCos sc_xnode = node_sincos_known ? rotated(sc_node, delta_node, [&] { return xnode; })
                                            : SinCos{std::sin(xnode), std::cos(xnode)};
  const SinCos sc_xinc = rotated({sinip, cosip}, delta_inc, [&] { return xinc; });
  const double sinsu = sc_su.s;
  const double cossu = sc_su.c;
  const double snod = sc_xnode.s;
  const double cnod = sc_xnode.c;
  const double sini = sc_xinc.s;
  const double cosi = sc_xinc.c;
  const double xmx = -snod * cosi;
  const double xmy = cnod * cosi;
  const double ux = xmx * sinsu + cnod * cossu;
  const double uy = xmy * sinsu + snod * cossu;
  const double uz = sini * sinsu;
  const double vx = xmx * cossu - cnod * sinsu;
  const double vy = xmy * cossu - snod * sinsu;
  const double vz = sini * cossu;

  const double mr = mrt * kRe_km;
  out.position_km = {mr * ux, mr * uy, mr * uz};
  out.velocity_kms = {(mvt * ux + rvdot * vx) * kVelocityKmps,
                      (mvt * uy + rvdot * vy) * kVelocityKmps,
                      (mvt * uz + rvdot * vz) * kVelocityKmps};
  if (mrt < 1.0) out.error = Sgp4Error::Decayed;  // state kept, as the reference does
  return out;
}

}  // namespace argus::astro
