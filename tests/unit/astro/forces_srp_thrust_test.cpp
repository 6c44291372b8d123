// Solar radiation pressure, the Earth's shadow, and the finite-burn thrust term.
#include <gtest/gtest.h>

#include <cmath>

#include "argus/astro/constants.hpp"
#include "argus/astro/forces/srp.hpp"
#include "argus/astro/forces/third_body.hpp"
#include "argus/astro/forces/thrust.hpp"
#include "argus/astro/propagator.hpp"
#include "orbit_test_util.hpp"

namespace argus::astro {
namespace {

TEST(Shadow, SunlitUmbraAndPenumbra) {
  const Eigen::Vector3d sun = sun_position_gcrf(test::kTestEpoch);
  const Eigen::Vector3d e_sun = sun.normalized();
  const Eigen::Vector3d side = e_sun.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d sunlit = 7000e3 * e_sun;
  const Eigen::Vector3d behind = -7000e3 * e_sun;
  for (const ShadowModel model : {ShadowModel::Cylindrical, ShadowModel::Conical}) {
    EXPECT_EQ(shadow_fraction(sunlit, sun, model), 1.0);
    EXPECT_EQ(shadow_fraction(behind, sun, model), 0.0);
    EXPECT_EQ(shadow_fraction(7000e3 * side, sun, model), 1.0);
  }
  EXPECT_EQ(shadow_fraction(behind, sun, ShadowModel::None), 1.0);
  // On the edge of the shadow cylinder the conical model is in penumbra, and the fraction grows
  // monotonically outward through it.
  const double re = constants::kEarthRadius_m;
  double previous = -1.0;
  for (double offset_km = -30.0; offset_km <= 30.0; offset_km += 5.0) {
    const Eigen::Vector3d r = -7000e3 * e_sun + (re + offset_km * 1e3) * side;
    const double nu = shadow_fraction(r, sun, ShadowModel::Conical);
    EXPECT_GE(nu, previous);
    previous = nu;
  }
  const double edge = shadow_fraction(-7000e3 * e_sun + re * side, sun, ShadowModel::Conical);
  EXPECT_GT(edge, 0.2);
  EXPECT_LT(edge, 0.8);
}

TEST(SolarRadiationPressure, PushesAwayFromTheSunWithTheInverseSquareLaw) {
  const double cr_a_m = 0.02;
  const auto srp = make_srp(cr_a_m, ShadowModel::Conical);
  const Epoch t = test::kTestEpoch;
  const Eigen::Vector3d sun = sun_position_gcrf(t);
  const Eigen::Vector3d r = 42164e3 * sun.normalized().cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d a = srp->acceleration(t, r, {});
  const double d = (r - sun).norm();
  const double au = constants::kAstronomicalUnit_m;
  // 4.56e-6 N/m^2 at 1 au (Montenbruck & Gill eq. 3.69) times Cr A/m times (1 au/d)^2.
  EXPECT_NEAR(a.norm(), 4.56e-6 * cr_a_m * au * au / (d * d), 1e-20);
  EXPECT_NEAR(a.normalized().dot((r - sun).normalized()), 1.0, 1e-15);
  EXPECT_EQ(srp->acceleration(t, -7000e3 * sun.normalized(), {}), Eigen::Vector3d::Zero());
}

TEST(Thrust, InertialBurnInFreeSpaceIsExactKinematics) {
  // No gravity: x(t) is piecewise quadratic, which DOP853 integrates exactly, provided no step
  // straddles the switch-on or switch-off (the propagator stops there).
  ConstantThrust burn;
  burn.start = test::after(1000.0);
  burn.duration_s = 600.0;
  burn.acceleration_mps2 = Eigen::Vector3d(1e-3, -2e-3, 5e-4);
  burn.frame = ThrustFrame::Inertial;
  const auto model = std::make_shared<const CompositeForceModel>(std::vector{make_thrust(burn)});
  std::vector<Epoch> cuts;
  model->discontinuities(test::kTestEpoch, test::after(5000.0), cuts);
  ASSERT_EQ(cuts.size(), 2u);
  const Propagator propagator(model);
  const CartesianState start{test::kTestEpoch, Eigen::Vector3d(7000e3, 0, 0),
                             Eigen::Vector3d(0, 7500, 0)};
  const double total_s = 5000.0;
  const CartesianState end = propagator.propagate_to(start, test::after(total_s));
  const Eigen::Vector3d dv = burn.delta_v_mps();
  const double mid_burn_s = 1000.0 + 300.0;
  EXPECT_LT((end.velocity_mps - (start.velocity_mps + dv)).norm(), 1e-9);
  const Eigen::Vector3d expected_r =
      start.position_m + start.velocity_mps * total_s + dv * (total_s - mid_burn_s);
  EXPECT_LT((end.position_m - expected_r).norm(), 1e-6);
  // Backward through the burn, too.
  const CartesianState back = propagator.propagate_to(end, test::kTestEpoch);
  EXPECT_LT((back.position_m - start.position_m).norm(), 1e-6);
}

TEST(Thrust, TangentialRtnBurnRaisesTheEnergyByVDotDv) {
  const test::Elements el{7000e3, 0.0, 0.5, 0.1, 0.0, 0.0};
  const CartesianState start = test::state_from_elements(test::kTestEpoch, el);
  ConstantThrust burn;
  burn.start = test::after(100.0);
  burn.duration_s = 10.0;
  burn.acceleration_mps2 = Eigen::Vector3d(0.0, 0.1, 0.0);  // 1 m/s along-track
  const auto model = std::make_shared<const CompositeForceModel>(
      std::vector{make_point_mass_gravity(), make_thrust(burn)});
  const CartesianState end = Propagator(model).propagate_to(start, test::after(3000.0));
  const double speed = start.velocity_mps.norm();
  // Specific energy gain v dv + dv^2/2 for a short burn along the velocity of a circular orbit.
  const double gain = test::specific_energy(end) - test::specific_energy(start);
  EXPECT_NEAR(gain, speed * 1.0 + 0.5, 1e-3 * speed);
  // The orbit normal is unchanged by an in-plane burn.
  const Eigen::Vector3d h0 = start.position_m.cross(start.velocity_mps).normalized();
  const Eigen::Vector3d h1 = end.position_m.cross(end.velocity_mps).normalized();
  EXPECT_LT((h1 - h0).norm(), 1e-12);
  EXPECT_THROW(make_thrust(ConstantThrust{test::kTestEpoch, -1.0, {}, ThrustFrame::Rtn}),
               std::invalid_argument);
}

}  // namespace
}  // namespace argus::astro
