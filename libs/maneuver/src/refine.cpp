// Ceres refinement of a maneuver hypothesis against the prior and post-maneuver ODs (refine.hpp).
#include "argus/maneuver/refine.hpp"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "argus/astro/constants.hpp"
#include "argus/astro/elements.hpp"

namespace argus::maneuver {

namespace {

// Ceres works on the finite-burn acceleration in mm/s^2, so that its Jacobian columns are of the
// same order as those of the epochs (s) and delta-v (m/s): the dense SVD of the covariance
// judges rank by the ratio of singular values, which units alone must not spoil.
constexpr double kAccelUnitMps2 = 1e-3;
// Each component of a finite burn's thrust acceleration stays within +-1 g. No satellite thrusts
// harder (an apogee motor of 400 N on 2 t gives 0.2 m/s^2), and Levenberg-Marquardt's first steps
// from a poor start can leap far beyond it: argus simulate, LEO, two 30 min along-track burns with
// an OD between them, a lowthrust-1 start from one burn's part stepped to 930 m/s^2 of cross-track
// thrust, whose propagation shrank its steps towards min_step_s for 30 s before it failed (one
// fit of 53 s in a scenario of 73 s).
constexpr double kMaxThrustAccelMps2 = 9.80665;
// Weight [1/s] of the hinge residual that keeps a finite burn's cut-off before the first post
// OD; it is zero wherever that holds.
constexpr double kCutoffHingeWeight = 10.0;

astro::Matrix6d cholesky_lower(const astro::Matrix6d& covariance, std::string_view what) {
  const Eigen::LLT<astro::Matrix6d> llt(0.5 * (covariance + covariance.transpose()));
  if (llt.info() != Eigen::Success || !covariance.allFinite()) {
    throw std::invalid_argument(
        fmt::format("refine_maneuver: the {} covariance is not positive definite", what));
  }
  return llt.matrixL();
}

// Where each burn parameter (burn_parameters order) lives among the Ceres blocks.
struct ParameterSlot {
  int block = 0;
  int component = 0;
  double unit = 1.0;  // physical = unit * ceres value
};

struct Layout {
  std::vector<int> block_sizes;  // block 0 is the whitened prior state z
  std::vector<ParameterSlot> slots;
};

Layout make_layout(ManeuverModel model) {
  Layout layout;
  layout.block_sizes.push_back(6);
  for (int i = 0; i < burn_count(model); ++i) {
    const int time_block = static_cast<int>(layout.block_sizes.size());
    layout.block_sizes.push_back(1);
    layout.slots.push_back({time_block, 0, 1.0});
    if (is_impulsive(model)) {
      const int dv_block = static_cast<int>(layout.block_sizes.size());
      layout.block_sizes.push_back(3);
      for (int c = 0; c < 3; ++c) layout.slots.push_back({dv_block, c, 1.0});
    } else {
      const int duration_block = static_cast<int>(layout.block_sizes.size());
      layout.block_sizes.push_back(1);
      layout.slots.push_back({duration_block, 0, 1.0});
      const int accel_block = static_cast<int>(layout.block_sizes.size());
      layout.block_sizes.push_back(3);
      for (int c = 0; c < 3; ++c) layout.slots.push_back({accel_block, c, kAccelUnitMps2});
    }
  }
  return layout;
}

// Everything the residuals need, shared by the cost function and the final evaluation.
struct FitContext {
  std::shared_ptr<const astro::ForceModel> base_model;
  astro::IntegratorSettings settings;
  QuadratureSettings quadrature;
  ManeuverModel model = ManeuverModel::Impulsive1;
  astro::CartesianState prior;
  astro::Matrix6d prior_sqrt;  // L0, prior covariance = L0 L0^T
  std::vector<astro::Epoch> epochs;
  std::vector<astro::Vector6d> observed;
  std::vector<astro::Matrix6d> whitening;  // W_k = L_k^-1
  Layout layout;

  astro::CartesianState prior_from(const double* z) const {
    const Eigen::Map<const astro::Vector6d> z_vec(z);
    return astro::CartesianState::from_vector(prior.epoch, prior.as_vector() + prior_sqrt * z_vec);
  }
  Eigen::VectorXd burns_from(double const* const* blocks) const {
    Eigen::VectorXd p(static_cast<Eigen::Index>(layout.slots.size()));
    for (std::size_t i = 0; i < layout.slots.size(); ++i) {
      const ParameterSlot& slot = layout.slots[i];
      p[static_cast<Eigen::Index>(i)] = slot.unit * blocks[slot.block][slot.component];
    }
    return p;
  }
};

// The post-OD residuals W_k (x_k - y_k) over every block, with analytic Jacobians.
class PostOdResiduals final : public ceres::CostFunction {
 public:
  explicit PostOdResiduals(const FitContext& context) : context_(context) {
    set_num_residuals(6 * static_cast<int>(context.epochs.size()));
    for (const int size : context.layout.block_sizes)
      mutable_parameter_block_sizes()->push_back(size);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const bool with_partials = jacobians != nullptr;
    PredictionWithPartials prediction;
    try {
      prediction =
          predict_with_partials(context_.base_model, context_.settings, context_.quadrature,
                                context_.prior_from(parameters[0]), context_.model,
                                context_.burns_from(parameters), context_.epochs, with_partials);
    } catch (const std::exception&) {
      return false;  // a failed propagation: Ceres rejects the step
    }
    const auto& blocks = context_.layout.block_sizes;
    for (std::size_t k = 0; k < context_.epochs.size(); ++k) {
      const astro::Matrix6d& w = context_.whitening[k];
      const astro::Vector6d r = w * (prediction.states[k].as_vector() - context_.observed[k]);
      const auto row0 = static_cast<int>(6 * k);
      for (int i = 0; i < 6; ++i) residuals[row0 + i] = r[i];
      if (!with_partials) continue;
      if (jacobians[0] != nullptr) {
        const astro::Matrix6d j = w * prediction.d_state_d_prior[k] * context_.prior_sqrt;
        for (int i = 0; i < 6; ++i) {
          for (int c = 0; c < 6; ++c) jacobians[0][(row0 + i) * 6 + c] = j(i, c);
        }
      }
      const Eigen::Matrix<double, 6, Eigen::Dynamic> j_burns = w * prediction.d_state_d_burns[k];
      for (std::size_t q = 0; q < context_.layout.slots.size(); ++q) {
        const ParameterSlot& slot = context_.layout.slots[q];
        double* jac = jacobians[slot.block];
        if (jac == nullptr) continue;
        const int size = blocks[static_cast<std::size_t>(slot.block)];
        for (int i = 0; i < 6; ++i) {
          jac[(row0 + i) * size + slot.component] =
              j_burns(i, static_cast<Eigen::Index>(q)) * slot.unit;
        }
      }
    }
    return true;
  }

 private:
  const FitContext& context_;
};

// The prior OD: z itself (z = L0^-1 (x0 - x0_OD)).
class PriorResidual final : public ceres::SizedCostFunction<6, 6> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    for (int i = 0; i < 6; ++i) residuals[i] = parameters[0][i];
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      for (int i = 0; i < 36; ++i) jacobians[0][i] = (i % 7 == 0) ? 1.0 : 0.0;
    }
    return true;
  }
};

// max(0, start + duration - window) * weight: a finite burn ends before the first post OD.
class CutoffHinge final : public ceres::SizedCostFunction<1, 1, 1> {
 public:
  explicit CutoffHinge(double window_s) : window_s_(window_s) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double excess_s = parameters[0][0] + parameters[1][0] - window_s_;
    const bool violated = excess_s > 0.0;
    residuals[0] = violated ? kCutoffHingeWeight * excess_s : 0.0;
    if (jacobians != nullptr) {
      for (int b = 0; b < 2; ++b) {
        if (jacobians[b] != nullptr) jacobians[b][0] = violated ? kCutoffHingeWeight : 0.0;
      }
    }
    return true;
  }

 private:
  double window_s_;
};

// The standard deviation of a uniform distribution over an interval of width `width`.
double uniform_sigma(double width) {
  return width / std::sqrt(12.0);
}

// A bounded parameter in the covariance: its flat prior over bounds of width `width` as the
// Gaussian of the same variance (sigma = width / sqrt(12)), centred at the solution so that it adds
// information and no pull. refine_maneuver adds it for each finite burn's ignition and duration
// once the fit is done, for ceres::Covariance only.
class BoundedParameterPrior final : public ceres::SizedCostFunction<1, 1> {
 public:
  BoundedParameterPrior(double centre, double width)
      : centre_(centre), inverse_sigma_(1.0 / uniform_sigma(width)) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    residuals[0] = (parameters[0][0] - centre_) * inverse_sigma_;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      jacobians[0][0] = inverse_sigma_;
    }
    return true;
  }

 private:
  double centre_;
  double inverse_sigma_;
};

// The parameter covariance, in Ceres's units and block order, of a fit that ceres::Covariance
// refused, from the Jacobian of `problem`'s residual blocks at the solution (the prior, the
// post ODs and each finite burn's BoundedParameterPrior; Problem::Evaluate gives it in the
// tangent space, the columns where `fitted` is true). Computed here because the bounds'
// information is small beside the thrust's columns (mm/s^2 sustained for hours: argus simulate,
// GEO, singular values of 6e-5 against 1e5), a ratio that an SVD of the unscaled Jacobian cannot
// resolve; the columns are scaled to unit norm first, and the scaled condition number is the one
// that matters. Held rows and columns stay zero. nullopt when the scaled Jacobian is still
// singular.
std::optional<Eigen::MatrixXd> covariance_with_scaled_columns(ceres::Problem& problem,
                                                              const std::vector<bool>& fitted) {
  ceres::CRSMatrix crs;
  if (!problem.Evaluate(ceres::Problem::EvaluateOptions{}, nullptr, nullptr, nullptr, &crs)) {
    return std::nullopt;
  }
  std::vector<Eigen::Index> columns;
  for (std::size_t c = 0; c < fitted.size(); ++c) {
    if (fitted[c]) {
      columns.push_back(static_cast<Eigen::Index>(c));
    }
  }
  const auto n_free = static_cast<Eigen::Index>(columns.size());
  if (crs.num_cols != n_free) {
    return std::nullopt;
  }
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(crs.num_rows, n_free);
  for (int row = 0; row < crs.num_rows; ++row) {
    for (auto k = static_cast<std::size_t>(crs.rows[static_cast<std::size_t>(row)]);
         k < static_cast<std::size_t>(crs.rows[static_cast<std::size_t>(row) + 1]); ++k) {
      jacobian(row, crs.cols[k]) = crs.values[k];
    }
  }
  const Eigen::VectorXd column_norms = jacobian.colwise().norm().transpose();
  if (!(column_norms.minCoeff() > 0.0)) {
    return std::nullopt;
  }
  const Eigen::MatrixXd scaled = jacobian * column_norms.cwiseInverse().asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled, Eigen::ComputeThinV);
  const Eigen::VectorXd& singular = svd.singularValues();
  // Resolved: the scaled Jacobian's smallest singular value at least 1e-7 of its largest, the
  // ratio Ceres's default asks of the unscaled one (1e-14 on the eigenvalues of J^T J), so that
  // rounding stays far below the digits a report keeps.
  constexpr double kMinSingularValueRatio = 1e-7;
  if (!(singular.minCoeff() >= kMinSingularValueRatio * singular.maxCoeff())) {
    return std::nullopt;
  }
  // (J D^-1)^+ = V S^-1 U^T, so cov = (J^T J)^-1 = D^-1 V S^-2 V^T D^-1.
  const Eigen::MatrixXd root = column_norms.cwiseInverse().asDiagonal() * svd.matrixV() *
                               singular.cwiseInverse().asDiagonal();
  const auto n_params = static_cast<Eigen::Index>(fitted.size());
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(n_params, n_params);
  covariance(columns, columns) = root * root.transpose();
  return covariance;
}

std::vector<std::string> parameter_names(ManeuverModel model) {
  std::vector<std::string> names{"x0.x_m",    "x0.y_m",    "x0.z_m",
                                 "x0.vx_mps", "x0.vy_mps", "x0.vz_mps"};
  for (int i = 1; i <= burn_count(model); ++i) {
    names.push_back(fmt::format("burn{}.epoch_s", i));
    if (is_impulsive(model)) {
      for (const char* c : {"r", "t", "n"}) names.push_back(fmt::format("burn{}.dv_{}_mps", i, c));
    } else {
      names.push_back(fmt::format("burn{}.duration_s", i));
      for (const char* c : {"r", "t", "n"}) {
        names.push_back(fmt::format("burn{}.accel_{}_mps2", i, c));
      }
    }
  }
  return names;
}

double sigma_of(const Eigen::RowVectorXd& gradient, const Eigen::MatrixXd& covariance) {
  return std::sqrt(std::max((gradient * covariance * gradient.transpose())(0, 0), 0.0));
}

// d |dv| / d (one burn's parameters, burn_parameters order): u^T d dv / d p, u the direction of
// dv. Zero for a zero dv, whose norm has no gradient.
Eigen::RowVectorXd dv_norm_gradient(bool impulsive, const Eigen::VectorXd& p) {
  Eigen::RowVectorXd g = Eigen::RowVectorXd::Zero(p.size());
  if (impulsive) {
    const Eigen::Vector3d dv = p.segment<3>(1);
    if (dv.norm() > 0.0) {
      g.segment<3>(1) = dv.normalized().transpose();
    }
  } else {
    const Eigen::Vector3d a = p.segment<3>(2);
    if (a.norm() > 0.0) {
      // |dv| = |a| * duration
      g[1] = a.norm();
      g.segment<3>(2) = p[1] * a.normalized().transpose();
    }
  }
  return g;
}

// 1-sigma of the report's quantities of one burn from the covariance `c` of its own parameters
// (burn_parameters order), by first-order propagation through their definitions.
BurnSigmas burn_sigmas(bool impulsive, const Eigen::VectorXd& p, const Eigen::MatrixXd& c) {
  BurnSigmas sigmas;
  sigmas.start_s = std::sqrt(std::max(c(0, 0), 0.0));
  const Eigen::Index n = p.size();
  Eigen::MatrixXd dv_jacobian = Eigen::MatrixXd::Zero(3, n);  // d dv_rtn / d p
  Eigen::Vector3d dv;
  if (impulsive) {
    dv = p.segment<3>(1);
    dv_jacobian.block<3, 3>(0, 1).setIdentity();
  } else {
    const double duration_s = p[1];
    const Eigen::Vector3d a = p.segment<3>(2);
    dv = a * duration_s;
    sigmas.duration_s = std::sqrt(std::max(c(1, 1), 0.0));
    dv_jacobian.col(1) = a;
    dv_jacobian.block<3, 3>(0, 2) = duration_s * Eigen::Matrix3d::Identity();
    const double a_norm = a.norm();
    if (a_norm > 0.0) {
      Eigen::RowVectorXd g = Eigen::RowVectorXd::Zero(n);
      g.segment<3>(2) = a.transpose() / a_norm;
      sigmas.accel_mps2 = sigma_of(g, c);
      // In-plane angle atan2(a_r, a_t) and out-of-plane angle asin(a_n / |a|).
      constexpr double kDeg = 180.0 / std::numbers::pi;
      const double rt2 = a.x() * a.x() + a.y() * a.y();
      if (rt2 > 0.0) {
        Eigen::RowVectorXd g_alpha = Eigen::RowVectorXd::Zero(n);
        g_alpha[2] = a.y() / rt2;
        g_alpha[3] = -a.x() / rt2;
        sigmas.in_plane_angle_deg = sigma_of(g_alpha, c) * kDeg;
        const double rt = std::sqrt(rt2);
        Eigen::RowVectorXd g_beta = Eigen::RowVectorXd::Zero(n);
        const Eigen::Vector3d d_beta =
            (Eigen::Vector3d::UnitZ() * a_norm * a_norm - a.z() * a) / (a_norm * a_norm * rt);
        g_beta.segment<3>(2) = d_beta.transpose();
        sigmas.out_of_plane_angle_deg = sigma_of(g_beta, c) * kDeg;
      }
    }
  }
  const Eigen::Matrix3d dv_covariance = dv_jacobian * c * dv_jacobian.transpose();
  sigmas.dv_rtn_mps = dv_covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  if (dv.norm() > 0.0) {
    sigmas.dv_mps = sigma_of(dv_norm_gradient(impulsive, p), c);
  }
  return sigmas;
}

// The per-burn parameter count of `model`, after checking that `parameters` and `covariance`
// have the sizes of its RefinementResult (`caller` names the function in the error).
Eigen::Index checked_parameters_per_burn(ManeuverModel model, const Eigen::VectorXd& parameters,
                                         const Eigen::MatrixXd& covariance,
                                         std::string_view caller) {
  const int per_burn = is_impulsive(model) ? 4 : 5;
  const Eigen::Index expected = 6 + static_cast<Eigen::Index>(burn_count(model)) * per_burn;
  if (parameters.size() != expected || covariance.rows() != expected ||
      covariance.cols() != expected) {
    throw std::invalid_argument(fmt::format(
        "{}: {} takes {} parameters, got {} and a {}x{} covariance", caller, to_string(model),
        expected, parameters.size(), covariance.rows(), covariance.cols()));
  }
  return per_burn;
}

}  // namespace

std::vector<BurnSigmas> burn_sigmas_from_covariance(ManeuverModel model,
                                                    const Eigen::VectorXd& parameters,
                                                    const Eigen::MatrixXd& covariance) {
  const Eigen::Index per_burn =
      checked_parameters_per_burn(model, parameters, covariance, "burn_sigmas_from_covariance");
  std::vector<BurnSigmas> sigmas;
  for (int i = 0; i < burn_count(model); ++i) {
    const Eigen::Index o = 6 + static_cast<Eigen::Index>(i) * per_burn;
    sigmas.push_back(burn_sigmas(is_impulsive(model), parameters.segment(o, per_burn),
                                 covariance.block(o, o, per_burn, per_burn)));
  }
  return sigmas;
}

double dv_total_sigma_from_covariance(ManeuverModel model, const Eigen::VectorXd& parameters,
                                      const Eigen::MatrixXd& covariance) {
  const Eigen::Index per_burn =
      checked_parameters_per_burn(model, parameters, covariance, "dv_total_sigma_from_covariance");
  Eigen::RowVectorXd gradient = Eigen::RowVectorXd::Zero(parameters.size());
  for (int i = 0; i < burn_count(model); ++i) {
    const Eigen::Index o = 6 + static_cast<Eigen::Index>(i) * per_burn;
    gradient.segment(o, per_burn) =
        dv_norm_gradient(is_impulsive(model), parameters.segment(o, per_burn));
  }
  return sigma_of(gradient, covariance);
}

std::string_view to_string(RefineStatus status) {
  switch (status) {
    case RefineStatus::Converged:
      return "converged";
    case RefineStatus::NoConvergence:
      return "no-convergence";
    case RefineStatus::Failed:
      return "failed";
  }
  return "failed";
}

const OrbitDetermination& burn_window_end(const std::vector<OrbitDetermination>& after,
                                          const RefineOptions& options) {
  if (after.empty() || options.burns_before_post_od == 0) {
    throw std::invalid_argument("burn_window_end: no post OD, or burns_before_post_od is 0");
  }
  std::vector<const OrbitDetermination*> in_time_order;
  in_time_order.reserve(after.size());
  for (const OrbitDetermination& od : after) {
    in_time_order.push_back(&od);
  }
  std::stable_sort(in_time_order.begin(), in_time_order.end(),
                   [](const OrbitDetermination* a, const OrbitDetermination* b) {
                     return a->state.epoch < b->state.epoch;
                   });
  return *in_time_order[std::min(options.burns_before_post_od, in_time_order.size()) - 1];
}

double max_burn_duration_s(const astro::CartesianState& before, double window_s,
                           const RefineOptions& options) {
  const double r_m = before.position_m.norm();
  const double inverse_a =
      2.0 / r_m - before.velocity_mps.squaredNorm() / astro::constants::kEarthMu_m3s2;
  if (inverse_a > 0.0 && options.max_burn_revolutions > 0.0) {
    return std::min(window_s, options.max_burn_revolutions * astro::period_s(1.0 / inverse_a));
  }
  return window_s;
}

RefinementResult refine_maneuver(const std::shared_ptr<const astro::ForceModel>& base_model,
                                 const OrbitDetermination& before,
                                 const std::vector<OrbitDetermination>& after,
                                 const ManeuverHypothesis& initial, const RefineOptions& options) {
  if (!base_model) throw std::invalid_argument("refine_maneuver: no force model");
  if (after.empty()) throw std::invalid_argument("refine_maneuver: no post-maneuver OD");
  const ManeuverModel model = initial.model;
  const int burns = burn_count(model);
  const int per_burn = is_impulsive(model) ? 4 : 5;

  FitContext context;
  context.base_model = options.approximate_partials
                           ? astro::with_approximate_partials(
                                 base_model, astro::make_force_model(astro::ForceModelPreset::J2))
                           : base_model;
  context.settings = options.integrator;
  context.quadrature = options.quadrature;
  context.model = model;
  context.prior = before.state;
  context.prior_sqrt = cholesky_lower(before.covariance, "prior OD");
  context.layout = make_layout(model);
  astro::Epoch last_post = after.front().state.epoch;
  for (std::size_t k = 0; k < after.size(); ++k) {
    const OrbitDetermination& od = after[k];
    if (!(od.state.epoch > before.state.epoch)) {
      throw std::invalid_argument(
          fmt::format("refine_maneuver: post OD {} at {} is not after the prior OD at {}", k,
                      od.state.epoch.to_utc_iso(), before.state.epoch.to_utc_iso()));
    }
    last_post = std::max(last_post, od.state.epoch);
    context.epochs.push_back(od.state.epoch);
    context.observed.push_back(od.state.as_vector());
    const astro::Matrix6d l = cholesky_lower(od.covariance, fmt::format("post OD {}", k));
    context.whitening.push_back(
        l.triangularView<Eigen::Lower>().solve(astro::Matrix6d::Identity()));
  }
  const double window_s =
      burn_window_end(after, options).state.epoch.seconds_since(before.state.epoch);

  const double max_duration_s = max_burn_duration_s(before.state, window_s, options);

  // Starting point, clamped into the feasible set: epochs in [0, window], durations in
  // (0, min(window - start, max_duration)].
  Eigen::VectorXd p0 = burn_parameters(initial, before.state.epoch);
  for (int i = 0; i < burns; ++i) {
    const int o = i * per_burn;
    if (is_impulsive(model)) {
      p0[o] = std::clamp(p0[o], 0.0, window_s);
      continue;
    }
    const double min_duration_s = 1e-3 * window_s;
    if (!options.radial_thrust) {
      p0[o + 2] = 0.0;
    }
    const Eigen::Vector3d dv = p0.segment<3>(o + 2) * p0[o + 1];
    p0[o + 1] = std::clamp(p0[o + 1], min_duration_s, max_duration_s);
    p0[o] = std::clamp(p0[o], 0.0, window_s - p0[o + 1]);
    p0.segment<3>(o + 2) =
        (dv / p0[o + 1]).cwiseMax(-kMaxThrustAccelMps2).cwiseMin(kMaxThrustAccelMps2);
  }

  // Ceres blocks: z, then each burn's blocks (Layout).
  std::vector<std::vector<double>> storage;
  for (const int size : context.layout.block_sizes) {
    storage.emplace_back(static_cast<std::size_t>(size), 0.0);
  }
  for (std::size_t q = 0; q < context.layout.slots.size(); ++q) {
    const ParameterSlot& slot = context.layout.slots[q];
    storage[static_cast<std::size_t>(slot.block)][static_cast<std::size_t>(slot.component)] =
        p0[static_cast<Eigen::Index>(q)] / slot.unit;
  }
  std::vector<double*> blocks;
  for (auto& block : storage) blocks.push_back(block.data());

  ceres::Problem::Options problem_options;
  ceres::Problem problem(problem_options);
  problem.AddResidualBlock(new PriorResidual, nullptr, blocks[0]);
  problem.AddResidualBlock(new PostOdResiduals(context), nullptr, blocks);
  std::vector<ceres::ResidualBlockId> hinges;
  for (int i = 0; i < burns; ++i) {
    const auto time_block = static_cast<std::size_t>(
        context.layout.slots[static_cast<std::size_t>(i * per_burn)].block);
    problem.SetParameterLowerBound(blocks[time_block], 0, 0.0);
    problem.SetParameterUpperBound(blocks[time_block], 0, window_s);
    if (!is_impulsive(model)) {
      double* duration = blocks[time_block + 1];
      problem.SetParameterLowerBound(duration, 0, 0.0);
      problem.SetParameterUpperBound(duration, 0, max_duration_s);
      hinges.push_back(problem.AddResidualBlock(new CutoffHinge(window_s), nullptr,
                                                blocks[time_block], duration));
      if (options.hold_duration) {
        problem.SetParameterBlockConstant(duration);
      }
      double* accel = blocks[time_block + 2];
      for (int c = 0; c < 3; ++c) {
        problem.SetParameterLowerBound(accel, c, -kMaxThrustAccelMps2 / kAccelUnitMps2);
        problem.SetParameterUpperBound(accel, c, kMaxThrustAccelMps2 / kAccelUnitMps2);
      }
      if (!options.radial_thrust) {
        // The acceleration block is (a_r, a_t, a_n): a_r stays at its starting zero.
        problem.SetManifold(blocks[time_block + 2], new ceres::SubsetManifold(3, {0}));
      }
    }
  }

  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  solver_options.gradient_tolerance = options.gradient_tolerance;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);

  RefinementResult result;
  result.chi2_initial = 2.0 * summary.initial_cost;
  result.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  result.termination = summary.message;
  result.status = summary.termination_type == ceres::CONVERGENCE      ? RefineStatus::Converged
                  : summary.termination_type == ceres::NO_CONVERGENCE ? RefineStatus::NoConvergence
                                                                      : RefineStatus::Failed;
  const int k_posts = static_cast<int>(after.size());
  result.residual_count = 6 * (1 + k_posts);
  // Post ODs that follow every burn see only the post-burn orbit: at most six burn parameters
  // are determined unless some post OD lies inside the burn window.
  int interleaved_posts = 0;
  for (const astro::Epoch& e : context.epochs) {
    if (e.seconds_since(before.state.epoch) < window_s) ++interleaved_posts;
  }
  const int free_burn_parameters =
      parameter_count(model) - (is_impulsive(model) ? 0
                                                    : burns * ((options.radial_thrust ? 0 : 1) +
                                                               (options.hold_duration ? 1 : 0)));
  const int determinable = std::min(free_burn_parameters, 6 * (1 + interleaved_posts));
  result.degrees_of_freedom = 6 * k_posts - determinable;
  result.underdetermined = free_burn_parameters > determinable;

  // The solution in physical units, with the two burns in time order (the model is symmetric
  // under exchanging them).
  Eigen::VectorXd p = context.burns_from(blocks.data());
  std::vector<int> order(static_cast<std::size_t>(burns));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return p[a * per_burn] < p[b * per_burn]; });
  const int n_burn_params = parameter_count(model);
  const int n_params = 6 + n_burn_params;
  // permutation[new index] = old index, over the physical parameter vector [x0, burns].
  std::vector<int> permutation(static_cast<std::size_t>(n_params));
  std::iota(permutation.begin(), permutation.begin() + 6, 0);
  for (int i = 0; i < burns; ++i) {
    for (int j = 0; j < per_burn; ++j) {
      permutation[static_cast<std::size_t>(6 + i * per_burn + j)] =
          6 + order[static_cast<std::size_t>(i)] * per_burn + j;
    }
  }
  const astro::CartesianState x0 = context.prior_from(blocks[0]);
  Eigen::VectorXd unsorted(n_params);
  unsorted << x0.as_vector(), p;
  result.parameters.resize(n_params);
  for (int i = 0; i < n_params; ++i) {
    result.parameters[i] = unsorted[permutation[static_cast<std::size_t>(i)]];
  }
  const Eigen::VectorXd p_sorted = result.parameters.tail(n_burn_params);
  result.parameter_names = parameter_names(model);
  result.hypothesis = hypothesis_from_parameters(model, p_sorted, before.state.epoch);
  result.hypothesis.method = "ceres";
  result.hypothesis.notes = initial.notes;

  // Final evaluation: chi-square of the data blocks, the post state and its sensitivities.
  const PredictionWithPartials final_prediction =
      predict_with_partials(context.base_model, options.integrator, options.quadrature, x0, model,
                            p_sorted, context.epochs, true);
  const Eigen::Map<const astro::Vector6d> z(blocks[0]);
  result.chi2 = z.squaredNorm();
  std::size_t last_index = 0;
  for (std::size_t k = 0; k < context.epochs.size(); ++k) {
    result.chi2 +=
        (context.whitening[k] * (final_prediction.states[k].as_vector() - context.observed[k]))
            .squaredNorm();
    if (context.epochs[k] == last_post) last_index = k;
  }
  result.post_state = final_prediction.states[last_index];

  // Covariance of every parameter (ceres::Covariance, dense SVD: it detects rank deficiency
  // instead of returning a meaningless inverse). Ceres's default refuses a Jacobian whose
  // eigenvalue ratio (of J^T J) is below 1e-14, singular values 1e-7 apart. On LEO fits that
  // ratio is reached without a true degeneracy: the prior state's whitened columns give singular
  // values of ~3e4, while a small along-track impulse's epoch seen from two post ODs gives
  // ~2e-3 per second, an epoch sigma of ~500 s (argus simulate's LEO scenario: 2 of 20 reports
  // had no sigma for that reason). So eigenvalue ratios down to kWeakReciprocalCondition
  // (singular values 3e-9 apart) are accepted: the Jacobian comes from variational equations
  // integrated to 1e-12 relative, so such singular values are still resolved, and an exactly flat
  // direction (a zero singular value) is still refused. Not lower: the covariance amplifies the
  // rounding of its inputs by about the inverse singular-value ratio, and reports must agree to
  // ~1e-7 between a run and its replay (a weak fit at 3e-16 differed by 5e-8 in its post-state
  // covariance in durability_test, where well-determined fits differ by 1e-11). A fit below
  // Ceres's default is marked weakly_determined (the ratio is read back from the covariance,
  // whose eigenvalues in Ceres's parameter units are 1 / sigma_i^2), and its poorly fixed epoch
  // is flagged by the epoch-sigma rule below.
  constexpr double kWeakReciprocalCondition = 1e-17;
  const double ceres_default_reciprocal_condition =
      ceres::Covariance::Options{}.min_reciprocal_condition_number;
  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;
  covariance_options.null_space_rank = 0;
  covariance_options.min_reciprocal_condition_number = kWeakReciprocalCondition;
  covariance_options.num_threads = 1;
  ceres::Covariance covariance(covariance_options);
  // The covariance is the data's alone: a cut-off hinge that is active at the solution (a burn
  // pressed against the first post OD) would otherwise count its weight as a measurement of the
  // burn's end. The bound says where the burn cannot be, not where it is. argus simulate, LEO, a
  // 2.3 m/s burn fitted to end at the post OD: ignition, duration and |dv| sigmas 4.0 s, 4.0 s
  // and 5.9 mm/s with the hinge, 5.8 s, 6.5 s and 11.8 mm/s without.
  for (const ceres::ResidualBlockId hinge : hinges) {
    problem.RemoveResidualBlock(hinge);
  }
  // What the bounds do say: ignition in [0, window], duration in [0, the longest arc allowed],
  // each uniform (BoundedParameterPrior). Against the ODs' information it is nothing where they fix
  // the arc (LEO, a 30 min arc: sigma 6 s against a bound's 2.6 h), and where they hardly do it
  // keeps the sigmas to what physics allows: a 20 min arc in GEO seen 8 and 16 h later had a
  // duration sigma of 53000 s, beyond the 8 h the burn had, and its |dv| sigma followed.
  if (!is_impulsive(model)) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(burns); ++i) {
      const auto time_block = static_cast<std::size_t>(
          context.layout.slots[i * static_cast<std::size_t>(per_burn)].block);
      problem.AddResidualBlock(new BoundedParameterPrior(blocks[time_block][0], window_s), nullptr,
                               blocks[time_block]);
      problem.AddResidualBlock(new BoundedParameterPrior(blocks[time_block + 1][0], max_duration_s),
                               nullptr, blocks[time_block + 1]);
    }
  }
  std::vector<std::pair<const double*, const double*>> pairs;
  for (std::size_t a = 0; a < blocks.size(); ++a) {
    for (std::size_t b = a; b < blocks.size(); ++b) pairs.emplace_back(blocks[a], blocks[b]);
  }
  const std::vector<const double*> const_blocks(blocks.begin(), blocks.end());
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> ceres_cov(n_params,
                                                                                   n_params);
  // A poorly determined fit says why in its notes.
  auto flag_ambiguous = [&result](std::string why) {
    result.ambiguous = true;
    result.hypothesis.notes.push_back(std::move(why));
  };
  // An underdetermined fit has a flat family of solutions: skip the SVD that would only report
  // (and log) the rank deficiency.
  const bool may_have_covariance = !result.underdetermined && !options.hold_duration;
  bool have_covariance = may_have_covariance && covariance.Compute(pairs, &problem) &&
                         covariance.GetCovarianceMatrix(const_blocks, ceres_cov.data());
  // Which of Ceres's parameters are fitted (block order, which is the slots' order after z): a held
  // radial thrust is not.
  std::vector<bool> fitted_columns(static_cast<std::size_t>(n_params), true);
  if (!is_impulsive(model) && !options.radial_thrust) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(burns); ++i) {
      fitted_columns[6 + i * static_cast<std::size_t>(per_burn) + 2] = false;  // accel_r
    }
  }
  // A finite burn's ignition and duration trade against its thrust where the ODs see only the
  // arc's net effect: for an arc short against the orbit, dv and its centre to first order, the
  // arc's length only through the second-order loss of a thrust that turns with the orbit
  // (~(n T)^2 / 24 of dv). The bounds' information then fixes the arc, but it is too small beside
  // the thrust's columns for ceres::Covariance's SVD of the unscaled Jacobian (GEO: singular
  // values of 6e-5 against 1e5), which refuses the fit, and the report had no sigma of dv either,
  // though dv trades with the arc only at second order: argus simulate, GEO with 8 h ODs,
  // lowthrust-2 with an OD inside (two 2 h arcs 6 h apart, three post ODs), 6 of 15 reports without
  // sigma, their dv 0.5-3.6 % from the truth. So the covariance is computed again from the same
  // Jacobian with its columns scaled (covariance_with_scaled_columns).
  if (may_have_covariance && !have_covariance && !is_impulsive(model)) {
    if (const auto bounded = covariance_with_scaled_columns(problem, fitted_columns)) {
      ceres_cov = *bounded;
      have_covariance = true;
      result.covariance_from_bounds = true;
      flag_ambiguous(fmt::format(
          "{}: the ODs cannot separate the {} burn parameters (rank-deficient Jacobian from {} "
          "post OD(s)): the covariance takes each burn's ignition and duration as uniform over "
          "their bounds (1-sigma {:.0f} s and {:.0f} s)",
          to_string(model), free_burn_parameters, k_posts, uniform_sigma(window_s),
          uniform_sigma(max_duration_s)));
    }
  }
  double reciprocal_condition = 1.0;
  if (have_covariance) {
    // Over the fitted parameters: a component held constant (radial_thrust false) has a zero row
    // in the ambient covariance, which says nothing about how well the others are determined.
    // (With a SubsetManifold the fitted rows and columns of the ambient covariance are the
    // tangent-space covariance.)
    std::vector<Eigen::Index> fitted;
    for (Eigen::Index c = 0; c < n_params; ++c) {
      if (fitted_columns[static_cast<std::size_t>(c)]) {
        fitted.push_back(c);
      }
    }
    const Eigen::MatrixXd free_cov = ceres_cov(fitted, fitted);
    if (is_impulsive(model)) {
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(
          0.5 * (free_cov + free_cov.transpose()), Eigen::EigenvaluesOnly);
      reciprocal_condition = eigen.eigenvalues().minCoeff() / eigen.eigenvalues().maxCoeff();
    } else {
      // How well the ODs alone determine the fit: the information without the bounds' share
      // (BoundedParameterPrior), which would otherwise make a weak fit look well conditioned
      // and hide the rounding it amplifies (durability_test compares a run with its replay).
      Eigen::MatrixXd information =
          free_cov.ldlt().solve(Eigen::MatrixXd::Identity(free_cov.rows(), free_cov.cols()));
      for (std::size_t k = 0; k < fitted.size(); ++k) {
        const Eigen::Index slot = fitted[k] - 6;
        if (slot < 0) {
          continue;
        }
        const Eigen::Index in_burn = slot % per_burn;
        const auto i = static_cast<Eigen::Index>(k);
        if (in_burn == 0) {
          information(i, i) -= 1.0 / std::pow(uniform_sigma(window_s), 2);
        } else if (in_burn == 1) {
          information(i, i) -= 1.0 / std::pow(uniform_sigma(max_duration_s), 2);
        }
      }
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(
          0.5 * (information + information.transpose()), Eigen::EigenvaluesOnly);
      reciprocal_condition =
          std::max(eigen.eigenvalues().minCoeff(), 0.0) / eigen.eigenvalues().maxCoeff();
    }
    result.weakly_determined = reciprocal_condition < ceres_default_reciprocal_condition;
  }
  if (have_covariance) {
    // Ceres units -> physical: x0 = x0_OD + L0 z, burn parameter = unit * ceres value.
    Eigen::MatrixXd to_physical = Eigen::MatrixXd::Zero(n_params, n_params);
    to_physical.topLeftCorner<6, 6>() = context.prior_sqrt;
    for (std::size_t q = 0; q < context.layout.slots.size(); ++q) {
      const auto i = static_cast<Eigen::Index>(6 + q);
      to_physical(i, i) = context.layout.slots[q].unit;
    }
    const Eigen::MatrixXd physical = to_physical * ceres_cov * to_physical.transpose();
    Eigen::MatrixXd sorted(n_params, n_params);
    for (int i = 0; i < n_params; ++i) {
      for (int j = 0; j < n_params; ++j) {
        sorted(i, j) = physical(permutation[static_cast<std::size_t>(i)],
                                permutation[static_cast<std::size_t>(j)]);
      }
    }
    result.covariance = sorted;
    Eigen::Matrix<double, 6, Eigen::Dynamic> post_jacobian(6, n_params);
    post_jacobian << final_prediction.d_state_d_prior[last_index],
        final_prediction.d_state_d_burns[last_index];
    result.post_covariance = post_jacobian * sorted * post_jacobian.transpose();
    if (result.weakly_determined && !result.covariance_from_bounds) {
      // The ratio itself stays out of the note: computed from the covariance it is only good to
      // tens of percent (the smallest eigenvalue of a near-singular matrix), and a report must
      // not change with the rounding of a replay (durability_test compares them).
      flag_ambiguous(fmt::format(
          "{}: the ODs barely separate the {} burn parameters (near-singular Jacobian from {} "
          "post OD(s), reciprocal condition number below 1e-14): the covariance is that of a "
          "weakly determined fit",
          to_string(model), free_burn_parameters, k_posts));
    }
  } else if (!result.underdetermined) {
    flag_ambiguous(fmt::format(
        "{}: the ODs cannot separate the {} burn parameters (rank-deficient Jacobian from {} "
        "post OD(s)); no covariance",
        to_string(model), free_burn_parameters, k_posts));
  }
  if (result.underdetermined) {
    flag_ambiguous(fmt::format(
        "{}: {} burn parameters but the post ODs fix only the post-burn orbit (6): a "
        "{}-parameter family of burns fits equally well; these are the refinement of the initial "
        "guess ({})",
        to_string(model), free_burn_parameters, free_burn_parameters - determinable,
        initial.method));
  }

  result.sigmas = result.covariance
                      ? burn_sigmas_from_covariance(model, result.parameters, *result.covariance)
                      : std::vector<BurnSigmas>(static_cast<std::size_t>(burns));
  if (result.covariance) {
    result.dv_total_sigma_mps =
        dv_total_sigma_from_covariance(model, result.parameters, *result.covariance);
  }
  for (int i = 0; i < burns; ++i) {
    const Eigen::Index o = 6 + i * per_burn;
    const Eigen::VectorXd burn_p = result.parameters.segment(o, per_burn);
    if (result.covariance) {
      const double sigma_epoch_s = *result.sigmas[static_cast<std::size_t>(i)].start_s;
      if (sigma_epoch_s > options.ambiguous_epoch_sigma_s) {
        flag_ambiguous(fmt::format(
            "burn {} epoch poorly observable: 1-sigma {:.0f} s (the ODs fix the burn's effect, not "
            "when it happened)",
            i + 1, sigma_epoch_s));
      }
    }
    const double epoch_s = burn_p[0];
    const double end_s = epoch_s + (is_impulsive(model) ? 0.0 : burn_p[1]);
    if (epoch_s <= 1e-6 || end_s >= window_s - 1e-6) {
      result.hypothesis.notes.push_back(fmt::format(
          "burn {} at the edge of the window between the ODs: the bound is active", i + 1));
    }
    if (!is_impulsive(model) && max_duration_s < window_s &&
        burn_p[1] >= max_duration_s * (1.0 - 1e-9)) {
      result.hypothesis.notes.push_back(fmt::format(
          "burn {} lasts the longest arc allowed, {} revolution(s) ({:.0f} s): the bound is active",
          i + 1, options.max_burn_revolutions, max_duration_s));
    }
  }
  if (result.status != RefineStatus::Converged) {
    result.hypothesis.notes.push_back(
        fmt::format("refinement {}: {}", to_string(result.status), summary.message));
  }
  return result;
}

}  // namespace argus::maneuver
