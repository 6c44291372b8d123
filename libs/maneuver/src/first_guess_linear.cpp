// Seed 001's linearised relations about a circular orbit: the impulsive system (1) and its
// sweep, the long-burn relations (2)-(13). Pure functions of dimensionless deviations; the
// mapping from real states lives in first_guess.cpp.
#include <algorithm>
#include <cmath>

#include "argus/maneuver/first_guess.hpp"

namespace argus::maneuver {
namespace {

constexpr double kPi = astro::constants::kPi;
constexpr double kTwoPi = 2.0 * kPi;

// Travel-angle contributions of one impulse (RTN, units of V0) at travel angle dphi to the six
// deviations of (1).
void add_impulse(double dphi, const Eigen::Vector3d& dv, Eigen::Matrix<double, 6, 1>& out) {
  const double s = std::sin(dphi);
  const double c = std::cos(dphi);
  out(0) += dv.x() * s + 2.0 * dv.y() * (1.0 - c);
  out(1) += dv.x() * c + 2.0 * dv.y() * s;
  out(2) += -dv.x() * s - dv.y() * (1.0 - 2.0 * c);
  out(3) += -2.0 * dv.x() * (1.0 - c) - dv.y() * (3.0 * dphi - 4.0 * s);
  out(4) += dv.z() * s;
  out(5) += dv.z() * c;
}

}  // namespace

Eigen::Matrix<double, 6, 1> linear_deviations_from_impulses(double dphi1_rad,
                                                            const Eigen::Vector3d& dv1,
                                                            double dphi2_rad,
                                                            const Eigen::Vector3d& dv2) {
  Eigen::Matrix<double, 6, 1> out = Eigen::Matrix<double, 6, 1>::Zero();
  add_impulse(dphi1_rad, dv1, out);  // seed 001, eq. (1), i = 1
  add_impulse(dphi2_rad, dv2, out);  // seed 001, eq. (1), i = 2
  return out;
}

std::optional<ImpulsePair> solve_two_impulses(const OrbitDeviations& deviations, double dphi1_rad,
                                              double dphi2_rad) {
  // In-plane block of (1): unknowns (dVr1, dVt1, dVr2, dVt2); the columns are (1)'s coefficients.
  Eigen::Matrix4d a;
  const double phis[2] = {dphi1_rad, dphi2_rad};
  for (Eigen::Index i = 0; i < 2; ++i) {
    const double p = phis[i];
    const double s = std::sin(p);
    const double c = std::cos(p);
    a.col(2 * i) << s, c, -s, -2.0 * (1.0 - c);
    a.col(2 * i + 1) << 2.0 * (1.0 - c), 2.0 * s, -(1.0 - 2.0 * c), -(3.0 * p - 4.0 * s);
  }
  const Eigen::Vector4d b(deviations.dr, deviations.dvr, deviations.dvt, deviations.du);
  const Eigen::PartialPivLU<Eigen::Matrix4d> lu(a);
  if (!(lu.rcond() > 1e-12)) {
    return std::nullopt;
  }
  const Eigen::Vector4d in_plane = lu.solve(b);
  // Out-of-plane block: [sin1 sin2; cos1 cos2] (dVz1, dVz2) = (z, Vz); det = sin(dphi1 - dphi2).
  double dvz1 = 0.0;
  double dvz2 = 0.0;
  const bool no_plane_change = deviations.z == 0.0 && deviations.vz == 0.0;
  if (!no_plane_change) {
    const double det = std::sin(dphi1_rad - dphi2_rad);
    if (std::abs(det) < 1e-9) {
      return std::nullopt;
    }
    dvz1 = (deviations.z * std::cos(dphi2_rad) - deviations.vz * std::sin(dphi2_rad)) / det;
    dvz2 = (deviations.vz * std::sin(dphi1_rad) - deviations.z * std::cos(dphi1_rad)) / det;
  }
  ImpulsePair pair;
  pair.dv1 = {in_plane(0), in_plane(1), dvz1};
  pair.dv2 = {in_plane(2), in_plane(3), dvz2};
  if (!pair.dv1.allFinite() || !pair.dv2.allFinite()) {
    return std::nullopt;
  }
  return pair;
}

std::optional<TwoImpulseSweep> sweep_two_impulses(const OrbitDeviations& deviations,
                                                  double span_rad, double step_rad,
                                                  int max_points) {
  if (!(span_rad > 0.0) || !(step_rad > 0.0) || max_points < 2) {
    return std::nullopt;
  }
  std::optional<TwoImpulseSweep> best;
  const auto consider = [&](double d1, double d2) {
    if (!(d1 > d2) || d2 < 0.0 || d1 > span_rad) {
      return;
    }
    const auto pair = solve_two_impulses(deviations, d1, d2);
    if (pair && (!best || pair->dv_total() < best->impulses.dv_total())) {
      best = TwoImpulseSweep{d1, d2, *pair};
    }
  };
  // Coarse grid over the whole span (seed 001: "sweep phi1, phi2, keep the least total dV").
  const int points =
      std::clamp(static_cast<int>(std::ceil(span_rad / step_rad)) + 1, 2, max_points);
  const double h = span_rad / (points - 1);
  for (int i = 1; i < points; ++i) {
    for (int j = 0; j < i; ++j) {
      consider(i * h, j * h);
    }
  }
  if (!best) {
    return best;
  }
  // Two finer grids around the best pair, each 1/8 of the previous spacing.
  double spacing = h;
  for (int level = 0; level < 2; ++level) {
    const TwoImpulseSweep centre = *best;
    const double fine = spacing / 8.0;
    for (int i = -8; i <= 8; ++i) {
      for (int j = -8; j <= 8; ++j) {
        consider(std::clamp(centre.dphi1_rad + i * fine, 0.0, span_rad),
                 std::clamp(centre.dphi2_rad + j * fine, 0.0, span_rad));
      }
    }
    spacing = fine;
  }
  return best;
}

double arc_from_eccentricity_ratio(double de_over_da) {
  // seed 001, eq. (4): de / da = 2 sin(dphi/2) / dphi, strictly decreasing from 1 (dphi -> 0) to
  // 0 (dphi = 2 pi); bisection on that bracket.
  constexpr double kMinArc = 1e-6;
  constexpr double kMaxArc = kTwoPi * (1.0 - 1e-9);
  const auto ratio = [](double arc) { return 2.0 * std::sin(0.5 * arc) / arc; };
  if (!(de_over_da < ratio(kMinArc))) {
    return kMinArc;  // impulsive limit (also for a NaN ratio: no eccentricity information)
  }
  if (de_over_da <= ratio(kMaxArc)) {
    return kMaxArc;
  }
  double lo = kMinArc;
  double hi = kMaxArc;
  for (int k = 0; k < 200 && hi - lo > 1e-14; ++k) {
    const double mid = 0.5 * (lo + hi);
    (ratio(mid) > de_over_da ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

InPlaneArc in_plane_arc(double da, const Eigen::Vector2d& de) {
  InPlaneArc out;
  const double de_norm = de.norm();
  out.arc_rad = da == 0.0 ? arc_from_eccentricity_ratio(1.0)
                          : arc_from_eccentricity_ratio(de_norm / std::abs(da));
  out.accel_over_wc = 0.5 * da / out.arc_rad;        // seed 001, eq. (3): da = 2 (w/wc) dphi
  out.dv_over_v0 = out.arc_rad * out.accel_over_wc;  // dV = dphi (w/wc) V0
  // seed 001, eq. (5), with atan2. An accelerating tangential burn moves the eccentricity vector
  // towards the arc centre, a braking one away from it.
  out.centre_alpha_rad = std::atan2(de.y(), de.x()) + (da < 0.0 ? kPi : 0.0);
  return out;
}

std::optional<double> out_of_plane_arc(double di, double accel_over_wc) {
  if (!(accel_over_wc > 0.0)) {
    return std::nullopt;
  }
  const double argument = 0.5 * std::abs(di) / accel_over_wc;  // seed 001, eq. (7)
  if (argument > 1.0) {
    return std::nullopt;
  }
  return 2.0 * std::asin(argument);
}

YawedArc yawed_arc(const OrbitDeviations& deviations, double min_yaw_for_plane_line_rad) {
  const InPlaneArc in_plane = in_plane_arc(deviations.da, deviations.de);
  YawedArc out;
  out.arc_rad = in_plane.arc_rad;                              // seed 001, eq. (4)
  out.tangential_over_wc = 0.5 * deviations.da / out.arc_rad;  // eq. (8)
  const double half_sine = std::sin(0.5 * out.arc_rad);
  const double normal_magnitude = 0.5 * deviations.di / half_sine;  // eq. (9)
  const double yaw_magnitude = std::atan2(normal_magnitude, std::abs(out.tangential_over_wc));
  // Unit angular momentum turns by dh = -(w_z/wc) 2 sin(dphi/2) T(alpha_c) (dh = r x dv_z N):
  // the centre lies on the line perpendicular to dh in the plane, the planes' intersection.
  const auto transverse = [](double alpha) {
    return Eigen::Vector2d(-std::sin(alpha), std::cos(alpha));
  };
  if (deviations.di > 0.0 && yaw_magnitude >= min_yaw_for_plane_line_rad) {
    const double line_alpha = std::atan2(deviations.dh.x(), -deviations.dh.y());  // w_z > 0 end
    const bool near_end = std::cos(line_alpha - in_plane.centre_alpha_rad) >= 0.0;
    out.centre_alpha_rad = near_end ? line_alpha : line_alpha + kPi;
    out.normal_over_wc = near_end ? normal_magnitude : -normal_magnitude;
    out.centre_on_plane_line = true;
  } else {
    out.centre_alpha_rad = in_plane.centre_alpha_rad;
    out.normal_over_wc = -deviations.dh.dot(transverse(out.centre_alpha_rad)) / (2.0 * half_sine);
  }
  out.centre_alpha_rad = std::remainder(out.centre_alpha_rad, kTwoPi);
  out.yaw_rad = std::atan2(out.normal_over_wc, std::abs(out.tangential_over_wc));  // eq. (10)
  out.dvt_over_v0 = out.arc_rad * out.tangential_over_wc;                          // eq. (11)
  out.dvz_over_v0 = out.arc_rad * out.normal_over_wc;                              // eq. (12)
  return out;
}

double along_track_lead_of_arc(double accel_over_wc, double dphi_centre_rad, double arc_rad) {
  // seed 001, eq. (1), du row for dVt: -dVt (3 phi - 4 sin phi) per impulse; a tangential thrust
  // gives dVt/V0 = (w/wc) dphi per travel angle, so integrate over the arc.
  const auto antiderivative = [](double phi) { return 1.5 * phi * phi + 4.0 * std::cos(phi); };
  const double lo = dphi_centre_rad - 0.5 * arc_rad;
  const double hi = dphi_centre_rad + 0.5 * arc_rad;
  return -accel_over_wc * (antiderivative(hi) - antiderivative(lo));
}

std::optional<TwoArcs> two_in_plane_arcs(double da, double de_norm, double accel_over_wc) {
  if (!(accel_over_wc > 0.0)) {
    return std::nullopt;
  }
  // seed 001, eq. (13) and its closed-form solution.
  const double q = da / accel_over_wc;  // wc da / w
  const double c = std::cos(q / 8.0);
  if (!(c > 0.0)) {
    return std::nullopt;
  }
  const double argument = de_norm / accel_over_wc / (8.0 * c);
  if (!(std::abs(argument) <= 1.0)) {
    return std::nullopt;
  }
  return TwoArcs{q / 4.0 + 2.0 * std::asin(argument), q / 4.0 - 2.0 * std::asin(argument)};
}

}  // namespace argus::maneuver
