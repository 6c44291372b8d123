#include "argus/maneuver/single_impulse.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "argus/astro/frames.hpp"

namespace argus::maneuver {
namespace {

struct OrbitPair {
  const astro::Propagator& propagator;
  const astro::CartesianState& before;
  const astro::CartesianState& after;

  double separation_m(astro::Epoch t) const {
    return (propagator.propagate_to(before, t).position_m -
            propagator.propagate_to(after, t).position_m)
        .norm();
  }
};

}  // namespace

ImpulseEstimate estimate_impulse_at_orbit_intersection(const astro::Propagator& propagator,
                                                       const astro::CartesianState& before,
                                                       const astro::CartesianState& after,
                                                       const IntersectionSearch& search) {
  const double span_s = after.epoch.seconds_since(before.epoch);
  if (!(span_s > 0.0)) {
    throw std::invalid_argument(fmt::format("orbit intersection needs t1 > t0 (got {} s)", span_s));
  }
  // Coarse scan, marching both orbits sample by sample (each step a short propagation).
  const auto steps = static_cast<int>(std::ceil(span_s / search.scan_step_s));
  const double h = span_s / steps;
  std::vector<astro::CartesianState> prior(static_cast<std::size_t>(steps) + 1);
  std::vector<astro::CartesianState> posterior(static_cast<std::size_t>(steps) + 1);
  prior.front() = before;
  posterior.back() = after;
  for (int k = 1; k <= steps; ++k) {
    prior[k] = propagator.propagate_to(prior[k - 1], before.epoch.plus_seconds(k * h));
  }
  for (int k = steps - 1; k >= 0; --k) {
    posterior[k] = propagator.propagate_to(posterior[k + 1], before.epoch.plus_seconds(k * h));
  }
  int best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= steps; ++k) {
    const double d = (prior[k].position_m - posterior[k].position_m).norm();
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  // Golden-section refinement inside the bracket of the best sample.
  const OrbitPair pair{propagator, prior[std::max(best - 1, 0)],
                       posterior[std::min(best + 1, steps)]};
  double lo = std::max(best - 1, 0) * h;
  double hi = std::min(best + 1, steps) * h;
  const double golden = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = hi - golden * (hi - lo);
  double x2 = lo + golden * (hi - lo);
  double f1 = pair.separation_m(before.epoch.plus_seconds(x1));
  double f2 = pair.separation_m(before.epoch.plus_seconds(x2));
  while (hi - lo > search.epoch_tolerance_s) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - golden * (hi - lo);
      f1 = pair.separation_m(before.epoch.plus_seconds(x1));
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + golden * (hi - lo);
      f2 = pair.separation_m(before.epoch.plus_seconds(x2));
    }
  }
  const astro::Epoch burn_epoch = before.epoch.plus_seconds(0.5 * (lo + hi));
  ImpulseEstimate estimate;
  estimate.epoch = burn_epoch;
  estimate.pre_burn = propagator.propagate_to(pair.before, burn_epoch);
  estimate.post_burn = propagator.propagate_to(pair.after, burn_epoch);
  estimate.miss_distance_m = (estimate.pre_burn.position_m - estimate.post_burn.position_m).norm();
  const Eigen::Matrix3d to_rtn =
      astro::rtn_frame(estimate.pre_burn.position_m, estimate.pre_burn.velocity_mps);
  estimate.dv_rtn_mps = to_rtn * (estimate.post_burn.velocity_mps - estimate.pre_burn.velocity_mps);
  return estimate;
}

astro::CartesianState apply_impulse(const astro::Propagator& propagator,
                                    const ImpulseEstimate& impulse, astro::Epoch target) {
  astro::CartesianState state = impulse.pre_burn;
  const Eigen::Matrix3d to_rtn = astro::rtn_frame(state.position_m, state.velocity_mps);
  state.velocity_mps += to_rtn.transpose() * impulse.dv_rtn_mps;
  return propagator.propagate_to(state, target);
}

}  // namespace argus::maneuver
