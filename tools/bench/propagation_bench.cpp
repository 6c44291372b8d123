// Numerical propagation cost: one day of a LEO orbit with each force-model preset, with and
// without the state transition matrix, and the cost of one evaluation of each force term and of
// the partials the STM needs.
//
// The Earth-rotation nodes (12 h apart, ~60 us each) are cached per thread and shared by all
// propagations over the same days; the "cold" variant clears that benefit by moving the epoch
// by 30 days each iteration, so that it pays for them every time.
//
// Issue 3's target: the Leo preset over one day in under 2 ms without the STM. The default
// method (IntegrationMethod::Automatic) integrates this near-circular arc with the fixed-step
// Stormer-Cowell / Adams predictor-corrector: 2 evaluations per step, ~40 s steps for the 12x12
// field, ~4400 evaluations for the day. The *_dop853 variants run DOP853 on the same arc (the
// method before it, and still the one for eccentric orbits and shadowed arcs): ~9300
// evaluations at the default tolerances (rel 1e-12, abs 1e-6), the count set by the orbit and
// the tolerance. Divide by those counts for the cost of one evaluation. The *_simd variants
// force the AVX2/FMA kernel for the harmonics' acceleration too (HarmonicKernel::Fastest uses
// it for the Jacobian only, having measured the portable recursion faster for the acceleration).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "argus/astro/constants.hpp"
#include "argus/astro/force_model.hpp"
#include "argus/astro/forces/drag.hpp"
#include "argus/astro/forces/gravity.hpp"
#include "argus/astro/forces/srp.hpp"
#include "argus/astro/forces/third_body.hpp"
#include "argus/astro/propagator.hpp"

namespace {

using namespace argus::astro;

constexpr Epoch kEpoch = Epoch::from_tai_ns(825'681'600'000'000'000LL);  // ~2026-03

Epoch after(Epoch e, double seconds) {
  return Epoch::from_tai_ns(e.tai_ns() + std::llround(seconds * 1e9));
}

// A 400 km, 51.6 deg, near-circular orbit (ISS-like).
CartesianState leo_state(Epoch epoch) {
  const double r = constants::kEarthRadius_m + 400e3;
  const double v = std::sqrt(constants::kEarthMu_m3s2 / r);
  const double inc = 51.6 * constants::kPi / 180.0;
  return {epoch, Eigen::Vector3d(r, 0.0, 0.0),
          Eigen::Vector3d(0.0, v * std::cos(inc), v * std::sin(inc))};
}

void BM_PropagateLeoOneDay(benchmark::State& state, ForceModelPreset preset, bool with_stm,
                           bool cold, IntegrationMethod method = IntegrationMethod::Automatic) {
  IntegratorSettings settings;
  settings.method = method;
  const Propagator propagator(make_force_model(preset), settings);
  int iteration = 0;
  for (auto _ : state) {
    const Epoch epoch = cold ? after(kEpoch, 30.0 * 86400.0 * ++iteration) : kEpoch;
    const CartesianState start = leo_state(epoch);
    if (with_stm) {
      benchmark::DoNotOptimize(propagator.propagate_with_stm(start, after(epoch, 86400.0)));
    } else {
      benchmark::DoNotOptimize(propagator.propagate_to(start, after(epoch, 86400.0)));
    }
  }
  state.SetLabel(std::string(to_string(preset)) + (with_stm ? " +STM" : "") +
                 (cold ? " cold rotation cache" : "") +
                 (method == IntegrationMethod::Dop853 ? " DOP853" : ""));
}

BENCHMARK_CAPTURE(BM_PropagateLeoOneDay, twobody, ForceModelPreset::TwoBody, false, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PropagateLeoOneDay, j2, ForceModelPreset::J2, false, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PropagateLeoOneDay, leo, ForceModelPreset::Leo, false, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PropagateLeoOneDay, leo_cold, ForceModelPreset::Leo, false, true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PropagateLeoOneDay, leo_stm, ForceModelPreset::Leo, true, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PropagateLeoOneDay, j2_stm, ForceModelPreset::J2, true, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PropagateLeoOneDay, leo_dop853, ForceModelPreset::Leo, false, false,
                  IntegrationMethod::Dop853)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PropagateLeoOneDay, leo_stm_dop853, ForceModelPreset::Leo, true, false,
                  IntegrationMethod::Dop853)
    ->Unit(benchmark::kMillisecond);

// The Leo preset's terms with the AVX2/FMA spherical-harmonic kernel forced, for comparison.
void BM_PropagateLeoSimdOneDay(benchmark::State& state, bool with_stm) {
  const Propagator propagator(
      std::make_shared<const CompositeForceModel>(std::vector<std::shared_ptr<const ForceModel>>{
          make_point_mass_gravity(),
          make_spherical_harmonic_gravity(kLeoGravityDegree, kLeoGravityDegree,
                                          GravityField::egm96(), HarmonicKernel::Simd),
          make_drag(make_harris_priester_atmosphere(4), ObjectParameters{}.drag_m2kg),
          make_sun_gravity(), make_moon_gravity()}));
  const CartesianState start = leo_state(kEpoch);
  for (auto _ : state) {
    if (with_stm) {
      benchmark::DoNotOptimize(propagator.propagate_with_stm(start, after(kEpoch, 86400.0)));
    } else {
      benchmark::DoNotOptimize(propagator.propagate_to(start, after(kEpoch, 86400.0)));
    }
  }
  state.SetLabel(std::string("leo, SIMD harmonics kernel") + (with_stm ? " +STM" : ""));
}
BENCHMARK_CAPTURE(BM_PropagateLeoSimdOneDay, leo_simd, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PropagateLeoSimdOneDay, leo_simd_stm, true)->Unit(benchmark::kMillisecond);

void BM_ForceTerm(benchmark::State& state, std::shared_ptr<const ForceModel> term) {
  const CartesianState s = leo_state(kEpoch);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        term->acceleration(after(kEpoch, 0.37 * (++k % 1000)), s.position_m, s.velocity_mps));
  }
  state.SetLabel(std::string(term->name()));
}

// The partials d(acceleration)/d(position, velocity) each term feeds the variational equations.
void BM_ForceTermPartials(benchmark::State& state, std::shared_ptr<const ForceModel> term) {
  const CartesianState s = leo_state(kEpoch);
  Eigen::Matrix3d da_dr;
  Eigen::Matrix3d da_dv;
  int k = 0;
  for (auto _ : state) {
    term->partials(after(kEpoch, 0.37 * (++k % 1000)), s.position_m, s.velocity_mps, da_dr, da_dv);
    benchmark::DoNotOptimize(da_dr);
    benchmark::DoNotOptimize(da_dv);
  }
  state.SetLabel(std::string(term->name()));
}

// The acceleration and partials together, as the variational equations ask for them.
void BM_ForceTermAccelerationAndPartials(benchmark::State& state,
                                         std::shared_ptr<const ForceModel> term) {
  const CartesianState s = leo_state(kEpoch);
  Eigen::Vector3d a;
  Eigen::Matrix3d da_dr;
  Eigen::Matrix3d da_dv;
  int k = 0;
  for (auto _ : state) {
    term->acceleration_and_partials(after(kEpoch, 0.37 * (++k % 1000)), s.position_m,
                                    s.velocity_mps, a, da_dr, da_dv);
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(da_dr);
  }
  state.SetLabel(std::string(term->name()));
}

BENCHMARK_CAPTURE(BM_ForceTermAccelerationAndPartials, egm96_12x12,
                  make_spherical_harmonic_gravity(12, 12));
BENCHMARK_CAPTURE(BM_ForceTermAccelerationAndPartials, leo_preset,
                  make_force_model(ForceModelPreset::Leo));
BENCHMARK_CAPTURE(BM_ForceTermAccelerationAndPartials, egm96_12x12_portable,
                  make_spherical_harmonic_gravity(12, 12, GravityField::egm96(),
                                                  HarmonicKernel::Portable));
BENCHMARK_CAPTURE(BM_ForceTermPartials, egm96_12x12, make_spherical_harmonic_gravity(12, 12));
BENCHMARK_CAPTURE(BM_ForceTermPartials, egm96_20x20, make_spherical_harmonic_gravity(20, 20));
BENCHMARK_CAPTURE(BM_ForceTermPartials, drag_harris_priester,
                  make_drag(make_harris_priester_atmosphere(4), 0.01));

BENCHMARK_CAPTURE(BM_ForceTerm, point_mass, make_point_mass_gravity());
BENCHMARK_CAPTURE(BM_ForceTerm, j2, make_j2_gravity());
BENCHMARK_CAPTURE(BM_ForceTerm, egm96_8x8, make_spherical_harmonic_gravity(8, 8));
BENCHMARK_CAPTURE(BM_ForceTerm, egm96_12x12, make_spherical_harmonic_gravity(12, 12));
BENCHMARK_CAPTURE(BM_ForceTerm, egm96_12x12_simd,
                  make_spherical_harmonic_gravity(12, 12, GravityField::egm96(),
                                                  HarmonicKernel::Simd));
BENCHMARK_CAPTURE(BM_ForceTerm, egm96_20x20, make_spherical_harmonic_gravity(20, 20));
BENCHMARK_CAPTURE(BM_ForceTerm, drag_exponential, make_drag(make_exponential_atmosphere(), 0.01));
BENCHMARK_CAPTURE(BM_ForceTerm, drag_harris_priester,
                  make_drag(make_harris_priester_atmosphere(4), 0.01));
BENCHMARK_CAPTURE(BM_ForceTerm, sun, make_sun_gravity());
BENCHMARK_CAPTURE(BM_ForceTerm, moon, make_moon_gravity());
BENCHMARK_CAPTURE(BM_ForceTerm, srp, make_srp(0.01, ShadowModel::Conical));

}  // namespace

BENCHMARK_MAIN();
