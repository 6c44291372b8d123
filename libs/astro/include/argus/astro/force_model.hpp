#pragma once
// Force models: small terms composed into the acceleration the propagator integrates.
#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "argus/astro/state.hpp"

namespace argus::astro {

// One term of the acceleration on the object, in GCRF. Terms are stateless and thread-safe.
class ForceModel {
 public:
  virtual ~ForceModel() = default;
  virtual std::string_view name() const = 0;
  // [m/s^2] at epoch `t`, GCRF position [m] and velocity [m/s].
  virtual Eigen::Vector3d acceleration(Epoch t, const Eigen::Vector3d& position_m,
                                       const Eigen::Vector3d& velocity_mps) const = 0;
  // d(acceleration)/d(position) and d(acceleration)/d(velocity), for the variational equations.
  // The default differentiates acceleration() numerically; gravity terms override it analytically.
  virtual void partials(Epoch t, const Eigen::Vector3d& position_m,
                        const Eigen::Vector3d& velocity_mps, Eigen::Matrix3d& da_dr,
                        Eigen::Matrix3d& da_dv) const;
  // acceleration() and partials() at once, which the variational equations need at every
  // evaluation: terms whose two share most of their work (a recursion, a density) override it.
  // Default: the two calls.
  virtual void acceleration_and_partials(Epoch t, const Eigen::Vector3d& position_m,
                                         const Eigen::Vector3d& velocity_mps,
                                         Eigen::Vector3d& acceleration_mps2, Eigen::Matrix3d& da_dr,
                                         Eigen::Matrix3d& da_dv) const {
    acceleration_mps2 = acceleration(t, position_m, velocity_mps);
    partials(t, position_m, velocity_mps, da_dr, da_dv);
  }
  // Epochs strictly between `from` and `to` (either order) where the acceleration jumps, such as
  // a thrust switching on or off. The propagator ends a step exactly at each, so that no
  // Runge-Kutta step straddles a discontinuity (which would cost accuracy and many rejected
  // steps). Default: none.
  virtual void discontinuities(Epoch from, Epoch to, std::vector<Epoch>& out) const {
    (void)from;
    (void)to;
    (void)out;
  }
  // Where the acceleration stops being smooth along the trajectory itself (entering or leaving
  // the Earth's shadow): switching_function_count() smooth functions of the state whose zeros
  // mark those places, appended to `values`. The propagator ends a step at each zero it finds,
  // re-integrating the step that crossed it, so that DOP853's error control never has to step
  // over a kink it cannot see. Default: none.
  virtual int switching_function_count() const { return 0; }
  virtual void switching_functions(Epoch t, const Eigen::Vector3d& position_m,
                                   const Eigen::Vector3d& velocity_mps,
                                   std::vector<double>& values) const {
    (void)t;
    (void)position_m;
    (void)velocity_mps;
    (void)values;
  }
  // The highest degree of the Earth's gravity field in the term (2 for J2; 0 for a term
  // without one). Along an orbit a degree-n field varies at up to about n times the orbital
  // frequency, which is what the fixed step of the multistep integrator must resolve.
  virtual int harmonic_degree() const { return 0; }
  // Whether partials() may give a nonzero d(acceleration)/d(velocity). false lets the
  // variational equations skip that product (gravity terms); default true.
  virtual bool partials_depend_on_velocity() const { return true; }
};

// The sum of several terms.
class CompositeForceModel final : public ForceModel {
 public:
  explicit CompositeForceModel(std::vector<std::shared_ptr<const ForceModel>> terms);
  std::string_view name() const override { return name_; }
  Eigen::Vector3d acceleration(Epoch t, const Eigen::Vector3d& position_m,
                               const Eigen::Vector3d& velocity_mps) const override;
  void partials(Epoch t, const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_mps,
                Eigen::Matrix3d& da_dr, Eigen::Matrix3d& da_dv) const override;
  void acceleration_and_partials(Epoch t, const Eigen::Vector3d& position_m,
                                 const Eigen::Vector3d& velocity_mps,
                                 Eigen::Vector3d& acceleration_mps2, Eigen::Matrix3d& da_dr,
                                 Eigen::Matrix3d& da_dv) const override;
  void discontinuities(Epoch from, Epoch to, std::vector<Epoch>& out) const override;
  int switching_function_count() const override { return switching_count_; }
  void switching_functions(Epoch t, const Eigen::Vector3d& position_m,
                           const Eigen::Vector3d& velocity_mps,
                           std::vector<double>& values) const override;
  int harmonic_degree() const override { return harmonic_degree_; }
  bool partials_depend_on_velocity() const override { return velocity_partials_; }
  const std::vector<std::shared_ptr<const ForceModel>>& terms() const { return terms_; }

 private:
  std::vector<std::shared_ptr<const ForceModel>> terms_;
  std::string name_;
  int switching_count_ = 0;
  int harmonic_degree_ = 0;
  bool velocity_partials_ = false;
};

// A model whose acceleration is `exact`'s and whose partials (the variational equations' matrix)
// are `approximate`'s. For estimators that iterate: a least-squares fit converges to the minimum
// of its exact residuals whatever Jacobian leads it there, and the Jacobian of a full LEO model
// is dominated by point-mass + J2 (the rest is below 1e-3 of it) while costing most of the
// time of the variational equations (the 12x12 field's partials, numerically differentiated
// drag, Sun and Moon). Discontinuities and switching functions are `exact`'s.
std::shared_ptr<const ForceModel> with_approximate_partials(
    std::shared_ptr<const ForceModel> exact, std::shared_ptr<const ForceModel> approximate);

// Point-mass Earth gravity, mu = constants::kEarthMu_m3s2.
std::shared_ptr<const ForceModel> make_point_mass_gravity();
// The J2 zonal term alone (add it to point-mass gravity).
std::shared_ptr<const ForceModel> make_j2_gravity();

// The named presets of the CLI (`--force-model twobody|j2|leo|geo`) and of the daemon config.
enum class ForceModelPreset { TwoBody, J2, Leo, Geo };
std::optional<ForceModelPreset> parse_force_model_preset(std::string_view text);
std::string_view to_string(ForceModelPreset preset);

// Per-object physical parameters that some terms need.
struct ObjectParameters {
  double drag_m2kg = 0.01;  // Cd * A / m
  double srp_m2kg = 0.01;   // Cr * A / m
};

// Degree and order of the EGM96 field in the Leo and Geo presets.
inline constexpr int kLeoGravityDegree = 12;
inline constexpr int kGeoGravityDegree = 8;

// The composite force model of a preset:
//   TwoBody  point-mass Earth;
//   J2       + the J2 zonal term (axis = GCRF z);
//   Leo      point mass + EGM96 kLeoGravityDegree^2 in ITRF + Harris-Priester drag
//            (object.drag_m2kg) + Sun + Moon;
//   Geo      point mass + EGM96 kGeoGravityDegree^2 + Sun + Moon + cannonball SRP with conical
//            shadow (object.srp_m2kg).
// The individual terms live in argus/astro/forces/*.hpp, for custom compositions.
std::shared_ptr<const ForceModel> make_force_model(ForceModelPreset preset,
                                                   const ObjectParameters& object = {});

}  // namespace argus::astro
