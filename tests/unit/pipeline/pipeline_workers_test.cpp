// PipelineWorkers: per-object parallelism must give exactly what one sequential pipeline gives,
// hold back input when its queues are full instead of dropping it, and stop on a sink failure.
#include "argus/pipeline/pipeline_workers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <future>
#include <map>
#include <set>

#include "argus/astro/frames.hpp"
#include "argus/astro/propagator.hpp"

namespace argus::pipeline {
namespace {

using namespace std::chrono_literals;

io::StateRecord od(const std::string& id, const astro::CartesianState& state) {
  io::StateRecord r;
  r.object_id = id;
  r.state = state;
  return r;
}

PipelineInput input_of(const io::StateRecord& record) {
  return {record, "test"};
}

// Submits, waiting as long as it takes (the tests' workers always make progress).
void submit(PipelineWorkers& workers, PipelineInput input) {
  while (!workers.submit_for(input, 100ms)) {
  }
}

// A small catalog on J2 dynamics (fast, and a quiet residual is integration noise only): `count`
// circular LEO objects at different altitudes and planes, four ODs six hours apart each, and
// object "burn-3" burning 0.8 m/s along-track between its second and third OD. Interleaved by
// epoch, as a catalog arrives.
std::vector<io::StateRecord> small_catalog(int count) {
  const astro::Propagator truth{astro::make_force_model(astro::ForceModelPreset::J2)};
  const auto t0 = astro::Epoch::from_utc_iso("2026-03-01T00:00:00Z");
  std::vector<io::StateRecord> ods;
  for (int k = 0; k < count; ++k) {
    const double radius_m = 6900e3 + 25e3 * k;
    const double v = std::sqrt(3.986004418e14 / radius_m);
    const double i = (40.0 + 3.0 * k) * 3.14159265358979323846 / 180.0;
    astro::CartesianState state{t0, {radius_m, 0.0, 0.0}, {0.0, v * std::cos(i), v * std::sin(i)}};
    const std::string id = (k == 3 ? "burn-" : "obj-") + std::to_string(k);
    for (int n = 0; n < 4; ++n) {
      ods.push_back(od(id, state));
      auto next_epoch = state.epoch.plus_seconds(6 * 3600.0);
      if (k == 3 && n == 1) {
        auto at_burn = truth.propagate_to(state, state.epoch.plus_seconds(2 * 3600.0));
        const Eigen::Matrix3d to_rtn = astro::rtn_frame(at_burn.position_m, at_burn.velocity_mps);
        at_burn.velocity_mps += to_rtn.transpose() * Eigen::Vector3d(0.0, 0.8, 0.0);
        state = at_burn;
      }
      state = truth.propagate_to(state, next_epoch);
    }
  }
  std::stable_sort(ods.begin(), ods.end(),
                   [](const auto& a, const auto& b) { return a.state.epoch < b.state.epoch; });
  return ods;
}

PipelineConfig fast_config() {
  PipelineConfig config;
  config.test.force_model = astro::ForceModelPreset::J2;
  config.refine_estimates = false;  // the provisional estimate is enough to compare runs
  return config;
}

// Per object, the verdicts in order, and every report by id: what a run concluded.
struct RunSummary {
  std::map<std::string, std::vector<std::string>> verdicts;
  std::map<std::string, double> report_dv_mps;
  std::size_t events = 0;
  std::size_t accepted = 0;
  void add(const StepResult& step) {
    accepted += step.accepted ? 1 : 0;
    events += step.events.size();
    for (const auto& d : step.decisions) {
      verdicts[d.object_id].push_back(d.verdict);
    }
    for (const auto& r : step.reports) {
      report_dv_mps[r.report_id] = r.dv_total_mps;
    }
  }
};

TEST(BoundedQueue, WaitsWhenFullAndDrainsAfterClose) {
  BoundedQueue<int> queue(2);
  int a = 1, b = 2, c = 3;
  EXPECT_TRUE(queue.push_for(a, 0ms));
  EXPECT_TRUE(queue.push_for(b, 0ms));
  EXPECT_FALSE(queue.push_for(c, 20ms));  // full: c stays with the caller
  EXPECT_EQ(c, 3);
  EXPECT_EQ(queue.pop_batch(1), std::vector<int>{1});
  EXPECT_TRUE(queue.push_for(c, 0ms));
  queue.close();
  int d = 4;
  EXPECT_FALSE(queue.push_for(d, 0ms));  // closed
  EXPECT_EQ(queue.pop_batch(10), (std::vector<int>{2, 3}));
  EXPECT_TRUE(queue.pop_batch(10).empty());
}

TEST(PipelineWorkers, ThreeWorkersConcludeWhatOnePipelineConcludes) {
  const auto ods = small_catalog(9);
  const PipelineConfig config = fast_config();

  RunSummary sequential;
  CatalogPipeline pipeline(config);
  for (const auto& record : ods) {
    sequential.add(pipeline.ingest(record, "test"));
  }
  for (const auto& step : pipeline.finish()) {
    sequential.add(step);
  }
  ASSERT_EQ(sequential.report_dv_mps.size(), 1u) << "the scenario has one burn";
  // The jump OD is held pending; the next OD continues it (and not the old orbit): confirmed.
  ASSERT_EQ(sequential.verdicts["burn-3"],
            (std::vector<std::string>{"consistent", "jump-pending", "not-continued",
                                      "maneuver-confirmed"}));

  std::mutex mutex;
  RunSummary parallel;
  std::set<std::size_t> workers_used;
  std::size_t inputs_seen = 0;
  {
    PipelineWorkers workers(config, {.workers = 3, .queue_capacity = 4, .max_batch = 3},
                            [&](WorkerOutput&& output) {
                              std::lock_guard lock(mutex);
                              workers_used.insert(output.worker);
                              inputs_seen += output.inputs;
                              for (const auto& step : output.steps) {
                                parallel.add(step);
                              }
                            });
    workers.start();
    for (const auto& record : ods) {
      submit(workers, input_of(record));
    }
    workers.join();
    EXPECT_EQ(workers.track_count(), 9u);
    EXPECT_EQ(workers.pending_count(), 0u);
    EXPECT_EQ(workers.latest_epoch(), ods.back().state.epoch);
  }
  EXPECT_EQ(inputs_seen, ods.size());
  EXPECT_EQ(workers_used.size(), 3u) << "nine objects should spread over three workers";
  EXPECT_EQ(parallel.accepted, sequential.accepted);
  EXPECT_EQ(parallel.events, sequential.events);
  EXPECT_EQ(parallel.verdicts, sequential.verdicts);
  EXPECT_EQ(parallel.report_dv_mps, sequential.report_dv_mps);
}

TEST(PipelineWorkers, AFullQueueHoldsInputBackAndLosesNone) {
  const auto ods = small_catalog(2);
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<std::size_t> processed{0};
  PipelineWorkers workers(fast_config(), {.workers = 1, .queue_capacity = 2, .max_batch = 1},
                          [&](WorkerOutput&& output) {
                            released.wait();  // a store that has stalled
                            processed += output.inputs;
                          });
  workers.start();
  // One input in the stalled sink, two in the queue: the fourth finds no room.
  std::size_t submitted = 0;
  for (; submitted < 3; ++submitted) {
    auto input = input_of(ods[submitted]);
    ASSERT_TRUE(workers.submit_for(input, 2s));
  }
  auto blocked = input_of(ods[3]);
  EXPECT_FALSE(workers.submit_for(blocked, 50ms));
  EXPECT_EQ(blocked.object_id(), ods[3].object_id) << "a refused input stays with the caller";
  EXPECT_GE(workers.full_queue_waits(), 1u);
  EXPECT_EQ(workers.queue_depth(0), 2u);
  release.set_value();
  for (; submitted < ods.size(); ++submitted) {
    submit(workers, input_of(ods[submitted]));
  }
  workers.join();
  EXPECT_EQ(processed.load(), ods.size());
}

TEST(PipelineWorkers, RefusedInputsReachTheSinkAsEvents) {
  std::vector<io::TrackEvent> events;
  PipelineWorkers workers(fast_config(), {.workers = 2}, [&](WorkerOutput&& output) {
    for (const auto& step : output.steps) {
      EXPECT_FALSE(step.accepted);
      events.insert(events.end(), step.events.begin(), step.events.end());
    }
  });
  workers.start();
  submit(workers, {make_rejection_event("", "bad-json", "not JSON", "dds"), "dds"});
  workers.join();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].reason, "bad-json");
}

TEST(PipelineWorkers, ASinkFailureStopsTheWorkersAndReachesTheFeeder) {
  const auto ods = small_catalog(3);
  PipelineWorkers workers(fast_config(), {.workers = 2, .queue_capacity = 1, .max_batch = 1},
                          [](WorkerOutput&&) { throw std::runtime_error("store is gone"); });
  workers.start();
  // The feeder learns of the failure from submit_for (or, at the latest, from join).
  bool thrown = false;
  try {
    for (const auto& record : ods) {
      submit(workers, input_of(record));
      std::this_thread::sleep_for(5ms);
    }
  } catch (const std::runtime_error& e) {
    thrown = true;
    EXPECT_STREQ(e.what(), "store is gone");
  }
  EXPECT_TRUE(thrown);
  EXPECT_THROW(workers.join(), std::runtime_error);
  EXPECT_TRUE(workers.failure());
}

TEST(PipelineWorkers, ResumedTracksGoToTheirOwnersAndExpiredJumpsAreFlushed) {
  const auto ods = small_catalog(4);
  PipelineConfig config = fast_config();
  // Make a pending jump of "burn-3", then resume it into a pool whose clock is a day later.
  CatalogPipeline first(config);
  std::optional<Track> pending;
  for (const auto& record : ods) {
    if (record.object_id == "burn-3" &&
        record.state.epoch > ods.front().state.epoch.plus_seconds(7 * 3600.0)) {
      first.ingest(record, "test");
      pending = *first.track("burn-3");
      break;
    }
    first.ingest(record, "test");
  }
  ASSERT_TRUE(pending && pending->pending) << "the burn's first OD after it is pending";
  auto late = *first.track("obj-0");
  late.last_od.state.epoch =
      late.last_od.state.epoch.plus_seconds(4 * 86400.0);  // past the timeout

  PipelineWorkers workers(config, {.workers = 3}, [](WorkerOutput&&) {});
  workers.restore_track(*pending);
  workers.restore_track(late);
  EXPECT_EQ(workers.track_count(), 2u);
  EXPECT_EQ(workers.pending_count(), 1u);
  const auto flushed = workers.flush_expired_before_start();
  ASSERT_EQ(flushed.size(), 1u);
  ASSERT_EQ(flushed[0].reports.size(), 1u);
  EXPECT_FALSE(flushed[0].reports[0].confirmed);
  EXPECT_EQ(workers.pending_count(), 0u);
}

}  // namespace
}  // namespace argus::pipeline
