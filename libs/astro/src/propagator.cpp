// The numerical propagator: DOP853, or the Stormer-Cowell multistep method on long near-circular
// arcs, over a ForceModel, with the variational equations for the STM.
#include "argus/astro/propagator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "argus/astro/constants.hpp"
#include "argus/astro/forces/drag.hpp"
#include "argus/astro/multistep.hpp"
#include "integrators/dop853.hpp"
#include "integrators/stormer_cowell.hpp"
#include "propagation_detail.hpp"

namespace argus::astro {

namespace detail {

Epoch epoch_at(Epoch origin, double offset_s) {
  return Epoch::from_tai_ns(origin.tai_ns() + std::llround(offset_s * 1e9));
}

StepControl step_control(const IntegratorSettings& settings, int controlled_components) {
  StepControl control;
  control.relative_tolerance = settings.relative_tolerance;
  control.absolute_tolerance = settings.absolute_tolerance;
  control.max_step = settings.max_step_s;
  control.min_step = settings.min_step_s;
  control.max_steps = settings.max_steps;
  control.controlled_components = controlled_components;
  return control;
}

void check_initial_state(const CartesianState& initial) {
  if (!initial.position_m.allFinite() || !initial.velocity_mps.allFinite()) {
    throw PropagationError("initial state at tai_ns " + std::to_string(initial.epoch.tai_ns()) +
                           " is not finite");
  }
  if (initial.position_m.norm() < 1.0) {
    throw PropagationError("initial state at tai_ns " + std::to_string(initial.epoch.tai_ns()) +
                           " is at the Earth's centre");
  }
}

void throw_on_failure(StepFailure failure, const CartesianState& initial, double reached_s,
                      double target_s) {
  if (failure == StepFailure::None) return;
  std::string reason;
  switch (failure) {
    case StepFailure::TooManySteps:
      reason = "too many steps (IntegratorSettings::max_steps)";
      break;
    case StepFailure::StepTooSmall:
      reason = "step size fell below IntegratorSettings::min_step_s";
      break;
    case StepFailure::NotFinite:
      reason = "the dynamics returned a non-finite value";
      break;
    case StepFailure::None:
      break;
  }
  throw PropagationError("propagation from tai_ns " + std::to_string(initial.epoch.tai_ns()) +
                         " stopped at " + std::to_string(reached_s) + " s of " +
                         std::to_string(target_s) + " s: " + reason);
}

}  // namespace detail

namespace {

// Offsets [s from the start] where a step must end: the force model's discontinuities strictly
// inside the span, in propagation order, then the span itself.
std::vector<double> segment_ends(const ForceModel& force_model, Epoch origin, Epoch target) {
  const double span_s = target.seconds_since(origin);
  std::vector<Epoch> cuts;
  force_model.discontinuities(origin, target, cuts);
  std::vector<double> ends;
  for (const Epoch e : cuts) {
    const double offset_s = e.seconds_since(origin);
    if (offset_s * span_s > 0.0 && std::abs(offset_s) < std::abs(span_s)) ends.push_back(offset_s);
  }
  std::sort(ends.begin(), ends.end(),
            [span_s](double a, double b) { return span_s > 0.0 ? a < b : a > b; });
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  ends.push_back(span_s);
  return ends;
}

// The Illinois variant of regula falsi (Dowell & Jarratt, BIT 11, 1971): the zero of g on [a, b],
// g(a) and g(b) of opposite signs, to `tolerance` in t.
template <typename G>
double find_root(G&& g, double a, double ga, double b, double gb, double tolerance) {
  int side = 0;
  for (int iteration = 0; iteration < 100 && std::abs(b - a) > tolerance; ++iteration) {
    const double c = (a * gb - b * ga) / (gb - ga);
    const double gc = g(c);
    if (gc == 0.0) return c;
    if ((gc > 0.0) == (gb > 0.0)) {
      b = c;
      gb = gc;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      a = c;
      ga = gc;
      if (side == 1) gb *= 0.5;
      side = 1;
    }
  }
  return 0.5 * (a + b);
}

// The formulas of each order, computed once.
const MultistepFormulas& formulas_of_order(int order) {
  static const std::array<MultistepFormulas, kMaxMultistepOrder + 1> table = [] {
    std::array<MultistepFormulas, kMaxMultistepOrder + 1> t{};
    for (int k = 2; k <= kMaxMultistepOrder; ++k)
      t[static_cast<std::size_t>(k)] = multistep_formulas(k);
    return t;
  }();
  return table[static_cast<std::size_t>(order)];
}

// Orbits whose perigee angular rate exceeds the mean motion by more than (1.1)^2 / 0.99^1.5
// ~ 1.23 (e > 0.1) get DOP853: a fixed step sized for the perigee wastes evaluations elsewhere,
// and the adaptive step is what such orbits need.
constexpr double kMaxMultistepEccentricity = 0.1;
// The step as an angle of the orbit at perigee [rad], at the default relative tolerance 1e-12:
// kMultistepStepAngle / max(n, 8) for a field of degree n, which varies at up to ~n times the
// orbital frequency. Measured with k = 14 on one day of a 400 km orbit against a DOP853 run at
// rel 1e-14: point mass at 75 s 4e-6 m; the Leo preset (12x12 field, drag, Sun, Moon) at 43 s
// 4e-5 m, 50 s 3e-4 m, 55 s 1e-3 m, 60 s 3.5e-2 m (where the field stops being resolved); the
// 20x20 field at 30 s 1e-5 m (at 45 s, k = 12: 6e-2 m). The step is set by the field and
// not by a local error estimate because the predictor-corrector difference under-estimates
// the global effect of an under-resolved field by orders of magnitude (the same runs: its
// estimates stayed below 1e-4 of the tolerance while the error grew to centimetres). Other
// tolerances scale the step as tolerance^(1/(k+1)), the order of the local error.
constexpr double kMultistepStepAngle = 0.68;
// Multistep only where its start-up (k - 1 short DOP853 legs) is a small part of the arc.
constexpr int kMinMultistepStepsPerOrder = 3;

// The Stormer-Cowell step for the osculating orbit of y (first block = r, v); 0 when the orbit
// is not one for a fixed-step method (unbound, or e > kMaxMultistepEccentricity).
template <int N>
double multistep_step_for(const Eigen::Matrix<double, N, 1>& y, const IntegratorSettings& settings,
                          int harmonic_degree) {
  const Eigen::Vector3d r = y.template segment<3>(0);
  const Eigen::Vector3d v = y.template segment<3>(3);
  const double mu = constants::kEarthMu_m3s2;
  const double radius = r.norm();
  const double energy = 0.5 * v.squaredNorm() - mu / radius;
  if (!(energy < 0.0)) return 0.0;
  const double a = -mu / (2.0 * energy);
  const double p = r.cross(v).squaredNorm() / mu;  // semi-latus rectum
  const double e = std::sqrt(std::max(0.0, 1.0 - p / a));
  if (!(e <= kMaxMultistepEccentricity)) return 0.0;
  const double mean_motion = std::sqrt(mu / (a * a * a));
  const double perigee_rate = mean_motion * (1.0 + e) * (1.0 + e) / std::pow(1.0 - e * e, 1.5);
  const double scale =
      std::pow(settings.relative_tolerance / 1e-12, 1.0 / (settings.multistep_order + 1.0));
  const double angle = kMultistepStepAngle / std::max(harmonic_degree, 8);
  return std::min(settings.max_step_s, angle * scale / perigee_rate);
}

// Carries (t, y) toward `end` with the Stormer-Cowell stepper. Returns true when it got there;
// false when the arc is not one for it or it gave up, with (t, y) the last point it reached, from
// which the caller goes on with DOP853.
template <int N, typename Rhs>
bool integrate_multistep(Rhs& rhs, double& t, Eigen::Matrix<double, N, 1>& y, double end,
                         const IntegratorSettings& settings, detail::StepControl& control,
                         const CartesianState& initial) {
  using Blocks = detail::MultistepBlocks<N>;
  using Half = typename Blocks::Half;
  using Vec = Eigen::Matrix<double, N, 1>;
  const MultistepFormulas& formulas = formulas_of_order(settings.multistep_order);
  const int k = formulas.order;
  // The STM's columns take the newest of the same k accelerations (stormer_cowell.hpp).
  const MultistepFormulas& variational =
      formulas_of_order(std::min(settings.multistep_stm_order, k));
  double h_target = multistep_step_for<N>(y, settings, rhs.force_model.harmonic_degree());
  if (!(h_target > 0.0)) return false;
  for (int restarts = 0; restarts <= 8; ++restarts) {
    const double remaining = end - t;
    const double steps = std::ceil(std::abs(remaining) / h_target);
    if (steps < kMinMultistepStepsPerOrder * k) return false;
    const double h = remaining / steps;
    // Start-up: the k points t + i h, i < k, from DOP853, in legs of two grid intervals that
    // end on the grid, the point inside each leg from the leg's dense output (3 more
    // evaluations) and one evaluation there. DOP853's own step at the default tolerance is
    // about twice the grid's (110 s on a 400 km orbit with the Leo preset), so a leg is one
    // step: 16 evaluations per two points instead of 24 with a step per point, a third of the
    // start-up, which is a quarter of a 6-hour LEO prediction. The dense output is of order 7:
    // at these steps its error stays below the integration's (multistep_test.cpp measures it).
    detail::StepControl start_control = control;
    start_control.max_step = std::min(control.max_step, 2.0 * std::abs(h));
    detail::Dop853Stepper<N, Rhs> starter(rhs, t, y, 2.0 * std::abs(h), start_control);
    std::array<Half, kMaxMultistepOrder> accelerations;
    accelerations[0] = Blocks::velocity_part(starter.derivative());
    Half position_before_last = Blocks::position_part(y);
    Vec y_inside;
    Vec f_inside;
    for (int i = 0; i < k - 1;) {
      const int leg = i + 2 <= k - 1 ? 2 : 1;
      const double t_inside = t + (i + 1) * h;
      const double t_grid = t + (i + leg) * h;
      bool inside_done = leg == 1;
      while (starter.t() != t_grid) {
        if (starter.step_toward(t_grid) != detail::StepFailure::None) return false;
        // The last step reached or passed the point inside the leg (it started before it).
        if (!inside_done && (starter.t() - t_inside) * h >= 0.0) {
          y_inside = starter.dense_output().evaluate(t_inside);
          rhs(t_inside, y_inside, f_inside);
          accelerations[static_cast<std::size_t>(i + 1)] = Blocks::velocity_part(f_inside);
          if (i + 1 == k - 2) position_before_last = Blocks::position_part(y_inside);
          inside_done = true;
        }
      }
      accelerations[static_cast<std::size_t>(i + leg)] =
          Blocks::velocity_part(starter.derivative());
      if (i + leg == k - 2) position_before_last = Blocks::position_part(starter.y());
      i += leg;
    }
    control.max_steps -= starter.accepted_steps() + starter.rejected_steps();
    detail::StormerCowellStepper<N, Rhs> stepper(rhs, formulas, variational, h, starter.t(),
                                                 accelerations, position_before_last, starter.y(),
                                                 control, settings.multistep_linearized_correction);
    const auto total = static_cast<long>(steps);
    long done = k - 1;
    detail::MultistepOutcome outcome = detail::MultistepOutcome::Stepped;
    while (done < total) {
      if (--control.max_steps < 0) {
        detail::throw_on_failure(detail::StepFailure::TooManySteps, initial, stepper.t(), end);
      }
      outcome = stepper.step();
      if (outcome != detail::MultistepOutcome::Stepped) break;
      ++done;
    }
    if (outcome == detail::MultistepOutcome::Stepped) {
      t = end;
      y = stepper.y();
      return true;
    }
    t = stepper.t();
    y = stepper.y();
    if (outcome == detail::MultistepOutcome::NotFinite) return false;
    // A step whose local error alone exceeds the tolerance (a safety net: the step rule keeps
    // the estimates far below it): restart from the last good point with the step it asks for.
    h_target = std::abs(h) * std::max(0.2, 0.9 * std::pow(stepper.last_error(), -1.0 / (k + 1.0)));
  }
  return false;
}

bool crossed(double before, double after) {
  return (before < 0.0 && after >= 0.0) || (before > 0.0 && after <= 0.0);
}

// Integrates from offset 0 to the last of `ends`, restarting the stepper at each end (a
// discontinuity) and at each zero of the force model's switching functions (a kink, such as a
// shadow edge: the step that crossed it is re-integrated up to the zero). on_step(stepper) is
// called after every step that is kept; it returns false to stop early. Returns the state at
// the last point reached.
// Segments without switching functions may go by the Stormer-Cowell stepper instead (when
// `allow_multistep`: the callers that watch each step need DOP853's dense output).
template <int N, typename Rhs, typename OnStep>
Eigen::Matrix<double, N, 1> integrate_segments(Rhs& rhs, const Eigen::Matrix<double, N, 1>& y0,
                                               const std::vector<double>& ends,
                                               const IntegratorSettings& settings,
                                               const CartesianState& initial, OnStep&& on_step,
                                               bool allow_multistep = false) {
  using Vec = Eigen::Matrix<double, N, 1>;
  const ForceModel& model = rhs.force_model;
  const int switch_count = model.switching_function_count();
  auto switching = [&](double t, const Vec& y, std::vector<double>& values) {
    values.clear();
    model.switching_functions(detail::epoch_at(initial.epoch, t), y.template segment<3>(0),
                              y.template segment<3>(3), values);
  };
  double t = 0.0;
  Vec y = y0;
  double h = settings.initial_step_s;
  detail::StepControl control = detail::step_control(settings, 6);
  std::vector<double> g_before;
  std::vector<double> g_after;
  std::size_t segment = 0;
  while (segment < ends.size()) {
    const double end = ends[segment];
    const double segment_start = t;
    rhs.clock.set_segment(detail::epoch_at(initial.epoch, t), detail::epoch_at(initial.epoch, end));
    if (allow_multistep && switch_count == 0 && settings.method == IntegrationMethod::Automatic &&
        integrate_multistep<N>(rhs, t, y, end, settings, control, initial)) {
      ++segment;
      continue;
    }
    detail::Dop853Stepper<N, Rhs> stepper(rhs, t, y, h, control);
    if (switch_count > 0) switching(t, y, g_before);
    bool restarted = false;
    while (stepper.t() != end) {
      detail::throw_on_failure(stepper.step_toward(end), initial, stepper.t(), ends.back());
      if (switch_count > 0) {
        switching(stepper.t(), stepper.y(), g_after);
        // The earliest zero in this step (ignoring one at the segment's own start, where the
        // previous restart put us).
        const auto& dense = stepper.dense_output();
        double t_switch = 0.0;
        bool found = false;
        for (int i = 0; i < switch_count; ++i) {
          if (!crossed(g_before[i], g_after[i])) continue;
          auto g_at = [&](double tau) {
            std::vector<double> values;
            switching(tau, dense.evaluate(tau), values);
            return values[static_cast<std::size_t>(i)];
          };
          const double root =
              find_root(g_at, dense.t_old, g_before[i], stepper.t(), g_after[i], 1e-6);
          if (std::abs(root - segment_start) < 1e-3) continue;
          if (!found || std::abs(root - dense.t_old) < std::abs(t_switch - dense.t_old)) {
            t_switch = root;
            found = true;
          }
        }
        if (found) {
          // Redo the step up to the zero, then start a new segment there.
          const double t_old = dense.t_old;
          const Vec y_old = dense.y_old;
          control.max_steps -= stepper.accepted_steps() + stepper.rejected_steps();
          rhs.clock.set_segment(detail::epoch_at(initial.epoch, t_old),
                                detail::epoch_at(initial.epoch, t_switch));
          detail::Dop853Stepper<N, Rhs> redo(rhs, t_old, y_old, std::abs(t_switch - t_old),
                                             control);
          while (redo.t() != t_switch) {
            detail::throw_on_failure(redo.step_toward(t_switch), initial, redo.t(), ends.back());
            if (!on_step(redo)) return redo.y();
          }
          control.max_steps -= redo.accepted_steps() + redo.rejected_steps();
          t = t_switch;
          y = redo.y();
          h = stepper.step_size();
          restarted = true;
          break;
        }
        std::swap(g_before, g_after);
      }
      if (!on_step(stepper)) return stepper.y();
    }
    if (restarted) continue;
    control.max_steps -= stepper.accepted_steps() + stepper.rejected_steps();
    t = end;
    y = stepper.y();
    h = stepper.step_size();
    ++segment;
  }
  return y;
}

struct NoObserver {
  template <typename Stepper>
  bool operator()(Stepper&) const {
    return true;
  }
};

}  // namespace

Propagator::Propagator(std::shared_ptr<const ForceModel> force_model, IntegratorSettings settings)
    : force_model_(std::move(force_model)), settings_(settings) {
  if (!force_model_) throw std::invalid_argument("Propagator needs a force model");
  if (!(settings_.relative_tolerance > 0.0) || !(settings_.absolute_tolerance > 0.0) ||
      !(settings_.max_step_s > 0.0) || !(settings_.initial_step_s > 0.0)) {
    throw std::invalid_argument("IntegratorSettings: tolerances and steps must be positive");
  }
  if (settings_.multistep_order < 2 || settings_.multistep_order > kMaxMultistepOrder) {
    throw std::invalid_argument("IntegratorSettings: multistep_order must be in [2, " +
                                std::to_string(kMaxMultistepOrder) + "]");
  }
  if (settings_.multistep_stm_order < 2 || settings_.multistep_stm_order > kMaxMultistepOrder) {
    throw std::invalid_argument("IntegratorSettings: multistep_stm_order must be in [2, " +
                                std::to_string(kMaxMultistepOrder) + "]");
  }
}

CartesianState Propagator::propagate_to(const CartesianState& initial, Epoch target) const {
  detail::check_initial_state(initial);
  const double span_s = target.seconds_since(initial.epoch);
  if (span_s == 0.0) return initial;
  detail::StateRhs rhs(*force_model_, initial.epoch);
  const Vector6d y = integrate_segments<6>(rhs, initial.as_vector(),
                                           segment_ends(*force_model_, initial.epoch, target),
                                           settings_, initial, NoObserver{}, true);
  return CartesianState::from_vector(target, y);
}

StateWithStm Propagator::propagate_with_stm(const CartesianState& initial, Epoch target) const {
  detail::check_initial_state(initial);
  const double span_s = target.seconds_since(initial.epoch);
  if (span_s == 0.0) return {initial, Matrix6d::Identity()};
  detail::StateStmRhs rhs(*force_model_, initial.epoch);
  const detail::Vector42d y = integrate_segments<42>(
      rhs, detail::pack_state_stm(initial.as_vector(), Matrix6d::Identity()),
      segment_ends(*force_model_, initial.epoch, target), settings_, initial, NoObserver{}, true);
  StateWithStm out;
  out.state = CartesianState::from_vector(target, y.head<6>());
  out.stm = detail::unpack_stm(y);
  return out;
}

Trajectory Propagator::propagate_dense(const CartesianState& initial, Epoch target) const {
  detail::check_initial_state(initial);
  Trajectory trajectory;
  trajectory.start_ = initial.epoch;
  trajectory.end_ = target;
  if (target == initial.epoch) {
    Trajectory::Step step;
    step.y_old = initial.as_vector();
    for (auto& c : step.coefficients) c.setZero();
    trajectory.steps_.push_back(step);
    return trajectory;
  }
  detail::StateRhs rhs(*force_model_, initial.epoch);
  integrate_segments<6>(rhs, initial.as_vector(),
                        segment_ends(*force_model_, initial.epoch, target), settings_, initial,
                        [&trajectory](auto& stepper) {
                          const auto& dense = stepper.dense_output();
                          Trajectory::Step step;
                          step.t_old_s = dense.t_old;
                          step.h_s = dense.h;
                          step.y_old = dense.y_old;
                          step.coefficients = dense.f;
                          trajectory.steps_.push_back(step);
                          return true;
                        });
  return trajectory;
}

CartesianState Trajectory::state_at(Epoch t) const {
  const double span_s = end_.seconds_since(start_);
  const double offset_s = t.seconds_since(start_);
  const bool inside = span_s >= 0.0 ? (offset_s >= 0.0 && offset_s <= span_s)
                                    : (offset_s <= 0.0 && offset_s >= span_s);
  if (!inside || steps_.empty()) {
    throw std::out_of_range("Trajectory::state_at: tai_ns " + std::to_string(t.tai_ns()) +
                            " outside the arc [" + std::to_string(start_.tai_ns()) + ", " +
                            std::to_string(end_.tai_ns()) + "]");
  }
  // The last step that starts at or before `offset_s` in the direction of propagation.
  const double direction = span_s >= 0.0 ? 1.0 : -1.0;
  auto it = std::upper_bound(
      steps_.begin(), steps_.end(), offset_s * direction,
      [direction](double value, const Step& step) { return value < step.t_old_s * direction; });
  if (it != steps_.begin()) --it;
  const Step& step = *it;
  if (step.h_s == 0.0) return CartesianState::from_vector(t, step.y_old);
  detail::Dop853DenseStep<6> dense;
  dense.t_old = step.t_old_s;
  dense.h = step.h_s;
  dense.y_old = step.y_old;
  dense.f = step.coefficients;
  return CartesianState::from_vector(t, dense.evaluate(offset_s));
}

namespace {

bool direction_matches(EventDirection direction, bool increasing) {
  return direction == EventDirection::Both ||
         (direction == EventDirection::Increasing) == increasing;
}

}  // namespace

PropagationWithEvents Propagator::propagate_with_events(
    const CartesianState& initial, Epoch target,
    const std::vector<EventDetector>& detectors) const {
  detail::check_initial_state(initial);
  PropagationWithEvents result;
  result.final_state = initial;
  if (target == initial.epoch) return result;
  std::vector<double> previous(detectors.size());
  for (std::size_t i = 0; i < detectors.size(); ++i) previous[i] = detectors[i].g(initial);
  double previous_t = 0.0;
  detail::StateRhs rhs(*force_model_, initial.epoch);
  const Epoch origin = initial.epoch;
  // Each step is checked at 4 points of its dense output, so that two crossings within one step
  // (an apsis grazing the altitude) are not missed.
  constexpr int kSubsamples = 4;
  const Vector6d y_end = integrate_segments<6>(
      rhs, initial.as_vector(), segment_ends(*force_model_, origin, target), settings_, initial,
      [&](auto& stepper) {
        const auto& dense = stepper.dense_output();
        const double t_step_end = stepper.t();
        for (int k = 1; k <= kSubsamples; ++k) {
          const double t_sample =
              k == kSubsamples ? t_step_end : dense.t_old + dense.h * k / kSubsamples;
          const CartesianState sample = CartesianState::from_vector(
              detail::epoch_at(origin, t_sample),
              k == kSubsamples ? Vector6d(stepper.y()) : Vector6d(dense.evaluate(t_sample)));
          // Earliest crossing among the detectors in (previous_t, t_sample].
          double first_t = 0.0;
          std::size_t first = detectors.size();
          std::vector<double> now(detectors.size());
          for (std::size_t i = 0; i < detectors.size(); ++i) {
            now[i] = detectors[i].g(sample);
            const bool crossed =
                (previous[i] < 0.0 && now[i] >= 0.0) || (previous[i] > 0.0 && now[i] <= 0.0);
            if (!crossed) continue;
            const bool increasing = now[i] > previous[i];
            auto g_at = [&](double t) {
              return detectors[i].g(
                  CartesianState::from_vector(detail::epoch_at(origin, t), dense.evaluate(t)));
            };
            const double t_root = find_root(g_at, previous_t, previous[i], t_sample, now[i], 1e-6);
            const Epoch epoch = detail::epoch_at(origin, t_root);
            EventOccurrence occurrence{detectors[i].name,
                                       CartesianState::from_vector(epoch, dense.evaluate(t_root)),
                                       increasing};
            if (!direction_matches(detectors[i].direction, increasing)) continue;
            result.events.push_back(occurrence);
            if (detectors[i].stop &&
                (first == detectors.size() || std::abs(t_root) < std::abs(first_t))) {
              first = i;
              first_t = t_root;
            }
          }
          std::sort(result.events.begin(), result.events.end(),
                    [&](const EventOccurrence& a, const EventOccurrence& b) {
                      return std::abs(a.state.epoch.seconds_since(origin)) <
                             std::abs(b.state.epoch.seconds_since(origin));
                    });
          if (first != detectors.size()) {
            // Drop the events after the stopping one.
            const Epoch stop_epoch = detail::epoch_at(origin, first_t);
            while (!result.events.empty() &&
                   std::abs(result.events.back().state.epoch.seconds_since(origin)) >
                       std::abs(stop_epoch.seconds_since(origin))) {
              result.events.pop_back();
            }
            result.final_state = CartesianState::from_vector(stop_epoch, dense.evaluate(first_t));
            result.stopped = true;
            return false;
          }
          previous = now;
          previous_t = t_sample;
        }
        return true;
      });
  if (!result.stopped) result.final_state = CartesianState::from_vector(target, y_end);
  return result;
}

EventDetector altitude_crossing(double altitude_m, EventDirection direction, bool stop) {
  return {"altitude " + std::to_string(altitude_m) + " m",
          [altitude_m](const CartesianState& s) {
            return geodetic_altitude_gcrf_m(s.epoch, s.position_m) - altitude_m;
          },
          direction, stop};
}

EventDetector node_crossing(EventDirection direction, bool stop) {
  return {"node", [](const CartesianState& s) { return s.position_m.z(); }, direction, stop};
}

}  // namespace argus::astro
