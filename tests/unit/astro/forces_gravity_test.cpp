// Gravity terms, the composite model, the numerical partials of the base class and the presets.
#include <gtest/gtest.h>

#include <cmath>

#include "argus/astro/constants.hpp"
#include "argus/astro/force_model.hpp"
#include "orbit_test_util.hpp"

namespace argus::astro {
namespace {

using test::kTestEpoch;
constexpr double kMu = constants::kEarthMu_m3s2;
constexpr double kRe = constants::kEarthRadius_m;
constexpr double kJ2 = constants::kEarthJ2;

// Central differences of a term's acceleration with a small fixed step, as an independent check
// of analytic partials (a different step from the base class's).
void numeric_partials(const ForceModel& model, const Eigen::Vector3d& r, const Eigen::Vector3d& v,
                      Eigen::Matrix3d& da_dr, Eigen::Matrix3d& da_dv) {
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d dr = Eigen::Vector3d::Zero();
    dr[j] = 1.0;  // 1 m
    da_dr.col(j) =
        (model.acceleration(kTestEpoch, r + dr, v) - model.acceleration(kTestEpoch, r - dr, v)) /
        2.0;
    Eigen::Vector3d dv = Eigen::Vector3d::Zero();
    dv[j] = 1e-3;  // 1 mm/s
    da_dv.col(j) =
        (model.acceleration(kTestEpoch, r, v + dv) - model.acceleration(kTestEpoch, r, v - dv)) /
        2e-3;
  }
}

const Eigen::Vector3d kSamplePosition(4123e3, -3217e3, 4480e3);
const Eigen::Vector3d kSampleVelocity(2.1e3, 6.3e3, -3.0e3);

TEST(PointMassGravity, IsMuOverRSquaredTowardTheCentre) {
  const auto gravity = make_point_mass_gravity();
  const Eigen::Vector3d a = gravity->acceleration(kTestEpoch, kSamplePosition, kSampleVelocity);
  const double r = kSamplePosition.norm();
  EXPECT_NEAR(a.norm(), kMu / (r * r), 1e-15 * kMu / (r * r) * 10);
  EXPECT_NEAR(a.normalized().dot(-kSamplePosition.normalized()), 1.0, 1e-15);
  EXPECT_EQ(gravity->name(), "point-mass");
}

TEST(J2Gravity, MatchesTheZonalPotentialAtEquatorAndPole) {
  const auto j2 = make_j2_gravity();
  const double r = 7000e3;
  // Equator: U = mu/r (1 + J2/2 (Re/r)^2) -> radial -3/2 J2 mu Re^2 / r^4 (inward).
  const Eigen::Vector3d a_eq = j2->acceleration(kTestEpoch, {r, 0, 0}, {});
  EXPECT_NEAR(a_eq.x(), -1.5 * kJ2 * kMu * kRe * kRe / std::pow(r, 4), 1e-18);
  EXPECT_EQ(a_eq.y(), 0.0);
  EXPECT_EQ(a_eq.z(), 0.0);
  // Pole: U = mu/r (1 - J2 (Re/r)^2) -> radial +3 J2 mu Re^2 / r^4 (outward).
  const Eigen::Vector3d a_pole = j2->acceleration(kTestEpoch, {0, 0, r}, {});
  EXPECT_NEAR(a_pole.z(), 3.0 * kJ2 * kMu * kRe * kRe / std::pow(r, 4), 1e-18);
  EXPECT_NEAR(a_pole.head<2>().norm(), 0.0, 1e-20);
}

TEST(J2Gravity, IsTheGradientOfThePotential) {
  // U_J2 = -mu J2 Re^2 / r^3 * P2(z / r), P2(x) = (3 x^2 - 1) / 2 (Vallado 4th ed., eq. 8-24).
  auto potential = [](const Eigen::Vector3d& p) {
    const double r = p.norm();
    const double s = p.z() / r;
    return -kMu * kJ2 * kRe * kRe / (r * r * r) * 0.5 * (3.0 * s * s - 1.0);
  };
  const auto j2 = make_j2_gravity();
  const Eigen::Vector3d a = j2->acceleration(kTestEpoch, kSamplePosition, kSampleVelocity);
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[j] = 10.0;
    const double gradient =
        (potential(kSamplePosition + d) - potential(kSamplePosition - d)) / 20.0;
    EXPECT_NEAR(a[j], gradient, 1e-9 * a.norm()) << "component " << j;
  }
}

TEST(GravityPartials, AnalyticMatchNumeric) {
  for (const auto& model : {make_point_mass_gravity(), make_j2_gravity()}) {
    for (const Eigen::Vector3d& r :
         {kSamplePosition, Eigen::Vector3d(7000e3, 0, 0), Eigen::Vector3d(0, 0, 6600e3),
          Eigen::Vector3d(-30000e3, 25000e3, -1000e3)}) {
      Eigen::Matrix3d analytic_dr, analytic_dv, numeric_dr, numeric_dv;
      model->partials(kTestEpoch, r, kSampleVelocity, analytic_dr, analytic_dv);
      numeric_partials(*model, r, kSampleVelocity, numeric_dr, numeric_dv);
      EXPECT_LT((analytic_dr - numeric_dr).norm(), 1e-7 * numeric_dr.norm())
          << model->name() << " at " << r.transpose() << "\n"
          << analytic_dr << "\nvs\n"
          << numeric_dr;
      EXPECT_EQ(analytic_dv, Eigen::Matrix3d::Zero());
      // Gravity is a gradient field: its Jacobian is symmetric.
      EXPECT_LT((analytic_dr - analytic_dr.transpose()).norm(), 1e-12 * analytic_dr.norm());
      // ...and harmonic outside the masses: trace (Laplacian of U) = 0.
      EXPECT_LT(std::abs(analytic_dr.trace()), 1e-12 * analytic_dr.norm());
    }
  }
}

// A toy term with a closed-form Jacobian, to check the base class's finite differences:
// a = -k |v| v + c (r . r) e_x  ->  da/dv = -k (|v| I + v v^T / |v|),  da/dr = 2 c e_x r^T.
class ToyDrag final : public ForceModel {
 public:
  static constexpr double kK = 1e-12;
  static constexpr double kC = 1e-18;
  std::string_view name() const override { return "toy"; }
  Eigen::Vector3d acceleration(Epoch, const Eigen::Vector3d& r,
                               const Eigen::Vector3d& v) const override {
    return -kK * v.norm() * v + kC * r.squaredNorm() * Eigen::Vector3d::UnitX();
  }
};

TEST(ForceModelPartials, DefaultFiniteDifferencesMatchClosedForm) {
  const ToyDrag toy;
  Eigen::Matrix3d da_dr, da_dv;
  toy.partials(kTestEpoch, kSamplePosition, kSampleVelocity, da_dr, da_dv);
  const double speed = kSampleVelocity.norm();
  const Eigen::Matrix3d expected_dv =
      -ToyDrag::kK *
      (speed * Eigen::Matrix3d::Identity() + kSampleVelocity * kSampleVelocity.transpose() / speed);
  Eigen::Matrix3d expected_dr = Eigen::Matrix3d::Zero();
  expected_dr.row(0) = 2.0 * ToyDrag::kC * kSamplePosition.transpose();
  EXPECT_LT((da_dv - expected_dv).norm(), 1e-8 * expected_dv.norm());
  EXPECT_LT((da_dr - expected_dr).norm(), 1e-8 * expected_dr.norm());
}

TEST(CompositeForceModel, SumsTermsAndPartials) {
  const auto point = make_point_mass_gravity();
  const auto j2 = make_j2_gravity();
  const CompositeForceModel both({point, j2, nullptr});
  EXPECT_EQ(both.name(), "point-mass+j2");
  EXPECT_EQ(both.terms().size(), 2u);
  const Eigen::Vector3d sum = point->acceleration(kTestEpoch, kSamplePosition, kSampleVelocity) +
                              j2->acceleration(kTestEpoch, kSamplePosition, kSampleVelocity);
  EXPECT_EQ(both.acceleration(kTestEpoch, kSamplePosition, kSampleVelocity), sum);
  Eigen::Matrix3d dr, dv, dr1, dv1, dr2, dv2;
  both.partials(kTestEpoch, kSamplePosition, kSampleVelocity, dr, dv);
  point->partials(kTestEpoch, kSamplePosition, kSampleVelocity, dr1, dv1);
  j2->partials(kTestEpoch, kSamplePosition, kSampleVelocity, dr2, dv2);
  EXPECT_LT((dr - (dr1 + dr2)).norm(), 1e-15 * dr.norm());
  const CompositeForceModel none({});
  EXPECT_EQ(none.acceleration(kTestEpoch, kSamplePosition, kSampleVelocity),
            Eigen::Vector3d::Zero());
}

TEST(ApproximatePartials, AccelerationFromOneModelPartialsFromTheOther) {
  const auto leo = make_force_model(ForceModelPreset::Leo);
  const auto j2 = make_force_model(ForceModelPreset::J2);
  const auto mixed = with_approximate_partials(leo, j2);
  EXPECT_EQ(mixed->acceleration(kTestEpoch, kSamplePosition, kSampleVelocity),
            leo->acceleration(kTestEpoch, kSamplePosition, kSampleVelocity));
  Eigen::Vector3d a;
  Eigen::Matrix3d dr, dv, dr_j2, dv_j2, dr_leo, dv_leo;
  mixed->acceleration_and_partials(kTestEpoch, kSamplePosition, kSampleVelocity, a, dr, dv);
  j2->partials(kTestEpoch, kSamplePosition, kSampleVelocity, dr_j2, dv_j2);
  leo->partials(kTestEpoch, kSamplePosition, kSampleVelocity, dr_leo, dv_leo);
  EXPECT_EQ(a, leo->acceleration(kTestEpoch, kSamplePosition, kSampleVelocity));
  EXPECT_EQ(dr, dr_j2);
  EXPECT_EQ(dv, dv_j2);
  // What the approximation leaves out: well below 1e-3 of the gradient at 500 km.
  EXPECT_LT((dr_leo - dr_j2).norm(), 1e-3 * dr_leo.norm());
  EXPECT_NE(mixed->name().find("partials: point-mass+j2"), std::string_view::npos) << mixed->name();
  EXPECT_THROW(with_approximate_partials(nullptr, j2), std::invalid_argument);
}

// partials_depend_on_velocity lets the variational equations skip d(a)/d(v) Phi_v: true as
// soon as a term's partials may depend on the velocity (drag), and then da/dv is not zero;
// false for gravity alone, whose da/dv is zero; the approximate-partials model says what its
// partials' model says.
TEST(ForceModelPartials, SayWhetherTheyDependOnTheVelocity) {
  const auto leo = make_force_model(ForceModelPreset::Leo);  // drag among its terms
  const auto j2 = make_force_model(ForceModelPreset::J2);
  EXPECT_TRUE(leo->partials_depend_on_velocity());
  EXPECT_FALSE(j2->partials_depend_on_velocity());
  EXPECT_FALSE(make_force_model(ForceModelPreset::TwoBody)->partials_depend_on_velocity());
  EXPECT_FALSE(with_approximate_partials(leo, j2)->partials_depend_on_velocity());
  EXPECT_TRUE(with_approximate_partials(j2, leo)->partials_depend_on_velocity());
  Eigen::Matrix3d dr, dv;
  leo->partials(kTestEpoch, kSamplePosition, kSampleVelocity, dr, dv);
  EXPECT_GT(dv.norm(), 0.0);
  j2->partials(kTestEpoch, kSamplePosition, kSampleVelocity, dr, dv);
  EXPECT_EQ(dv, Eigen::Matrix3d::Zero());
}

TEST(ForceModelPreset, ParsesAndPrints) {
  for (const auto preset : {ForceModelPreset::TwoBody, ForceModelPreset::J2, ForceModelPreset::Leo,
                            ForceModelPreset::Geo}) {
    EXPECT_EQ(parse_force_model_preset(to_string(preset)), preset);
  }
  EXPECT_EQ(parse_force_model_preset("TwoBody"), ForceModelPreset::TwoBody);
  EXPECT_EQ(parse_force_model_preset("two-body"), ForceModelPreset::TwoBody);
  EXPECT_EQ(parse_force_model_preset("J2"), ForceModelPreset::J2);
  EXPECT_EQ(parse_force_model_preset("LEO"), ForceModelPreset::Leo);
  EXPECT_FALSE(parse_force_model_preset("j3").has_value());
  EXPECT_FALSE(parse_force_model_preset("").has_value());
}

TEST(ForceModelPreset, TwoBodyAndJ2AreWhatTheySay) {
  const auto two_body = make_force_model(ForceModelPreset::TwoBody);
  EXPECT_EQ(two_body->acceleration(kTestEpoch, kSamplePosition, kSampleVelocity),
            make_point_mass_gravity()->acceleration(kTestEpoch, kSamplePosition, kSampleVelocity));
  const auto j2 = make_force_model(ForceModelPreset::J2);
  EXPECT_EQ(j2->name(), "point-mass+j2");
}

}  // namespace
}  // namespace argus::astro
