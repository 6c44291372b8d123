// Spherical-harmonic gravity: EGM96 table, exact limits (J2), the potential's gradient, the
// analytic Jacobian against central differences, Laplace's equation, and the published GEO
// equilibrium longitudes.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "argus/astro/constants.hpp"
#include "argus/astro/forces/gravity.hpp"
#include "argus/astro/frames.hpp"
#include "orbit_test_util.hpp"

namespace argus::astro {
namespace {

const std::vector<Eigen::Vector3d> kPositions = {{6778e3, 0.0, 0.0},
                                                 {4123e3, -3217e3, 4480e3},
                                                 {-1000e3, 2000e3, -6600e3},
                                                 {26000e3, 12000e3, 3000e3},
                                                 {100e3, 50e3, 7000e3}};

TEST(Egm96, HasThePublishedLowDegreeCoefficients) {
  const GravityField& field = GravityField::egm96();
  EXPECT_EQ(field.max_degree(), 20);
  EXPECT_EQ(field.mu_m3s2(), 3.986004415e14);
  EXPECT_EQ(field.radius_m(), 6378136.3);
  EXPECT_EQ(field.c(0, 0), 1.0);
  EXPECT_EQ(field.c(2, 0), -0.484165371736e-03);
  EXPECT_EQ(field.c(2, 2), 0.243914352398e-05);
  EXPECT_EQ(field.s(2, 2), -0.140016683654e-05);
  EXPECT_EQ(field.c(20, 20), 0.401448327968e-08);
  EXPECT_EQ(field.s(20, 20), -0.120450644785e-07);
  // J2 = -sqrt(5) C20bar, the constant the J2 term uses.
  EXPECT_NEAR(-std::sqrt(5.0) * field.c(2, 0), constants::kEarthJ2, 1e-14);
  // Degree 1 is absent (origin at the geocentre).
  EXPECT_EQ(field.c(1, 0), 0.0);
  EXPECT_EQ(field.c(1, 1), 0.0);
}

TEST(SphericalHarmonicGravity, ZonalDegreeTwoIsTheJ2Term) {
  GravityField j2_only(constants::kEarthMu_m3s2, constants::kEarthRadius_m, 2);
  j2_only.set(2, 0, -constants::kEarthJ2 / std::sqrt(5.0), 0.0);
  const auto j2 = make_j2_gravity();
  for (const Eigen::Vector3d& r : kPositions) {
    const Eigen::Vector3d expected = j2->acceleration(test::kTestEpoch, r, {});
    const Eigen::Vector3d got = spherical_harmonic_acceleration(j2_only, 2, 0, r);
    EXPECT_LT((got - expected).norm(), 1e-12 * expected.norm()) << r.transpose();
  }
}

TEST(SphericalHarmonicGravity, AccelerationIsTheGradientOfThePotential) {
  const GravityField& field = GravityField::egm96();
  for (const Eigen::Vector3d& r : kPositions) {
    const Eigen::Vector3d a = spherical_harmonic_acceleration(field, 20, 20, r);
    Eigen::Vector3d gradient;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[j] = 1.0;
      gradient[j] = (spherical_harmonic_potential(field, 20, 20, r + d) -
                     spherical_harmonic_potential(field, 20, 20, r - d)) /
                    2.0;
    }
    EXPECT_LT((a - gradient).norm(), 1e-8 * a.norm()) << r.transpose();
    // Tesseral terms only, to check their part separately from the dominant J2.
    GravityField tesseral = field;
    for (int n = 2; n <= 20; ++n) tesseral.set(n, 0, 0.0, 0.0);
    const Eigen::Vector3d a_t = spherical_harmonic_acceleration(tesseral, 20, 20, r);
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[j] = 1.0;
      gradient[j] = (spherical_harmonic_potential(tesseral, 20, 20, r + d) -
                     spherical_harmonic_potential(tesseral, 20, 20, r - d)) /
                    2.0;
    }
    EXPECT_LT((a_t - gradient).norm(), 1e-7 * a_t.norm()) << r.transpose();
  }
}

// An independent evaluation of the potential: fully normalised associated Legendre functions
// by the standard forward recursions (Holmes & Featherstone, J. Geodesy 76, 2002, eqs. 11-13),
// U = GM/r sum_n (a/r)^n sum_m Pbar_nm(sin phi) (C cos m lambda + S sin m lambda).
double potential_by_legendre(const GravityField& field, int degree, const Eigen::Vector3d& r) {
  const double rr = r.norm();
  const double t = r.z() / rr;              // sin(latitude)
  const double u = std::sqrt(1.0 - t * t);  // cos(latitude)
  const double lon = std::atan2(r.y(), r.x());
  std::vector<std::vector<double>> p(degree + 1, std::vector<double>(degree + 1, 0.0));
  p[0][0] = 1.0;
  for (int m = 1; m <= degree; ++m) {
    p[m][m] = u * std::sqrt((2.0 * m + 1.0) / (2.0 * m)) * p[m - 1][m - 1] *
              (m == 1 ? std::sqrt(2.0) : 1.0);
  }
  for (int m = 0; m <= degree; ++m) {
    for (int n = m + 1; n <= degree; ++n) {
      const double a = std::sqrt((2.0 * n - 1.0) * (2.0 * n + 1.0) / ((n - m) * (n + m)));
      const double b = std::sqrt((2.0 * n + 1.0) * (n + m - 1.0) * (n - m - 1.0) /
                                 ((n - m) * (n + m) * (2.0 * n - 3.0)));
      p[n][m] = a * t * p[n - 1][m] - (n >= m + 2 ? b * p[n - 2][m] : 0.0);
    }
  }
  double sum = 0.0;
  for (int n = 2; n <= degree; ++n) {
    double row = 0.0;
    for (int m = 0; m <= n; ++m) {
      row += p[n][m] * (field.c(n, m) * std::cos(m * lon) + field.s(n, m) * std::sin(m * lon));
    }
    sum += std::pow(field.radius_m() / rr, n) * row;
  }
  return field.mu_m3s2() / rr * sum;
}

TEST(SphericalHarmonicGravity, PotentialMatchesAnIndependentLegendreSum) {
  const GravityField& field = GravityField::egm96();
  for (const Eigen::Vector3d& r : kPositions) {
    for (const int degree : {2, 5, 12, 20}) {
      const double expected = potential_by_legendre(field, degree, r);
      EXPECT_NEAR(spherical_harmonic_potential(field, degree, degree, r), expected,
                  1e-11 * std::abs(expected))
          << degree << " at " << r.transpose();
    }
  }
}

TEST(SphericalHarmonicGravity, JacobianIsSymmetricAndTraceFree) {
  const auto term = make_spherical_harmonic_gravity(20, 20);
  for (const Eigen::Vector3d& r : kPositions) {
    Eigen::Matrix3d da_dr, da_dv;
    term->partials(test::kTestEpoch, r, Eigen::Vector3d(1e3, 7e3, 0.0), da_dr, da_dv);
    // A potential field is curl-free (symmetric Jacobian) and harmonic outside the masses.
    EXPECT_LT((da_dr - da_dr.transpose()).norm(), 1e-6 * da_dr.norm()) << r.transpose();
    EXPECT_LT(std::abs(da_dr.trace()), 1e-6 * da_dr.norm()) << r.transpose();
    EXPECT_EQ(da_dv, Eigen::Matrix3d::Zero());
  }
}

// Central differences of the acceleration, step h_m in each coordinate.
Eigen::Matrix3d jacobian_by_differences(const GravityField& field, int degree, int order,
                                        const Eigen::Vector3d& r, double h_m) {
  Eigen::Matrix3d out;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[j] = h_m;
    out.col(j) = (spherical_harmonic_acceleration(field, degree, order, r + d) -
                  spherical_harmonic_acceleration(field, degree, order, r - d)) /
                 (2.0 * h_m);
  }
  return out;
}

TEST(SphericalHarmonicGravity, AnalyticJacobianMatchesCentralDifferences) {
  const GravityField& field = GravityField::egm96();
  GravityField tesseral = field;  // without the zonals, which dominate the full Jacobian
  for (int n = 2; n <= 20; ++n) tesseral.set(n, 0, 0.0, 0.0);
  // LEO points (1 m steps) and GEO points (10 m steps): the truncation error of the difference,
  // ~(h n / r)^2, and its rounding error, ~1e-16 |a| / (h |J|), both stay near 1e-9.
  const std::vector<std::pair<Eigen::Vector3d, double>> points = {
      {{6778e3, 0.0, 0.0}, 1.0},         {{4123e3, -3217e3, 4480e3}, 1.0},
      {{-1000e3, 2000e3, -6600e3}, 1.0}, {{100e3, 50e3, 7000e3}, 1.0},
      {{42164e3, 0.0, 0.0}, 10.0},       {{-29814e3, 29814e3, 200e3}, 10.0}};
  for (const int degree : {12, 20}) {
    for (const auto& [r, h_m] : points) {
      for (const GravityField* f : {&field, static_cast<const GravityField*>(&tesseral)}) {
        const Eigen::Matrix3d analytic =
            spherical_harmonic_acceleration_jacobian(*f, degree, degree, r);
        const Eigen::Matrix3d numeric = jacobian_by_differences(*f, degree, degree, r, h_m);
        EXPECT_LT((analytic - numeric).norm(), 1e-7 * numeric.norm())
            << degree << "x" << degree << (f == &field ? "" : " tesseral") << " at "
            << r.transpose() << "\n"
            << analytic << "\n"
            << numeric;
      }
    }
  }
}

TEST(SphericalHarmonicGravity, AnalyticJacobianOfATruncatedOrderMatchesDifferences) {
  // Order below degree: the recursion stops at order + 2 columns.
  const GravityField& field = GravityField::egm96();
  const Eigen::Vector3d r(4123e3, -3217e3, 4480e3);
  for (const int order : {0, 1, 4}) {
    const Eigen::Matrix3d analytic = spherical_harmonic_acceleration_jacobian(field, 12, order, r);
    const Eigen::Matrix3d numeric = jacobian_by_differences(field, 12, order, r, 1.0);
    EXPECT_LT((analytic - numeric).norm(), 1e-7 * numeric.norm()) << "12x" << order;
  }
}

TEST(SphericalHarmonicGravity, ForceTermPartialsMatchDifferencesInGcrf) {
  // The term's partials include the GCRF -> ITRF rotation: compare with central differences
  // of the term's own acceleration at an epoch away from the rotation nodes.
  const auto term = make_spherical_harmonic_gravity(12, 12);
  const Epoch t = test::after(43200.0 * 3 + 1234.5);
  const Eigen::Vector3d r(4123e3, -3217e3, 4480e3);
  Eigen::Matrix3d da_dr, da_dv;
  term->partials(t, r, Eigen::Vector3d(1e3, 7e3, 0.0), da_dr, da_dv);
  Eigen::Matrix3d numeric;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[j] = 1.0;
    numeric.col(j) = (term->acceleration(t, r + d, {}) - term->acceleration(t, r - d, {})) / 2.0;
  }
  EXPECT_LT((da_dr - numeric).norm(), 1e-7 * numeric.norm()) << da_dr << "\n" << numeric;
  EXPECT_EQ(da_dv, Eigen::Matrix3d::Zero());
}

TEST(SphericalHarmonicGravity, TruncationConverges) {
  // Each added degree changes the LEO acceleration by less: |a_20 - a_n| shrinks with n.
  const GravityField& field = GravityField::egm96();
  const Eigen::Vector3d r(4123e3, -3217e3, 4480e3);
  const Eigen::Vector3d full = spherical_harmonic_acceleration(field, 20, 20, r);
  const double err4 = (spherical_harmonic_acceleration(field, 4, 4, r) - full).norm();
  const double err8 = (spherical_harmonic_acceleration(field, 8, 8, r) - full).norm();
  const double err16 = (spherical_harmonic_acceleration(field, 16, 16, r) - full).norm();
  EXPECT_GT(err4, err8);
  EXPECT_GT(err8, err16);
  EXPECT_LT(err16, 1e-4);  // degree 17-20 at LEO: ~1e-5 m/s^2 (Kaula's rule)
  EXPECT_GT(err4, 1e-4);
}

// The geostationary longitudes where the tesseral along-track acceleration vanishes: stable
// near 75.1 E and 105.3 W, unstable near 11.5 W and 161.9 E (Soop, Handbook of Geostationary
// Orbits, 1994, sec. 4.3; also Vallado 4th ed., sec. 9.8).
TEST(SphericalHarmonicGravity, GeostationaryEquilibriumLongitudes) {
  const GravityField& field = GravityField::egm96();
  const double r = 42164.2e3;
  auto east_acceleration = [&](double longitude_deg) {
    const double lon = longitude_deg * constants::kPi / 180.0;
    const Eigen::Vector3d pos(r * std::cos(lon), r * std::sin(lon), 0.0);
    const Eigen::Vector3d east(-std::sin(lon), std::cos(lon), 0.0);
    return spherical_harmonic_acceleration(field, 20, 20, pos).dot(east);
  };
  std::vector<double> zeros;
  for (double lon = -180.0; lon < 180.0; lon += 0.5) {
    double lo = lon;
    double hi = lon + 0.5;
    if ((east_acceleration(lo) > 0.0) == (east_acceleration(hi) > 0.0)) continue;
    while (hi - lo > 1e-4) {
      const double mid = 0.5 * (lo + hi);
      ((east_acceleration(mid) > 0.0) == (east_acceleration(lo) > 0.0) ? lo : hi) = mid;
    }
    zeros.push_back(0.5 * (lo + hi));
  }
  ASSERT_EQ(zeros.size(), 4u);
  const double expected[] = {-105.3, -11.5, 75.1, 161.9};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(zeros[k], expected[k], 1.0) << k;
}

TEST(GravityField, ParsesTheDistributionFormat) {
  const GravityField field = GravityField::from_text(
      "# comment\n"
      "    2    0 -0.484165371736D-03  0.000000000000D+00  0.35610635D-10  0.00000000D+00\n"
      "\n"
      "gfc  2    2  0.243914352398e-05 -0.140016683654e-05\n"
      "    9    9 -0.477475386132E-07  0.966412847714E-07\n",
      3.986004415e14, 6378136.3, 4);
  EXPECT_EQ(field.c(2, 0), -0.484165371736e-03);
  EXPECT_EQ(field.s(2, 2), -0.140016683654e-05);
  EXPECT_EQ(field.max_degree(), 4);
  EXPECT_THROW(GravityField::from_text("2 0 x y\n", 1.0, 1.0, 4), std::invalid_argument);
  EXPECT_THROW(GravityField::from_text("2 3 1 1\n", 1.0, 1.0, 4), std::invalid_argument);
  EXPECT_THROW(make_spherical_harmonic_gravity(21, 21), std::invalid_argument);
  EXPECT_THROW(make_spherical_harmonic_gravity(8, 9), std::invalid_argument);
  EXPECT_THROW(make_spherical_harmonic_gravity(1, 0), std::invalid_argument);
}

TEST(SphericalHarmonicGravity, ForceTermRotatesIntoItrf) {
  // The term must equal R^T a_itrf(R r) with R the full GCRF->ITRF matrix of frames.hpp, to the
  // interpolation accuracy of the rotation cache (< 1e-9 rad).
  const auto term = make_spherical_harmonic_gravity(8, 8);
  const GravityField& field = GravityField::egm96();
  for (double offset_s : {0.0, 3600.0, 21600.0, 43200.0 * 3 + 1234.5, -86400.0 * 5}) {
    const Epoch t = test::after(offset_s);
    const Eigen::Matrix3d m = gcrf_to_itrf_matrix(t, EarthOrientation::current(t));
    const Eigen::Vector3d r(4123e3, -3217e3, 4480e3);
    const Eigen::Vector3d expected =
        m.transpose() * spherical_harmonic_acceleration(field, 8, 8, m * r);
    const Eigen::Vector3d got = term->acceleration(t, r, {});
    EXPECT_LT((got - expected).norm(), 2e-9 * 1e-2) << offset_s;
  }
}

// The AVX2/FMA kernels (column-wise recursion) against the portable row-wise one: the same sums
// in another order, so they agree to rounding, for every degree/order shape the column pairing
// handles (even and odd order counts, order below degree, order 0).
TEST(SphericalHarmonicGravity, SimdKernelsAgreeWithThePortableOne) {
  if (!harmonic_simd_kernel_available()) GTEST_SKIP() << "no AVX2/FMA on this CPU";
  const GravityField& field = GravityField::egm96();
  const std::vector<std::pair<int, int>> shapes = {{2, 0},  {2, 2},  {3, 1},   {8, 8},   {12, 12},
                                                   {12, 5}, {12, 0}, {13, 13}, {20, 20}, {20, 7}};
  for (const auto& [degree, order] : shapes) {
    for (const Eigen::Vector3d& r : kPositions) {
      const Eigen::Vector3d fast =
          spherical_harmonic_acceleration(field, degree, order, r, HarmonicKernel::Simd);
      const Eigen::Vector3d portable =
          spherical_harmonic_acceleration(field, degree, order, r, HarmonicKernel::Portable);
      EXPECT_LT((fast - portable).norm(), 1e-14 * portable.norm())
          << degree << "x" << order << " at " << r.transpose();
      const Eigen::Matrix3d fast_jacobian =
          spherical_harmonic_acceleration_jacobian(field, degree, order, r, HarmonicKernel::Simd);
      const Eigen::Matrix3d portable_jacobian = spherical_harmonic_acceleration_jacobian(
          field, degree, order, r, HarmonicKernel::Portable);
      EXPECT_LT((fast_jacobian - portable_jacobian).norm(), 1e-14 * portable_jacobian.norm())
          << degree << "x" << order << " at " << r.transpose();
    }
  }
}

// The STM path asks for acceleration and partials at once: they must be those of the separate
// calls, the acceleration bit for bit (a propagation must not move when the STM is asked for),
// with each kernel.
TEST(SphericalHarmonicGravity, AccelerationAndPartialsTogetherMatchTheSeparateCalls) {
  const Epoch t = test::after(43200.0 * 3 + 1234.5);
  for (const HarmonicKernel kernel :
       {HarmonicKernel::Fastest, HarmonicKernel::Portable, HarmonicKernel::Simd}) {
    for (const int degree : {4, 12, 20}) {
      const auto term =
          make_spherical_harmonic_gravity(degree, degree, GravityField::egm96(), kernel);
      for (const Eigen::Vector3d& r : kPositions) {
        Eigen::Vector3d a;
        Eigen::Matrix3d da_dr, da_dv;
        term->acceleration_and_partials(t, r, Eigen::Vector3d(1e3, 7e3, 0.0), a, da_dr, da_dv);
        const Eigen::Vector3d expected = term->acceleration(t, r, {});
        Eigen::Matrix3d expected_dr, expected_dv;
        term->partials(t, r, {}, expected_dr, expected_dv);
        EXPECT_EQ(a, expected) << degree << " " << r.transpose();
        EXPECT_LT((da_dr - expected_dr).norm(), 1e-14 * expected_dr.norm()) << degree;
        EXPECT_EQ(da_dv, Eigen::Matrix3d::Zero());
      }
    }
  }
}

}  // namespace
}  // namespace argus::astro
