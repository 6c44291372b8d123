// The maneuver models, their parameter counts, and propagation of a state through a hypothesis.
#include "argus/maneuver/maneuver_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "argus/astro/forces/thrust.hpp"
#include "argus/astro/frames.hpp"

namespace argus::maneuver {

std::string_view to_string(ManeuverModel model) {
  switch (model) {
    case ManeuverModel::Impulsive1:
      return "impulsive-1";
    case ManeuverModel::Impulsive2:
      return "impulsive-2";
    case ManeuverModel::LowThrust1:
      return "lowthrust-1";
    case ManeuverModel::LowThrust2:
      return "lowthrust-2";
  }
  return "unknown";
}

std::optional<ManeuverModel> parse_maneuver_model(std::string_view text) {
  for (const ManeuverModel model : {ManeuverModel::Impulsive1, ManeuverModel::Impulsive2,
                                    ManeuverModel::LowThrust1, ManeuverModel::LowThrust2}) {
    if (text == to_string(model)) return model;
  }
  return std::nullopt;
}

int burn_count(ManeuverModel model) {
  return model == ManeuverModel::Impulsive1 || model == ManeuverModel::LowThrust1 ? 1 : 2;
}

bool is_impulsive(ManeuverModel model) {
  return model == ManeuverModel::Impulsive1 || model == ManeuverModel::Impulsive2;
}

int parameter_count(ManeuverModel model) {
  // Impulse: epoch + 3 dv components; finite burn: ignition, duration, acceleration magnitude
  // and two direction angles (equivalently the 3-vector acceleration in RTN).
  return burn_count(model) * (is_impulsive(model) ? 4 : 5);
}

std::optional<double> BurnHypothesis::accel_mps2() const {
  if (is_impulsive()) return std::nullopt;
  return dv_rtn_mps.norm() / duration_s;
}

astro::Epoch BurnHypothesis::end() const {
  // The same rounding as astro::ConstantThrust::end(), so that a burn and its thrust term agree
  // on the cut-off to the nanosecond.
  return astro::Epoch::from_tai_ns(start.tai_ns() + std::llround(duration_s * 1e9));
}

double ManeuverHypothesis::dv_total_mps() const {
  double total = 0.0;
  for (const auto& burn : burns) total += burn.dv_rtn_mps.norm();
  return total;
}

namespace {

// Where the propagation must stop: an impulse, a thrust switching on or off.
struct TimelineEvent {
  astro::Epoch epoch;
  enum class Kind { ThrustOff, Impulse, ThrustOn } kind;
  std::size_t burn;
};

}  // namespace

astro::CartesianState propagate_through_maneuver(
    const std::shared_ptr<const astro::ForceModel>& base_model,
    const astro::IntegratorSettings& settings, const astro::CartesianState& before,
    const ManeuverHypothesis& hypothesis, astro::Epoch target) {
  if (!base_model) throw std::invalid_argument("propagate_through_maneuver: no force model");
  if (target < before.epoch) {
    throw std::invalid_argument(
        fmt::format("propagate_through_maneuver: target {} is before the prior state {}",
                    target.to_utc_iso(), before.epoch.to_utc_iso()));
  }
  std::vector<TimelineEvent> events;
  for (std::size_t i = 0; i < hypothesis.burns.size(); ++i) {
    const BurnHypothesis& burn = hypothesis.burns[i];
    if (!(burn.duration_s >= 0.0) || !std::isfinite(burn.duration_s) ||
        !burn.dv_rtn_mps.allFinite()) {
      throw std::invalid_argument(
          fmt::format("propagate_through_maneuver: burn {} has a bad duration ({} s) or delta-v", i,
                      burn.duration_s));
    }
    if (burn.start < before.epoch || burn.end() > target) {
      throw std::invalid_argument(
          fmt::format("propagate_through_maneuver: burn {} [{}, {}] lies outside [{}, {}]", i,
                      burn.start.to_utc_iso(), burn.end().to_utc_iso(), before.epoch.to_utc_iso(),
                      target.to_utc_iso()));
    }
    if (burn.is_impulsive()) {
      events.push_back({burn.start, TimelineEvent::Kind::Impulse, i});
    } else {
      events.push_back({burn.start, TimelineEvent::Kind::ThrustOn, i});
      events.push_back({burn.end(), TimelineEvent::Kind::ThrustOff, i});
    }
  }
  // At a shared epoch a burn that ends goes first, then impulses, then ignitions.
  std::stable_sort(events.begin(), events.end(),
                   [](const TimelineEvent& a, const TimelineEvent& b) {
                     if (a.epoch != b.epoch) return a.epoch < b.epoch;
                     return a.kind < b.kind;
                   });

  std::vector<std::shared_ptr<const astro::ForceModel>> thrust_terms(hypothesis.burns.size());
  std::vector<bool> active(hypothesis.burns.size(), false);
  auto segment_model = [&]() -> std::shared_ptr<const astro::ForceModel> {
    std::vector<std::shared_ptr<const astro::ForceModel>> terms{base_model};
    for (std::size_t i = 0; i < active.size(); ++i) {
      if (active[i]) terms.push_back(thrust_terms[i]);
    }
    if (terms.size() == 1) return base_model;
    return std::make_shared<const astro::CompositeForceModel>(std::move(terms));
  };

  astro::CartesianState state = before;
  for (const TimelineEvent& event : events) {
    if (event.epoch != state.epoch) {
      state = astro::Propagator(segment_model(), settings).propagate_to(state, event.epoch);
    }
    const BurnHypothesis& burn = hypothesis.burns[event.burn];
    switch (event.kind) {
      case TimelineEvent::Kind::Impulse: {
        // DESIGN.md: dv_rtn_mps is in the RTN frame of the pre-burn state.
        const Eigen::Matrix3d to_rtn = astro::rtn_frame(state.position_m, state.velocity_mps);
        state.velocity_mps += to_rtn.transpose() * burn.dv_rtn_mps;
        break;
      }
      case TimelineEvent::Kind::ThrustOn: {
        astro::ConstantThrust thrust;
        thrust.start = burn.start;
        thrust.duration_s = burn.duration_s;
        thrust.acceleration_mps2 = burn.dv_rtn_mps / burn.duration_s;
        thrust.frame = astro::ThrustFrame::Rtn;
        thrust_terms[event.burn] = astro::make_thrust(thrust);
        active[event.burn] = true;
        break;
      }
      case TimelineEvent::Kind::ThrustOff:
        active[event.burn] = false;
        break;
    }
  }
  if (target != state.epoch) {
    state = astro::Propagator(segment_model(), settings).propagate_to(state, target);
  }
  return state;
}

}  // namespace argus::maneuver
