// Atmospheric entry (issue 8): time per trajectory of seed 000's analytic method and of the
// numerical reference, measured in the same run, and their ratio (target: analytic >= 100x
// faster at l = k = 3, dh = 5 km, and under 20 us).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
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

// The floor of an analytic step: the transcendental calls one step of analytic_entry still makes
// (l = k = 3, refined constants, a descending step with a2 < 0), with arguments that change
// from step to step as they do in a trajectory: the density at the step's end (exp), the log
// of the density ratio, sin and cos of the course, tan and cos of the latitude, sin and cos of
// theta at the predicted middle and at the end, the predicted and final speed (two exp), the
// atanh part of the integrals (two log1p), theta0^2 of the time series (pow, as the direct
// expansion evaluates it) and four square roots.
struct StepTranscendentals {
  double h = 120e3, theta = -0.02, eps = 0.1, phi = 0.001;
  double operator()() {
    h = h > 20e3 ? h - 5e3 : 120e3;
    theta = theta > -0.5 ? theta * 1.1 : -0.02;
    eps += 1e-4;
    phi += 1e-6;
    const double rho1 = 1.23 * std::exp(-0.165e-3 * h);
    return rho1 + std::log(rho1 * 2.3) + std::cos(eps) + std::sin(eps) + std::tan(phi) +
           std::cos(phi) + std::sin(0.9 * theta) + std::cos(0.9 * theta) + std::sin(theta) +
           std::cos(theta) + std::exp(0.01 * theta) + std::exp(0.02 * theta) +
           std::log1p(-0.1 * theta) + std::log1p(0.1 * theta) + std::pow(theta, 2) +
           std::sqrt(rho1 + 1.0) + std::sqrt(rho1 + 2.0) + std::sqrt(rho1 + 3.0) +
           std::sqrt(rho1 + 4.0);
  }
};

void BM_AnalyticStepTranscendentals(benchmark::State& state) {
  StepTranscendentals step;
  for (auto _ : state) benchmark::DoNotOptimize(step());
}
BENCHMARK(BM_AnalyticStepTranscendentals);

// Analytic steps per trajectory (samples minus the initial state).
std::size_t analytic_steps(const EntryProblem& p, AnalyticSettings s) {
  s.keep_samples = true;
  return analytic_entry(p, s).samples.size() - 1;
}

// Thread CPU time [us]: the machine may be shared (CI, parallel builds), and wall time then
// counts other processes' slices; both methods are measured the same way.
double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

// Median CPU time per call [us] over 15 batches.
template <class F>
double median_us(F&& f, int calls_per_batch) {
  std::vector<double> batches;
  for (int b = 0; b < 15; ++b) {
    const double t0 = thread_cpu_us();
    for (int i = 0; i < calls_per_batch; ++i) benchmark::DoNotOptimize(f());
    const double t1 = thread_cpu_us();
    batches.push_back((t1 - t0) / calls_per_batch);
  }
  std::sort(batches.begin(), batches.end());
  return batches[batches.size() / 2];
}

void print_ratios() {
  std::printf(
      "\nCPU time per trajectory (median of 15 batches) and ratio numeric/analytic (target: "
      ">= 100, analytic < 20 us):\n");
  std::printf("%-28s %12s %12s %9s %7s %13s\n", "case", "analytic us", "numeric us", "ratio",
              "steps", "ns per step");
  for (const auto& named : {std::pair{"Table 1 nominal, l=k=3 dh=5", table1_nominal()},
                            std::pair{"Table 2 K=0.5, l=k=3 dh=5", table2_base()}}) {
    const char* name = named.first;
    const EntryProblem& p = named.second;
    const AnalyticSettings a = analytic(3, 5000.0);
    const NumericSettings n = numeric();
    const double ta = median_us([&] { return analytic_entry(p, a); }, 2000);
    const double tn = median_us([&] { return integrate_entry(p, n); }, 50);
    const std::size_t steps = analytic_steps(p, a);
    std::printf("%-28s %12.2f %12.1f %9.1f %7zu %13.0f\n", name, ta, tn, tn / ta, steps,
                1e3 * ta / static_cast<double>(steps));
  }
  // The floor: a trajectory of 21 steps that did nothing but its transcendental calls.
  StepTranscendentals step;
  const double floor_us = median_us(step, 100000);
  std::printf(
      "Transcendental calls of one analytic step (exp x3, log, log1p x2, pow, sin x3, cos x4, "
      "tan, sqrt x4): %.0f ns; times 21 steps: %.2f us\n",
      1e3 * floor_us, 21.0 * floor_us);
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
