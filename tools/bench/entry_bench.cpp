// Atmospheric entry (issue 8): time per trajectory of seed 000's analytic method and of the
// numerical reference, measured in the same run, and their ratio (target: analytic >= 100x
// faster at l = k = 3, dh = 5 km, and under 20 us).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numbers>
#include <vector>

#include "argus/entry/analytic.hpp"
#include "argus/entry/numeric.hpp"
#include "argus/entry/scenarios.hpp"

namespace {

using namespace argus::entry;

EntryProblem table1_nominal() {
  EntryProblem p;
  p.atmosphere = seed_nominal_atmosphere();
  p.vehicle.ballistic_coefficient_kgm2 = 250.0;
  p.initial = deorbit_entry_interface(DeorbitScenario{}, p.planet).value().state;
  p.end_altitude_m = 15e3;
  p.exit_altitude_m = 121e3;
  return p;
}

EntryProblem table2_base() {
  EntryProblem p;
  p.atmosphere = seed_atmosphere_with_beta(0.16);
  p.vehicle.ballistic_coefficient_kgm2 = 300.0;
  p.vehicle.initial = {30.0 * std::numbers::pi / 180.0, 0.5};
  p.initial = {0.0, 13000.0, -9.8 * std::numbers::pi / 180.0, 0.0, 106e3, 0.0, 0.0};
  p.end_altitude_m = 0.0;
  p.exit_altitude_m = 106e3;
  return p;
}

AnalyticSettings analytic(int terms, double step_m) {
  AnalyticSettings s;
  s.range_terms = s.time_terms = terms;
  s.step_m = step_m;
  s.keep_samples = false;
  return s;
}

NumericSettings numeric() {
  NumericSettings s;
  s.keep_samples = false;
  return s;
}

void BM_AnalyticBallistic_l3_dh5(benchmark::State& state) {
  const EntryProblem p = table1_nominal();
  const AnalyticSettings s = analytic(3, 5000.0);
  for (auto _ : state) benchmark::DoNotOptimize(analytic_entry(p, s));
}
BENCHMARK(BM_AnalyticBallistic_l3_dh5);

void BM_AnalyticBallistic_l5_dh1(benchmark::State& state) {
  const EntryProblem p = table1_nominal();
  const AnalyticSettings s = analytic(5, 1000.0);
  for (auto _ : state) benchmark::DoNotOptimize(analytic_entry(p, s));
}
BENCHMARK(BM_AnalyticBallistic_l5_dh1);

void BM_NumericBallistic(benchmark::State& state) {
  const EntryProblem p = table1_nominal();
  const NumericSettings s = numeric();
  for (auto _ : state) benchmark::DoNotOptimize(integrate_entry(p, s));
}
BENCHMARK(BM_NumericBallistic);

void BM_AnalyticSkip_l3_dh5(benchmark::State& state) {
  const EntryProblem p = table2_base();
  const AnalyticSettings s = analytic(3, 5000.0);
  for (auto _ : state) benchmark::DoNotOptimize(analytic_entry(p, s));
}
BENCHMARK(BM_AnalyticSkip_l3_dh5);

void BM_NumericSkip(benchmark::State& state) {
  const EntryProblem p = table2_base();
  const NumericSettings s = numeric();
  for (auto _ : state) benchmark::DoNotOptimize(integrate_entry(p, s));
}
BENCHMARK(BM_NumericSkip);

// Median time per call [us] over 15 batches.
template <class F>
double median_us(F&& f, int calls_per_batch) {
  std::vector<double> batches;
  for (int b = 0; b < 15; ++b) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls_per_batch; ++i) benchmark::DoNotOptimize(f());
    const auto t1 = std::chrono::steady_clock::now();
    batches.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / calls_per_batch);
  }
  std::sort(batches.begin(), batches.end());
  return batches[batches.size() / 2];
}

void print_ratios() {
  std::printf("\nTime per trajectory (median of 15 batches) and ratio numeric/analytic:\n");
  std::printf("%-28s %12s %12s %9s\n", "case", "analytic us", "numeric us", "ratio");
  for (const auto& [name, p] : {std::pair{"Table 1 nominal, l=k=3 dh=5", table1_nominal()},
                                std::pair{"Table 2 K=0.5, l=k=3 dh=5", table2_base()}}) {
    const AnalyticSettings a = analytic(3, 5000.0);
    const NumericSettings n = numeric();
    const double ta = median_us([&] { return analytic_entry(p, a); }, 2000);
    const double tn = median_us([&] { return integrate_entry(p, n); }, 50);
    std::printf("%-28s %12.2f %12.1f %9.0f\n", name, ta, tn, tn / ta);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_ratios();
  return 0;
}
