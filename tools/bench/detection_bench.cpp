// Jump detection: the detection curve (rate against burn size) on a simulated LEO catalog, and
// the throughput of the two tests: OD pairs per second with the full LEO model (EGM96 12x12,
// drag, Sun, Moon) and the STM over a 12 h gap, and TLE pairs per second in SGP4 space. Also
// what argusd computes per OD in tools/bench/e2e_bench.sh (6 h gaps, the pipeline's integrator
// settings), whole and split into its two propagations.
//
// The curve: objects on 7000 km orbits, ODs every 6 h with 10 m / 2 mm/s noise drawn from the
// reported covariance, one along-track burn each between two ODs, through the pipeline with
// confirmation; a burn counts as detected when a report brackets it. Run:
//   build/release/tools/bench/detection_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cmath>
#include <random>
#include <vector>

#include "argus/astro/elements.hpp"
#include "argus/astro/force_model.hpp"
#include "argus/astro/frames.hpp"
#include "argus/astro/propagator.hpp"
#include "argus/maneuver/jump_test.hpp"
#include "argus/maneuver/tle_jump.hpp"
#include "argus/pipeline/catalog_pipeline.hpp"
#include "argus/pipeline/config.hpp"

namespace {

using namespace argus;

constexpr double kPi = 3.14159265358979323846;

astro::CartesianState leo_orbit(astro::Epoch epoch, double raan_deg, double u_deg) {
  astro::KeplerianElements e;
  e.semi_major_axis_m = 7000e3;
  e.inclination_rad = 51.6 * kPi / 180.0;
  e.raan_rad = raan_deg * kPi / 180.0;
  e.true_anomaly_rad = u_deg * kPi / 180.0;
  return astro::CartesianState::from_vector(epoch, astro::cartesian_from_keplerian(e));
}

void print_detection_curve() {
  const astro::Epoch start = astro::Epoch::from_utc_iso("2026-03-01T00:00:00Z");
  const astro::Propagator truth(astro::make_force_model(astro::ForceModelPreset::Leo));
  constexpr double kInterval_s = 6 * 3600.0;
  constexpr int kOds = 6;  // 30 h per object
  constexpr int kObjectsPerSize = 6;
  std::mt19937_64 rng(2026);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform;
  astro::Matrix6d covariance = astro::Matrix6d::Zero();
  covariance.diagonal() << 100.0, 100.0, 100.0, 4e-6, 4e-6, 4e-6;
  fmt::print(
      "detection curve (LEO, full model, ODs every 6 h, 10 m / 2 mm/s, p_fa 1e-4, "
      "confirmed by the next OD):\n  dv [m/s]  detected\n");
  for (const double dv : {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0}) {
    pipeline::CatalogPipeline pipeline(pipeline::PipelineConfig{});
    int detected = 0;
    for (int k = 0; k < kObjectsPerSize; ++k) {
      const std::string id = fmt::format("{}", 1000 + k);
      auto state = leo_orbit(start, 37.0 * k, 11.0 * k);
      const astro::Epoch burn = start.plus_seconds(kInterval_s * (1.0 + uniform(rng)));
      bool burned = false;
      int reports = 0;
      for (int i = 0; i < kOds; ++i) {
        const astro::Epoch epoch = start.plus_seconds(kInterval_s * i);
        if (!burned && burn <= epoch) {
          auto at_burn = truth.propagate_to(state, burn);
          const Eigen::Matrix3d to_rtn = astro::rtn_frame(at_burn.position_m, at_burn.velocity_mps);
          at_burn.velocity_mps += to_rtn.transpose() * Eigen::Vector3d(0.0, dv, 0.0);
          state = at_burn;
          burned = true;
        }
        state = truth.propagate_to(state, epoch);
        io::StateRecord od;
        od.object_id = id;
        od.state = state;
        od.covariance = covariance;
        for (int j = 0; j < 3; ++j) {
          od.state.position_m(j) += 10.0 * normal(rng);
          od.state.velocity_mps(j) += 2e-3 * normal(rng);
        }
        for (const auto& report : pipeline.ingest(od, "bench").reports) {
          reports += report.detected_before <= burn && burn <= report.detected_after ? 1 : 0;
        }
      }
      for (const auto& step : pipeline.finish()) {
        for (const auto& report : step.reports) {
          reports += report.object_id == id && report.detected_before <= burn &&
                             burn <= report.detected_after
                         ? 1
                         : 0;
        }
      }
      detected += reports > 0 ? 1 : 0;
    }
    fmt::print("  {:8.3f}  {}/{}\n", dv, detected, kObjectsPerSize);
  }
}

// One OD pair, 12 h apart, full LEO model with the STM: predict + test.
void BM_OdPairFullLeo12h(benchmark::State& bench) {
  maneuver::StatisticalTestSettings settings;  // force model: the regime's (LEO -> Leo preset)
  const maneuver::JumpDetector detector(settings);
  const auto start = leo_orbit(astro::Epoch::from_utc_iso("2026-03-01T00:00:00Z"), 30.0, 0.0);
  astro::Matrix6d covariance = astro::Matrix6d::Zero();
  covariance.diagonal() << 100.0, 100.0, 100.0, 1e-6, 1e-6, 1e-6;
  const maneuver::OdSample first{start, covariance, {}, {}};
  const auto later =
      detector.propagator_for(first).propagate_to(start, start.epoch.plus_seconds(12 * 3600.0));
  const maneuver::OdSample second{later, covariance, {}, {}};
  for (auto _ : bench) {
    benchmark::DoNotOptimize(detector.test(first, second));
  }
  bench.counters["od_pairs_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OdPairFullLeo12h)->Unit(benchmark::kMillisecond);

// What argusd computes per OD of e2e_bench.sh's catalog: one OD pair 6 h apart with the
// pipeline's integrator settings (pipeline_integrator_defaults), whole (predict + test) and in
// its two propagations: the state with the full LEO model, the STM with point mass + J2
// (StatisticalTestSettings::approximate_stm, maneuver::approximate_stm_integrator).
enum class PredictionPart { Whole, State, Stm };
void BM_OdPairPipelineLeo6h(benchmark::State& bench, PredictionPart part) {
  const maneuver::StatisticalTestSettings settings;
  const astro::IntegratorSettings integrator = pipeline::pipeline_integrator_defaults();
  const maneuver::JumpDetector detector(settings, integrator);
  const astro::Propagator stm_propagator(astro::make_force_model(astro::ForceModelPreset::J2),
                                         maneuver::approximate_stm_integrator(integrator));
  const auto start = leo_orbit(astro::Epoch::from_utc_iso("2026-03-01T00:00:00Z"), 30.0, 0.0);
  astro::Matrix6d covariance = astro::Matrix6d::Zero();
  covariance.diagonal() << 100.0, 100.0, 100.0, 1e-6, 1e-6, 1e-6;
  const maneuver::OdSample first{start, covariance, {}, {}};
  const astro::Epoch to = start.epoch.plus_seconds(6 * 3600.0);
  const astro::Propagator& propagator = detector.propagator_for(first);
  const maneuver::OdSample second{propagator.propagate_to(start, to), covariance, {}, {}};
  for (auto _ : bench) {
    switch (part) {
      case PredictionPart::Whole:
        benchmark::DoNotOptimize(detector.test(first, second));
        break;
      case PredictionPart::State:
        benchmark::DoNotOptimize(propagator.propagate_to(start, to));
        break;
      case PredictionPart::Stm:
        benchmark::DoNotOptimize(stm_propagator.propagate_with_stm(start, to));
        break;
    }
  }
  bench.counters["od_pairs_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_OdPairPipelineLeo6h, whole, PredictionPart::Whole)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OdPairPipelineLeo6h, state, PredictionPart::State)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OdPairPipelineLeo6h, stm, PredictionPart::Stm)->Unit(benchmark::kMicrosecond);

// One TLE pair a day apart: both SGP4 initialisations, two propagations, the three statistics.
void BM_TlePair(benchmark::State& bench) {
  astro::Sgp4Elements e;
  e.epoch_days_since_1950 = 27450.25;
  e.bstar_per_earth_radii = 2e-5;
  e.eccentricity = 0.0006;
  e.inclination_rad = 51.6 * kPi / 180.0;
  e.raan_rad = 1.2;
  e.arg_perigee_rad = 0.7;
  e.mean_anomaly_rad = 2.1;
  e.mean_motion_radpmin = 15.5 * 2 * kPi / 1440.0;
  auto next = e;
  next.epoch_days_since_1950 += 1.0;
  next.mean_anomaly_rad += 0.3;
  const maneuver::TleJumpDetector detector;
  for (auto _ : bench) {
    const maneuver::TleSample a{astro::Sgp4(e), 1e-4};
    const maneuver::TleSample b{astro::Sgp4(next), 1e-4};
    benchmark::DoNotOptimize(detector.test(a, b));
  }
  bench.counters["tle_pairs_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TlePair);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  print_detection_curve();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
