// Frames: RTN, EME2000 frame bias, TEME, ITRF (IAU 2006/2000A) and Earth orientation parameters.
#include "argus/astro/frames.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "argus/astro/earth_orientation.hpp"

namespace argus::astro {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kArcsecond_rad = kPi / (180.0 * 3600.0);
constexpr double kMas_rad = kArcsecond_rad * 1e-3;

// ---------------------------------------------------------------------------------------------
// RTN

TEST(Rtn, OrthonormalRightHandedAndOriented) {
  const Eigen::Vector3d r(7000e3, 0.0, 0.0);
  const double incl = 0.9;
  const Eigen::Vector3d v(0.0, 7.5e3 * std::cos(incl), 7.5e3 * std::sin(incl));
  const Eigen::Matrix3d m = rtn_frame(r, v);
  EXPECT_LT((m * m.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(m.determinant(), 1.0, 1e-15);
  EXPECT_LT((m.row(0).transpose() - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  // Circular orbit: T along v; N = r x v / |r x v| = (0, -sin i, cos i).
  EXPECT_LT((m.row(1).transpose() - v.normalized()).norm(), 1e-15);
  EXPECT_LT((m.row(2).transpose() - Eigen::Vector3d(0.0, -std::sin(incl), std::cos(incl))).norm(),
            1e-15);
  // Components: the velocity is all transverse.
  const Eigen::Vector3d v_rtn = m * v;
  EXPECT_NEAR(v_rtn.x(), 0.0, 1e-9);
  EXPECT_NEAR(v_rtn.y(), 7.5e3, 1e-9);
  EXPECT_NEAR(v_rtn.z(), 0.0, 1e-9);
}

TEST(Rtn, EccentricOrbitKeepsRadialVelocityInR) {
  const Eigen::Vector3d r(-4000e3, 5500e3, 2100e3);
  const Eigen::Vector3d v(-3.1e3, -4.2e3, 5.0e3);
  const Eigen::Matrix3d m = rtn_frame(r, v);
  EXPECT_LT((m * m.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  const Eigen::Vector3d v_rtn = m * v;
  EXPECT_NEAR(v_rtn.x(), r.dot(v) / r.norm(), 1e-9);           // radial rate
  EXPECT_NEAR(v_rtn.y(), r.cross(v).norm() / r.norm(), 1e-9);  // h / r
  EXPECT_NEAR(v_rtn.z(), 0.0, 1e-9);
  EXPECT_NEAR((m * r).x(), r.norm(), 1e-6);
}

TEST(Rtn, RejectsDegenerateStates) {
  EXPECT_THROW(rtn_frame(Eigen::Vector3d(7e6, 0, 0), Eigen::Vector3d(1e3, 0, 0)),
               std::invalid_argument);
  EXPECT_THROW(rtn_frame(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 1e3, 0)),
               std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// EME2000 and GCRF

TEST(Eme2000, FrameBiasHasThePublishedAngles) {
  // IERS Conventions (2010), ch. 5: B = R1(-eta0) R2(xi0) R3(dalpha0) with dalpha0 = -14.6 mas,
  // xi0 = -16.6170 mas, eta0 = -6.8192 mas; to first order B = I - [w]x with
  // w = (-eta0, xi0, dalpha0), about 23 mas in all.
  const Eigen::Matrix3d b = gcrf_to_eme2000_matrix();
  EXPECT_LT((b * b.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(b(1, 2) / kMas_rad, 6.8192, 0.001);     //  w1 = -eta0
  EXPECT_NEAR(-b(0, 2) / kMas_rad, -16.6170, 0.001);  // w2 = xi0
  EXPECT_NEAR(b(0, 1) / kMas_rad, -14.6, 0.001);      // w3 = dalpha0
  const Eigen::Vector3d w(b(1, 2), -b(0, 2), b(0, 1));
  EXPECT_NEAR(w.norm() / kMas_rad, std::sqrt(6.8192 * 6.8192 + 16.617 * 16.617 + 14.6 * 14.6),
              0.002);
  EXPECT_NEAR(w.norm() / kMas_rad, 23.15, 0.05);
}

TEST(Eme2000, RoundTripAndSizeOfTheShift) {
  const CartesianState gcrf{Epoch::from_utc_iso("2026-03-01T12:00:00Z"),
                            {6778137.0, -1200e3, 300e3},
                            {1.1e3, 7.4e3, 0.9e3}};
  const CartesianState eme = from_gcrf(gcrf, Frame::EME2000);
  const CartesianState back = to_gcrf(eme, Frame::EME2000);
  EXPECT_LT((back.position_m - gcrf.position_m).norm(), 1e-8);
  EXPECT_LT((back.velocity_mps - gcrf.velocity_mps).norm(), 1e-11);
  // 23 mas at 6.9e6 m is at most 0.78 m.
  const double shift_m = (eme.position_m - gcrf.position_m).norm();
  EXPECT_GT(shift_m, 0.2);
  EXPECT_LT(shift_m, 23.2 * kMas_rad * gcrf.position_m.norm());
  EXPECT_EQ(eme.epoch, gcrf.epoch);
}

TEST(Gcrf, IsTheIdentity) {
  const CartesianState s{Epoch::from_utc_iso("2026-03-01T12:00:00Z"), {1, 2, 3}, {4, 5, 6}};
  EXPECT_EQ(to_gcrf(s, Frame::GCRF).position_m, s.position_m);
  EXPECT_EQ(from_gcrf(s, Frame::GCRF).velocity_mps, s.velocity_mps);
}

TEST(FrameNames, ParseAndPrint) {
  EXPECT_EQ(parse_frame("gcrf"), Frame::GCRF);
  EXPECT_EQ(parse_frame("J2000"), Frame::EME2000);
  EXPECT_EQ(parse_frame("eme2000"), Frame::EME2000);
  EXPECT_EQ(parse_frame("TEME"), Frame::TEME);
  EXPECT_EQ(parse_frame("itrf2014"), Frame::ITRF);
  EXPECT_EQ(parse_frame("ITRF2020"), Frame::ITRF);
  EXPECT_EQ(parse_frame("ITRF"), Frame::ITRF);
  EXPECT_EQ(parse_frame("ICRF"), std::nullopt);
  EXPECT_EQ(parse_frame(""), std::nullopt);
  for (Frame f : {Frame::GCRF, Frame::EME2000, Frame::TEME, Frame::ITRF}) {
    EXPECT_EQ(parse_frame(to_string(f)), f);
  }
}

// ---------------------------------------------------------------------------------------------
// Vallado's GCRF/ITRF example

// Vallado, Fundamentals of Astrodynamics and Applications, 4th ed., Example 3-15 (also Vallado,
// Crawford, Hujsak, Kelso, AIAA 2006-6753): 2004-04-06 07:51:28.386009 UTC, dUT1 = -0.4399619 s,
// dAT = 32 s, x_p = -0.140682", y_p = 0.333309", LOD = 0.0015563 s, dX = -0.000205",
// dY = -0.000136".
struct ValladoCase {
  Epoch epoch = Epoch::from_utc_iso("2004-04-06T07:51:28.386009Z");
  Eigen::Vector3d r_itrf_m{-1033.4793830e3, 7901.2952754e3, 6380.3565958e3};
  Eigen::Vector3d v_itrf_mps{-3.225636520e3, -2.872451450e3, 5.531924446e3};
  EarthOrientationParameters eop() const {
    EarthOrientationParameters e;
    e.x_pole_rad = -0.140682 * kArcsecond_rad;
    e.y_pole_rad = 0.333309 * kArcsecond_rad;
    e.ut1_minus_utc_s = -0.4399619;
    e.length_of_day_s = 0.0015563;
    e.dx_cip_rad = -0.000205 * kArcsecond_rad;
    e.dy_cip_rad = -0.000136 * kArcsecond_rad;
    return e;
  }
  // Vallado carries JD(UT1) in one double: 2453101.82740678..., whose nearest double lies
  // 14.69 us after the true UT1, a 1.07e-9 rad (9 mm at this radius) turn of his results about
  // the pole. We compute UT1 exactly, so to compare with his printed digits we feed that same
  // rounding into UT1 - UTC (computed here, not typed in).
  EarthOrientationParameters eop_as_vallado_rounds() const {
    EarthOrientationParameters e = eop();
    volatile double fraction = (7 * 3600 + 51 * 60 + 28.386009 - 0.4399619) / 86400.0;
    volatile double jd_ut1 = 2453101.5 + fraction;
    const double rounding_s = ((jd_ut1 - 2453101.5) - fraction) * 86400.0;
    EXPECT_NEAR(rounding_s, 14.69e-6, 0.01e-6);
    e.ut1_minus_utc_s += rounding_s;
    return e;
  }
  CartesianState itrf() const { return {epoch, r_itrf_m, v_itrf_mps}; }
};

TEST(ValladoExample, ItrfToGcrfIau2006CioBased) {
  const ValladoCase c;
  const CartesianState gcrf = to_gcrf(c.itrf(), Frame::ITRF, c.eop_as_vallado_rounds());
  // Vallado 4th ed., Table 3-6, IAU-2006/2000 CIO-based row (with dX, dY):
  // r = (5102.5089529, 6123.0113991, 6378.1369338) km,
  // v = (-4.7432201610, 0.7905364950, 5.5337557240) km/s.
  // We agree within 0.7 mm and 0.7 um/s: his last printed digit of position (0.1 mm) differs by
  // up to 7 units, a 0.02 mas difference between his evaluation of the X, Y, s series and ERFA's.
  const Eigen::Vector3d r_expected_m(5102.5089529e3, 6123.0113991e3, 6378.1369338e3);
  const Eigen::Vector3d v_expected_mps(-4.7432201610e3, 0.7905364950e3, 5.5337557240e3);
  EXPECT_LT((gcrf.position_m - r_expected_m).cwiseAbs().maxCoeff(), 1.0e-3);
  EXPECT_LT((gcrf.velocity_mps - v_expected_mps).cwiseAbs().maxCoeff(), 1.0e-6);
}

TEST(ValladoExample, ItrfToGcrfWithoutPoleOffsetsToThePrintedDigits) {
  // The example's IAU-2006/2000 CIO-based result without dX, dY, printed to 1 mm and
  // 0.01 mm/s: r = (5102.508959, 6123.011403, 6378.136925) km,
  // v = (-4.74322016, 0.79053650, 5.53375573) km/s. Every component rounds to his digits.
  const ValladoCase c;
  EarthOrientationParameters eop = c.eop_as_vallado_rounds();
  eop.dx_cip_rad = 0.0;
  eop.dy_cip_rad = 0.0;
  const CartesianState gcrf = to_gcrf(c.itrf(), Frame::ITRF, eop);
  const Eigen::Vector3d r_printed_km(5102.508959, 6123.011403, 6378.136925);
  const Eigen::Vector3d v_printed_kms(-4.74322016, 0.79053650, 5.53375573);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(gcrf.position_m[i] / 1e3, r_printed_km[i], 0.5e-6) << i;
    EXPECT_NEAR(gcrf.velocity_mps[i] / 1e3, v_printed_kms[i], 0.5e-8) << i;
  }
}

TEST(ValladoExample, GcrfToItrfReproducesTheGivenItrfState) {
  const ValladoCase c;
  const CartesianState gcrf{c.epoch,
                            {5102.5089529e3, 6123.0113991e3, 6378.1369338e3},
                            {-4.7432201610e3, 0.7905364950e3, 5.5337557240e3}};
  const CartesianState itrf = from_gcrf(gcrf, Frame::ITRF, c.eop_as_vallado_rounds());
  EXPECT_LT((itrf.position_m - c.r_itrf_m).cwiseAbs().maxCoeff(), 1.0e-3);
  EXPECT_LT((itrf.velocity_mps - c.v_itrf_mps).cwiseAbs().maxCoeff(), 1.0e-6);
}

TEST(ValladoExample, UnroundedUt1DiffersByTheRotationOfTheRounding) {
  // Our exact UT1 against his rounded one: a turn of omega * 14.69 us about z, ~9 mm here.
  const ValladoCase c;
  const CartesianState exact = to_gcrf(c.itrf(), Frame::ITRF, c.eop());
  const CartesianState rounded = to_gcrf(c.itrf(), Frame::ITRF, c.eop_as_vallado_rounds());
  const double rho_m = std::hypot(c.r_itrf_m.x(), c.r_itrf_m.y());
  EXPECT_NEAR((exact.position_m - rounded.position_m).norm(), 7.292115e-5 * 14.69e-6 * rho_m,
              0.1e-3);
}

TEST(ValladoExample, TemeAgreesWithTheIau1980Based) {
  // AIAA 2006-6753 gives the same satellite in TEME: r = (5094.18016210, 6127.64465950,
  // 6380.34453270) km, v = (-4.746131487, 0.785818041, 5.531931288) km/s. TEME is defined with
  // the IAU 1976/1980 precession-nutation and GMST 1982; we realise it with IAU 2006/2000A and
  // its equation of the equinoxes, which differ by a few mas: ~0.1 m here.
  const ValladoCase c;
  const CartesianState gcrf = to_gcrf(c.itrf(), Frame::ITRF, c.eop());
  const CartesianState teme = from_gcrf(gcrf, Frame::TEME);
  const Eigen::Vector3d r_teme_m(5094.18016210e3, 6127.64465950e3, 6380.34453270e3);
  const Eigen::Vector3d v_teme_mps(-4.746131487e3, 0.785818041e3, 5.531931288e3);
  EXPECT_LT((teme.position_m - r_teme_m).norm(), 0.2);
  EXPECT_LT((teme.velocity_mps - v_teme_mps).norm(), 1e-4);
  // And the TEME/GCRF difference itself is the large precession since J2000 (~10 km here).
  EXPECT_GT((teme.position_m - gcrf.position_m).norm(), 5e3);
}

// ---------------------------------------------------------------------------------------------
// Round trips

TEST(FrameRoundTrip, GcrfItrfGcrfWithinAMicrometre) {
  EarthOrientationParameters eop;
  eop.x_pole_rad = 0.21 * kArcsecond_rad;
  eop.y_pole_rad = 0.35 * kArcsecond_rad;
  eop.ut1_minus_utc_s = -0.123;
  eop.length_of_day_s = 0.0011;
  eop.dx_cip_rad = 0.3 * kMas_rad;
  eop.dy_cip_rad = -0.2 * kMas_rad;
  for (const char* when :
       {"1995-05-05T05:05:05Z", "2004-04-06T07:51:28.386009Z", "2026-03-01T12:00:00Z"}) {
    const CartesianState gcrf{Epoch::from_utc_iso(when),
                              {-4200e3, 41000e3, 1200e3},  // GEO-like, to stress velocity terms
                              {-2.99e3, -0.31e3, 0.05e3}};
    const CartesianState back = to_gcrf(from_gcrf(gcrf, Frame::ITRF, eop), Frame::ITRF, eop);
    EXPECT_LT((back.position_m - gcrf.position_m).norm(), 1e-6) << when;
    EXPECT_LT((back.velocity_mps - gcrf.velocity_mps).norm(), 1e-9) << when;
  }
}

TEST(FrameRoundTrip, TemeGcrfTemeWithinAMicrometre) {
  for (const char* when :
       {"1980-01-06T00:00:00Z", "2000-01-01T12:00:00Z", "2026-03-01T12:00:00.5Z"}) {
    const CartesianState teme{Epoch::from_utc_iso(when),
                              {6524.834e3, 6862.875e3, 6448.296e3},
                              {4.901327e3, 5.533756e3, -1.976341e3}};
    const CartesianState back = from_gcrf(to_gcrf(teme, Frame::TEME), Frame::TEME);
    EXPECT_LT((back.position_m - teme.position_m).norm(), 1e-6) << when;
    EXPECT_LT((back.velocity_mps - teme.velocity_mps).norm(), 1e-9) << when;
    const Eigen::Matrix3d m = gcrf_to_teme_matrix(teme.epoch);
    EXPECT_LT((m * m.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  }
}

TEST(FrameRoundTrip, ItrfVelocityIsTheRotatingFrameDerivative) {
  // A point fixed on the Earth has zero ITRF velocity; in GCRF it moves at omega x r.
  const Epoch t = Epoch::from_utc_iso("2026-03-01T12:00:00Z");
  const CartesianState ground{t, {6378137.0, 0.0, 0.0}, Eigen::Vector3d::Zero()};
  const CartesianState gcrf = to_gcrf(ground, Frame::ITRF, EarthOrientationParameters{});
  EXPECT_NEAR(gcrf.velocity_mps.norm(), 7.292115146706979e-5 * 6378137.0, 1e-3);
  // Finite difference of the GCRF position over +-1 s agrees with that velocity to 1 mm/s.
  const CartesianState later = to_gcrf({t.plus_seconds(1.0), ground.position_m, {}}, Frame::ITRF,
                                       EarthOrientationParameters{});
  const CartesianState earlier = to_gcrf({t.plus_seconds(-1.0), ground.position_m, {}}, Frame::ITRF,
                                         EarthOrientationParameters{});
  const Eigen::Vector3d fd = (later.position_m - earlier.position_m) / 2.0;
  EXPECT_LT((fd - gcrf.velocity_mps).norm(), 1e-3);
}

// ---------------------------------------------------------------------------------------------
// What zero EOP costs

TEST(EarthOrientationCost, ZeroParametersCostHundredsOfMetresAtTheEquator) {
  // With no EOP file Argus uses UT1 = UTC, no polar motion, no dX/dY. |UT1 - UTC| is kept
  // below 0.9 s; at the equator the Earth turns 465 m/s, so that alone moves a surface point by
  // up to ~420 m. Polar motion (|x_p|, |y_p| < ~0.6") moves a point near the pole by up to
  // ~20 m; dX/dY (< 1 mas) by ~3 cm.
  const Epoch t = Epoch::from_utc_iso("2026-03-01T12:00:00Z");
  const CartesianState equator{t, {6378137.0, 0.0, 0.0}, Eigen::Vector3d::Zero()};
  const CartesianState pole{t, {0.0, 0.0, 6356752.0}, Eigen::Vector3d::Zero()};
  const auto gcrf_with = [](const CartesianState& s, const EarthOrientationParameters& e) {
    return to_gcrf(s, Frame::ITRF, e).position_m;
  };
  const EarthOrientationParameters zero;
  EarthOrientationParameters ut1 = zero;
  ut1.ut1_minus_utc_s = 0.9;
  const double ut1_cost_m = (gcrf_with(equator, ut1) - gcrf_with(equator, zero)).norm();
  EXPECT_NEAR(ut1_cost_m, 0.9 * 7.292115e-5 * 6378137.0, 0.5);  // 418.6 m
  EXPECT_GT(ut1_cost_m, 400.0);

  EarthOrientationParameters polar = zero;
  polar.x_pole_rad = 0.3 * kArcsecond_rad;
  polar.y_pole_rad = 0.5 * kArcsecond_rad;
  const double polar_cost_m = (gcrf_with(pole, polar) - gcrf_with(pole, zero)).norm();
  EXPECT_NEAR(polar_cost_m, std::hypot(0.3, 0.5) * kArcsecond_rad * 6356752.0, 0.01);  // 18 m

  EarthOrientationParameters offsets = zero;
  offsets.dx_cip_rad = 0.3 * kMas_rad;
  offsets.dy_cip_rad = 0.3 * kMas_rad;
  const double offsets_cost_m = (gcrf_with(pole, offsets) - gcrf_with(pole, zero)).norm();
  EXPECT_LT(offsets_cost_m, 0.02);
  EXPECT_GT(offsets_cost_m, 0.005);
}

// ---------------------------------------------------------------------------------------------
// finals2000A

// One line in the fixed format of readme.finals2000A: (I2,I2,I2,1X,F8.2,1X,A1,1X,F9.6,F9.6,1X,
// F9.6,F9.6,2X,A1,F10.7,F10.7,1X,F7.4,F7.4,2X,A1,1X,F9.3,F9.3,1X,F9.3,F9.3). Written from the
// Fortran format, independently of the column numbers the reader uses. Values are synthetic.
std::string finals_line(int y, int m, int d, double mjd, double xp_as, double yp_as, double dut1_s,
                        double lod_ms, double dx_mas, double dy_mas) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "%2d%2d%2d %8.2f I %9.6f%9.6f %9.6f%9.6f  I%10.7f%10.7f %7.4f%7.4f  I %9.3f%9.3f "
                "%9.3f%9.3f",
                y % 100, m, d, mjd, xp_as, 0.000091, yp_as, 0.000082, dut1_s, 0.0000144, lod_ms,
                0.0101, dx_mas, 0.128, dy_mas, 0.160);
  return buf;
}

// Rows around the 2016-12-31 leap second; UT1 - UTC jumps by +1 s while UT1 - TAI is smooth.
std::string leap_second_finals() {
  return finals_line(16, 12, 30, 57752.0, 0.0300, 0.2800, -0.4062, 1.2, 0.10, -0.20) + "\n" +
         finals_line(16, 12, 31, 57753.0, 0.0310, 0.2820, -0.4074, 1.1, 0.12, -0.22) + "\n" +
         finals_line(17, 1, 1, 57754.0, 0.0320, 0.2840, 0.5925, 1.0, 0.14, -0.24) + "\n" +
         // The end of a real file: predictions with only the date.
         "17 1 2 57755.00                                                                   \n";
}

TEST(EarthOrientationTable, ReadsAndInterpolatesFinals2000A) {
  const EarthOrientation eop = EarthOrientation::from_finals2000a_text(leap_second_finals());
  ASSERT_EQ(eop.size(), 3U);
  EXPECT_EQ(eop.first_mjd(), 57752.0);
  EXPECT_EQ(eop.last_mjd(), 57754.0);

  const EarthOrientationParameters at_row = eop.at(Epoch::from_utc_iso("2016-12-31T00:00:00Z"));
  EXPECT_NEAR(at_row.x_pole_rad / kArcsecond_rad, 0.0310, 1e-12);
  EXPECT_NEAR(at_row.y_pole_rad / kArcsecond_rad, 0.2820, 1e-12);
  EXPECT_NEAR(at_row.ut1_minus_utc_s, -0.4074, 1e-12);
  EXPECT_NEAR(at_row.length_of_day_s, 1.1e-3, 1e-15);
  EXPECT_NEAR(at_row.dx_cip_rad / kMas_rad, 0.12, 1e-12);
  EXPECT_NEAR(at_row.dy_cip_rad / kMas_rad, -0.22, 1e-12);

  // Noon of the leap day. The rows are 86401 SI seconds apart there, noon is 43200 s after the
  // first: every parameter is that fraction of the way, and UT1 - UTC is interpolated through
  // UT1 - TAI (-36.4074 and -36.4075 s), not across its 1 s jump.
  const double w = 43200.0 / 86401.0;
  const EarthOrientationParameters noon = eop.at(Epoch::from_utc_iso("2016-12-31T12:00:00Z"));
  EXPECT_NEAR(noon.x_pole_rad / kArcsecond_rad, 0.0310 + 0.0010 * w, 1e-12);
  EXPECT_NEAR(noon.dy_cip_rad / kMas_rad, -0.22 - 0.02 * w, 1e-12);
  EXPECT_NEAR(noon.ut1_minus_utc_s, -36.4074 - 0.0001 * w + 36.0, 1e-9);
  const EarthOrientationParameters after = eop.at(Epoch::from_utc_iso("2017-01-01T00:00:00Z"));
  EXPECT_NEAR(after.ut1_minus_utc_s, 0.5925, 1e-9);
  // Outside the table the end values hold.
  EXPECT_NEAR(eop.at(Epoch::from_utc_iso("2030-01-01T00:00:00Z")).ut1_minus_utc_s, 0.5925, 1e-9);
  EXPECT_NEAR(eop.at(Epoch::from_utc_iso("2010-01-01T00:00:00Z")).x_pole_rad / kArcsecond_rad,
              0.0300, 1e-12);
  // An empty table is all zeros.
  EXPECT_EQ(EarthOrientation{}.at(Epoch{}).ut1_minus_utc_s, 0.0);
}

TEST(EarthOrientationTable, RejectsMalformedFilesWithTheLine) {
  std::string bad = leap_second_finals();
  bad.replace(bad.find("0.031000"), 8, "0.03x000");
  try {
    (void)EarthOrientation::from_finals2000a_text(bad, "test.finals");
    FAIL() << "accepted a bad PM-x";
  } catch (const EopError& e) {
    EXPECT_NE(std::string(e.what()).find("test.finals:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("PM-x"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)EarthOrientation::from_finals2000a_text(""), EopError);
  EXPECT_THROW((void)EarthOrientation::from_finals2000a_file("/nonexistent/finals2000A.all"),
               EopError);
  // Rows out of order.
  const std::string swapped =
      finals_line(17, 1, 1, 57754.0, 0.03, 0.28, 0.59, 1.0, 0.1, 0.1) + "\n" +
      finals_line(16, 12, 31, 57753.0, 0.03, 0.28, -0.40, 1.0, 0.1, 0.1) + "\n";
  EXPECT_THROW((void)EarthOrientation::from_finals2000a_text(swapped), EopError);
}

TEST(EarthOrientationTable, InstalledTableDrivesItrfConversions) {
  // Vallado's example parameters written as finals2000A rows for 2004-04-06 and -07; the
  // installed table must then give the same GCRF state as passing the parameters by hand.
  const ValladoCase c;
  const std::string text =
      finals_line(4, 4, 6, 53101.0, -0.140682, 0.333309, -0.4399619, 1.5563, -0.205, -0.136) +
      "\n" +
      finals_line(4, 4, 7, 53102.0, -0.140682, 0.333309, -0.4399619, 1.5563, -0.205, -0.136) + "\n";
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("argus_finals_" + std::to_string(::getpid()));
  {
    std::ofstream out(path);
    out << text;
  }
  const EarthOrientation table = EarthOrientation::from_finals2000a_file(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(table.size(), 2U);

  EarthOrientation::clear();
  const CartesianState zero_eop = to_gcrf(c.itrf(), Frame::ITRF);
  EarthOrientation::install(table);
  const CartesianState with_table = to_gcrf(c.itrf(), Frame::ITRF);
  const CartesianState by_hand = to_gcrf(c.itrf(), Frame::ITRF, c.eop());
  EarthOrientation::clear();
  EXPECT_LT((with_table.position_m - by_hand.position_m).norm(), 1e-6);
  EXPECT_LT((with_table.velocity_mps - by_hand.velocity_mps).norm(), 1e-9);
  // And zero EOP is off by the ~0.44 s of UT1 - UTC and the polar motion: ~200 m here.
  EXPECT_GT((zero_eop.position_m - by_hand.position_m).norm(), 100.0);
  EXPECT_EQ(EarthOrientation::installed(), nullptr);
}

// The interpolated rotation of the force models (12 h nodes, cubic in the slow part, the Earth
// rotation angle exact) against the full IAU 2006/2000A matrix, with zero EOP: within 1e-10 rad
// everywhere (an orientation error of 1e-10 rad moves a LEO point by 0.7 mm), including at the
// nodes and across the points where the interpolation switches nodes.
TEST(GcrfToItrfInterpolated, StaysWithin1e10RadOfTheFullRotation) {
  EarthOrientation::clear();
  constexpr std::int64_t kNode_ns = 43'200'000'000'000LL;
  constexpr Epoch kStart = Epoch::from_tai_ns(825'681'600'000'000'000LL);  // ~2026-03
  const std::int64_t first_node = (kStart.tai_ns() / kNode_ns + 1) * kNode_ns;
  std::vector<std::int64_t> epochs_ns;
  for (int i = 0; i < 1000; ++i) {  // 3 days at an interval incommensurate with the nodes
    epochs_ns.push_back(kStart.tai_ns() + static_cast<std::int64_t>(i) * 259'300'000'000LL);
  }
  for (int k = 0; k < 6; ++k) {
    for (const std::int64_t at :
         {first_node + k * kNode_ns, first_node + k * kNode_ns + kNode_ns / 2}) {
      for (const std::int64_t d : {-1LL, 0LL, 1LL}) epochs_ns.push_back(at + d);
    }
  }
  double worst_rad = 0.0;
  for (const std::int64_t ns : epochs_ns) {
    const Epoch t = Epoch::from_tai_ns(ns);
    const Eigen::Matrix3d full = gcrf_to_itrf_matrix(t, EarthOrientationParameters{});
    const Eigen::Matrix3d fast = gcrf_to_itrf_matrix_interpolated(t);
    // For a small rotation R = I + [theta x] + O(theta^2), |R - I|_F = sqrt(2) theta.
    const double angle_rad =
        (fast * full.transpose() - Eigen::Matrix3d::Identity()).norm() / std::sqrt(2.0);
    worst_rad = std::max(worst_rad, angle_rad);
    EXPECT_LT((fast * fast.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-13);
  }
  EXPECT_LT(worst_rad, 1e-10);
  EXPECT_GT(worst_rad, 1e-13);  // it is an interpolation, not the full matrix again
}

}  // namespace
}  // namespace argus::astro
