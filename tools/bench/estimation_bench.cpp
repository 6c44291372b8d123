// Maneuver estimation time per maneuver, single thread (issue 5 targets: impulsive-1 refinement
// p95 < 20 ms, lowthrust-1 < 200 ms, full model selection < 500 ms), with seed 001's analytic
// first guesses beside it, and the pipeline's whole estimation path (BM_PipelineEstimation).
//
// Scenario: a ~500 km near-circular LEO orbit (i = 51.6 deg); the prior OD, the burn(s), and two
// post ODs at 1.7 and 2.2 orbits (10 m / 1 cm/s OD noise, a different fixed-seed draw per
// sample). Each benchmark runs under the J2 force model and under the Leo preset (EGM96 12x12,
// Harris-Priester drag, Sun, Moon), named in the benchmark. Every sample is timed on its own
// (manual time = wall), and p50/p95 of wall and thread CPU time are reported as counters [ms].
// The refinement runs with its default Jacobians (point mass + J2) and, under the Leo preset,
// also with the full model's, to show what RefineOptions::approximate_partials saves.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <random>
#include <string>

#include "argus/astro/constants.hpp"
#include "argus/maneuver/first_guess.hpp"
#include "argus/maneuver/model_choice.hpp"
#include "argus/maneuver/refine.hpp"
#include "argus/pipeline/config.hpp"

namespace {

using argus::astro::CartesianState;
using argus::astro::Epoch;
using argus::maneuver::BurnHypothesis;
using argus::maneuver::ManeuverHypothesis;
using argus::maneuver::ManeuverModel;
using argus::maneuver::OrbitDetermination;

const Epoch kT0 = Epoch::from_utc_iso("2026-03-01T00:00:00Z");

struct Case {
  OrbitDetermination before;
  std::vector<OrbitDetermination> after;
  ManeuverHypothesis truth;
};

argus::astro::Matrix6d covariance() {
  argus::astro::Vector6d d;
  d << 100.0, 100.0, 100.0, 1e-4, 1e-4, 1e-4;  // 10 m, 1 cm/s
  return d.asDiagonal();
}

ManeuverHypothesis truth_for(ManeuverModel model) {
  ManeuverHypothesis h;
  h.model = model;
  if (model == ManeuverModel::Impulsive1) {
    h.burns.push_back({kT0.plus_seconds(2100.0), 0.0, {0.3, 1.2, -0.4}});
  } else {
    h.burns.push_back(
        {kT0.plus_seconds(1200.0), 1800.0, Eigen::Vector3d{0.5e-4, 4.6e-4, 1.8e-4} * 1800.0});
  }
  return h;
}

std::vector<Case> make_cases(const std::shared_ptr<const argus::astro::ForceModel>& model,
                             ManeuverModel truth_model, int count) {
  const double r = 6878e3;
  const double v = std::sqrt(argus::astro::constants::kEarthMu_m3s2 / r) * 1.0005;
  const double inc = 51.6 * argus::astro::constants::kPi / 180.0;
  const CartesianState prior{kT0, {r, 0.0, 0.0}, {0.0, v * std::cos(inc), v * std::sin(inc)}};
  const ManeuverHypothesis truth = truth_for(truth_model);
  const argus::astro::Matrix6d c = covariance();
  const Eigen::Matrix<double, 6, 6> l = Eigen::LLT<argus::astro::Matrix6d>(c).matrixL();
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto noisy = [&](const CartesianState& x) {
    argus::astro::Vector6d u;
    for (int i = 0; i < 6; ++i) u[i] = normal(rng);
    return OrbitDetermination{CartesianState::from_vector(x.epoch, x.as_vector() + l * u), c};
  };
  std::vector<CartesianState> exact;
  for (const double offset_s : {9700.0, 12500.0}) {
    exact.push_back(argus::maneuver::propagate_through_maneuver(model, {}, prior, truth,
                                                                kT0.plus_seconds(offset_s)));
  }
  std::vector<Case> cases;
  for (int i = 0; i < count; ++i) {
    Case k;
    k.truth = truth;
    k.before = noisy(prior);
    for (const auto& x : exact) k.after.push_back(noisy(x));
    cases.push_back(k);
  }
  return cases;
}

// Starting points a first-guess stage would give: the truth shifted by 150 s and 8 % off.
ManeuverHypothesis perturbed(const ManeuverHypothesis& truth) {
  ManeuverHypothesis h = truth;
  for (auto& b : h.burns) {
    b.start = b.start.plus_seconds(150.0);
    b.dv_rtn_mps *= 1.08;
  }
  h.method = "perturbed truth";
  return h;
}

std::vector<ManeuverHypothesis> all_candidates(const ManeuverHypothesis& truth) {
  const BurnHypothesis& b = truth.burns.front();
  const double centre_s = b.start.seconds_since(kT0) + 0.5 * b.duration_s;
  ManeuverHypothesis i1{
      ManeuverModel::Impulsive1, {{kT0.plus_seconds(centre_s), 0.0, b.dv_rtn_mps}}, "guess", {}};
  ManeuverHypothesis i2{ManeuverModel::Impulsive2,
                        {{kT0.plus_seconds(centre_s - 600.0), 0.0, 0.5 * b.dv_rtn_mps},
                         {kT0.plus_seconds(centre_s + 600.0), 0.0, 0.5 * b.dv_rtn_mps}},
                        "guess",
                        {}};
  ManeuverHypothesis l1{ManeuverModel::LowThrust1,
                        {{kT0.plus_seconds(centre_s - 700.0), 1400.0, b.dv_rtn_mps}},
                        "guess",
                        {}};
  ManeuverHypothesis l2{ManeuverModel::LowThrust2,
                        {{kT0.plus_seconds(centre_s - 900.0), 600.0, 0.5 * b.dv_rtn_mps},
                         {kT0.plus_seconds(centre_s + 300.0), 600.0, 0.5 * b.dv_rtn_mps}},
                        "guess",
                        {}};
  return {i1, i2, l1, l2};
}

void report_percentiles(benchmark::State& state, const std::string& prefix,
                        std::vector<double> samples_ms) {
  if (samples_ms.empty()) return;
  std::sort(samples_ms.begin(), samples_ms.end());
  auto at = [&](double q) {
    const auto i =
        static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples_ms.size()))) - 1;
    return samples_ms[std::min(i, samples_ms.size() - 1)];
  };
  state.counters[prefix + "_p50_ms"] = at(0.50);
  state.counters[prefix + "_p95_ms"] = at(0.95);
}

std::shared_ptr<const argus::astro::ForceModel> force_model(int preset) {
  return argus::astro::make_force_model(preset == 0 ? argus::astro::ForceModelPreset::J2
                                                    : argus::astro::ForceModelPreset::Leo);
}

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Times every sample: wall time is the benchmark's manual time; the thread's CPU time is kept
// too, since on a shared machine it is the better measure of single-thread cost.
template <typename Work>
void timed_loop(benchmark::State& state, Work&& work) {
  std::vector<double> wall_ms;
  std::vector<double> cpu_ms;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = thread_cpu_s();
    work(i++);
    const double cpu = thread_cpu_s() - cpu_start;
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    state.SetIterationTime(elapsed.count());
    wall_ms.push_back(elapsed.count() * 1e3);
    cpu_ms.push_back(cpu * 1e3);
  }
  report_percentiles(state, "wall", wall_ms);
  report_percentiles(state, "cpu", cpu_ms);
}

// Seed 001's analytic first guesses for all four models (first_guess.hpp).
void BM_FirstGuesses(benchmark::State& state) {
  const auto model = force_model(static_cast<int>(state.range(0)));
  const auto cases = make_cases(model, ManeuverModel::Impulsive1, 8);
  const argus::astro::Propagator propagator(model);
  timed_loop(state, [&](std::size_t i) {
    const Case& k = cases[i % cases.size()];
    benchmark::DoNotOptimize(
        argus::maneuver::first_guesses(propagator, k.before.state, k.after.front().state));
  });
}

// Args: leo_preset (0: J2, 1: Leo), exact_partials (0: the default point-mass + J2 Jacobians,
// 1: the full model's, for comparison; RefineOptions::approximate_partials).
void BM_Refine(benchmark::State& state, ManeuverModel truth_model) {
  const auto model = force_model(static_cast<int>(state.range(0)));
  const auto cases = make_cases(model, truth_model, 8);
  argus::maneuver::RefineOptions options;
  options.approximate_partials = state.range(1) == 0;
  timed_loop(state, [&](std::size_t i) {
    const Case& k = cases[i % cases.size()];
    const auto r =
        argus::maneuver::refine_maneuver(model, k.before, k.after, perturbed(k.truth), options);
    state.counters["iterations"] = r.iterations;
    benchmark::DoNotOptimize(r);
  });
}

// The truth of the model-choice benchmarks: 0, the long burn; 1, the impulse, whose radial and
// cross-track parts (0.3 and -0.4 of 1.2 m/s along track) make the choice spread it into long
// burns at its own and the other revolutions (ModelChoiceOptions::off_track_spread_restarts),
// the search's costliest path for a maneuver one impulse explains.
ManeuverModel choice_truth(const benchmark::State& state) {
  return state.range(1) == 0 ? ManeuverModel::LowThrust1 : ManeuverModel::Impulsive1;
}

void BM_ModelSelection(benchmark::State& state) {
  const auto model = force_model(static_cast<int>(state.range(0)));
  const auto cases = make_cases(model, choice_truth(state), 8);
  argus::maneuver::ModelChoiceOptions options;
  timed_loop(state, [&](std::size_t i) {
    const Case& k = cases[i % cases.size()];
    benchmark::DoNotOptimize(argus::maneuver::choose_maneuver_model(
        model, k.before, k.after, all_candidates(k.truth), options));
  });
}

// What the pipeline runs per maneuver (CatalogPipeline::refine_estimate): the starting points of
// every model (seed 001's first guesses; the lowthrust-1 restarts where its fit did not
// converge), each refined, and the BIC choice among them. BM_ModelSelection above refines one
// perturbed truth per model instead, so the restarts' cost shows here.
void BM_PipelineEstimation(benchmark::State& state) {
  const auto model = force_model(static_cast<int>(state.range(0)));
  const auto cases = make_cases(model, choice_truth(state), 8);
  const argus::astro::Propagator propagator(model);
  argus::maneuver::ModelChoiceOptions options;
  options.refine.integrator = propagator.settings();
  options.radial_thrust_prior_odds = argus::pipeline::PipelineConfig{}.radial_thrust_prior_odds;
  timed_loop(state, [&](std::size_t i) {
    const Case& k = cases[i % cases.size()];
    const auto guesses =
        argus::maneuver::first_guesses(propagator, k.before.state, k.after.front().state);
    const auto restarts =
        argus::maneuver::lowthrust1_restarts(guesses, k.before.state, k.after.front().state);
    benchmark::DoNotOptimize(argus::maneuver::choose_maneuver_model(model, k.before, k.after,
                                                                    guesses, restarts, options));
  });
}

// Argument: 0 = J2 force model, 1 = Leo preset.
BENCHMARK(BM_FirstGuesses)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("leo_preset")
    ->UseManualTime()
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Refine, impulsive1, ManeuverModel::Impulsive1)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({1, 1})
    ->ArgNames({"leo_preset", "exact_partials"})
    ->UseManualTime()
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Refine, lowthrust1, ManeuverModel::LowThrust1)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({1, 1})
    ->ArgNames({"leo_preset", "exact_partials"})
    ->UseManualTime()
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond);
// The whole choice per maneuver, under J2 and the Leo preset, for a long burn and an impulse
// (choice_truth), 10 samples.
void model_choice_runs(benchmark::internal::Benchmark* b) {
  b->Args({0, 0})->Args({1, 0})->Args({0, 1})->Args({1, 1});
  b->ArgNames({"leo_preset", "impulse_truth"})->UseManualTime()->Iterations(10);
  b->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_ModelSelection)->Apply(model_choice_runs);
BENCHMARK(BM_PipelineEstimation)->Apply(model_choice_runs);

}  // namespace

BENCHMARK_MAIN();
