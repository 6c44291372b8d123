// Frame conversions through ERFA (IAU 2006/2000A) and the RTN frame.
#include "argus/astro/frames.hpp"

#include <erfa.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace argus::astro {
namespace {

// Rate of the Earth rotation angle, d(ERA)/d(UT1) = 2 pi * 1.00273781191135448 / 86400 s
// (IERS Conventions 2010, eq. 5.15), the omega_earth of Vallado 4th ed. ch. 3, reduced by the
// excess length of day: omega = omega_nominal * (1 - LOD / 86400 s).
constexpr double kEraRate_radps = 7.292115146706979e-5;

Eigen::Matrix3d from_erfa(const double m[3][3]) {
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out(i, j) = m[i][j];
  }
  return out;
}

struct TtJulianDate {
  double jd1;
  double jd2;
};
TtJulianDate tt_of(Epoch epoch) {
  const JulianDate jd = epoch.julian_date(TimeScale::TT);
  return {jd.jd1, jd.jd2};
}

// The pieces of [ITRS] = W R Q [GCRS]: Q (GCRS -> CIRS, with dX/dY), R (CIRS -> TIRS, Earth
// rotation angle) and W (TIRS -> ITRS, polar motion), plus the rotation rate.
struct EarthRotation {
  Eigen::Matrix3d rq;  // R * Q: GCRS -> TIRS
  Eigen::Matrix3d w;   // TIRS -> ITRS
  double omega_radps;
};

EarthRotation earth_rotation(Epoch epoch, const EarthOrientationParameters& eop) {
  const TtJulianDate tt = tt_of(epoch);
  // CIP X, Y and CIO locator s from the IAU 2006/2000A series, then the observed pole offsets
  // dX, dY added to X, Y (IERS Conventions 2010, ch. 5); s is left as computed (the
  // offsets change it by far less than a microarcsecond).
  double x = 0.0;
  double y = 0.0;
  double s = 0.0;
  eraXys06a(tt.jd1, tt.jd2, &x, &y, &s);
  x += eop.dx_cip_rad;
  y += eop.dy_cip_rad;
  double rc2i[3][3];
  eraC2ixys(x, y, s, rc2i);
  // UT1 = TAI + (UT1 - UTC) - (TAI - UTC).
  const JulianDate tai = epoch.julian_date(TimeScale::TAI);
  const double ut1_minus_tai_s = eop.ut1_minus_utc_s - tai_minus_utc_s(epoch);
  const double era = eraEra00(tai.jd1, tai.jd2 + ut1_minus_tai_s / 86400.0);
  double rcirs_to_tirs[3][3];
  eraIr(rcirs_to_tirs);
  eraRz(era, rcirs_to_tirs);
  double rq[3][3];
  eraRxr(rcirs_to_tirs, rc2i, rq);
  // Polar motion with the TIO locator s' (IERS Conventions 2010, eq. 5.3 and 5.13).
  double rpom[3][3];
  eraPom00(eop.x_pole_rad, eop.y_pole_rad, eraSp00(tt.jd1, tt.jd2), rpom);
  return {from_erfa(rq), from_erfa(rpom), kEraRate_radps * (1.0 - eop.length_of_day_s / 86400.0)};
}

CartesianState gcrf_to_itrf(const CartesianState& gcrf, const EarthOrientationParameters& eop) {
  const EarthRotation rot = earth_rotation(gcrf.epoch, eop);
  const Eigen::Vector3d omega(0.0, 0.0, rot.omega_radps);
  // Velocity seen in the rotating frame: v_TIRS = RQ v - omega x r_TIRS (Vallado 4th ed. ch. 3,
  // CIO-based reduction); polar motion and precession-nutation rates are negligible.
  const Eigen::Vector3d r_tirs = rot.rq * gcrf.position_m;
  const Eigen::Vector3d v_tirs = rot.rq * gcrf.velocity_mps - omega.cross(r_tirs);
  return {gcrf.epoch, rot.w * r_tirs, rot.w * v_tirs};
}

CartesianState itrf_to_gcrf(const CartesianState& itrf, const EarthOrientationParameters& eop) {
  const EarthRotation rot = earth_rotation(itrf.epoch, eop);
  const Eigen::Vector3d omega(0.0, 0.0, rot.omega_radps);
  const Eigen::Vector3d r_tirs = rot.w.transpose() * itrf.position_m;
  const Eigen::Vector3d v_tirs = rot.w.transpose() * itrf.velocity_mps;
  return {itrf.epoch, rot.rq.transpose() * r_tirs,
          rot.rq.transpose() * (v_tirs + omega.cross(r_tirs))};
}

CartesianState rotated(const CartesianState& state, const Eigen::Matrix3d& m) {
  return {state.epoch, m * state.position_m, m * state.velocity_mps};
}

}  // namespace

Eigen::Matrix3d rtn_frame(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_mps) {
  // Vallado 4th ed., sect. 3.3 (RSW frame): R = r/|r|, W = (r x v)/|r x v|, S = W x R.
  const Eigen::Vector3d h = position_m.cross(velocity_mps);
  const double r_norm = position_m.norm();
  const double h_norm = h.norm();
  if (!(r_norm > 0.0) || !(h_norm > 1e-12 * r_norm * velocity_mps.norm()) ||
      !std::isfinite(h_norm)) {
    throw std::invalid_argument(
        "rtn_frame: position and velocity define no orbit plane (|r| = " + std::to_string(r_norm) +
        " m, |r x v| = " + std::to_string(h_norm) + " m^2/s)");
  }
  const Eigen::Vector3d r_hat = position_m / r_norm;
  const Eigen::Vector3d n_hat = h / h_norm;
  const Eigen::Vector3d t_hat = n_hat.cross(r_hat);
  Eigen::Matrix3d m;
  m.row(0) = r_hat;
  m.row(1) = t_hat;
  m.row(2) = n_hat;
  return m;
}

Eigen::Matrix3d gcrf_to_eme2000_matrix() {
  // The bias matrix is independent of the date; ERFA returns it with P and N*P*B.
  double rb[3][3];
  double rp[3][3];
  double rbp[3][3];
  eraBp06(2451545.0, 0.0, rb, rp, rbp);
  return from_erfa(rb);
}

Eigen::Matrix3d gcrf_to_teme_matrix(Epoch epoch) {
  const TtJulianDate tt = tt_of(epoch);
  double npb[3][3];
  eraPnm06a(tt.jd1, tt.jd2, npb);
  // R3(EqE): from the true equinox back to the mean equinox along the true equator
  // (GAST = GMST + EqE, so r_TEME = R3(EqE) r_TOD; AIAA 2006-6753, TEME section).
  eraRz(eraEe06a(tt.jd1, tt.jd2), npb);
  return from_erfa(npb);
}

Eigen::Matrix3d gcrf_to_itrf_matrix(Epoch epoch, const EarthOrientationParameters& eop) {
  const EarthRotation rot = earth_rotation(epoch, eop);
  return rot.w * rot.rq;
}

CartesianState to_gcrf(const CartesianState& state, Frame from,
                       const EarthOrientationParameters& eop) {
  switch (from) {
    case Frame::GCRF:
      return state;
    case Frame::EME2000:
      return rotated(state, gcrf_to_eme2000_matrix().transpose());
    case Frame::TEME:
      return rotated(state, gcrf_to_teme_matrix(state.epoch).transpose());
    case Frame::ITRF:
      return itrf_to_gcrf(state, eop);
  }
  throw std::invalid_argument("to_gcrf: unknown frame");
}

CartesianState from_gcrf(const CartesianState& state, Frame to,
                         const EarthOrientationParameters& eop) {
  switch (to) {
    case Frame::GCRF:
      return state;
    case Frame::EME2000:
      return rotated(state, gcrf_to_eme2000_matrix());
    case Frame::TEME:
      return rotated(state, gcrf_to_teme_matrix(state.epoch));
    case Frame::ITRF:
      return gcrf_to_itrf(state, eop);
  }
  throw std::invalid_argument("from_gcrf: unknown frame");
}

CartesianState to_gcrf(const CartesianState& state, Frame from) {
  if (from != Frame::ITRF) return to_gcrf(state, from, EarthOrientationParameters{});
  return to_gcrf(state, from, EarthOrientation::current(state.epoch));
}

CartesianState from_gcrf(const CartesianState& state, Frame to) {
  if (to != Frame::ITRF) return from_gcrf(state, to, EarthOrientationParameters{});
  return from_gcrf(state, to, EarthOrientation::current(state.epoch));
}

}  // namespace argus::astro
