// Orbital elements and Kepler's equation.
#include "argus/astro/elements.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace argus::astro {
namespace {

constexpr double kPi = constants::kPi;
constexpr double kTwoPi = 2.0 * constants::kPi;
// Below these, e and sin(i) are treated as zero (the undefined angles are set to zero). 1e-11
// of eccentricity is 0.07 mm of radius difference on a LEO orbit.
constexpr double kCircularEccentricity = 1e-11;
constexpr double kEquatorialSinInclination = 1e-11;
// |e - 1| below this is parabolic: no finite semi-major axis.
constexpr double kParabolicBand = 1e-10;

double wrap_two_pi(double angle_rad) {
  double wrapped = std::fmod(angle_rad, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  return wrapped >= kTwoPi ? 0.0 : wrapped;
}

// Angle from `a` to `b` measured positively about the unit normal `w`.
double angle_about(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& w) {
  return std::atan2(w.dot(a.cross(b)), a.dot(b));
}

// Moves `angle` by whole turns to the revolution of `reference` (anomaly conversions are done
// on (-pi, pi] and put back where the caller's angle was).
double on_revolution_of(double angle, double reference) {
  return angle + kTwoPi * std::round((reference - angle) / kTwoPi);
}

void check_eccentricity(double e, const char* function) {
  if (!(e >= 0.0) || !std::isfinite(e)) {
    throw ElementsError(std::string(function) + ": eccentricity must be finite and >= 0, got " +
                        std::to_string(e));
  }
}

void check_elliptic(double e, const char* function) {
  check_eccentricity(e, function);
  if (e >= 1.0) {
    throw ElementsError(std::string(function) +
                        ": needs an ellipse (e < 1), got e = " + std::to_string(e));
  }
}

void check_hyperbolic(double e, const char* function) {
  if (!(e > 1.0) || !std::isfinite(e)) {
    throw ElementsError(std::string(function) +
                        ": needs a hyperbola (e > 1), got e = " + std::to_string(e));
  }
}

// x - sin x and sinh x - x without cancellation for small |x| (Taylor series), so that the
// near-parabolic Kepler equations keep their precision near periapsis (Danby, sect. 6.9).
double x_minus_sin(double x) {
  if (std::abs(x) >= 0.5) return x - std::sin(x);
  const double x2 = x * x;
  double term = x * x2 / 6.0;
  double sum = 0.0;
  for (int k = 1; k < 20 && std::abs(term) > 1e-18 * std::abs(sum); ++k) {
    sum += term;
    term *= -x2 / ((2.0 * k + 2.0) * (2.0 * k + 3.0));
  }
  return sum;
}

double sinh_minus_x(double x) {
  if (std::abs(x) >= 0.5) return std::sinh(x) - x;
  const double x2 = x * x;
  double term = x * x2 / 6.0;
  double sum = 0.0;
  for (int k = 1; k < 20 && std::abs(term) > 1e-18 * std::abs(sum); ++k) {
    sum += term;
    term *= x2 / ((2.0 * k + 2.0) * (2.0 * k + 3.0));
  }
  return sum;
}

struct EquinoctialFrame {
  Eigen::Vector3d f;
  Eigen::Vector3d g;
};

// Unit vectors of the equinoctial frame in the inertial frame (Broucke and Cefola 1972, prograde
// factor +1): f, g span the orbit plane, f is turned back from the node by Omega.
EquinoctialFrame equinoctial_frame(double hx, double hy) {
  const double k = 1.0 / (1.0 + hx * hx + hy * hy);
  EquinoctialFrame frame;
  frame.f = k * Eigen::Vector3d(1.0 - hy * hy + hx * hx, 2.0 * hx * hy, -2.0 * hy);
  frame.g = k * Eigen::Vector3d(2.0 * hx * hy, 1.0 + hy * hy - hx * hx, 2.0 * hx);
  return frame;
}

// Kepler's equation in equinoctial form, lambda = F + ey cos F - ex sin F, for the eccentric
// longitude F (Newton; F' = r / a > 0).
double eccentric_longitude(double mean_longitude, double ex, double ey) {
  double f = mean_longitude;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double c = std::cos(f);
    const double s = std::sin(f);
    const double step = (f + ey * c - ex * s - mean_longitude) / (1.0 - ey * s - ex * c);
    f -= step;
    if (std::abs(step) < 1e-15 * std::max(1.0, std::abs(f))) return f;
  }
  throw ElementsError("equinoctial Kepler equation did not converge (e = " +
                      std::to_string(std::hypot(ex, ey)) + ")");
}

}  // namespace

// --- Keplerian ------------------------------------------------------------------------------

KeplerianElements keplerian_from_cartesian(const Vector6d& rv, double mu) {
  // Vallado 4th ed., alg. 9 (RV2COE), with the angles taken by atan2 in the orbit plane.
  const Eigen::Vector3d r = rv.head<3>();
  const Eigen::Vector3d v = rv.tail<3>();
  const double r_norm = r.norm();
  const Eigen::Vector3d h = r.cross(v);
  const double h_norm = h.norm();
  if (!(r_norm > 0.0) || !(h_norm > 1e-14 * r_norm * v.norm()) || !std::isfinite(h_norm)) {
    throw ElementsError("keplerian_from_cartesian: rectilinear or invalid state (|r x v| = " +
                        std::to_string(h_norm) + ")");
  }
  const Eigen::Vector3d w = h / h_norm;
  const Eigen::Vector3d e_vec = ((v.squaredNorm() - mu / r_norm) * r - r.dot(v) * v) / mu;
  const double e = e_vec.norm();
  const double energy = 0.5 * v.squaredNorm() - mu / r_norm;
  if (std::abs(e - 1.0) < kParabolicBand) {
    throw ElementsError("keplerian_from_cartesian: parabolic orbit (e = 1) has no semi-major axis");
  }
  KeplerianElements out;
  out.semi_major_axis_m = -mu / (2.0 * energy);
  out.eccentricity = e;
  out.inclination_rad = std::atan2(std::hypot(h.x(), h.y()), h.z());
  const Eigen::Vector3d node(-h.y(), h.x(), 0.0);
  const bool equatorial = node.norm() < kEquatorialSinInclination * h_norm;
  const bool circular = e < kCircularEccentricity;
  const Eigen::Vector3d reference = equatorial ? Eigen::Vector3d::UnitX() : node;
  out.raan_rad = equatorial ? 0.0 : wrap_two_pi(std::atan2(node.y(), node.x()));
  out.arg_periapsis_rad = circular ? 0.0 : wrap_two_pi(angle_about(reference, e_vec, w));
  out.true_anomaly_rad =
      wrap_two_pi(circular ? angle_about(reference, r, w) : angle_about(e_vec, r, w));
  return out;
}

Vector6d cartesian_from_keplerian(const KeplerianElements& k, double mu) {
  // Vallado 4th ed., alg. 10 (COE2RV): perifocal position and velocity, rotated by
  // R3(-Omega) R1(-i) R3(-omega).
  const double e = k.eccentricity;
  check_eccentricity(e, "cartesian_from_keplerian");
  if (std::abs(e - 1.0) < kParabolicBand) {
    throw ElementsError("cartesian_from_keplerian: parabolic elements need p, not a");
  }
  const double a = k.semi_major_axis_m;
  if (!std::isfinite(a) || (e < 1.0 && !(a > 0.0)) || (e > 1.0 && !(a < 0.0))) {
    throw ElementsError("cartesian_from_keplerian: semi-major axis " + std::to_string(a) +
                        " m does not fit e = " + std::to_string(e));
  }
  const double p = a * (1.0 - e * e);
  const double cos_nu = std::cos(k.true_anomaly_rad);
  const double sin_nu = std::sin(k.true_anomaly_rad);
  const double denominator = 1.0 + e * cos_nu;
  if (!(denominator > 0.0)) {
    throw ElementsError("cartesian_from_keplerian: true anomaly beyond the hyperbola's asymptote");
  }
  const double radius = p / denominator;
  const double speed_scale = std::sqrt(mu / p);
  const double x_pf = radius * cos_nu;
  const double y_pf = radius * sin_nu;
  const double vx_pf = -speed_scale * sin_nu;
  const double vy_pf = speed_scale * (e + cos_nu);

  const double co = std::cos(k.raan_rad);
  const double so = std::sin(k.raan_rad);
  const double cw = std::cos(k.arg_periapsis_rad);
  const double sw = std::sin(k.arg_periapsis_rad);
  const double ci = std::cos(k.inclination_rad);
  const double si = std::sin(k.inclination_rad);
  const Eigen::Vector3d p_hat(co * cw - so * sw * ci, so * cw + co * sw * ci, sw * si);
  const Eigen::Vector3d q_hat(-co * sw - so * cw * ci, -so * sw + co * cw * ci, cw * si);
  Vector6d out;
  out << x_pf * p_hat + y_pf * q_hat, vx_pf * p_hat + vy_pf * q_hat;
  return out;
}

// --- equinoctial ----------------------------------------------------------------------------

EquinoctialElements equinoctial_from_cartesian(const Vector6d& rv, double mu) {
  const Eigen::Vector3d r = rv.head<3>();
  const Eigen::Vector3d v = rv.tail<3>();
  const double r_norm = r.norm();
  const Eigen::Vector3d h = r.cross(v);
  const double h_norm = h.norm();
  if (!(r_norm > 0.0) || !(h_norm > 1e-14 * r_norm * v.norm()) || !std::isfinite(h_norm)) {
    throw ElementsError("equinoctial_from_cartesian: rectilinear or invalid state");
  }
  const double energy = 0.5 * v.squaredNorm() - mu / r_norm;
  if (!(energy < 0.0)) {
    throw ElementsError("equinoctial_from_cartesian: not an ellipse (energy " +
                        std::to_string(energy) + " J/kg)");
  }
  const Eigen::Vector3d w = h / h_norm;
  if (1.0 + w.z() < 1e-12) {
    throw ElementsError("equinoctial_from_cartesian: retrograde equatorial orbit (i = 180 deg)");
  }
  EquinoctialElements out;
  out.semi_major_axis_m = -mu / (2.0 * energy);
  // hx = tan(i/2) cos(Omega), hy = tan(i/2) sin(Omega) from w = (sin i sin Omega,
  // -sin i cos Omega, cos i).
  out.hx = -w.y() / (1.0 + w.z());
  out.hy = w.x() / (1.0 + w.z());
  const EquinoctialFrame frame = equinoctial_frame(out.hx, out.hy);
  const Eigen::Vector3d e_vec = v.cross(h) / mu - r / r_norm;
  out.ex = e_vec.dot(frame.f);
  out.ey = e_vec.dot(frame.g);
  // Eccentric longitude F from the in-plane coordinates, inverting
  // X = a[(1 - ey^2 b) cos F + ex ey b sin F - ex], Y = a[(1 - ex^2 b) sin F + ex ey b cos F - ey]
  // with b = 1 / (1 + sqrt(1 - ex^2 - ey^2)); the determinant of that map is sqrt(1 - e^2).
  const double x = r.dot(frame.f);
  const double y = r.dot(frame.g);
  const double s = std::sqrt(1.0 - out.ex * out.ex - out.ey * out.ey);
  const double b = 1.0 / (1.0 + s);
  const double a = out.semi_major_axis_m;
  const double cos_f =
      out.ex + ((1.0 - out.ex * out.ex * b) * x - out.ex * out.ey * b * y) / (a * s);
  const double sin_f =
      out.ey + ((1.0 - out.ey * out.ey * b) * y - out.ex * out.ey * b * x) / (a * s);
  const double f = std::atan2(sin_f, cos_f);
  out.mean_longitude_rad = wrap_two_pi(f + out.ey * std::cos(f) - out.ex * std::sin(f));
  return out;
}

Vector6d cartesian_from_equinoctial(const EquinoctialElements& q, double mu) {
  const double a = q.semi_major_axis_m;
  const double e2 = q.ex * q.ex + q.ey * q.ey;
  if (!(a > 0.0) || !(e2 < 1.0) || !std::isfinite(a)) {
    throw ElementsError("cartesian_from_equinoctial: needs a > 0 and e < 1");
  }
  const double f = eccentric_longitude(q.mean_longitude_rad, q.ex, q.ey);
  const double cos_f = std::cos(f);
  const double sin_f = std::sin(f);
  const double s = std::sqrt(1.0 - e2);
  const double b = 1.0 / (1.0 + s);
  const double x = a * ((1.0 - q.ey * q.ey * b) * cos_f + q.ex * q.ey * b * sin_f - q.ex);
  const double y = a * ((1.0 - q.ex * q.ex * b) * sin_f + q.ex * q.ey * b * cos_f - q.ey);
  const double radius = a * (1.0 - q.ex * cos_f - q.ey * sin_f);
  // dF/dt = n a / r, from d(lambda)/dt = n.
  const double rate = std::sqrt(mu / a) / radius * a;  // n a^2 / r
  const double x_dot = rate * (q.ex * q.ey * b * cos_f - (1.0 - q.ey * q.ey * b) * sin_f);
  const double y_dot = rate * ((1.0 - q.ex * q.ex * b) * cos_f - q.ex * q.ey * b * sin_f);
  const EquinoctialFrame frame = equinoctial_frame(q.hx, q.hy);
  Vector6d out;
  out << x * frame.f + y * frame.g, x_dot * frame.f + y_dot * frame.g;
  return out;
}

EquinoctialElements equinoctial_from_keplerian(const KeplerianElements& k) {
  check_elliptic(k.eccentricity, "equinoctial_from_keplerian");
  if (std::abs(std::cos(k.inclination_rad) + 1.0) < 1e-15) {
    throw ElementsError("equinoctial_from_keplerian: retrograde equatorial orbit (i = 180 deg)");
  }
  const double longitude_of_periapsis = k.arg_periapsis_rad + k.raan_rad;
  const double t = std::tan(0.5 * k.inclination_rad);
  EquinoctialElements q;
  q.semi_major_axis_m = k.semi_major_axis_m;
  q.ex = k.eccentricity * std::cos(longitude_of_periapsis);
  q.ey = k.eccentricity * std::sin(longitude_of_periapsis);
  q.hx = t * std::cos(k.raan_rad);
  q.hy = t * std::sin(k.raan_rad);
  q.mean_longitude_rad = wrap_two_pi(mean_from_true_anomaly(k.true_anomaly_rad, k.eccentricity) +
                                     longitude_of_periapsis);
  return q;
}

KeplerianElements keplerian_from_equinoctial(const EquinoctialElements& q) {
  KeplerianElements k;
  k.semi_major_axis_m = q.semi_major_axis_m;
  k.eccentricity = std::hypot(q.ex, q.ey);
  check_elliptic(k.eccentricity, "keplerian_from_equinoctial");
  const double tan_half_i = std::hypot(q.hx, q.hy);
  k.inclination_rad = 2.0 * std::atan(tan_half_i);
  // Same special-case conventions as keplerian_from_cartesian.
  const bool equatorial = std::sin(k.inclination_rad) < kEquatorialSinInclination;
  const bool circular = k.eccentricity < kCircularEccentricity;
  k.raan_rad = equatorial ? 0.0 : wrap_two_pi(std::atan2(q.hy, q.hx));
  const double longitude_of_periapsis = std::atan2(q.ey, q.ex);
  if (circular) {
    k.arg_periapsis_rad = 0.0;
    k.true_anomaly_rad = wrap_two_pi(q.mean_longitude_rad - k.raan_rad);
  } else {
    k.arg_periapsis_rad = wrap_two_pi(longitude_of_periapsis - k.raan_rad);
    k.true_anomaly_rad = wrap_two_pi(
        true_from_mean_anomaly(q.mean_longitude_rad - longitude_of_periapsis, k.eccentricity));
  }
  return k;
}

// --- elliptic anomalies ---------------------------------------------------------------------

double eccentric_from_true_anomaly(double nu, double e) {
  check_elliptic(e, "eccentric_from_true_anomaly");
  const double ecc = std::atan2(std::sqrt(1.0 - e * e) * std::sin(nu), e + std::cos(nu));
  return on_revolution_of(ecc, nu);
}

double true_from_eccentric_anomaly(double ecc, double e) {
  check_elliptic(e, "true_from_eccentric_anomaly");
  const double nu = std::atan2(std::sqrt(1.0 - e * e) * std::sin(ecc), std::cos(ecc) - e);
  return on_revolution_of(nu, ecc);
}

double mean_from_eccentric_anomaly(double ecc, double e) {
  check_elliptic(e, "mean_from_eccentric_anomaly");
  return ecc - e * std::sin(ecc);
}

double eccentric_from_mean_anomaly(double mean, double e) {
  check_elliptic(e, "eccentric_from_mean_anomaly");
  if (!std::isfinite(mean)) throw ElementsError("eccentric_from_mean_anomaly: non-finite M");
  // Reduce to [-pi, pi], start from Danby's E0 = M + 0.85 e sign(sin M) (Danby, Fundamentals of
  // Celestial Mechanics, 2nd ed., sect. 6.6), Newton to machine precision.
  const double m = std::remainder(mean, kTwoPi);
  double ecc = m + 0.85 * e * (std::sin(m) >= 0.0 ? 1.0 : -1.0);
  // E - e sin E written as (E - sin E) + (1 - e) sin E, exact near E = 0 when e is near 1.
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double residual = x_minus_sin(ecc) + (1.0 - e) * std::sin(ecc) - m;
    const double step = residual / (1.0 - e * std::cos(ecc));
    ecc -= step;
    if (std::abs(step) < 1e-15 * std::max(1.0, std::abs(ecc))) return ecc + (mean - m);
  }
  throw ElementsError("Kepler's equation did not converge (M = " + std::to_string(mean) +
                      ", e = " + std::to_string(e) + ")");
}

// --- hyperbolic anomalies -------------------------------------------------------------------

double hyperbolic_from_true_anomaly(double nu, double e) {
  check_hyperbolic(e, "hyperbolic_from_true_anomaly");
  const double nu_reduced = std::remainder(nu, kTwoPi);
  if (!(1.0 + e * std::cos(nu_reduced) > 0.0)) {
    throw ElementsError("hyperbolic_from_true_anomaly: true anomaly beyond the asymptote");
  }
  return 2.0 * std::atanh(std::sqrt((e - 1.0) / (e + 1.0)) * std::tan(0.5 * nu_reduced));
}

double true_from_hyperbolic_anomaly(double hyp, double e) {
  check_hyperbolic(e, "true_from_hyperbolic_anomaly");
  return 2.0 * std::atan(std::sqrt((e + 1.0) / (e - 1.0)) * std::tanh(0.5 * hyp));
}

double mean_from_hyperbolic_anomaly(double hyp, double e) {
  check_hyperbolic(e, "mean_from_hyperbolic_anomaly");
  return e * std::sinh(hyp) - hyp;
}

double hyperbolic_from_mean_anomaly(double mean, double e) {
  check_hyperbolic(e, "hyperbolic_from_mean_anomaly");
  if (!std::isfinite(mean)) throw ElementsError("hyperbolic_from_mean_anomaly: non-finite M");
  // e sinh H - H is odd and, for H > 0, increasing and convex, so Newton from a start above the
  // root descends monotonically. Since e sinh H - H >= (e - 1) sinh H and >= H^3 / 6, the root
  // lies below both asinh(M / (e - 1)) and cbrt(6 M).
  const double m = std::abs(mean);
  double hyp = std::min(std::asinh(m / (e - 1.0)), std::cbrt(6.0 * m));
  // e sinh H - H written as (sinh H - H) + (e - 1) sinh H, exact near H = 0 when e is near 1.
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double residual = sinh_minus_x(hyp) + (e - 1.0) * std::sinh(hyp) - m;
    const double step = residual / ((e - 1.0) * std::cosh(hyp) + (std::cosh(hyp) - 1.0));
    hyp -= step;
    if (std::abs(step) < 1e-15 * std::max(1.0, std::abs(hyp))) return std::copysign(hyp, mean);
  }
  throw ElementsError("hyperbolic Kepler equation did not converge (M = " + std::to_string(mean) +
                      ", e = " + std::to_string(e) + ")");
}

// --- parabolic anomalies --------------------------------------------------------------------

double parabolic_from_true_anomaly(double nu) {
  const double nu_reduced = std::remainder(nu, kTwoPi);
  if (std::abs(nu_reduced) >= kPi) {
    throw ElementsError("parabolic_from_true_anomaly: true anomaly of 180 deg is at infinity");
  }
  return std::tan(0.5 * nu_reduced);
}

double true_from_parabolic_anomaly(double b) {
  return 2.0 * std::atan(b);
}

double mean_from_parabolic_anomaly(double b) {
  return b + b * b * b / 3.0;
}

double parabolic_from_mean_anomaly(double mean) {
  if (!std::isfinite(mean)) throw ElementsError("parabolic_from_mean_anomaly: non-finite M");
  // B^3 + 3 B - 3 M = 0 with B = z - 1/z gives z^3 = (3M + sqrt(9 M^2 + 4)) / 2 (Cardano); for
  // M >= 0 no cancellation, odd symmetry for M < 0; one Newton step polishes small |B|.
  const double m = std::abs(mean);
  const double z = std::cbrt(0.5 * (3.0 * m + std::sqrt(9.0 * m * m + 4.0)));
  double b = z - 1.0 / z;
  b -= (b + b * b * b / 3.0 - m) / (1.0 + b * b);
  return std::copysign(b, mean);
}

// --- any conic ------------------------------------------------------------------------------

double mean_from_true_anomaly(double nu, double e) {
  check_eccentricity(e, "mean_from_true_anomaly");
  if (e < 1.0) return mean_from_eccentric_anomaly(eccentric_from_true_anomaly(nu, e), e);
  if (e == 1.0) return mean_from_parabolic_anomaly(parabolic_from_true_anomaly(nu));
  return mean_from_hyperbolic_anomaly(hyperbolic_from_true_anomaly(nu, e), e);
}

double true_from_mean_anomaly(double mean, double e) {
  check_eccentricity(e, "true_from_mean_anomaly");
  if (e < 1.0) return true_from_eccentric_anomaly(eccentric_from_mean_anomaly(mean, e), e);
  if (e == 1.0) return true_from_parabolic_anomaly(parabolic_from_mean_anomaly(mean));
  return true_from_hyperbolic_anomaly(hyperbolic_from_mean_anomaly(mean, e), e);
}

// --- size and timing ------------------------------------------------------------------------

double mean_motion_radps(double semi_major_axis_m, double mu) {
  const double a = std::abs(semi_major_axis_m);
  if (!(a > 0.0) || !std::isfinite(a)) {
    throw ElementsError("mean_motion_radps: bad semi-major axis " +
                        std::to_string(semi_major_axis_m));
  }
  return std::sqrt(mu / (a * a * a));
}

double period_s(double semi_major_axis_m, double mu) {
  if (!(semi_major_axis_m > 0.0)) {
    throw ElementsError("period_s: an open orbit (a = " + std::to_string(semi_major_axis_m) +
                        " m) has no period");
  }
  return kTwoPi / mean_motion_radps(semi_major_axis_m, mu);
}

double periapsis_radius_m(double semi_major_axis_m, double eccentricity) {
  return semi_major_axis_m * (1.0 - eccentricity);
}

double apoapsis_radius_m(double semi_major_axis_m, double eccentricity) {
  if (eccentricity >= 1.0) return std::numeric_limits<double>::infinity();
  return semi_major_axis_m * (1.0 + eccentricity);
}

}  // namespace argus::astro
