// Seed 001's first guesses on real states: the reference arc, the deviations of the posterior
// OD from it, one hypothesis per model, and the domain check with its fallback.
#include "argus/maneuver/first_guess.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "argus/astro/elements.hpp"
#include "argus/astro/frames.hpp"

namespace argus::maneuver {
namespace {

constexpr double kPi = astro::constants::kPi;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kMu = astro::constants::kEarthMu_m3s2;

double semi_major_axis_m(const astro::CartesianState& s) {
  return 1.0 / (2.0 / s.position_m.norm() - s.velocity_mps.squaredNorm() / kMu);  // vis-viva
}

Eigen::Vector3d eccentricity_vector(const astro::CartesianState& s) {
  const Eigen::Vector3d& r = s.position_m;
  const Eigen::Vector3d& v = s.velocity_mps;
  return ((v.squaredNorm() - kMu / r.norm()) * r - r.dot(v) * v) / kMu;
}

double wrap_pi(double angle) {
  return std::remainder(angle, kTwoPi);
}

// Travel angles of the centres an arc of `arc_rad` can have when its centre points to the
// direction `alpha` (dphi = -alpha mod 2 pi, each revolution), kept inside [arc/2, span - arc/2]
// (clamped when the arc does not fit whole; `clamped` says so).
struct Centre {
  double dphi = 0.0;
  bool clamped = false;
};
std::vector<Centre> centres_for_direction(double alpha, double arc_rad, double span_rad) {
  std::vector<Centre> out;
  const double base = std::fmod(std::fmod(-alpha, kTwoPi) + kTwoPi, kTwoPi);
  const double half = 0.5 * std::abs(arc_rad);
  const double lo = std::min(half, 0.5 * span_rad);
  const double hi = std::max(span_rad - half, 0.5 * span_rad);
  const int revolutions = static_cast<int>(std::ceil(span_rad / kTwoPi)) + 1;
  for (int k = -1; k <= revolutions; ++k) {
    const double c = base + kTwoPi * k;
    if (c < -kPi || c > span_rad + kPi) {
      continue;
    }
    const double clamped = std::clamp(c, lo, hi);
    const bool was_clamped = std::abs(clamped - c) > 1e-9;
    const bool duplicate = std::any_of(
        out.begin(), out.end(), [&](const Centre& x) { return std::abs(x.dphi - clamped) < 1e-9; });
    if (!duplicate && (!was_clamped || (c > -half && c < span_rad + half))) {
      out.push_back({clamped, was_clamped});
    }
  }
  if (out.empty()) {
    out.push_back({std::clamp(base, lo, hi), true});
  }
  return out;
}

// A finite burn on the reference arc, travel angles [centre - arc/2, centre + arc/2].
BurnHypothesis finite_burn(const ReferenceArc& arc, double dphi_centre, double arc_rad,
                           const Eigen::Vector3d& dv_rtn_mps) {
  const double half = 0.5 * std::abs(arc_rad);
  BurnHypothesis burn;
  burn.start = arc.epoch_at_travel_angle(dphi_centre + half);
  burn.duration_s = arc.epoch_at_travel_angle(dphi_centre - half).seconds_since(burn.start);
  burn.dv_rtn_mps = dv_rtn_mps;
  return burn;
}

double orbit_eccentricity(const astro::CartesianState& s) {
  return eccentricity_vector(s).norm();
}

double orbit_period_s(const astro::CartesianState& s) {
  const double a = semi_major_axis_m(s);
  return a > 0.0 ? kTwoPi * std::sqrt(a * a * a / kMu) : 5400.0;
}

// Outside the near-circular domain: every model starts from the numerical orbit-intersection
// impulse (valid for any conic), which the refinement then reshapes.
std::vector<ManeuverHypothesis> fallback_guesses(const astro::Propagator& propagator,
                                                 const astro::CartesianState& before,
                                                 const astro::CartesianState& after,
                                                 const FirstGuessOptions& options,
                                                 const std::string& why) {
  const ImpulseEstimate impulse =
      estimate_impulse_at_orbit_intersection(propagator, before, after, options.intersection);
  std::vector<ManeuverHypothesis> out;
  ManeuverHypothesis one = first_guess_impulsive1(propagator, before, after, options);
  one.notes.push_back(why);
  out.push_back(one);

  // impulsive-2: the intersection impulse, then what velocity difference remains at t1.
  const astro::CartesianState landed = apply_impulse(propagator, impulse, after.epoch);
  const Eigen::Matrix3d to_rtn = astro::rtn_frame(landed.position_m, landed.velocity_mps);
  ManeuverHypothesis two;
  two.model = ManeuverModel::Impulsive2;
  two.burns = {
      BurnHypothesis{impulse.epoch, 0.0, impulse.dv_rtn_mps},
      BurnHypothesis{after.epoch, 0.0, to_rtn * (after.velocity_mps - landed.velocity_mps)}};
  two.method = "fallback: orbit-intersection impulse + velocity residual at t1";
  two.notes = {why, "seed 001 eq. (1) not used (near-circular linearisation)"};
  out.push_back(two);

  // lowthrust-1: the intersection impulse spread over 1/20 of a revolution around its epoch.
  const double span_s = after.epoch.seconds_since(before.epoch);
  const double duration_s = std::min(orbit_period_s(before) / 20.0, span_s);
  const double centre_s = std::clamp(impulse.epoch.seconds_since(before.epoch), 0.5 * duration_s,
                                     span_s - 0.5 * duration_s);
  ManeuverHypothesis low1;
  low1.model = ManeuverModel::LowThrust1;
  low1.burns = {BurnHypothesis{before.epoch.plus_seconds(centre_s - 0.5 * duration_s), duration_s,
                               impulse.dv_rtn_mps}};
  low1.method = "fallback: orbit-intersection impulse spread over 1/20 revolution";
  low1.notes = {why, "seed 001 eqs. (2)-(12) not used (near-circular linearisation)"};
  out.push_back(low1);

  // lowthrust-2: the two fallback impulses as short burns (the second ending at t1).
  ManeuverHypothesis low2;
  low2.model = ManeuverModel::LowThrust2;
  const double second_duration_s = std::min(duration_s, span_s - (centre_s + 0.5 * duration_s));
  low2.burns = {low1.burns.front(), BurnHypothesis{after.epoch.plus_seconds(-second_duration_s),
                                                   second_duration_s, two.burns.back().dv_rtn_mps}};
  low2.method = "fallback: orbit-intersection impulse + residual at t1, as short burns";
  low2.notes = {why, "seed 001 eq. (13) not used (near-circular linearisation)"};
  out.push_back(low2);
  return out;
}

// Second pass of a long-burn guess: the deviations again, now at the end of the first pass'
// last burn plus a margin, with the posterior OD propagated back there. Near the burn the
// linear relations hold far better than after a long coast, during which the along-track drift
// grows nonlinear and J2 acts differently on the two orbits (seed 001's phi_f may be any
// post-burn point).
template <class Guess>
ManeuverHypothesis at_burn_end(const astro::Propagator& propagator,
                               const astro::CartesianState& before,
                               const astro::CartesianState& after, ManeuverHypothesis first,
                               Guess guess, const FirstGuessOptions& options) {
  if (first.burns.empty()) {
    return first;
  }
  double end_s = 0.0;
  double burning_s = 0.0;
  for (const BurnHypothesis& b : first.burns) {
    end_s = std::max(end_s, b.start.seconds_since(before.epoch) + b.duration_s);
    burning_s += b.duration_s;
  }
  const double margin_s = 0.1 * burning_s + 30.0;
  const double eval_s = end_s + margin_s;
  const double span_s = after.epoch.seconds_since(before.epoch);
  if (eval_s > span_s - 1.0) {
    return first;
  }
  const astro::Epoch t_eval = before.epoch.plus_seconds(eval_s);
  const ReferenceArc arc(propagator, before, t_eval);
  ManeuverHypothesis second = guess(arc, propagator.propagate_to(after, t_eval), options);
  second.notes.push_back(
      fmt::format("deviations taken {:.0f} s after the first pass' burn end ({:.0f} s before t1)",
                  margin_s, span_s - eval_s));
  return second;
}

}  // namespace

ReferenceCircularOrbit ReferenceCircularOrbit::from_radius(double radius_m, double mu_m3s2) {
  ReferenceCircularOrbit o;
  o.radius_m = radius_m;
  o.speed_mps = std::sqrt(mu_m3s2 / radius_m);
  o.mean_motion_radps = o.speed_mps / radius_m;
  o.centripetal_accel_mps2 = o.speed_mps * o.speed_mps / radius_m;
  return o;
}

OrbitDeviations orbit_deviations(const astro::CartesianState& reference,
                                 const astro::CartesianState& final_state,
                                 const ReferenceCircularOrbit& orbit) {
  if (reference.epoch != final_state.epoch) {
    throw std::invalid_argument(
        fmt::format("orbit_deviations needs states at one epoch ({} s apart)",
                    final_state.epoch.seconds_since(reference.epoch)));
  }
  const Eigen::Matrix3d ref_rtn = astro::rtn_frame(reference.position_m, reference.velocity_mps);
  const Eigen::Matrix3d fin_rtn =
      astro::rtn_frame(final_state.position_m, final_state.velocity_mps);
  const Eigen::Vector3d r_axis = ref_rtn.row(0).transpose();
  const Eigen::Vector3d t_axis = ref_rtn.row(1).transpose();
  const Eigen::Vector3d n_axis = ref_rtn.row(2).transpose();
  const double r0 = orbit.radius_m;
  const double v0 = orbit.speed_mps;
  const Eigen::Vector3d& rf = final_state.position_m;
  const Eigen::Vector3d& vf = final_state.velocity_mps;

  OrbitDeviations d;
  d.dr = (rf.norm() - reference.position_m.norm()) / r0;
  d.dvr = (vf.dot(fin_rtn.row(0)) - reference.velocity_mps.dot(r_axis)) / v0;
  d.dvt = (vf.dot(fin_rtn.row(1)) - reference.velocity_mps.dot(t_axis)) / v0;
  d.du = std::atan2(rf.dot(t_axis), rf.dot(r_axis));
  d.z = rf.dot(n_axis) / r0;
  d.vz = (vf - reference.velocity_mps).dot(n_axis) / v0;

  // Element changes as (1) relates them to the deviations at phi_f (first order): a tangential
  // impulse dVt at travel angle phi gives da = 2 dVt, de = 2 dVt (cos phi, -sin phi), and (1)
  // gives dr = da - de_R, dVt = de_R - da / 2, dVr = -de_T; a radial one gives da = 0 and the
  // same three relations; an out-of-plane one turns the unit angular momentum by -dVz T(phi),
  // with z = -dh_R, Vz = -dh_T. Taken from the relative state rather than from osculating
  // elements: osculating a and e carry J2's short-period terms and second-order terms of the
  // large along-track drift after a long burn, which the linear relations do not.
  d.da = 2.0 * (d.dr + d.dvt);
  d.de = {d.dr + 2.0 * d.dvt, -d.dvr};
  d.dh = {-d.z, -d.vz};
  const Eigen::Vector3d n_final = fin_rtn.row(2).transpose();
  // The angle between the planes exactly: |dh| = hypot(z/r0, Vz/V0) is its
  // first-order value, and on a long yawed burn the difference (the orbit has
  // risen by da) biases psi of (10).
  d.di = std::atan2(n_axis.cross(n_final).norm(), n_axis.dot(n_final));
  d.inclination_change_rad =
      std::acos(std::clamp(n_final.z(), -1.0, 1.0)) - std::acos(std::clamp(n_axis.z(), -1.0, 1.0));
  d.raan_change_rad =
      wrap_pi(std::atan2(n_final.x(), -n_final.y()) - std::atan2(n_axis.x(), -n_axis.y()));
  return d;
}

ReferenceArc::ReferenceArc(const astro::Propagator& propagator, const astro::CartesianState& before,
                           astro::Epoch t1)
    : t0_(before.epoch),
      t1_(t1),
      orbit_(ReferenceCircularOrbit::from_radius(semi_major_axis_m(before))),
      trajectory_(propagator.propagate_dense(before, t1)) {
  const double span_s = t1.seconds_since(t0_);
  if (!(span_s > 0.0)) {
    throw std::invalid_argument(fmt::format("reference arc needs t1 > t0 (got {} s)", span_s));
  }
  at_t1_ = trajectory_.state_at(t1);
  // Samples every ~1/600 revolution (at most 10 s): the angle is smooth on a near-circular
  // orbit, so that linear interpolation between samples is far below the methods' accuracy.
  const double period_s = kTwoPi / orbit_.mean_motion_radps;
  const int count =
      std::max(2, static_cast<int>(std::ceil(span_s / std::min(10.0, period_s / 600.0))) + 1);
  sample_s_.resize(static_cast<std::size_t>(count));
  std::vector<astro::CartesianState> states(sample_s_.size());
  for (int k = 0; k < count; ++k) {
    sample_s_[k] = k == count - 1 ? span_s : span_s * k / (count - 1);
    states[k] = k == count - 1 ? at_t1_ : trajectory_.state_at(t0_.plus_seconds(sample_s_[k]));
  }
  travel_.assign(sample_s_.size(), 0.0);
  for (int k = count - 2; k >= 0; --k) {
    const Eigen::Vector3d& a = states[k].position_m;
    const Eigen::Vector3d& b = states[k + 1].position_m;
    const Eigen::Vector3d normal = a.cross(states[k].velocity_mps).normalized();
    travel_[k] = travel_[k + 1] + std::atan2(a.cross(b).dot(normal), a.dot(b));
  }
}

double ReferenceArc::travel_angle_at(astro::Epoch t) const {
  const double s = std::clamp(t.seconds_since(t0_), 0.0, sample_s_.back());
  const auto it = std::upper_bound(sample_s_.begin(), sample_s_.end(), s);
  const std::size_t k = std::min<std::size_t>(
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - sample_s_.begin() - 1, 0)),
      sample_s_.size() - 2);
  const double f = (s - sample_s_[k]) / (sample_s_[k + 1] - sample_s_[k]);
  return travel_[k] + f * (travel_[k + 1] - travel_[k]);
}

astro::Epoch ReferenceArc::epoch_at_travel_angle(double dphi_rad) const {
  const double target = std::clamp(dphi_rad, 0.0, travel_.front());
  // travel_ decreases with k: find the first sample at or below the target.
  const auto it = std::lower_bound(travel_.begin(), travel_.end(), target,
                                   [](double value, double t) { return value > t; });
  std::size_t k = static_cast<std::size_t>(it - travel_.begin());
  k = std::clamp<std::size_t>(k, 1, travel_.size() - 1);
  const double span = travel_[k - 1] - travel_[k];
  const double f = span > 0.0 ? (travel_[k - 1] - target) / span : 0.0;
  return t0_.plus_seconds(sample_s_[k - 1] + f * (sample_s_[k] - sample_s_[k - 1]));
}

ManeuverHypothesis first_guess_impulsive1(const astro::Propagator& propagator,
                                          const astro::CartesianState& before,
                                          const astro::CartesianState& after,
                                          const FirstGuessOptions& options) {
  const ImpulseEstimate impulse =
      estimate_impulse_at_orbit_intersection(propagator, before, after, options.intersection);
  ManeuverHypothesis h;
  h.model = ManeuverModel::Impulsive1;
  h.burns = {BurnHypothesis{impulse.epoch, 0.0, impulse.dv_rtn_mps}};
  h.method = std::string(kOrbitIntersectionMethod) + ", numerical (single_impulse)";
  h.notes.push_back(
      fmt::format("orbits' miss distance at the burn {:.3f} m", impulse.miss_distance_m));
  return h;
}

ManeuverHypothesis first_guess_straddling_impulses(const astro::Propagator& propagator,
                                                   const astro::CartesianState& before,
                                                   const astro::CartesianState& between,
                                                   const astro::CartesianState& after,
                                                   const FirstGuessOptions& options) {
  if (!(before.epoch < between.epoch) || !(between.epoch < after.epoch)) {
    throw std::invalid_argument(
        "first_guess_straddling_impulses: the three ODs' epochs must increase");
  }
  const ManeuverHypothesis first = first_guess_impulsive1(propagator, before, between, options);
  const ManeuverHypothesis second = first_guess_impulsive1(propagator, between, after, options);
  ManeuverHypothesis h;
  h.model = ManeuverModel::Impulsive2;
  h.burns = {first.burns.front(), second.burns.front()};
  h.method = std::string(kOrbitIntersectionMethod) + " of each OD pair, an OD between the impulses";
  h.notes.push_back(fmt::format("first impulse: {}; second impulse: {}", first.notes.front(),
                                second.notes.front()));
  return h;
}

ManeuverHypothesis first_guess_impulsive2(const ReferenceArc& arc,
                                          const astro::CartesianState& after,
                                          const FirstGuessOptions& options) {
  const OrbitDeviations d = orbit_deviations(arc.at_t1(), after, arc.orbit());
  ManeuverHypothesis h;
  h.model = ManeuverModel::Impulsive2;
  h.method = "seed 001 eq. (1) sweep over burn points, least total dV";
  const auto sweep = sweep_two_impulses(d, arc.span_rad(), options.sweep_step_rad);
  const double v0 = arc.orbit().speed_mps;
  if (!sweep) {
    // Every trial pair singular (a span far below a revolution): both burns at the ends.
    h.burns = {BurnHypothesis{arc.t0(), 0.0, Eigen::Vector3d::Zero()},
               BurnHypothesis{arc.t1(), 0.0, Eigen::Vector3d::Zero()}};
    h.notes.push_back("eq. (1) singular at every trial pair: no two-impulse guess");
    return h;
  }
  h.burns = {
      BurnHypothesis{arc.epoch_at_travel_angle(sweep->dphi1_rad), 0.0, v0 * sweep->impulses.dv1},
      BurnHypothesis{arc.epoch_at_travel_angle(sweep->dphi2_rad), 0.0, v0 * sweep->impulses.dv2}};
  const double smaller = std::min(sweep->impulses.dv1.norm(), sweep->impulses.dv2.norm());
  if (smaller < 0.02 * sweep->impulses.dv_total()) {
    h.notes.push_back("one of the two impulses is < 2 % of the total: the data look like one burn");
  }
  return h;
}

ManeuverHypothesis first_guess_lowthrust1(const ReferenceArc& arc,
                                          const astro::CartesianState& after,
                                          const FirstGuessOptions& options) {
  const OrbitDeviations d = orbit_deviations(arc.at_t1(), after, arc.orbit());
  const double v0 = arc.orbit().speed_mps;
  const double wc = arc.orbit().centripetal_accel_mps2;
  const double span = arc.span_rad();
  ManeuverHypothesis h;
  h.model = ManeuverModel::LowThrust1;
  const YawedArc yawed = yawed_arc(d);
  constexpr double kPlaneChangeOnlyYaw = 85.0 * kPi / 180.0;
  if (std::abs(yawed.yaw_rad) > kPlaneChangeOnlyYaw || d.da == 0.0) {
    // A plane change alone: (7) needs w, which the data cannot give; the revolution is not seen
    // either (an out-of-plane burn leaves du alone). Nominal w, centre nearest mid-span.
    h.method = "seed 001 eqs. (6)-(7), plane change with nominal acceleration";
    const double w = options.nominal_accel_mps2 / wc;
    const auto from_w = out_of_plane_arc(d.di, w);
    const double arc_rad = from_w.value_or(kPi);
    const double w_used = from_w ? w : 0.5 * d.di;              // arc pi: di = 2 (w/wc) sin(pi/2)
    const double line_alpha = std::atan2(d.dh.x(), -d.dh.y());  // end where w_z > 0
    Centre best{0.5 * span, true};
    for (const Centre& c : centres_for_direction(line_alpha, arc_rad, span)) {
      if (std::abs(c.dphi - 0.5 * span) < std::abs(best.dphi - 0.5 * span)) {
        best = c;
      }
    }
    h.burns = {finite_burn(arc, best.dphi, arc_rad, {0.0, 0.0, v0 * arc_rad * w_used})};
    h.notes.push_back(
        from_w ? fmt::format("arc from nominal w = {} m/s^2: not observable from a plane change",
                             options.nominal_accel_mps2)
               : "nominal w too small to turn the plane in one revolution: half-revolution arc");
    h.notes.push_back("revolution not observable (out-of-plane burn): centre nearest mid-span");
    return h;
  }
  h.method = "seed 001 eqs. (4), (8)-(12), one long burn, thrust fixed in RTN";
  // The revolution: (5) and the plane line fix the centre modulo 2 pi; du tells how long the
  // object has drifted on the new orbit, the du row of (1) integrated over the arc.
  Centre best{};
  double best_miss = std::numeric_limits<double>::infinity();
  for (const Centre& c : centres_for_direction(yawed.centre_alpha_rad, yawed.arc_rad, span)) {
    const double miss = std::abs(
        wrap_pi(along_track_lead_of_arc(yawed.tangential_over_wc, c.dphi, yawed.arc_rad) - d.du));
    if (miss < best_miss) {
      best_miss = miss;
      best = c;
    }
  }
  h.burns = {finite_burn(arc, best.dphi, yawed.arc_rad,
                         {0.0, v0 * yawed.dvt_over_v0, v0 * yawed.dvz_over_v0})};
  h.notes.push_back(yawed.centre_on_plane_line
                        ? "arc centre on the orbit planes' intersection (seed 001)"
                        : "arc centre from the eccentricity-vector change, eq. (5)");
  h.notes.push_back(fmt::format("revolution chosen by du (miss {:.2e} rad); w = {:.4e} m/s^2",
                                best_miss, yawed.accel_over_wc() * wc));
  if (best.clamped) {
    h.notes.push_back("burn arc clipped to the interval between the ODs");
  }
  return h;
}

ManeuverHypothesis first_guess_lowthrust2(const ReferenceArc& arc,
                                          const astro::CartesianState& after,
                                          const FirstGuessOptions& options) {
  const OrbitDeviations d = orbit_deviations(arc.at_t1(), after, arc.orbit());
  const double v0 = arc.orbit().speed_mps;
  const double wc = arc.orbit().centripetal_accel_mps2;
  const double span = arc.span_rad();
  const double de_norm = d.de.norm();
  const double alpha1 = std::atan2(d.de.y(), d.de.x());  // (13): burn 1 centred along de
  ManeuverHypothesis h;
  h.model = ManeuverModel::LowThrust2;
  h.method = "seed 001 eq. (13), two long in-plane burns on the relative apsidal line";

  // Candidate accelerations (units of wc).
  std::vector<double> accels;
  if (options.known_accel_mps2) {
    accels.push_back(*options.known_accel_mps2 / wc);
  } else {
    // From the lowest acceleration whose arcs fit in their half-orbits (|dphi_i| <= pi) to
    // 1000 times it (the impulsive limit), log-spaced. Impulsive-limit dV per burn:
    // da = 2 (dv1 + dv2), de = 2 (dv1 - dv2).
    const double dv_max = std::max(std::abs(d.da + de_norm), std::abs(d.da - de_norm)) / 4.0;
    const auto fits = [&](double x) {
      const auto arcs = two_in_plane_arcs(d.da, de_norm, x);
      return arcs && std::max(std::abs(arcs->arc1_rad), std::abs(arcs->arc2_rad)) <= kPi;
    };
    double lo = dv_max / (10.0 * kPi);
    double hi = 1000.0 * dv_max / kPi;
    if (dv_max > 0.0 && fits(hi)) {
      for (int k = 0; k < 100 && hi / lo > 1.0 + 1e-9; ++k) {
        const double mid = std::sqrt(lo * hi);
        (fits(mid) ? hi : lo) = mid;
      }
      for (int k = 0; k <= 120; ++k) {
        accels.push_back(hi * std::pow(1000.0, k / 120.0));
      }
    }
  }

  struct Choice {
    double accel = 0.0;
    TwoArcs arcs;
    Centre c1;
    Centre c2;
    double miss = std::numeric_limits<double>::infinity();
  } best;
  for (const double x : accels) {
    const auto arcs = two_in_plane_arcs(d.da, de_norm, x);
    if (!arcs) {
      continue;
    }
    const double a1 = std::abs(arcs->arc1_rad);
    const double a2 = std::abs(arcs->arc2_rad);
    for (const Centre& c1 : centres_for_direction(alpha1, a1, span)) {
      for (const double side : {-kPi, kPi}) {  // burn 2 half a revolution before or after
        const double c2_dphi = c1.dphi + side;
        const double half2 = 0.5 * a2;
        if (c2_dphi - half2 < -1e-9 || c2_dphi + half2 > span + 1e-9) {
          continue;
        }
        const double lead = along_track_lead_of_arc(std::copysign(x, arcs->arc1_rad), c1.dphi, a1) +
                            along_track_lead_of_arc(std::copysign(x, arcs->arc2_rad), c2_dphi, a2);
        const double miss = std::abs(wrap_pi(lead - d.du));
        if (miss < best.miss) {
          best = Choice{x, *arcs, c1, Centre{c2_dphi, false}, miss};
        }
      }
    }
  }
  if (!std::isfinite(best.miss)) {
    // No consecutive half-orbit placement fits between the ODs (or no in-plane change): the
    // impulsive-limit split, burns at the two nearest apsidal points.
    const double dv1 = (d.da + de_norm) / 4.0;
    const double dv2 = (d.da - de_norm) / 4.0;
    const double c1 = centres_for_direction(alpha1, 0.0, span).front().dphi;
    const double c2 = std::clamp(c1 >= kPi ? c1 - kPi : c1 + kPi, 0.0, span);
    const double tiny = 1e-3;
    h.burns = {finite_burn(arc, c1, tiny, {0.0, v0 * dv1, 0.0}),
               finite_burn(arc, c2, tiny, {0.0, v0 * dv2, 0.0})};
    h.notes.push_back("no two-burn placement half a revolution apart fits: impulsive-limit split");
  } else {
    h.burns = {finite_burn(arc, best.c1.dphi, best.arcs.arc1_rad,
                           {0.0, v0 * best.arcs.arc1_rad * best.accel, 0.0}),
               finite_burn(arc, best.c2.dphi, best.arcs.arc2_rad,
                           {0.0, v0 * best.arcs.arc2_rad * best.accel, 0.0})};
    h.notes.push_back(options.known_accel_mps2
                          ? fmt::format("w known: {} m/s^2", *options.known_accel_mps2)
                          : fmt::format("w fitted to du: {:.4e} m/s^2 (du miss {:.2e} rad)",
                                        best.accel * wc, best.miss));
  }
  std::sort(h.burns.begin(), h.burns.end(),
            [](const BurnHypothesis& a, const BurnHypothesis& b) { return a.start < b.start; });
  return h;
}

std::vector<ManeuverHypothesis> first_guesses(const astro::Propagator& propagator,
                                              const astro::CartesianState& before,
                                              const astro::CartesianState& after,
                                              const FirstGuessOptions& options) {
  const double span_s = after.epoch.seconds_since(before.epoch);
  if (!(span_s > 0.0)) {
    throw std::invalid_argument(fmt::format("first guesses need t1 > t0 (got {} s)", span_s));
  }
  const double e0 = orbit_eccentricity(before);
  const double e1 = orbit_eccentricity(after);
  if (std::max(e0, e1) > options.max_eccentricity) {
    return fallback_guesses(
        propagator, before, after, options,
        fmt::format("outside the near-circular domain of seed 001 (e = {:.4f} before, {:.4f} "
                    "after > {}): general orbit-intersection fallback",
                    e0, e1, options.max_eccentricity));
  }
  const ReferenceArc arc(propagator, before, after.epoch);
  return {first_guess_impulsive1(propagator, before, after, options),
          first_guess_impulsive2(arc, after, options),
          at_burn_end(
              propagator, before, after,
              at_burn_end(propagator, before, after, first_guess_lowthrust1(arc, after, options),
                          first_guess_lowthrust1, options),
              first_guess_lowthrust1, options),
          at_burn_end(
              propagator, before, after,
              at_burn_end(propagator, before, after, first_guess_lowthrust2(arc, after, options),
                          first_guess_lowthrust2, options),
              first_guess_lowthrust2, options)};
}

namespace {

// refined_long_burn_restarts: which burns get them, the arcs tried, the least share kept.
constexpr double kArcRestartMinOffTrackShare = 0.1;
constexpr std::array<double, 2> kArcRestartFactors{0.75, 1.33};
constexpr double kArcRestartMinShare = 0.2;

// A lowthrust-1 start of `duration_s` beginning `start_s` after `before`, moved inside the
// interval [0, span_s]; none when it cannot be (no duration, no dv).
std::optional<ManeuverHypothesis> long_burn_start(const astro::CartesianState& before,
                                                  double span_s, double start_s, double duration_s,
                                                  const Eigen::Vector3d& dv_rtn_mps,
                                                  std::string method) {
  duration_s = std::min(duration_s, span_s);
  start_s = std::clamp(start_s, 0.0, span_s - duration_s);
  if (!(duration_s > 0.0) || !dv_rtn_mps.allFinite() || dv_rtn_mps.norm() == 0.0) {
    return std::nullopt;
  }
  ManeuverHypothesis h;
  h.model = ManeuverModel::LowThrust1;
  h.burns.push_back({before.epoch.plus_seconds(start_s), duration_s, dv_rtn_mps});
  h.method = std::move(method);
  return h;
}

// The one burn of a one-impulse hypothesis, with its epoch after `before`, the interval's span
// and the orbit's period; none when the hypothesis is not one burn or the interval is empty.
struct ImpulseInInterval {
  BurnHypothesis burn;
  double epoch_s = 0.0;
  double span_s = 0.0;
  double period_s = 0.0;
};
std::optional<ImpulseInInterval> impulse_in_interval(const ManeuverHypothesis& impulse,
                                                     const astro::CartesianState& before,
                                                     const astro::CartesianState& after) {
  const double span_s = after.epoch.seconds_since(before.epoch);
  const double period_s = orbit_period_s(before);
  if (impulse.burns.size() != 1 || !(span_s > 0.0) || !(period_s > 0.0)) {
    return std::nullopt;
  }
  const BurnHypothesis& burn = impulse.burns.front();
  return ImpulseInInterval{burn, burn.start.seconds_since(before.epoch), span_s, period_s};
}

}  // namespace

std::vector<ManeuverHypothesis> lowthrust1_restarts(const std::vector<ManeuverHypothesis>& guesses,
                                                    const astro::CartesianState& before,
                                                    const astro::CartesianState& after) {
  const double span_s = after.epoch.seconds_since(before.epoch);
  const double period_s = orbit_period_s(before);
  std::vector<ManeuverHypothesis> out;
  if (!(span_s > 0.0) || !(period_s > 0.0)) {
    return out;
  }
  auto add = [&](double start_s, double duration_s, const Eigen::Vector3d& dv_rtn_mps,
                 std::string method) {
    if (auto h =
            long_burn_start(before, span_s, start_s, duration_s, dv_rtn_mps, std::move(method))) {
      out.push_back(std::move(*h));
    }
  };
  for (const ManeuverHypothesis& guess : guesses) {
    if (guess.burns.empty()) {
      continue;
    }
    const BurnHypothesis& burn = guess.burns.front();
    const double start_s = burn.start.seconds_since(before.epoch);
    if (guess.model == ManeuverModel::Impulsive1) {
      for (const double fraction : {0.25, 0.5}) {
        const double duration_s = fraction * period_s;
        add(start_s - 0.5 * duration_s, duration_s, burn.dv_rtn_mps,
            fmt::format("orbit-intersection impulse spread over {} revolution", fraction));
      }
    } else if (guess.model == ManeuverModel::LowThrust1) {
      for (const double shift : {-1.0, 1.0}) {
        const double shifted_s = start_s + shift * period_s;
        if (shifted_s >= 0.0 && shifted_s + burn.duration_s <= span_s) {
          add(shifted_s, burn.duration_s, burn.dv_rtn_mps,
              guess.method + fmt::format(", ignition {:+.0f} revolution", shift));
        }
      }
    }
  }
  return out;
}

std::vector<ManeuverHypothesis> impulse_revolution_restarts(const ManeuverHypothesis& impulse,
                                                            const astro::CartesianState& before,
                                                            const astro::CartesianState& after) {
  std::vector<ManeuverHypothesis> out;
  const auto in_interval = impulse_in_interval(impulse, before, after);
  if (!in_interval) {
    return out;
  }
  const auto& [burn, epoch_s, span_s, period_s] = *in_interval;
  for (const double shift : {-1.0, -0.5, 0.5, 1.0}) {
    const double moved_s = epoch_s + shift * period_s;
    if (moved_s < 0.0 || moved_s > span_s) {
      continue;
    }
    Eigen::Vector3d dv_rtn_mps = burn.dv_rtn_mps;
    if (std::abs(shift) == 0.5) {
      dv_rtn_mps.x() = -dv_rtn_mps.x();
      dv_rtn_mps.z() = -dv_rtn_mps.z();
    }
    ManeuverHypothesis h;
    h.model = ManeuverModel::Impulsive1;
    h.burns.push_back({before.epoch.plus_seconds(moved_s), 0.0, dv_rtn_mps});
    h.method = fmt::format("refined impulse moved by {:+} revolution", shift);
    out.push_back(std::move(h));
  }
  return out;
}

std::vector<ManeuverHypothesis> impulse_spread_restarts(const ManeuverHypothesis& impulse,
                                                        const astro::CartesianState& before,
                                                        const astro::CartesianState& after) {
  std::vector<ManeuverHypothesis> out;
  const auto in_interval = impulse_in_interval(impulse, before, after);
  if (!in_interval) {
    return out;
  }
  const auto& [burn, epoch_s, span_s, period_s] = *in_interval;
  for (const double fraction : {0.2, 0.35, 0.5}) {
    const double duration_s = std::min(fraction * period_s, span_s);
    const double dphi = kTwoPi * duration_s / period_s;
    const double arc_scale = dphi / (2.0 * std::sin(0.5 * dphi));
    const Eigen::Vector3d dv_rtn_mps(arc_scale * burn.dv_rtn_mps.x(), burn.dv_rtn_mps.y(),
                                     arc_scale * burn.dv_rtn_mps.z());
    if (auto h =
            long_burn_start(before, span_s, epoch_s - 0.5 * duration_s, duration_s, dv_rtn_mps,
                            fmt::format("refined impulse spread over {} revolution", fraction))) {
      out.push_back(std::move(*h));
    }
  }
  return out;
}

std::optional<ManeuverHypothesis> long_burn_arc_rescaled(const ManeuverHypothesis& long_burn,
                                                         std::size_t burn_index, double duration_s,
                                                         const astro::CartesianState& before,
                                                         const astro::CartesianState& after) {
  const double span_s = after.epoch.seconds_since(before.epoch);
  const double period_s = orbit_period_s(before);
  if (is_impulsive(long_burn.model) || burn_index >= long_burn.burns.size() || !(span_s > 0.0) ||
      !(period_s > 0.0)) {
    return std::nullopt;
  }
  const BurnHypothesis& burn = long_burn.burns[burn_index];
  const Eigen::Vector3d& dv = burn.dv_rtn_mps;
  if (!(burn.duration_s > 0.0) || !dv.allFinite()) {
    return std::nullopt;
  }
  // sin(x) / x of half the arc: the share of an impulse's eccentricity-vector and plane change
  // that the same dv spread over the arc makes (seed 001, eq. (4)).
  auto arc_share = [period_s](double arc_s) {
    const double half_arc = kPi * arc_s / period_s;
    return std::sin(half_arc) / half_arc;
  };
  const double share = arc_share(burn.duration_s);
  duration_s = std::min(duration_s, span_s);
  const double new_share = arc_share(duration_s);
  // Past about 0.8 revolution the share falls fast towards its zero at one revolution, and the
  // scaled dv would be a guess of the same effect from a burn that mostly cancels itself.
  if (!(share > 0.0) || !(new_share >= kArcRestartMinShare)) {
    return std::nullopt;
  }
  const double scale = share / new_share;
  const Eigen::Vector3d scaled(scale * dv.x(), dv.y(), scale * dv.z());
  const double centre_s = burn.start.seconds_since(before.epoch) + 0.5 * burn.duration_s;
  const auto arc = long_burn_start(before, span_s, centre_s - 0.5 * duration_s, duration_s, scaled,
                                   long_burn.method);
  if (!arc) {
    return std::nullopt;
  }
  ManeuverHypothesis rescaled = long_burn;
  rescaled.burns[burn_index] = arc->burns.front();
  return rescaled;
}

std::vector<ManeuverHypothesis> refined_long_burn_restarts(const ManeuverHypothesis& long_burn,
                                                           const astro::CartesianState& before,
                                                           const astro::CartesianState& after) {
  std::vector<ManeuverHypothesis> out;
  const double span_s = after.epoch.seconds_since(before.epoch);
  const double period_s = orbit_period_s(before);
  if (long_burn.model != ManeuverModel::LowThrust1 || long_burn.burns.size() != 1 ||
      !(span_s > 0.0) || !(period_s > 0.0)) {
    return out;
  }
  const BurnHypothesis& burn = long_burn.burns.front();
  const Eigen::Vector3d& dv = burn.dv_rtn_mps;
  if (!(burn.duration_s > 0.0) || !dv.allFinite()) {
    return out;
  }
  if (std::hypot(dv.x(), dv.z()) < kArcRestartMinOffTrackShare * dv.norm()) {
    return out;
  }
  for (const double factor : kArcRestartFactors) {
    if (auto h = long_burn_arc_rescaled(long_burn, 0, factor * burn.duration_s, before, after)) {
      h->method = fmt::format("refined long burn, arc scaled by {}", factor);
      h->notes.clear();
      out.push_back(std::move(*h));
    }
  }
  // The same burn a revolution earlier or later: two post ODs fix a near-circular orbit's change,
  // not the revolution it happened on, unless the drift between them tells (the impulse's case,
  // impulse_revolution_restarts).
  for (const double shift : {-1.0, 1.0}) {
    const double start_s = burn.start.seconds_since(before.epoch) + shift * period_s;
    if (start_s >= 0.0 && start_s + burn.duration_s <= span_s) {
      if (auto h =
              long_burn_start(before, span_s, start_s, burn.duration_s, dv,
                              fmt::format("refined long burn moved by {:+} revolution", shift))) {
        out.push_back(std::move(*h));
      }
    }
  }
  return out;
}

std::optional<ManeuverHypothesis> impulse_radial_exchange_restart(
    const ManeuverHypothesis& impulse, const astro::CartesianState& before,
    const astro::CartesianState& after) {
  const auto in_interval = impulse_in_interval(impulse, before, after);
  if (!in_interval) {
    return std::nullopt;
  }
  const auto& [burn, epoch_s, span_s, period_s] = *in_interval;
  const double radial_mps = burn.dv_rtn_mps.x();
  const double along_track_mps = burn.dv_rtn_mps.y();
  if (along_track_mps == 0.0 || std::abs(radial_mps) < 0.01 * burn.dv_rtn_mps.norm()) {
    return std::nullopt;
  }
  const double mean_motion_radps = kTwoPi / period_s;
  const double moved_s =
      std::clamp(epoch_s - radial_mps / (2.0 * along_track_mps * mean_motion_radps), 0.0, span_s);
  ManeuverHypothesis h;
  h.model = ManeuverModel::Impulsive1;
  h.burns.push_back({before.epoch.plus_seconds(moved_s), 0.0,
                     Eigen::Vector3d(0.0, along_track_mps, burn.dv_rtn_mps.z())});
  h.method = "refined impulse, radial part traded for an epoch shift";
  return h;
}

}  // namespace argus::maneuver
