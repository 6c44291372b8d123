// The ForceModel base (numerical partials), the composite of terms, and the named presets.
#include "argus/astro/force_model.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "argus/astro/forces/drag.hpp"
#include "argus/astro/forces/gravity.hpp"
#include "argus/astro/forces/srp.hpp"
#include "argus/astro/forces/third_body.hpp"

namespace argus::astro {

void ForceModel::partials(Epoch t, const Eigen::Vector3d& position_m,
                          const Eigen::Vector3d& velocity_mps, Eigen::Matrix3d& da_dr,
                          Eigen::Matrix3d& da_dv) const {
  // Central differences, truncation error O(h^2), rounding error O(eps / h): the step that
  // balances them is about cbrt(eps) times the length over which the acceleration changes
  // (Press et al., Numerical Recipes 3rd ed., sec. 5.7). That length is taken as |r| for
  // position (gravity; drag changes over a scale height ~ 50 km, still (h/H)^2 < 1e-6) and |v|
  // for velocity.
  const double cbrt_eps = std::cbrt(std::numeric_limits<double>::epsilon());
  const double h_r = cbrt_eps * std::max(position_m.norm(), 1.0);
  const double h_v = cbrt_eps * std::max(velocity_mps.norm(), 1.0);
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d r_plus = position_m;
    Eigen::Vector3d r_minus = position_m;
    r_plus[j] += h_r;
    r_minus[j] -= h_r;
    da_dr.col(j) =
        (acceleration(t, r_plus, velocity_mps) - acceleration(t, r_minus, velocity_mps)) /
        (r_plus[j] - r_minus[j]);
    Eigen::Vector3d v_plus = velocity_mps;
    Eigen::Vector3d v_minus = velocity_mps;
    v_plus[j] += h_v;
    v_minus[j] -= h_v;
    da_dv.col(j) = (acceleration(t, position_m, v_plus) - acceleration(t, position_m, v_minus)) /
                   (v_plus[j] - v_minus[j]);
  }
}

CompositeForceModel::CompositeForceModel(std::vector<std::shared_ptr<const ForceModel>> terms)
    : terms_(std::move(terms)) {
  terms_.erase(std::remove(terms_.begin(), terms_.end(), nullptr), terms_.end());
  for (const auto& term : terms_) {
    if (!name_.empty()) name_ += '+';
    name_ += term->name();
  }
  if (name_.empty()) name_ = "none";
  for (const auto& term : terms_) {
    switching_count_ += term->switching_function_count();
    harmonic_degree_ = std::max(harmonic_degree_, term->harmonic_degree());
    velocity_partials_ = velocity_partials_ || term->partials_depend_on_velocity();
  }
}

void CompositeForceModel::switching_functions(Epoch t, const Eigen::Vector3d& position_m,
                                              const Eigen::Vector3d& velocity_mps,
                                              std::vector<double>& values) const {
  for (const auto& term : terms_) {
    if (term->switching_function_count() > 0) {
      term->switching_functions(t, position_m, velocity_mps, values);
    }
  }
}

Eigen::Vector3d CompositeForceModel::acceleration(Epoch t, const Eigen::Vector3d& position_m,
                                                  const Eigen::Vector3d& velocity_mps) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& term : terms_) sum += term->acceleration(t, position_m, velocity_mps);
  return sum;
}

void CompositeForceModel::partials(Epoch t, const Eigen::Vector3d& position_m,
                                   const Eigen::Vector3d& velocity_mps, Eigen::Matrix3d& da_dr,
                                   Eigen::Matrix3d& da_dv) const {
  da_dr.setZero();
  da_dv.setZero();
  Eigen::Matrix3d term_dr;
  Eigen::Matrix3d term_dv;
  for (const auto& term : terms_) {
    term->partials(t, position_m, velocity_mps, term_dr, term_dv);
    da_dr += term_dr;
    da_dv += term_dv;
  }
}

void CompositeForceModel::acceleration_and_partials(Epoch t, const Eigen::Vector3d& position_m,
                                                    const Eigen::Vector3d& velocity_mps,
                                                    Eigen::Vector3d& acceleration_mps2,
                                                    Eigen::Matrix3d& da_dr,
                                                    Eigen::Matrix3d& da_dv) const {
  acceleration_mps2.setZero();
  da_dr.setZero();
  da_dv.setZero();
  Eigen::Vector3d term_a;
  Eigen::Matrix3d term_dr;
  Eigen::Matrix3d term_dv;
  for (const auto& term : terms_) {
    term->acceleration_and_partials(t, position_m, velocity_mps, term_a, term_dr, term_dv);
    acceleration_mps2 += term_a;
    da_dr += term_dr;
    da_dv += term_dv;
  }
}

void CompositeForceModel::discontinuities(Epoch from, Epoch to, std::vector<Epoch>& out) const {
  for (const auto& term : terms_) term->discontinuities(from, to, out);
}

namespace {

class ApproximatePartialsModel final : public ForceModel {
 public:
  ApproximatePartialsModel(std::shared_ptr<const ForceModel> exact,
                           std::shared_ptr<const ForceModel> approximate)
      : exact_(std::move(exact)),
        approximate_(std::move(approximate)),
        name_(std::string(exact_->name()) + " (partials: " + std::string(approximate_->name()) +
              ")") {}
  std::string_view name() const override { return name_; }
  Eigen::Vector3d acceleration(Epoch t, const Eigen::Vector3d& position_m,
                               const Eigen::Vector3d& velocity_mps) const override {
    return exact_->acceleration(t, position_m, velocity_mps);
  }
  void partials(Epoch t, const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_mps,
                Eigen::Matrix3d& da_dr, Eigen::Matrix3d& da_dv) const override {
    approximate_->partials(t, position_m, velocity_mps, da_dr, da_dv);
  }
  void acceleration_and_partials(Epoch t, const Eigen::Vector3d& position_m,
                                 const Eigen::Vector3d& velocity_mps,
                                 Eigen::Vector3d& acceleration_mps2, Eigen::Matrix3d& da_dr,
                                 Eigen::Matrix3d& da_dv) const override {
    acceleration_mps2 = exact_->acceleration(t, position_m, velocity_mps);
    approximate_->partials(t, position_m, velocity_mps, da_dr, da_dv);
  }
  void discontinuities(Epoch from, Epoch to, std::vector<Epoch>& out) const override {
    exact_->discontinuities(from, to, out);
  }
  int switching_function_count() const override { return exact_->switching_function_count(); }
  int harmonic_degree() const override { return exact_->harmonic_degree(); }
  bool partials_depend_on_velocity() const override {
    return approximate_->partials_depend_on_velocity();
  }
  void switching_functions(Epoch t, const Eigen::Vector3d& position_m,
                           const Eigen::Vector3d& velocity_mps,
                           std::vector<double>& values) const override {
    exact_->switching_functions(t, position_m, velocity_mps, values);
  }

 private:
  std::shared_ptr<const ForceModel> exact_;
  std::shared_ptr<const ForceModel> approximate_;
  std::string name_;
};

}  // namespace

std::shared_ptr<const ForceModel> with_approximate_partials(
    std::shared_ptr<const ForceModel> exact, std::shared_ptr<const ForceModel> approximate) {
  if (!exact || !approximate) {
    throw std::invalid_argument("with_approximate_partials: both models are needed");
  }
  return std::make_shared<const ApproximatePartialsModel>(std::move(exact), std::move(approximate));
}

std::optional<ForceModelPreset> parse_force_model_preset(std::string_view text) {
  std::string lower;
  lower.reserve(text.size());
  for (const char c : text) {
    if (c == '-' || c == '_') continue;  // "two-body", "two_body"
    lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (lower == "twobody") return ForceModelPreset::TwoBody;
  if (lower == "j2") return ForceModelPreset::J2;
  if (lower == "leo") return ForceModelPreset::Leo;
  if (lower == "geo") return ForceModelPreset::Geo;
  return std::nullopt;
}

std::string_view to_string(ForceModelPreset preset) {
  switch (preset) {
    case ForceModelPreset::TwoBody:
      return "twobody";
    case ForceModelPreset::J2:
      return "j2";
    case ForceModelPreset::Leo:
      return "leo";
    case ForceModelPreset::Geo:
      return "geo";
  }
  return "unknown";
}

std::shared_ptr<const ForceModel> make_force_model(ForceModelPreset preset,
                                                   const ObjectParameters& object) {
  std::vector<std::shared_ptr<const ForceModel>> terms{make_point_mass_gravity()};
  switch (preset) {
    case ForceModelPreset::TwoBody:
      break;
    case ForceModelPreset::J2:
      terms.push_back(make_j2_gravity());
      break;
    case ForceModelPreset::Leo:
      // EGM96 12x12, Harris-Priester drag with the diurnal bulge, Sun and Moon. At 400 km the
      // field beyond 12x12 still moves the orbit by ~350 m per day (beyond 8x8: ~650 m, both
      // measured against 20x20), below what a 20 % density error does (~1 km): 12x12 is the
      // balance between fidelity and the cost of the recursion (~0.1 us of ~0.25 us per
      // evaluation with the AVX2 kernel, tools/bench/propagation_bench).
      terms.push_back(make_spherical_harmonic_gravity(kLeoGravityDegree, kLeoGravityDegree));
      terms.push_back(make_drag(make_harris_priester_atmosphere(4), object.drag_m2kg));
      terms.push_back(make_sun_gravity());
      terms.push_back(make_moon_gravity());
      break;
    case ForceModelPreset::Geo:
      // At GEO the field beyond degree 8 is negligible (1e-12 m/s^2) and the Sun, the Moon and
      // radiation pressure dominate the perturbations.
      terms.push_back(make_spherical_harmonic_gravity(kGeoGravityDegree, kGeoGravityDegree));
      terms.push_back(make_sun_gravity());
      terms.push_back(make_moon_gravity());
      terms.push_back(make_srp(object.srp_m2kg, ShadowModel::Conical));
      break;
  }
  return std::make_shared<CompositeForceModel>(std::move(terms));
}

}  // namespace argus::astro
