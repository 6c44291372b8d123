// Seed 001's first guesses: each relation inverted against its own forward form, the linear
// system (1) against two-body propagation in the linear limit, and the entry point on burns
// propagated numerically (impulses added to the velocity, finite burns with make_thrust).
#include "argus/maneuver/first_guess.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "argus/astro/elements.hpp"
#include "argus/astro/forces/thrust.hpp"
#include "argus/astro/frames.hpp"

namespace argus::maneuver {
namespace {

constexpr double kPi = astro::constants::kPi;
constexpr double kDeg = kPi / 180.0;
constexpr double kMu = astro::constants::kEarthMu_m3s2;
constexpr double kRadius_m = 6911e3;  // ~533 km, seed 001's orbit

astro::CartesianState circular_orbit(double inclination_rad = 51.6 * kDeg) {
  astro::KeplerianElements k;
  k.semi_major_axis_m = kRadius_m;
  k.inclination_rad = inclination_rad;
  k.raan_rad = 0.5;
  return astro::CartesianState::from_vector(astro::Epoch::from_utc_iso("2026-03-01T00:00:00Z"),
                                            astro::cartesian_from_keplerian(k));
}

astro::Propagator two_body() {
  return astro::Propagator(astro::make_force_model(astro::ForceModelPreset::TwoBody));
}

astro::CartesianState with_impulse(const astro::Propagator& p, const astro::CartesianState& s,
                                   double after_s, const Eigen::Vector3d& dv_rtn) {
  auto at = p.propagate_to(s, s.epoch.plus_seconds(after_s));
  at.velocity_mps += astro::rtn_frame(at.position_m, at.velocity_mps).transpose() * dv_rtn;
  return at;
}

// --- (1) --------------------------------------------------------------------------------------

TEST(LinearSystem, InvertedReproducesTheImpulses) {
  const Eigen::Vector3d dv1(1.3e-4, -2.1e-4, 0.7e-4);
  const Eigen::Vector3d dv2(-0.4e-4, 3.2e-4, -1.1e-4);
  for (const auto& [d1, d2] : {std::pair{5.0, 1.2}, std::pair{9.7, 0.3}, std::pair{2.0, 0.4}}) {
    const auto lhs = linear_deviations_from_impulses(d1, dv1, d2, dv2);
    OrbitDeviations d;
    d.dr = lhs(0);
    d.dvr = lhs(1);
    d.dvt = lhs(2);
    d.du = lhs(3);
    d.z = lhs(4);
    d.vz = lhs(5);
    const auto pair = solve_two_impulses(d, d1, d2);
    ASSERT_TRUE(pair.has_value());
    EXPECT_LT((pair->dv1 - dv1).norm(), 1e-14);
    EXPECT_LT((pair->dv2 - dv2).norm(), 1e-14);
  }
  OrbitDeviations any;
  any.z = 1e-5;
  EXPECT_FALSE(solve_two_impulses(any, 1.0 + kPi, 1.0).has_value());  // 2x2 block singular
}

// The deviations of two-body states, as ReferenceArc and orbit_deviations define them, match
// (1) in the linear limit: (1) is the Clohessy-Wiltshire solution with dVt transversal.
TEST(LinearSystem, MatchesTwoBodyPropagationInTheLinearLimit) {
  const auto p = two_body();
  const auto before = circular_orbit();
  const double span_s = 3.0 * 3600.0;
  const Eigen::Vector3d dv1_mps(0.004, 0.007, -0.005);
  const Eigen::Vector3d dv2_mps(-0.003, -0.002, 0.006);
  const double t1_s = 2000.0;
  const double t2_s = 7300.0;
  auto s = with_impulse(p, before, t1_s, dv1_mps);
  s = with_impulse(p, s, t2_s - t1_s, dv2_mps);
  const auto after = p.propagate_to(s, before.epoch.plus_seconds(span_s));

  const ReferenceArc arc(p, before, after.epoch);
  const double n = arc.orbit().mean_motion_radps;
  EXPECT_NEAR(arc.span_rad(), n * span_s, 1e-9);
  EXPECT_NEAR(arc.travel_angle_at(before.epoch.plus_seconds(t1_s)), n * (span_s - t1_s), 1e-9);
  EXPECT_NEAR(arc.epoch_at_travel_angle(1.234).seconds_since(after.epoch), -1.234 / n, 1e-3);

  const auto d = orbit_deviations(arc.at_t1(), after, arc.orbit());
  const double v0 = arc.orbit().speed_mps;
  const auto predicted = linear_deviations_from_impulses(n * (span_s - t1_s), dv1_mps / v0,
                                                         n * (span_s - t2_s), dv2_mps / v0);
  const Eigen::Matrix<double, 6, 1> measured =
      (Eigen::Matrix<double, 6, 1>() << d.dr, d.dvr, d.dvt, d.du, d.z, d.vz).finished();
  // dv/V0 ~ 1e-6: second-order terms ~1e-12 against first-order ones ~1e-6.
  EXPECT_LT((measured - predicted).norm(), 1e-5 * predicted.norm());
  // ... and the system inverted at the true points gives the impulses back.
  const auto pair = solve_two_impulses(d, n * (span_s - t1_s), n * (span_s - t2_s));
  ASSERT_TRUE(pair.has_value());
  EXPECT_LT((v0 * pair->dv1 - dv1_mps).norm(), 1e-4 * dv1_mps.norm());
  EXPECT_LT((v0 * pair->dv2 - dv2_mps).norm(), 1e-4 * dv2_mps.norm());
}

TEST(LinearSystem, SweepFindsNoMoreThanTheTrueDeltaV) {
  const Eigen::Vector3d dv1(0.0, 2e-4, 0.0);
  const Eigen::Vector3d dv2(1e-4, -1e-4, 3e-5);
  const double span = 3.0 * 2.0 * kPi;
  const auto lhs = linear_deviations_from_impulses(14.0, dv1, 5.0, dv2);
  OrbitDeviations d;
  d.dr = lhs(0);
  d.dvr = lhs(1);
  d.dvt = lhs(2);
  d.du = lhs(3);
  d.z = lhs(4);
  d.vz = lhs(5);
  const auto sweep = sweep_two_impulses(d, span, 6.0 * kDeg);
  ASSERT_TRUE(sweep.has_value());
  EXPECT_LE(sweep->impulses.dv_total(), (dv1.norm() + dv2.norm()) * (1.0 + 1e-9));
  EXPECT_GT(sweep->dphi1_rad, sweep->dphi2_rad);
  // The minimum is a solution of (1).
  const auto back = linear_deviations_from_impulses(sweep->dphi1_rad, sweep->impulses.dv1,
                                                    sweep->dphi2_rad, sweep->impulses.dv2);
  EXPECT_LT((back - lhs).norm(), 1e-10 * lhs.norm());
}

// --- (2)-(13) ---------------------------------------------------------------------------------

TEST(LongBurn, EccentricityRatioInvertsEquation4) {
  for (const double arc : {1e-3, 0.3, 1.5707963, 3.0, 5.5, 6.2}) {
    EXPECT_NEAR(arc_from_eccentricity_ratio(2.0 * std::sin(arc / 2.0) / arc), arc, 1e-7 * arc);
  }
  EXPECT_NEAR(arc_from_eccentricity_ratio(1.5), 1e-6, 1e-12);  // impulsive limit
}

TEST(LongBurn, InPlaneArcInvertsEquations2To5) {
  for (const double w : {4.19e-3, -2.0e-3}) {
    const double arc = 1.2;
    const double centre = 2.4;
    const double da = 2.0 * w * arc;                            // (3)
    const double de = 4.0 * std::abs(w) * std::sin(arc / 2.0);  // (2)
    const double de_direction = centre + (w < 0.0 ? kPi : 0.0);
    const auto got =
        in_plane_arc(da, de * Eigen::Vector2d(std::cos(de_direction), std::sin(de_direction)));
    EXPECT_NEAR(got.arc_rad, arc, 1e-9);
    EXPECT_NEAR(got.accel_over_wc, w, 1e-12);
    EXPECT_NEAR(got.dv_over_v0, w * arc, 1e-12);
    EXPECT_NEAR(std::remainder(got.centre_alpha_rad - centre, 2.0 * kPi), 0.0, 1e-12);
  }
}

TEST(LongBurn, OutOfPlaneArcInvertsEquation6) {
  const double w = 3e-3;
  const double arc = 0.9;
  const double di = 2.0 * w * std::sin(arc / 2.0);  // (6)
  ASSERT_TRUE(out_of_plane_arc(di, w).has_value());
  EXPECT_NEAR(*out_of_plane_arc(di, w), arc, 1e-12);
  EXPECT_FALSE(out_of_plane_arc(3.0 * w, w).has_value());
}

TEST(LongBurn, YawedArcInvertsEquations8To12) {
  for (const double yaw : {45.0 * kDeg, -15.0 * kDeg, 3.0 * kDeg}) {
    const double w = 4.19e-3;
    const double wt = w * std::cos(yaw);
    const double wz = w * std::sin(yaw);
    const double arc = kPi / 2.0;
    const double centre = -2.0;
    OrbitDeviations d;
    d.da = 2.0 * wt * arc;
    d.de = 4.0 * wt * std::sin(arc / 2.0) * Eigen::Vector2d(std::cos(centre), std::sin(centre));
    d.dh = -2.0 * wz * std::sin(arc / 2.0) * Eigen::Vector2d(-std::sin(centre), std::cos(centre));
    d.di = d.dh.norm();
    const auto got = yawed_arc(d);
    EXPECT_NEAR(got.arc_rad, arc, 1e-9);
    EXPECT_NEAR(got.tangential_over_wc, wt, 1e-12);
    EXPECT_NEAR(got.normal_over_wc, wz, 1e-12);
    EXPECT_NEAR(got.yaw_rad, yaw, 1e-9);
    EXPECT_NEAR(got.dv_over_v0(), w * arc, 1e-12);
    EXPECT_NEAR(std::remainder(got.centre_alpha_rad - centre, 2.0 * kPi), 0.0, 1e-9);
    EXPECT_EQ(got.centre_on_plane_line, std::abs(yaw) > 10.0 * kDeg);
  }
}

TEST(LongBurn, AlongTrackLeadIsTheIntegratedDuRow) {
  const double w = 2e-3;
  const double centre = 7.0;
  const double arc = 1.1;
  // Sum of many small impulses through (1).
  const int pieces = 2000;
  double du = 0.0;
  for (int k = 0; k < pieces; ++k) {
    const double phi = centre - arc / 2.0 + arc * (k + 0.5) / pieces;
    du += linear_deviations_from_impulses(phi, {0.0, w * arc / pieces, 0.0}, 0.0,
                                          Eigen::Vector3d::Zero())(3);
  }
  EXPECT_NEAR(along_track_lead_of_arc(w, centre, arc), du, 1e-7 * std::abs(du));
}

TEST(LongBurn, TwoArcsInvertEquation13) {
  const double w = 3e-3;
  for (const auto& [a1, a2] : {std::pair{1.2, 0.4}, std::pair{0.5, -0.9}}) {
    const double da = 2.0 * w * (a1 + a2);
    const double de = 4.0 * w * (std::sin(a1 / 2.0) - std::sin(a2 / 2.0));
    ASSERT_GT(de, 0.0);
    const auto got = two_in_plane_arcs(da, de, w);
    ASSERT_TRUE(got.has_value());
    EXPECT_NEAR(got->arc1_rad, a1, 1e-12);
    EXPECT_NEAR(got->arc2_rad, a2, 1e-12);
  }
  EXPECT_FALSE(two_in_plane_arcs(0.0, 1.0, 1e-3).has_value());
}

// --- the entry point on numerically propagated burns -------------------------------------------

double total_dv(const ManeuverHypothesis& h) {
  double sum = 0.0;
  for (const auto& b : h.burns) {
    sum += b.dv_rtn_mps.norm();
  }
  return sum;
}

TEST(FirstGuesses, OneLongYawedBurn) {
  const auto p = two_body();
  const auto before = circular_orbit();
  astro::ConstantThrust thrust;
  thrust.start = before.epoch.plus_seconds(3000.0);
  thrust.duration_s = 900.0;
  const double w = 2e-3;
  thrust.acceleration_mps2 = {0.0, w * std::cos(30 * kDeg), w * std::sin(30 * kDeg)};
  const astro::Propagator with_thrust(std::make_shared<astro::CompositeForceModel>(std::vector{
      astro::make_force_model(astro::ForceModelPreset::TwoBody), astro::make_thrust(thrust)}));
  const auto after = with_thrust.propagate_to(before, before.epoch.plus_seconds(3.0 * 3600.0));

  const auto guesses = first_guesses(p, before, after);
  ASSERT_EQ(guesses.size(), 4U);
  EXPECT_EQ(guesses[0].model, ManeuverModel::Impulsive1);
  EXPECT_EQ(guesses[1].model, ManeuverModel::Impulsive2);
  EXPECT_EQ(guesses[2].model, ManeuverModel::LowThrust1);
  EXPECT_EQ(guesses[3].model, ManeuverModel::LowThrust2);
  const auto& low = guesses[2];
  ASSERT_EQ(low.burns.size(), 1U);
  const auto& b = low.burns.front();
  // 1.8 m/s over 59 deg of arc: the linearisation is good to ~1e-3.
  EXPECT_LT((b.dv_rtn_mps - thrust.delta_v_mps()).norm(), 0.01 * thrust.delta_v_mps().norm());
  EXPECT_NEAR(b.duration_s, thrust.duration_s, 0.01 * thrust.duration_s);
  EXPECT_NEAR(b.start.seconds_since(thrust.start), 0.0, 10.0);
  EXPECT_NE(low.method.find("(8)-(12)"), std::string::npos);
}

TEST(FirstGuesses, TwoImpulses) {
  const auto p = two_body();
  const auto before = circular_orbit();
  auto s = with_impulse(p, before, 1500.0, {0.0, 0.5, 0.0});
  s = with_impulse(p, s, 4200.0, {0.0, 0.3, 0.0});  // a Hohmann-like raise, half a rev apart
  const auto after = p.propagate_to(s, before.epoch.plus_seconds(3.0 * 3600.0));
  const ReferenceArc arc(p, before, after.epoch);
  const auto two = first_guess_impulsive2(arc, after);
  ASSERT_EQ(two.burns.size(), 2U);
  // Least total dV is at most the true one, within the linearisation.
  EXPECT_LT(total_dv(two), 0.8 * 1.001);
  EXPECT_GT(total_dv(two), 0.8 * 0.99);
}

TEST(FirstGuesses, TwoLongBurnsWithKnownAcceleration) {
  const auto p = two_body();
  const auto before = circular_orbit();
  const double w = 1e-3;
  astro::ConstantThrust first;
  first.start = before.epoch.plus_seconds(2000.0);
  first.duration_s = 600.0;
  first.acceleration_mps2 = {0.0, w, 0.0};
  astro::ConstantThrust second = first;
  // Half a revolution later, centre to centre.
  second.duration_s = 300.0;
  second.start = first.start.plus_seconds(0.5 * astro::period_s(kRadius_m) + 150.0);
  const astro::Propagator with_thrust(std::make_shared<astro::CompositeForceModel>(
      std::vector{astro::make_force_model(astro::ForceModelPreset::TwoBody),
                  astro::make_thrust(first), astro::make_thrust(second)}));
  const auto after = with_thrust.propagate_to(before, before.epoch.plus_seconds(3.0 * 3600.0));
  const ReferenceArc arc(p, before, after.epoch);
  FirstGuessOptions options;
  options.known_accel_mps2 = w;
  const auto h = first_guess_lowthrust2(arc, after, options);
  ASSERT_EQ(h.burns.size(), 2U);
  EXPECT_NEAR(h.burns[0].duration_s, first.duration_s, 10.0);
  EXPECT_NEAR(h.burns[1].duration_s, second.duration_s, 10.0);
  EXPECT_NEAR(h.burns[0].start.seconds_since(first.start), 0.0, 30.0);
  EXPECT_NEAR(h.burns[1].start.seconds_since(second.start), 0.0, 30.0);
  EXPECT_NEAR(total_dv(h), 0.9, 0.01);
}

TEST(FirstGuesses, OutsideTheNearCircularDomainFallsBack) {
  const auto p = two_body();
  astro::KeplerianElements k;
  k.semi_major_axis_m = 7800e3;
  k.eccentricity = 0.1;
  k.inclination_rad = 1.0;
  const auto before = astro::CartesianState::from_vector(astro::Epoch::from_tai_ns(0),
                                                         astro::cartesian_from_keplerian(k));
  const Eigen::Vector3d dv(0.1, 1.0, -0.5);
  const auto after =
      p.propagate_to(with_impulse(p, before, 2500.0, dv), before.epoch.plus_seconds(9000.0));
  const auto guesses = first_guesses(p, before, after);
  ASSERT_EQ(guesses.size(), 4U);
  for (const auto& g : guesses) {
    ASSERT_FALSE(g.notes.empty());
    bool flagged = false;
    for (const auto& note : g.notes) {
      flagged |= note.find("outside the near-circular domain") != std::string::npos;
    }
    EXPECT_TRUE(flagged) << g.method;
  }
  EXPECT_LT((guesses[0].burns[0].dv_rtn_mps - dv).norm(), 2e-3 * dv.norm());
  EXPECT_NEAR(guesses[0].burns[0].start.seconds_since(before.epoch), 2500.0, 2.0);
  EXPECT_THROW(first_guesses(p, after, before), std::invalid_argument);
}

// The extra lowthrust-1 starting points (lowthrust1_restarts): the impulse spread over a
// quarter and a half revolution around its epoch with its direction, seed 001's burn one
// revolution earlier and later where that stays inside the interval, all inside [t0, t1].
TEST(FirstGuesses, LowThrustRestartsStayInsideTheIntervalAndKeepTheBurn) {
  const auto before = circular_orbit();
  const double period_s = 2.0 * kPi * std::sqrt(kRadius_m * kRadius_m * kRadius_m / kMu);
  const double span_s = 3.0 * 3600.0;
  ManeuverHypothesis impulse;
  impulse.model = ManeuverModel::Impulsive1;
  // Near the start: the spread burns must be moved to begin at t0.
  impulse.burns.push_back({before.epoch.plus_seconds(300.0), 0.0, {0.1, 1.0, -0.2}});
  ManeuverHypothesis seed;
  seed.model = ManeuverModel::LowThrust1;
  seed.method = "seed";
  // Ignition at 1.2 revolutions: one revolution earlier fits, one later (3.2 rev > 3 h) not.
  seed.burns.push_back({before.epoch.plus_seconds(1.2 * period_s), 900.0, {0.0, 1.5, 0.3}});
  const auto after_epoch = before.epoch.plus_seconds(span_s);
  astro::CartesianState after = before;
  after.epoch = after_epoch;
  const auto restarts = lowthrust1_restarts({impulse, seed}, before, after);
  ASSERT_EQ(restarts.size(), 3U);
  for (const auto& r : restarts) {
    EXPECT_EQ(r.model, ManeuverModel::LowThrust1);
    ASSERT_EQ(r.burns.size(), 1U);
    EXPECT_GE(r.burns[0].start.seconds_since(before.epoch), 0.0) << r.method;
    EXPECT_LE(r.burns[0].end().seconds_since(before.epoch), span_s + 1e-6) << r.method;
    EXPECT_FALSE(r.method.empty());
  }
  EXPECT_NEAR(restarts[0].burns[0].duration_s, 0.25 * period_s, 1e-6);
  EXPECT_NEAR(restarts[1].burns[0].duration_s, 0.5 * period_s, 1e-6);
  EXPECT_EQ(restarts[0].burns[0].start, before.epoch);  // clamped to t0
  EXPECT_EQ(restarts[0].burns[0].dv_rtn_mps, impulse.burns[0].dv_rtn_mps);
  EXPECT_NEAR(restarts[2].burns[0].start.seconds_since(before.epoch), 0.2 * period_s, 1e-3);
  EXPECT_EQ(restarts[2].burns[0].duration_s, 900.0);
  EXPECT_EQ(restarts[2].burns[0].dv_rtn_mps, seed.burns[0].dv_rtn_mps);
}

// What an orbit keeps of a maneuver, two-body: the unit angular momentum (the plane) and the
// eccentricity vector.
struct PlaneAndEccentricity {
  Eigen::Vector3d normal;
  Eigen::Vector3d eccentricity;
};
PlaneAndEccentricity plane_and_eccentricity(const astro::CartesianState& s) {
  const Eigen::Vector3d& r = s.position_m;
  const Eigen::Vector3d& v = s.velocity_mps;
  const Eigen::Vector3d h = r.cross(v);
  return {h.normalized(), ((v.squaredNorm() - kMu / r.norm()) * r - r.dot(v) * v) / kMu};
}

// Two-body: `start` propagated through `h` to `to` changes the plane and the eccentricity vector
// as the `reference` change does, to `tolerance` of the reference's plane change (rad) and
// eccentricity-vector change (from the unburned orbit).
void expect_same_orbit_change(const astro::CartesianState& start, astro::Epoch to,
                              const ManeuverHypothesis& h, const PlaneAndEccentricity& reference,
                              double plane_change, double eccentricity_change, double tolerance) {
  const auto model = astro::make_force_model(astro::ForceModelPreset::TwoBody);
  const auto state = plane_and_eccentricity(
      propagate_through_maneuver(model, two_body().settings(), start, h, to));
  EXPECT_LT(std::acos(std::min(1.0, state.normal.dot(reference.normal))), tolerance * plane_change)
      << h.method;
  EXPECT_LT((state.eccentricity - reference.eccentricity).norm(), tolerance * eccentricity_change)
      << h.method;
}

ManeuverHypothesis one_impulse(const astro::CartesianState& before, double after_s,
                               const Eigen::Vector3d& dv_rtn_mps) {
  ManeuverHypothesis h;
  h.model = ManeuverModel::Impulsive1;
  h.burns.push_back({before.epoch.plus_seconds(after_s), 0.0, dv_rtn_mps});
  return h;
}

// impulse_revolution_restarts: a whole revolution on, the same orbit; half a revolution on, with
// the radial and cross-track components reversed, the same plane and the same eccentricity
// change of the radial part (Gauss's equations, near-circular), so the start is where a
// refinement stuck at the wrong half revolution should have been.
TEST(FirstGuesses, ImpulseRevolutionRestartsKeepThePlaneAndTheRadialEccentricityChange) {
  const auto before = circular_orbit();
  const auto propagator = two_body();
  const double period_s = 2.0 * kPi * std::sqrt(kRadius_m * kRadius_m * kRadius_m / kMu);
  const double span_s = 6.0 * 3600.0;
  astro::CartesianState after = before;
  after.epoch = before.epoch.plus_seconds(span_s);
  // 0.8 revolution in: one revolution earlier is before t0, so three moves remain.
  const double epoch_s = 0.8 * period_s;
  const auto impulse = one_impulse(before, epoch_s, {0.3, 0.0, -0.5});
  const auto moved = impulse_revolution_restarts(impulse, before, after);
  ASSERT_EQ(moved.size(), 3U);
  const auto model = astro::make_force_model(astro::ForceModelPreset::TwoBody);
  const auto reference = plane_and_eccentricity(
      propagate_through_maneuver(model, propagator.settings(), before, impulse, after.epoch));
  const auto unburned = plane_and_eccentricity(propagator.propagate_to(before, after.epoch));
  const double plane_change = std::acos(reference.normal.dot(unburned.normal));
  const double eccentricity_change = (reference.eccentricity - unburned.eccentricity).norm();
  ASSERT_GT(plane_change, 5e-5);
  ASSERT_GT(eccentricity_change, 2e-5);  // dv_R / v for a radial impulse
  const std::vector<double> shifts{-0.5, 0.5, 1.0};
  for (std::size_t i = 0; i < moved.size(); ++i) {
    const auto& m = moved[i];
    EXPECT_EQ(m.model, ManeuverModel::Impulsive1);
    ASSERT_EQ(m.burns.size(), 1U);
    EXPECT_NEAR(m.burns[0].start.seconds_since(before.epoch), epoch_s + shifts[i] * period_s, 1e-6);
    // Second order in dv / v (~7e-5): well below a percent of the changes.
    expect_same_orbit_change(before, after.epoch, m, reference, plane_change, eccentricity_change,
                             0.01);
  }
}

// impulse_spread_restarts: burns of 0.2, 0.35 and 0.5 revolution centred on the impulse. Their
// radial and cross-track parts, scaled up by dphi / (2 sin(dphi / 2)), change the plane and the
// eccentricity vector as the impulse does; their along-track part, kept, changes a by all of
// itself and the eccentricity vector by 2 sin(dphi / 2) / dphi of the impulse's (seed 001, eq.
// (4)): what tells a long burn from an impulse, left to the refinement. First order in dv / v,
// so to a few percent.
TEST(FirstGuesses, ImpulseSpreadRestartsReproduceTheImpulsesOrbitChange) {
  const auto before = circular_orbit();
  const auto propagator = two_body();
  const auto model = astro::make_force_model(astro::ForceModelPreset::TwoBody);
  const double period_s = 2.0 * kPi * std::sqrt(kRadius_m * kRadius_m * kRadius_m / kMu);
  const double span_s = 6.0 * 3600.0;
  astro::CartesianState after = before;
  after.epoch = before.epoch.plus_seconds(span_s);
  const auto unburned_state = propagator.propagate_to(before, after.epoch);
  const auto unburned = plane_and_eccentricity(unburned_state);
  auto semi_major_axis = [](const astro::CartesianState& s) {
    return 1.0 / (2.0 / s.position_m.norm() - s.velocity_mps.squaredNorm() / kMu);
  };
  struct Change {
    Eigen::Vector3d normal;
    Eigen::Vector3d eccentricity;
    double semi_major_axis_m;
  };
  auto change_of = [&](const ManeuverHypothesis& h) {
    const auto state =
        propagate_through_maneuver(model, propagator.settings(), before, h, after.epoch);
    const auto orbit = plane_and_eccentricity(state);
    return Change{orbit.normal - unburned.normal, orbit.eccentricity - unburned.eccentricity,
                  semi_major_axis(state) - semi_major_axis(unburned_state)};
  };
  const std::vector<double> fractions{0.2, 0.35, 0.5};
  // Radial and cross-track: the plane and the eccentricity vector move as with the impulse.
  const auto out_of_plane = one_impulse(before, 2.0 * period_s, {0.3, 0.0, 0.4});
  const Change impulse_change = change_of(out_of_plane);
  const auto spread = impulse_spread_restarts(out_of_plane, before, after);
  ASSERT_EQ(spread.size(), 3U);
  for (std::size_t i = 0; i < spread.size(); ++i) {
    const auto& s = spread[i];
    EXPECT_EQ(s.model, ManeuverModel::LowThrust1);
    ASSERT_EQ(s.burns.size(), 1U);
    EXPECT_NEAR(s.burns[0].duration_s, fractions[i] * period_s, 1e-6);
    EXPECT_NEAR(s.burns[0].start.seconds_since(before.epoch) + 0.5 * s.burns[0].duration_s,
                2.0 * period_s, 1e-6);
    const Change c = change_of(s);
    EXPECT_LT((c.normal - impulse_change.normal).norm(), 0.03 * impulse_change.normal.norm())
        << s.method;
    EXPECT_LT((c.eccentricity - impulse_change.eccentricity).norm(),
              0.03 * impulse_change.eccentricity.norm())
        << s.method;
  }
  // Along-track: all of a, the arc's share of the eccentricity change.
  const auto along_track = one_impulse(before, 2.0 * period_s, {0.0, 0.5, 0.0});
  const Change tangential_change = change_of(along_track);
  const auto tangential_spread = impulse_spread_restarts(along_track, before, after);
  ASSERT_EQ(tangential_spread.size(), 3U);
  for (std::size_t i = 0; i < tangential_spread.size(); ++i) {
    const auto& s = tangential_spread[i];
    EXPECT_EQ(s.burns[0].dv_rtn_mps, along_track.burns[0].dv_rtn_mps);
    const double dphi = 2.0 * kPi * fractions[i];
    const double arc_share = 2.0 * std::sin(0.5 * dphi) / dphi;
    const Change c = change_of(s);
    EXPECT_NEAR(c.semi_major_axis_m, tangential_change.semi_major_axis_m,
                0.03 * std::abs(tangential_change.semi_major_axis_m))
        << s.method;
    EXPECT_LT((c.eccentricity - arc_share * tangential_change.eccentricity).norm(),
              0.03 * tangential_change.eccentricity.norm())
        << s.method;
  }
}

// refined_long_burn_restarts: a long burn's arc shortened (x0.75) and lengthened (x1.33) about its
// centre, the radial and cross-track parts scaled by the ratio of the arcs' shares
// sin(dphi / 2) / (dphi / 2), change the plane and the eccentricity vector as the burn does
// (first order in dv / v, so to a few percent); the same burn a revolution earlier and later
// does too. An along-track burn gets none: its arc hardly changes what it does.
TEST(FirstGuesses, RefinedLongBurnRestartsReproduceTheBurnsOrbitChange) {
  const auto before = circular_orbit();
  const auto propagator = two_body();
  const auto model = astro::make_force_model(astro::ForceModelPreset::TwoBody);
  const double period_s = 2.0 * kPi * std::sqrt(kRadius_m * kRadius_m * kRadius_m / kMu);
  astro::CartesianState after = before;
  after.epoch = before.epoch.plus_seconds(6.0 * 3600.0);
  const auto unburned = plane_and_eccentricity(propagator.propagate_to(before, after.epoch));
  const double arc_s = 0.4 * period_s;
  const double centre_s = 2.0 * period_s;
  ManeuverHypothesis long_burn;
  long_burn.model = ManeuverModel::LowThrust1;
  long_burn.burns.push_back(
      {before.epoch.plus_seconds(centre_s - 0.5 * arc_s), arc_s, Eigen::Vector3d{0.3, 0.0, 0.4}});
  const auto reference = plane_and_eccentricity(
      propagate_through_maneuver(model, propagator.settings(), before, long_burn, after.epoch));
  const double plane_change = std::acos(std::min(1.0, reference.normal.dot(unburned.normal)));
  const double eccentricity_change = (reference.eccentricity - unburned.eccentricity).norm();
  const auto restarts = refined_long_burn_restarts(long_burn, before, after);
  ASSERT_EQ(restarts.size(), 4U);
  auto share = [period_s](double duration_s) {
    const double half_arc = kPi * duration_s / period_s;
    return std::sin(half_arc) / half_arc;
  };
  const std::vector<double> durations{0.75 * arc_s, 1.33 * arc_s, arc_s, arc_s};
  const std::vector<double> centres{centre_s, centre_s, centre_s - period_s, centre_s + period_s};
  for (std::size_t i = 0; i < restarts.size(); ++i) {
    const auto& r = restarts[i];
    EXPECT_EQ(r.model, ManeuverModel::LowThrust1);
    ASSERT_EQ(r.burns.size(), 1U);
    const BurnHypothesis& burn = r.burns.front();
    EXPECT_NEAR(burn.duration_s, durations[i], 1e-6) << r.method;
    EXPECT_NEAR(burn.start.seconds_since(before.epoch) + 0.5 * burn.duration_s, centres[i], 1e-6)
        << r.method;
    EXPECT_NEAR(burn.dv_rtn_mps.x() / 0.3, share(arc_s) / share(burn.duration_s), 1e-12)
        << r.method;
    expect_same_orbit_change(before, after.epoch, r, reference, plane_change, eccentricity_change,
                             0.03);
  }
  ManeuverHypothesis along_track = long_burn;
  along_track.burns.front().dv_rtn_mps = {0.01, 0.5, 0.0};
  EXPECT_TRUE(refined_long_burn_restarts(along_track, before, after).empty());
  // Not a long burn: nothing.
  EXPECT_TRUE(
      refined_long_burn_restarts(one_impulse(before, centre_s, {0.3, 0.0, 0.4}), before, after)
          .empty());
}

// impulse_radial_exchange_restart: the radial part of an impulse traded for an epoch shift of
// its along-track part, -R / (2 T n), changes the eccentricity vector and a as the impulse does
// (first order: to a few percent of the radial part's effect), so two ODs cannot tell the two
// apart well; the start lies in the other minimum of that valley.
TEST(FirstGuesses, ImpulseRadialExchangeRestartChangesTheOrbitAsTheImpulseDoes) {
  const auto before = circular_orbit();
  const auto propagator = two_body();
  const auto model = astro::make_force_model(astro::ForceModelPreset::TwoBody);
  const double period_s = 2.0 * kPi * std::sqrt(kRadius_m * kRadius_m * kRadius_m / kMu);
  const double n_radps = 2.0 * kPi / period_s;
  astro::CartesianState after = before;
  after.epoch = before.epoch.plus_seconds(3.0 * 3600.0);
  const double epoch_s = 1.0 * period_s;
  const auto impulse = one_impulse(before, epoch_s, {-0.4, 2.0, 0.1});
  const auto exchanged = impulse_radial_exchange_restart(impulse, before, after);
  ASSERT_TRUE(exchanged);
  ASSERT_EQ(exchanged->burns.size(), 1U);
  EXPECT_EQ(exchanged->model, ManeuverModel::Impulsive1);
  EXPECT_NEAR(exchanged->burns[0].start.seconds_since(before.epoch),
              epoch_s + 0.4 / (2.0 * 2.0 * n_radps), 1e-6);
  EXPECT_EQ(exchanged->burns[0].dv_rtn_mps, Eigen::Vector3d(0.0, 2.0, 0.1));
  const auto unburned = plane_and_eccentricity(propagator.propagate_to(before, after.epoch));
  const auto with_impulse = plane_and_eccentricity(
      propagate_through_maneuver(model, propagator.settings(), before, impulse, after.epoch));
  const auto with_exchanged = plane_and_eccentricity(
      propagate_through_maneuver(model, propagator.settings(), before, *exchanged, after.epoch));
  // The radial part's own effect, 0.4 / v ~ 5e-5 of eccentricity: the exchange reproduces it.
  const double radial_effect = 0.4 / std::sqrt(kMu / kRadius_m);
  EXPECT_LT((with_exchanged.eccentricity - with_impulse.eccentricity).norm(), 0.05 * radial_effect);
  EXPECT_GT((with_impulse.eccentricity - unburned.eccentricity).norm(), 5.0 * radial_effect);
  // Nothing to trade: no radial part, or no along-track part.
  EXPECT_FALSE(impulse_radial_exchange_restart(one_impulse(before, epoch_s, {0.0, 2.0, 0.1}),
                                               before, after));
  EXPECT_FALSE(impulse_radial_exchange_restart(one_impulse(before, epoch_s, {0.4, 0.0, 0.1}),
                                               before, after));
}

}  // namespace
}  // namespace argus::maneuver
