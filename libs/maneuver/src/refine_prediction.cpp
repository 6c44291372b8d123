// The measurement model of the refinement: the prior state propagated through impulses and
// finite burns, with its partial derivatives through the state transition matrix (refine.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "argus/astro/forces/thrust.hpp"
#include "argus/astro/frames.hpp"
#include "argus/maneuver/refine.hpp"

namespace argus::maneuver {

namespace {

using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

int burn_parameter_count(ManeuverModel model) {
  return is_impulsive(model) ? 4 : 5;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

// d(u)/d(x) of u = x / |x|: (I - u u^T) / |x|.
Eigen::Matrix3d unit_vector_partial(const Eigen::Vector3d& u, double norm) {
  return (Eigen::Matrix3d::Identity() - u * u.transpose()) / norm;
}

// w = R^T c = c_r R + c_t T + c_n N for a fixed RTN vector c, with R = r/|r|, N = h/|h|,
// h = r x v, T = N x R (astro::rtn_frame): dw/dr and dw/dv, the rotation of the RTN frame with
// the state that an RTN-fixed impulse or thrust inherits.
void rtn_vector_partials(const Eigen::Vector3d& r, const Eigen::Vector3d& v,
                         const Eigen::Vector3d& c, Eigen::Matrix3d& dw_dr, Eigen::Matrix3d& dw_dv) {
  const Eigen::Vector3d h = r.cross(v);
  const Eigen::Vector3d r_hat = r.normalized();
  const Eigen::Vector3d n_hat = h.normalized();
  const Eigen::Matrix3d dR_dr = unit_vector_partial(r_hat, r.norm());
  const Eigen::Matrix3d dN_dh = unit_vector_partial(n_hat, h.norm());
  const Eigen::Matrix3d dN_dr = dN_dh * (-skew(v));  // d(r x v)/dr = -[v]x
  const Eigen::Matrix3d dN_dv = dN_dh * skew(r);     // d(r x v)/dv = [r]x
  // dT = dN x R + N x dR = -[R]x dN + [N]x dR.
  const Eigen::Matrix3d dT_dr = -skew(r_hat) * dN_dr + skew(n_hat) * dR_dr;
  const Eigen::Matrix3d dT_dv = -skew(r_hat) * dN_dv;
  dw_dr = c.x() * dR_dr + c.y() * dT_dr + c.z() * dN_dr;
  dw_dv = c.y() * dT_dv + c.z() * dN_dv;
}

// Gauss-Legendre nodes and weights on [-1, 1] by Newton's iteration on P_n, started from
// Tricomi's approximation (Abramowitz & Stegun 25.4.29; Press et al., Numerical Recipes 3rd
// ed., sec. 4.6).
struct GaussLegendre {
  std::vector<double> nodes;
  std::vector<double> weights;
};

GaussLegendre gauss_legendre(int n) {
  GaussLegendre rule;
  rule.nodes.resize(static_cast<std::size_t>(n));
  rule.weights.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0;
      double p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p0 = 1.0;
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-15) break;
    }
    // Ascending order.
    rule.nodes[static_cast<std::size_t>(n - 1 - i)] = x;
    rule.weights[static_cast<std::size_t>(n - 1 - i)] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
  return rule;
}

enum class EventKind { ThrustOff, Impulse, ThrustOn, ZeroLengthBurn, Observe };

struct Event {
  astro::Epoch epoch;
  EventKind kind;
  std::size_t index;  // burn index, or requested epoch index
};

struct FiniteBurn {
  astro::Epoch start;
  astro::Epoch end;
  Eigen::Vector3d accel_rtn_mps2;
  std::shared_ptr<const astro::ForceModel> term;
};

// The propagation state: the current state and d(state)/d(prior) and d(state)/d(burns).
struct Sensitivity {
  astro::CartesianState state;
  astro::Matrix6d d_prior = astro::Matrix6d::Identity();
  Matrix6Xd d_burns;
  void transition(const astro::Matrix6d& phi) {
    d_prior = phi * d_prior;
    d_burns = phi * d_burns;
  }
};

astro::Vector6d state_derivative(const astro::ForceModel& model, const astro::CartesianState& x) {
  astro::Vector6d f;
  f << x.velocity_mps, model.acceleration(x.epoch, x.position_m, x.velocity_mps);
  return f;
}

}  // namespace

Eigen::VectorXd burn_parameters(const ManeuverHypothesis& hypothesis, astro::Epoch origin) {
  if (static_cast<int>(hypothesis.burns.size()) != burn_count(hypothesis.model)) {
    throw std::invalid_argument(fmt::format("hypothesis {} has {} burns, the model needs {}",
                                            to_string(hypothesis.model), hypothesis.burns.size(),
                                            burn_count(hypothesis.model)));
  }
  const int per_burn = burn_parameter_count(hypothesis.model);
  Eigen::VectorXd p(parameter_count(hypothesis.model));
  for (std::size_t i = 0; i < hypothesis.burns.size(); ++i) {
    const BurnHypothesis& burn = hypothesis.burns[i];
    const int o = static_cast<int>(i) * per_burn;
    p[o] = burn.start.seconds_since(origin);
    if (is_impulsive(hypothesis.model)) {
      p.segment<3>(o + 1) = burn.dv_rtn_mps;
    } else {
      if (!(burn.duration_s > 0.0)) {
        throw std::invalid_argument(
            fmt::format("finite burn {} of a {} hypothesis has duration {} s", i + 1,
                        to_string(hypothesis.model), burn.duration_s));
      }
      p[o + 1] = burn.duration_s;
      p.segment<3>(o + 2) = burn.dv_rtn_mps / burn.duration_s;
    }
  }
  return p;
}

ManeuverHypothesis hypothesis_from_parameters(ManeuverModel model, const Eigen::VectorXd& p,
                                              astro::Epoch origin) {
  if (p.size() != parameter_count(model)) {
    throw std::invalid_argument(fmt::format("{} takes {} parameters, got {}", to_string(model),
                                            parameter_count(model), p.size()));
  }
  ManeuverHypothesis hypothesis;
  hypothesis.model = model;
  const int per_burn = burn_parameter_count(model);
  for (int i = 0; i < burn_count(model); ++i) {
    const int o = i * per_burn;
    BurnHypothesis burn;
    burn.start = origin.plus_seconds(p[o]);
    if (is_impulsive(model)) {
      burn.dv_rtn_mps = p.segment<3>(o + 1);
    } else {
      burn.duration_s = std::max(p[o + 1], 0.0);
      burn.dv_rtn_mps = p.segment<3>(o + 2) * burn.duration_s;
    }
    hypothesis.burns.push_back(burn);
  }
  return hypothesis;
}

PredictionWithPartials predict_with_partials(
    const std::shared_ptr<const astro::ForceModel>& base_model,
    const astro::IntegratorSettings& settings, const QuadratureSettings& quadrature,
    const astro::CartesianState& prior, ManeuverModel model, const Eigen::VectorXd& p,
    const std::vector<astro::Epoch>& epochs, bool with_partials) {
  if (!base_model) throw std::invalid_argument("predict_with_partials: no force model");
  if (p.size() != parameter_count(model) || !p.allFinite()) {
    throw std::invalid_argument(fmt::format("predict_with_partials: {} needs {} finite parameters",
                                            to_string(model), parameter_count(model)));
  }
  const int per_burn = burn_parameter_count(model);
  const int burns = burn_count(model);
  const bool impulsive = is_impulsive(model);

  // The timeline: impulses, thrust switches and the requested epochs, in time order. At a shared
  // epoch a thrust ends before impulses and ignitions, and observations come last (a burn at the
  // epoch of an OD is seen by it).
  std::vector<Event> events;
  std::vector<FiniteBurn> finite(static_cast<std::size_t>(impulsive ? 0 : burns));
  for (int i = 0; i < burns; ++i) {
    const int o = i * per_burn;
    const astro::Epoch start = prior.epoch.plus_seconds(p[o]);
    if (start < prior.epoch) {
      throw std::invalid_argument(
          fmt::format("predict_with_partials: burn {} starts {} s before the prior", i + 1, p[o]));
    }
    const auto b = static_cast<std::size_t>(i);
    if (impulsive) {
      events.push_back({start, EventKind::Impulse, b});
      continue;
    }
    if (p[o + 1] < 0.0) {
      throw std::invalid_argument(
          fmt::format("predict_with_partials: burn {} has duration {} s", i + 1, p[o + 1]));
    }
    astro::ConstantThrust thrust;
    thrust.start = start;
    thrust.duration_s = p[o + 1];
    thrust.acceleration_mps2 = p.segment<3>(o + 2);
    thrust.frame = astro::ThrustFrame::Rtn;
    finite[b] = {start, thrust.end(), thrust.acceleration_mps2, astro::make_thrust(thrust)};
    if (finite[b].end == start) {
      events.push_back({start, EventKind::ZeroLengthBurn, b});
    } else {
      events.push_back({start, EventKind::ThrustOn, b});
      events.push_back({finite[b].end, EventKind::ThrustOff, b});
    }
  }
  for (std::size_t k = 0; k < epochs.size(); ++k) {
    if (epochs[k] < prior.epoch) {
      throw std::invalid_argument("predict_with_partials: requested epoch before the prior");
    }
    events.push_back({epochs[k], EventKind::Observe, k});
  }
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    if (a.epoch != b.epoch) return a.epoch < b.epoch;
    return a.kind < b.kind;
  });

  std::vector<bool> active(finite.size(), false);
  auto segment_model = [&]() -> std::shared_ptr<const astro::ForceModel> {
    std::vector<std::shared_ptr<const astro::ForceModel>> terms{base_model};
    for (std::size_t i = 0; i < finite.size(); ++i) {
      if (active[i]) terms.push_back(finite[i].term);
    }
    if (terms.size() == 1) return base_model;
    return std::make_shared<const astro::CompositeForceModel>(std::move(terms));
  };
  const GaussLegendre rule = gauss_legendre(std::max(quadrature.nodes, 1));

  Sensitivity s;
  s.state = prior;
  s.d_burns = Matrix6Xd::Zero(6, p.size());
  PredictionWithPartials out;
  out.states.resize(epochs.size());
  if (with_partials) {
    out.d_state_d_prior.resize(epochs.size());
    out.d_state_d_burns.resize(epochs.size());
  }

  // Propagates the coast or thrust segment [s.state.epoch, to] under the active terms.
  auto propagate_segment = [&](astro::Epoch to) {
    if (to == s.state.epoch) return;
    const astro::Propagator propagator(segment_model(), settings);
    const bool thrusting = std::find(active.begin(), active.end(), true) != active.end();
    if (!with_partials) {
      s.state = propagator.propagate_to(s.state, to);
      return;
    }
    if (!thrusting) {
      const astro::StateWithStm step = propagator.propagate_with_stm(s.state, to);
      s.state = step.state;
      s.transition(step.stm);
      return;
    }
    // Thrust arc: stop at the quadrature nodes, then accumulate
    // int Phi(to, tau) [0; R^T(tau)] dtau for each active burn's acceleration vector.
    const astro::Epoch from = s.state.epoch;
    const double span_s = to.seconds_since(from);
    const int sub_arcs =
        std::max(1, static_cast<int>(std::ceil(span_s / std::max(quadrature.max_arc_s, 1.0))));
    const double sub_s = span_s / sub_arcs;
    struct Node {
      astro::CartesianState state;
      double weight_s;
      astro::Matrix6d phi_to_next;  // Phi(next node or `to`, this node)
    };
    std::vector<Node> nodes;
    astro::Matrix6d phi_first = astro::Matrix6d::Identity();  // Phi(first node, from)
    astro::CartesianState current = s.state;
    for (int a = 0; a < sub_arcs; ++a) {
      for (std::size_t j = 0; j < rule.nodes.size(); ++j) {
        const double offset_s = sub_s * (a + 0.5 * (rule.nodes[j] + 1.0));
        const astro::Epoch at = from.plus_seconds(offset_s);
        const astro::StateWithStm step = propagator.propagate_with_stm(current, at);
        if (nodes.empty()) {
          phi_first = step.stm;
        } else {
          nodes.back().phi_to_next = step.stm;
        }
        nodes.push_back({step.state, 0.5 * sub_s * rule.weights[j], astro::Matrix6d::Identity()});
        current = step.state;
      }
    }
    const astro::StateWithStm last = propagator.propagate_with_stm(current, to);
    nodes.back().phi_to_next = last.stm;
    // Backward: Psi = Phi(to, node_i).
    astro::Matrix6d psi = astro::Matrix6d::Identity();
    Matrix6Xd integral = Matrix6Xd::Zero(6, p.size());
    for (auto it = nodes.rbegin(); it != nodes.rend(); ++it) {
      psi = psi * it->phi_to_next;
      const Eigen::Matrix3d to_gcrf =
          astro::rtn_frame(it->state.position_m, it->state.velocity_mps).transpose();
      const Eigen::Matrix<double, 6, 3> psi_b = psi.rightCols<3>() * to_gcrf;
      for (std::size_t b = 0; b < finite.size(); ++b) {
        if (active[b]) {
          integral.middleCols<3>(static_cast<Eigen::Index>(b) * per_burn + 2) +=
              it->weight_s * psi_b;
        }
      }
    }
    s.transition(psi * phi_first);
    s.d_burns += integral;
    s.state = last.state;
  };

  for (const Event& event : events) {
    propagate_segment(event.epoch);
    const int o = static_cast<int>(event.index) * per_burn;
    switch (event.kind) {
      case EventKind::Observe:
        out.states[event.index] = s.state;
        if (with_partials) {
          out.d_state_d_prior[event.index] = s.d_prior;
          out.d_state_d_burns[event.index] = s.d_burns;
        }
        break;
      case EventKind::Impulse: {
        const Eigen::Vector3d dv_rtn = p.segment<3>(o + 1);
        const astro::CartesianState before = s.state;
        const Eigen::Matrix3d to_gcrf =
            astro::rtn_frame(before.position_m, before.velocity_mps).transpose();
        s.state.velocity_mps += to_gcrf * dv_rtn;
        if (with_partials) {
          Eigen::Matrix3d dw_dr;
          Eigen::Matrix3d dw_dv;
          rtn_vector_partials(before.position_m, before.velocity_mps, dv_rtn, dw_dr, dw_dv);
          astro::Matrix6d g = astro::Matrix6d::Identity();
          g.block<3, 3>(3, 0) += dw_dr;
          g.block<3, 3>(3, 3) += dw_dv;
          s.d_prior = g * s.d_prior;
          s.d_burns = g * s.d_burns;
          // d x+/d t_b = G f(x-) - f(x+): the impulse applied later sees the state moved on.
          const auto model_now = segment_model();
          s.d_burns.col(o) +=
              g * state_derivative(*model_now, before) - state_derivative(*model_now, s.state);
          s.d_burns.block<3, 3>(3, o + 1) += to_gcrf;
        }
        break;
      }
      case EventKind::ThrustOn:
      case EventKind::ThrustOff:
      case EventKind::ZeroLengthBurn: {
        const std::size_t b = event.index;
        if (event.kind == EventKind::ThrustOn) active[b] = true;
        if (event.kind == EventKind::ThrustOff) active[b] = false;
        if (!with_partials) break;
        // The jump of the state derivative at a switch is +-[0; a_gcrf]: a later ignition
        // leaves -a per second of delay, a later cut-off +a (cut-off = start + duration).
        const Eigen::Vector3d a_gcrf =
            astro::rtn_frame(s.state.position_m, s.state.velocity_mps).transpose() *
            finite[b].accel_rtn_mps2;
        if (event.kind == EventKind::ThrustOn) {
          s.d_burns.block<3, 1>(3, o) -= a_gcrf;
        } else if (event.kind == EventKind::ThrustOff) {
          s.d_burns.block<3, 1>(3, o) += a_gcrf;
          s.d_burns.block<3, 1>(3, o + 1) += a_gcrf;
        } else {
          s.d_burns.block<3, 1>(3, o + 1) += a_gcrf;
        }
        break;
      }
    }
  }
  return out;
}

Eigen::Vector2d thrust_angles_deg(const Eigen::Vector3d& rtn) {
  const double norm = rtn.norm();
  if (!(norm > 0.0)) return Eigen::Vector2d::Zero();
  constexpr double kDeg = 180.0 / std::numbers::pi;
  return {std::atan2(rtn.x(), rtn.y()) * kDeg,
          std::asin(std::clamp(rtn.z() / norm, -1.0, 1.0)) * kDeg};
}

}  // namespace argus::maneuver
