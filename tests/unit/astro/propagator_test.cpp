// The numerical propagator: conservation laws, the closed-form two-body solution, the J2 secular
// nodal rate, the STM against finite differences, time reversibility; dense output, event
// location, and the full force models end to end.
#include "argus/astro/propagator.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>

#include "argus/astro/constants.hpp"
#include "argus/astro/forces/drag.hpp"
#include "argus/astro/forces/gravity.hpp"
#include "argus/astro/forces/srp.hpp"
#include "argus/astro/forces/third_body.hpp"
#include "argus/astro/forces/thrust.hpp"
#include "orbit_test_util.hpp"

namespace argus::astro {
namespace {

using test::Elements;
using test::kTestEpoch;

Propagator two_body_propagator(IntegratorSettings settings = {}) {
  return Propagator(make_force_model(ForceModelPreset::TwoBody), settings);
}

TEST(Propagator, TwoBodyConservesEnergyAndAngularMomentumOver10Days) {
  const Elements el{7000e3, 0.01, 0.9, 0.3, 0.5, 0.2};
  const CartesianState start = test::state_from_elements(kTestEpoch, el);
  const Propagator propagator = two_body_propagator();
  const double energy0 = test::specific_energy(start);
  const Eigen::Vector3d h0 = start.position_m.cross(start.velocity_mps);
  CartesianState s = start;
  for (int day = 1; day <= 10; ++day) {
    s = propagator.propagate_to(s, test::after(day * constants::kSecondsPerDay));
    const double energy = test::specific_energy(s);
    EXPECT_LT(std::abs((energy - energy0) / energy0), 1e-11) << "day " << day;
    const Eigen::Vector3d h = s.position_m.cross(s.velocity_mps);
    EXPECT_LT((h - h0).norm() / h0.norm(), 1e-11) << "day " << day;
  }
  // One call over the whole span too (no restarts).
  const CartesianState end =
      propagator.propagate_to(start, test::after(10 * constants::kSecondsPerDay));
  EXPECT_LT(std::abs((test::specific_energy(end) - energy0) / energy0), 1e-11);
}

// Position error after 2 days + 20 min against Kepler's equation, at the default tolerances and
// at 10x tighter ones, with each method: the global error must shrink with the tolerance, unless
// it is already at the floor set by round-off and the DOP853 start-up legs (here 1e-11 of the
// orbit's size: on the near-circular cases the multistep method ends at ~1e-12 of it, where
// tightening cannot help).
TEST(Propagator, TwoBodyMatchesClosedFormKepler) {
  struct Case {
    Elements elements;
    double max_error_default_m;
  };
  for (const IntegrationMethod method : {IntegrationMethod::Automatic, IntegrationMethod::Dop853}) {
    for (const Case& c : {Case{Elements{7000e3, 0.01, 0.9, 0.3, 0.5, 0.2}, 1e-3},
                          Case{Elements{26560e3, 0.7, 1.1, 2.0, 4.0, 3.0}, 5e-2},  // Molniya-like
                          Case{Elements{42164e3, 0.0005, 0.001, 0.0, 1.0, 5.0}, 1e-3}}) {
      const Elements& el = c.elements;
      const CartesianState start = test::state_from_elements(kTestEpoch, el);
      const double dt_s = 2.0 * constants::kSecondsPerDay + 1234.5;
      Elements later = el;
      const double n = std::sqrt(constants::kEarthMu_m3s2 / (el.a_m * el.a_m * el.a_m));
      later.mean_anomaly_rad = el.mean_anomaly_rad + n * dt_s;
      const Epoch target = test::after(dt_s);
      const CartesianState expected = test::state_from_elements(target, later);
      IntegratorSettings settings;
      settings.method = method;
      const CartesianState got = two_body_propagator(settings).propagate_to(start, target);
      const double error_m = (got.position_m - expected.position_m).norm();
      const int label = static_cast<int>(method);
      EXPECT_LT(error_m, c.max_error_default_m) << "a = " << el.a_m << ", method " << label;
      EXPECT_LT((got.velocity_mps - expected.velocity_mps).norm(), c.max_error_default_m * n * 10.0)
          << "a = " << el.a_m << ", method " << label;
      EXPECT_EQ(got.epoch, target);

      IntegratorSettings tighter = settings;
      tighter.relative_tolerance = settings.relative_tolerance / 10.0;
      const CartesianState better = two_body_propagator(tighter).propagate_to(start, target);
      const double better_error_m = (better.position_m - expected.position_m).norm();
      const double round_off_floor_m = 1e-11 * el.a_m;
      if (error_m > round_off_floor_m) {
        EXPECT_LT(better_error_m, 0.3 * error_m) << "a = " << el.a_m << ", method " << label;
      } else {
        EXPECT_LT(better_error_m, round_off_floor_m) << "a = " << el.a_m << ", method " << label;
      }
    }
  }
}

TEST(Propagator, BackwardPropagationReturnsToStart) {
  const CartesianState start =
      test::state_from_elements(kTestEpoch, Elements{6900e3, 0.02, 1.7, 1.0, 2.0, 3.0});
  const Propagator propagator(make_force_model(ForceModelPreset::J2));
  const Epoch later = test::after(3.0 * constants::kSecondsPerDay);
  const CartesianState forward = propagator.propagate_to(start, later);
  const CartesianState back = propagator.propagate_to(forward, kTestEpoch);
  EXPECT_EQ(back.epoch, kTestEpoch);
  // Each leg carries its own global error (a few mm at the default tolerances).
  EXPECT_LT((back.position_m - start.position_m).norm(), 1e-2);
  EXPECT_LT((back.velocity_mps - start.velocity_mps).norm(), 1e-5);
  // Backward first, then forward.
  const Epoch earlier = test::after(-1.5 * constants::kSecondsPerDay);
  const CartesianState past = propagator.propagate_to(start, earlier);
  const CartesianState again = propagator.propagate_to(past, kTestEpoch);
  EXPECT_LT((again.position_m - start.position_m).norm(), 1e-2);
}

// Mean of the osculating semi-major axis, eccentricity and inclination over whole orbits: to
// first order in J2 their short-period terms average out over the mean anomaly, which leaves
// the mean elements of the secular theory (Brouwer 1959; Vallado 4th ed., sec. 9.6).
TEST(Propagator, J2NodalRegressionMatchesSecularRate) {
  const Elements el{7000e3, 0.01, 0.9, 0.3, 0.5, 0.2};
  const CartesianState start = test::state_from_elements(kTestEpoch, el);
  const Propagator propagator(make_force_model(ForceModelPreset::J2));
  const double mu = constants::kEarthMu_m3s2;
  const double period_s = 2.0 * constants::kPi * std::sqrt(el.a_m * el.a_m * el.a_m / mu);
  const int samples_per_orbit = 64;
  const int orbits = 150;  // ~ 10 days
  const double dt_s = period_s / samples_per_orbit;
  // Linear least squares of the (unwrapped) node against time, and the means of a, e, i.
  double sum_t = 0, sum_t2 = 0, sum_node = 0, sum_t_node = 0, sum_a = 0, sum_e = 0, sum_i = 0;
  double previous_node = 0.0;
  double node_offset = 0.0;
  CartesianState s = start;
  const int count = orbits * samples_per_orbit;
  for (int k = 0; k < count; ++k) {
    if (k > 0) s = propagator.propagate_to(s, test::after(k * dt_s));
    const Eigen::Vector3d h = s.position_m.cross(s.velocity_mps);
    double node = std::atan2(h.x(), -h.y());
    if (k > 0 && node - previous_node > constants::kPi) node_offset -= 2.0 * constants::kPi;
    if (k > 0 && node - previous_node < -constants::kPi) node_offset += 2.0 * constants::kPi;
    previous_node = node;
    node += node_offset;
    const double r = s.position_m.norm();
    const double a = 1.0 / (2.0 / r - s.velocity_mps.squaredNorm() / mu);
    const Eigen::Vector3d e_vec = s.velocity_mps.cross(h) / mu - s.position_m / r;
    const double t = k * dt_s;
    sum_t += t;
    sum_t2 += t * t;
    sum_node += node;
    sum_t_node += t * node;
    sum_a += a;
    sum_e += e_vec.norm();
    sum_i += std::acos(h.z() / h.norm());
  }
  const double nd = static_cast<double>(count);
  const double rate = (nd * sum_t_node - sum_t * sum_node) / (nd * sum_t2 - sum_t * sum_t);
  const double a_mean = sum_a / nd;
  const double e_mean = sum_e / nd;
  const double i_mean = sum_i / nd;
  const double n_mean = std::sqrt(mu / (a_mean * a_mean * a_mean));
  const double p = a_mean * (1.0 - e_mean * e_mean);
  const double re_p = constants::kEarthRadius_m / p;
  // Vallado 4th ed., eq. 9-41: dRAAN/dt = -3/2 n J2 (Re/p)^2 cos i. This is first order in J2;
  // the second-order terms (Brouwer) are of relative size J2/2 (Re/p)^2 ~ 4.5e-4 times O(1) and
  // leave 7.5e-4 here, inside the 1e-3 the issue asks for.
  const double expected = -1.5 * n_mean * constants::kEarthJ2 * re_p * re_p * std::cos(i_mean);
  EXPECT_NEAR(rate / expected, 1.0, 1e-3) << "rate " << rate << " expected " << expected;
}

TEST(Propagator, StateIsTheSameWithAndWithoutStm) {
  const CartesianState start = test::state_from_elements(kTestEpoch, Elements{});
  const Propagator propagator(make_force_model(ForceModelPreset::J2));
  const Epoch target = test::after(20000.0);
  const CartesianState plain = propagator.propagate_to(start, target);
  const StateWithStm with_stm = propagator.propagate_with_stm(start, target);
  // The error control looks at the state part only, so both runs take the same steps.
  EXPECT_LT((plain.position_m - with_stm.state.position_m).norm(), 1e-9);
  EXPECT_LT((plain.velocity_mps - with_stm.state.velocity_mps).norm(), 1e-12);
}

// Each column of the STM against central differences of two propagations.
void expect_stm_matches_finite_differences(const Propagator& propagator,
                                           const CartesianState& start, Epoch target) {
  const StateWithStm nominal = propagator.propagate_with_stm(start, target);
  const Vector6d x0 = start.as_vector();
  const Vector6d delta = (Vector6d() << 10.0, 10.0, 10.0, 0.01, 0.01, 0.01).finished();
  Matrix6d numeric;
  for (int j = 0; j < 6; ++j) {
    Vector6d plus = x0;
    Vector6d minus = x0;
    plus[j] += delta[j];
    minus[j] -= delta[j];
    const Vector6d x_plus =
        propagator.propagate_to(CartesianState::from_vector(start.epoch, plus), target).as_vector();
    const Vector6d x_minus =
        propagator.propagate_to(CartesianState::from_vector(start.epoch, minus), target)
            .as_vector();
    numeric.col(j) = (x_plus - x_minus) / (2.0 * delta[j]);
  }
  // Compare blocks against their own magnitude: position/velocity rows and columns have
  // different units.
  for (int rb = 0; rb < 2; ++rb) {
    for (int cb = 0; cb < 2; ++cb) {
      const Eigen::Matrix3d analytic = nominal.stm.block<3, 3>(3 * rb, 3 * cb);
      const Eigen::Matrix3d finite = numeric.block<3, 3>(3 * rb, 3 * cb);
      EXPECT_LT((analytic - finite).norm(), 1e-6 * finite.norm())
          << "block (" << rb << "," << cb << ")\n"
          << analytic << "\nvs\n"
          << finite;
    }
  }
}

TEST(Propagator, StmMatchesFiniteDifferencesTwoBody) {
  IntegratorSettings tight;
  tight.relative_tolerance = 1e-13;
  tight.absolute_tolerance = 1e-9;
  const Propagator propagator(make_force_model(ForceModelPreset::TwoBody), tight);
  const CartesianState start = test::state_from_elements(kTestEpoch, Elements{});
  expect_stm_matches_finite_differences(propagator, start, test::after(6000.0));
  expect_stm_matches_finite_differences(propagator, start, test::after(-30000.0));
}

TEST(Propagator, StmMatchesFiniteDifferencesJ2) {
  IntegratorSettings tight;
  tight.relative_tolerance = 1e-13;
  tight.absolute_tolerance = 1e-9;
  const Propagator propagator(make_force_model(ForceModelPreset::J2), tight);
  const CartesianState start =
      test::state_from_elements(kTestEpoch, Elements{6800e3, 0.05, 1.2, 0.7, 0.1, 4.0});
  expect_stm_matches_finite_differences(propagator, start, test::after(86400.0));
}

TEST(Propagator, StmHasUnitDeterminant) {
  // Hamiltonian flow: the STM is symplectic, so det(Phi) = 1 (Liouville).
  const Propagator propagator(make_force_model(ForceModelPreset::J2));
  const CartesianState start = test::state_from_elements(kTestEpoch, Elements{});
  const StateWithStm out = propagator.propagate_with_stm(start, test::after(86400.0));
  EXPECT_NEAR(out.stm.determinant(), 1.0, 1e-6);
  const Matrix6d covariance = Matrix6d::Identity();
  const Matrix6d propagated = propagator.propagate_covariance(covariance, out.stm);
  EXPECT_LT((propagated - propagated.transpose()).norm(), 1e-9 * propagated.norm());
}

TEST(Propagator, ZeroSpanReturnsTheInitialState) {
  const CartesianState start = test::state_from_elements(kTestEpoch, Elements{});
  const Propagator propagator(make_force_model(ForceModelPreset::J2));
  const StateWithStm out = propagator.propagate_with_stm(start, kTestEpoch);
  EXPECT_EQ(out.state.position_m, start.position_m);
  EXPECT_EQ(out.stm, Matrix6d::Identity());
}

TEST(Propagator, RejectsBadInput) {
  const Propagator propagator(make_force_model(ForceModelPreset::TwoBody));
  CartesianState bad{kTestEpoch, Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d::Zero()};
  EXPECT_THROW(propagator.propagate_to(bad, test::after(10.0)), PropagationError);
  CartesianState centre{kTestEpoch, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  EXPECT_THROW(propagator.propagate_to(centre, test::after(10.0)), PropagationError);
  IntegratorSettings few;
  few.max_steps = 10;
  const Propagator limited(make_force_model(ForceModelPreset::TwoBody), few);
  const CartesianState start = test::state_from_elements(kTestEpoch, Elements{});
  EXPECT_THROW(limited.propagate_to(start, test::after(86400.0)), PropagationError);
  EXPECT_THROW(Propagator(nullptr), std::invalid_argument);
}

// --- dense output, events, full models ----------------------------------------------------

TEST(Trajectory, DenseOutputMatchesDirectPropagation) {
  const CartesianState start =
      test::state_from_elements(kTestEpoch, Elements{7000e3, 0.05, 0.9, 0.3, 0.5, 0.2});
  const Propagator propagator(make_force_model(ForceModelPreset::J2));
  for (const double span_s : {20000.0, -20000.0}) {
    const Trajectory arc = propagator.propagate_dense(start, test::after(span_s));
    EXPECT_GT(arc.step_count(), 10u);
    EXPECT_EQ(arc.start_epoch(), kTestEpoch);
    for (const double f : {0.0, 0.013, 0.25, 0.5, 0.77, 0.999, 1.0}) {
      const Epoch t = test::after(f * span_s);
      const CartesianState dense = arc.state_at(t);
      const CartesianState direct = propagator.propagate_to(start, t);
      // The 7th-order interpolant is as good as the steps (and the direct run has its own
      // global error of the same size).
      EXPECT_LT((dense.position_m - direct.position_m).norm(), 1e-3) << span_s << " " << f;
      EXPECT_LT((dense.velocity_mps - direct.velocity_mps).norm(), 1e-6) << span_s << " " << f;
      EXPECT_EQ(dense.epoch, t);
    }
    EXPECT_THROW(arc.state_at(test::after(1.5 * span_s)), std::out_of_range);
    EXPECT_THROW(arc.state_at(test::after(-0.5 * span_s)), std::out_of_range);
  }
}

TEST(Events, NodeCrossingsOfAKeplerOrbitAreOnePeriodApart) {
  const Elements el{7000e3, 0.01, 0.9, 0.3, 0.5, 0.2};
  const CartesianState start = test::state_from_elements(kTestEpoch, el);
  const double period_s =
      2.0 * constants::kPi * std::sqrt(el.a_m * el.a_m * el.a_m / constants::kEarthMu_m3s2);
  const Propagator propagator(make_force_model(ForceModelPreset::TwoBody));
  const PropagationWithEvents run = propagator.propagate_with_events(
      start, test::after(86400.0), {node_crossing(EventDirection::Increasing)});
  EXPECT_FALSE(run.stopped);
  ASSERT_EQ(run.events.size(), static_cast<std::size_t>(86400.0 / period_s));
  for (std::size_t k = 0; k < run.events.size(); ++k) {
    const EventOccurrence& e = run.events[k];
    EXPECT_TRUE(e.increasing);
    EXPECT_LT(std::abs(e.state.position_m.z()), 1e-2);  // 1 us of 7 km/s
    EXPECT_GT(e.state.velocity_mps.z(), 0.0);
    if (k > 0) {
      EXPECT_NEAR(e.state.epoch.seconds_since(run.events[k - 1].state.epoch), period_s, 1e-5);
    }
  }
  // Both directions: twice as many, alternating.
  const PropagationWithEvents both =
      propagator.propagate_with_events(start, test::after(86400.0), {node_crossing()});
  EXPECT_NEAR(static_cast<double>(both.events.size()), 2.0 * 86400.0 / period_s, 1.0);
  for (std::size_t k = 1; k < both.events.size(); ++k) {
    EXPECT_NE(both.events[k].increasing, both.events[k - 1].increasing);
  }
}

TEST(Events, AltitudeCrossingStopsThePropagation) {
  // Perigee ~300 km, apogee ~1000 km: descending through 600 km once per orbit.
  const double rp = constants::kEarthRadius_m + 300e3;
  const double ra = constants::kEarthRadius_m + 1000e3;
  const Elements el{0.5 * (rp + ra), (ra - rp) / (ra + rp), 1.2, 0.0, 0.0, 0.0};
  const CartesianState start = test::state_from_elements(kTestEpoch, el);
  const Propagator propagator(make_force_model(ForceModelPreset::J2));
  const PropagationWithEvents run = propagator.propagate_with_events(
      start, test::after(86400.0),
      {altitude_crossing(600e3, EventDirection::Decreasing, /*stop=*/true), node_crossing()});
  ASSERT_TRUE(run.stopped);
  ASSERT_FALSE(run.events.empty());
  const EventOccurrence& last = run.events.back();
  EXPECT_EQ(last.name, altitude_crossing(600e3).name);
  EXPECT_FALSE(last.increasing);
  EXPECT_EQ(run.final_state.epoch, last.state.epoch);
  EXPECT_NEAR(geodetic_altitude_gcrf_m(last.state.epoch, last.state.position_m), 600e3, 1e-2);
  // Starting at perigee, the first descent through 600 km comes after apogee.
  const double period_s =
      2.0 * constants::kPi * std::sqrt(el.a_m * el.a_m * el.a_m / constants::kEarthMu_m3s2);
  const double t_event = last.state.epoch.seconds_since(kTestEpoch);
  EXPECT_GT(t_event, 0.5 * period_s);
  EXPECT_LT(t_event, period_s);
  // Events before the stop are in time order and include the node crossings on the way.
  for (std::size_t k = 1; k < run.events.size(); ++k) {
    EXPECT_LT(run.events[k - 1].state.epoch, run.events[k].state.epoch);
  }
  // The final state is what a plain propagation to that epoch gives.
  const CartesianState direct = propagator.propagate_to(start, run.final_state.epoch);
  EXPECT_LT((direct.position_m - run.final_state.position_m).norm(), 1e-3);
}

TEST(ForceModelPreset, LeoAndGeoHoldTheirTerms) {
  const auto leo = make_force_model(ForceModelPreset::Leo, {0.02, 0.01});
  EXPECT_EQ(leo->name(), "point-mass+gravity-12x12+drag-harris-priester+sun+moon");
  const auto geo = make_force_model(ForceModelPreset::Geo);
  EXPECT_EQ(geo->name(), "point-mass+gravity-8x8+sun+moon+srp");
  // Drag scales with the object's ballistic coefficient.
  const CartesianState s =
      test::state_from_elements(kTestEpoch, Elements{6778e3, 0.001, 0.9, 0.0, 0.0, 0.0});
  const auto leo_heavy = make_force_model(ForceModelPreset::Leo, {0.01, 0.01});
  const auto gravity_only = std::make_shared<const CompositeForceModel>(
      std::vector{make_point_mass_gravity(), make_spherical_harmonic_gravity(12, 12),
                  make_sun_gravity(), make_moon_gravity()});
  const Eigen::Vector3d base = gravity_only->acceleration(kTestEpoch, s.position_m, s.velocity_mps);
  const Eigen::Vector3d drag_light =
      leo->acceleration(kTestEpoch, s.position_m, s.velocity_mps) - base;
  const Eigen::Vector3d drag_heavy =
      leo_heavy->acceleration(kTestEpoch, s.position_m, s.velocity_mps) - base;
  EXPECT_GT(drag_light.norm(), 1e-8);
  EXPECT_NEAR(drag_light.norm() / drag_heavy.norm(), 2.0, 1e-6);
}

// Issue 3: a LEO orbit over one day with the full model agrees with a second run at ten times
// tighter tolerance within 1 cm.
void expect_converged_over_one_day(const std::shared_ptr<const ForceModel>& model,
                                   const CartesianState& start) {
  const IntegratorSettings defaults;
  IntegratorSettings tighter = defaults;
  tighter.relative_tolerance /= 10.0;
  tighter.absolute_tolerance /= 10.0;
  const Epoch end = test::after(86400.0);
  const CartesianState a = Propagator(model, defaults).propagate_to(start, end);
  const CartesianState b = Propagator(model, tighter).propagate_to(start, end);
  EXPECT_LT((a.position_m - b.position_m).norm(), 1e-2) << model->name();
  EXPECT_LT((a.velocity_mps - b.velocity_mps).norm(), 1e-5) << model->name();
}

TEST(FullModel, LeoOneDayAgreesWithTenTimesTighterTolerance) {
  const CartesianState leo =
      test::state_from_elements(kTestEpoch, Elements{6778e3, 0.001, 0.9, 0.3, 0.5, 0.2});
  expect_converged_over_one_day(make_force_model(ForceModelPreset::Leo), leo);
  // Everything at once: 20x20, drag, Sun, Moon, SRP with shadow.
  const auto everything = std::make_shared<const CompositeForceModel>(
      std::vector{make_point_mass_gravity(), make_spherical_harmonic_gravity(20, 20),
                  make_drag(make_harris_priester_atmosphere(4), 0.02), make_sun_gravity(),
                  make_moon_gravity(), make_srp(0.02, ShadowModel::Conical)});
  expect_converged_over_one_day(everything, leo);
  // The exponential table (density jumps at its layer bases) and the cylindrical shadow: both
  // need the propagator to stop at their switching functions to converge.
  const auto tables = std::make_shared<const CompositeForceModel>(std::vector{
      make_point_mass_gravity(), make_j2_gravity(), make_drag(make_exponential_atmosphere(), 0.02),
      make_srp(0.02, ShadowModel::Cylindrical)});
  expect_converged_over_one_day(tables, leo);
}

TEST(FullModel, StmMatchesFiniteDifferencesWithDragAndHarmonics) {
  const CartesianState start =
      test::state_from_elements(kTestEpoch, Elements{6778e3, 0.001, 0.9, 0.3, 0.5, 0.2});
  IntegratorSettings tight;
  tight.relative_tolerance = 1e-13;
  tight.absolute_tolerance = 1e-9;
  const Propagator propagator(make_force_model(ForceModelPreset::Leo), tight);
  const Epoch target = test::after(6000.0);
  const StateWithStm nominal = propagator.propagate_with_stm(start, target);
  const Vector6d x0 = start.as_vector();
  const Vector6d delta = (Vector6d() << 10.0, 10.0, 10.0, 0.01, 0.01, 0.01).finished();
  for (int j = 0; j < 6; ++j) {
    Vector6d plus = x0;
    Vector6d minus = x0;
    plus[j] += delta[j];
    minus[j] -= delta[j];
    const Vector6d column =
        (propagator.propagate_to(CartesianState::from_vector(kTestEpoch, plus), target)
             .as_vector() -
         propagator.propagate_to(CartesianState::from_vector(kTestEpoch, minus), target)
             .as_vector()) /
        (2.0 * delta[j]);
    EXPECT_LT((nominal.stm.col(j).head<3>() - column.head<3>()).norm(),
              1e-5 * column.head<3>().norm())
        << "column " << j;
    EXPECT_LT((nominal.stm.col(j).tail<3>() - column.tail<3>()).norm(),
              1e-5 * column.tail<3>().norm())
        << "column " << j;
  }
}

// The variational equations take acceleration and partials from one call per term; for the
// composite presets that must be the sum of the separate calls.
TEST(ForceModelPreset, AccelerationAndPartialsTogetherMatchTheSeparateCalls) {
  const CartesianState s =
      test::state_from_elements(kTestEpoch, Elements{6778e3, 0.001, 0.9, 0.3, 0.5, 0.2});
  const Epoch t = test::after(777.7);
  for (const auto preset : {ForceModelPreset::TwoBody, ForceModelPreset::J2, ForceModelPreset::Leo,
                            ForceModelPreset::Geo}) {
    const auto model = make_force_model(preset);
    Eigen::Vector3d a;
    Eigen::Matrix3d da_dr, da_dv;
    model->acceleration_and_partials(t, s.position_m, s.velocity_mps, a, da_dr, da_dv);
    const Eigen::Vector3d expected = model->acceleration(t, s.position_m, s.velocity_mps);
    Eigen::Matrix3d expected_dr, expected_dv;
    model->partials(t, s.position_m, s.velocity_mps, expected_dr, expected_dv);
    EXPECT_LT((a - expected).norm(), 1e-14 * expected.norm()) << to_string(preset);
    EXPECT_LT((da_dr - expected_dr).norm(), 1e-13 * expected_dr.norm()) << to_string(preset);
    EXPECT_LT((da_dv - expected_dv).norm(), 1e-13 * expected_dv.norm() + 1e-30)
        << to_string(preset);
  }
}

}  // namespace
}  // namespace argus::astro

namespace argus::astro {
namespace {

// Counts the evaluations of the model it wraps (acceleration, or acceleration and partials).
class CountingModel final : public ForceModel {
 public:
  explicit CountingModel(std::shared_ptr<const ForceModel> inner) : inner_(std::move(inner)) {}
  std::string_view name() const override { return inner_->name(); }
  Eigen::Vector3d acceleration(Epoch t, const Eigen::Vector3d& r,
                               const Eigen::Vector3d& v) const override {
    ++count_;
    return inner_->acceleration(t, r, v);
  }
  void acceleration_and_partials(Epoch t, const Eigen::Vector3d& r, const Eigen::Vector3d& v,
                                 Eigen::Vector3d& a, Eigen::Matrix3d& da_dr,
                                 Eigen::Matrix3d& da_dv) const override {
    ++count_;
    inner_->acceleration_and_partials(t, r, v, a, da_dr, da_dv);
  }
  void discontinuities(Epoch from, Epoch to, std::vector<Epoch>& out) const override {
    inner_->discontinuities(from, to, out);
  }
  int harmonic_degree() const override { return inner_->harmonic_degree(); }
  long count() const { return count_.load(); }

 private:
  std::shared_ptr<const ForceModel> inner_;
  mutable std::atomic<long> count_{0};
};

IntegratorSettings with_method(IntegrationMethod method) {
  IntegratorSettings settings;
  settings.method = method;
  return settings;
}

// The two methods on the same arcs: one day of LEO with the full model (12x12, drag, Sun, Moon),
// with and without the STM, agree within the 1 cm the propagator promises for that arc; the
// multistep method gets there with well under half of DOP853's force evaluations.
TEST(Multistep, LeoDayAgreesWithDop853AtLessThanHalfTheEvaluations) {
  const CartesianState leo =
      test::state_from_elements(kTestEpoch, Elements{6778e3, 0.001, 0.9, 0.3, 0.5, 0.2});
  const Epoch end = test::after(86400.0);
  const auto multistep_model =
      std::make_shared<CountingModel>(make_force_model(ForceModelPreset::Leo));
  const auto dop853_model =
      std::make_shared<CountingModel>(make_force_model(ForceModelPreset::Leo));
  const Propagator multistep(multistep_model, with_method(IntegrationMethod::Automatic));
  const Propagator dop853(dop853_model, with_method(IntegrationMethod::Dop853));
  const CartesianState a = multistep.propagate_to(leo, end);
  const CartesianState b = dop853.propagate_to(leo, end);
  EXPECT_LT((a.position_m - b.position_m).norm(), 1e-2);
  EXPECT_LT((a.velocity_mps - b.velocity_mps).norm(), 1e-5);
  EXPECT_LT(multistep_model->count(), dop853_model->count() / 2)
      << multistep_model->count() << " vs " << dop853_model->count();

  const StateWithStm a_stm = multistep.propagate_with_stm(leo, end);
  const StateWithStm b_stm = dop853.propagate_with_stm(leo, end);
  EXPECT_EQ(a_stm.state.position_m, a.position_m);  // the same steps, the same accelerations
  EXPECT_LT((a_stm.stm - b_stm.stm).norm(), 1e-6 * b_stm.stm.norm());
}

// Orbits a fixed step does not suit (here e = 0.3) and arcs too short for the start-up to pay
// go by DOP853: the same evaluations, the same result.
TEST(Multistep, EccentricOrbitsAndShortArcsUseDop853) {
  for (const auto& [elements, span_s] :
       {std::pair{Elements{9000e3, 0.3, 0.9, 0.3, 0.5, 0.2}, 86400.0},
        std::pair{Elements{6778e3, 0.001, 0.9, 0.3, 0.5, 0.2}, 300.0}}) {
    const CartesianState start = test::state_from_elements(kTestEpoch, elements);
    const auto automatic_model =
        std::make_shared<CountingModel>(make_force_model(ForceModelPreset::J2));
    const auto dop853_model =
        std::make_shared<CountingModel>(make_force_model(ForceModelPreset::J2));
    const CartesianState a = Propagator(automatic_model, with_method(IntegrationMethod::Automatic))
                                 .propagate_to(start, test::after(span_s));
    const CartesianState b = Propagator(dop853_model, with_method(IntegrationMethod::Dop853))
                                 .propagate_to(start, test::after(span_s));
    EXPECT_EQ(automatic_model->count(), dop853_model->count()) << "e = " << elements.e;
    EXPECT_EQ(a.position_m, b.position_m) << "e = " << elements.e;
  }
}

// A finite burn splits the arc into three segments (ForceModel::discontinuities); each goes by
// the multistep method when long enough, restarting at the burn's ends. Both methods agree.
TEST(Multistep, ArcWithAFiniteBurnAgreesWithDop853) {
  const CartesianState leo =
      test::state_from_elements(kTestEpoch, Elements{6778e3, 0.001, 0.9, 0.3, 0.5, 0.2});
  ConstantThrust burn;
  burn.start = test::after(20000.0);
  burn.duration_s = 3000.0;
  burn.acceleration_mps2 = Eigen::Vector3d(1e-4, 5e-4, -2e-4);
  const auto model = std::make_shared<const CompositeForceModel>(
      std::vector{make_force_model(ForceModelPreset::Leo), make_thrust(burn)});
  const Epoch end = test::after(60000.0);
  const CartesianState a =
      Propagator(model, with_method(IntegrationMethod::Automatic)).propagate_to(leo, end);
  const CartesianState b =
      Propagator(model, with_method(IntegrationMethod::Dop853)).propagate_to(leo, end);
  EXPECT_LT((a.position_m - b.position_m).norm(), 1e-2);
  EXPECT_LT((a.velocity_mps - b.velocity_mps).norm(), 1e-5);
}

TEST(Multistep, OrderOutsideTheTablesIsRefused) {
  IntegratorSettings settings;
  settings.multistep_order = 1;
  EXPECT_THROW(Propagator(make_force_model(ForceModelPreset::J2), settings), std::invalid_argument);
  settings.multistep_order = kMaxMultistepOrder + 1;
  EXPECT_THROW(Propagator(make_force_model(ForceModelPreset::J2), settings), std::invalid_argument);
  settings = IntegratorSettings{};
  settings.multistep_stm_order = 1;
  EXPECT_THROW(Propagator(make_force_model(ForceModelPreset::J2), settings), std::invalid_argument);
  settings.multistep_stm_order = kMaxMultistepOrder + 1;
  EXPECT_THROW(Propagator(make_force_model(ForceModelPreset::J2), settings), std::invalid_argument);
}

}  // namespace
}  // namespace argus::astro
