// What a pipeline step writes to the store: a real pipeline (a LEO object, then an OD after a
// 5 m/s burn) through add_step, and the track record read back into a pipeline track.
#include "argus/catalog_store/step_batch.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "argus/astro/constants.hpp"

namespace argus::catalog_store {
namespace {

io::StateRecord leo_od(const astro::Epoch& epoch, double along_track_dv_mps) {
  const double r_m = 6778e3;
  const double v_mps = std::sqrt(astro::constants::kEarthMu_m3s2 / r_m);
  io::StateRecord od;
  od.object_id = "90001";
  od.state.epoch = epoch;
  od.state.position_m = {r_m, 0.0, 0.0};
  od.state.velocity_mps = {0.0, (v_mps + along_track_dv_mps) * std::cos(0.9),
                           (v_mps + along_track_dv_mps) * std::sin(0.9)};
  return od;
}

TEST(StepBatch, OneTrackPerObjectReportsEventsAndOneResidualPerDecision) {
  pipeline::PipelineConfig config;
  config.confirm = false;  // report the jump at once
  config.refine_estimates = false;
  pipeline::CatalogPipeline pipeline(config);
  const auto t0 = astro::Epoch::from_utc_iso("2026-03-01T00:00:00Z");
  store::StoreBatch batch;
  auto first = pipeline.ingest(leo_od(t0, 0.0), "a:1");
  add_step(batch, first);
  // A different orbit at the same place 0 s later is no OD pair; 90 min later with 5 m/s more
  // along-track it is a jump whatever the force model.
  auto second = pipeline.ingest(leo_od(t0.plus_seconds(5400.0), 5.0), "a:2");
  ASSERT_EQ(second.decisions.size(), 1U);
  const double distance = second.decisions[0].test.distance;
  const double threshold_chi2 = second.decisions[0].test.threshold_chi2;
  const std::size_t report_count = second.reports.size();
  add_step(batch, second);
  ASSERT_EQ(batch.tracks.size(), 1U);  // the latest state of the track only
  EXPECT_EQ(batch.tracks[0].object_id, "90001");
  EXPECT_EQ(batch.tracks[0].accepted_count, pipeline.track("90001")->accepted_count);
  EXPECT_EQ(batch.reports.size(), report_count);
  EXPECT_GE(report_count, 1U);
  ASSERT_EQ(batch.residuals.size(), 1U);
  const auto& residual = batch.residuals[0];
  EXPECT_EQ(residual.object_id, "90001");
  EXPECT_EQ(residual.previous_epoch, t0);
  EXPECT_EQ(residual.epoch, t0.plus_seconds(5400.0));
  EXPECT_EQ(residual.distance_sigma, distance);
  EXPECT_DOUBLE_EQ(residual.threshold_sigma, std::sqrt(threshold_chi2));
  EXPECT_GT(residual.distance_sigma, residual.threshold_sigma);
  EXPECT_EQ(residual.verdict, second.decisions[0].verdict);
}

TEST(StepBatch, TrackRecordsReadBackAndAnUnreadableStateResumesFromTheHead) {
  pipeline::CatalogPipeline pipeline(pipeline::PipelineConfig{});
  const auto t0 = astro::Epoch::from_utc_iso("2026-03-01T00:00:00Z");
  pipeline.ingest(leo_od(t0, 0.0), "a:1");
  const auto step = pipeline.ingest(leo_od(t0.plus_seconds(60.0), 0.0), "a:2");
  ASSERT_TRUE(step.updated_track);
  const store::TrackRecord record = to_track_record(*step.updated_track);
  std::string why;
  const pipeline::Track back = to_pipeline_track(record, &why);
  EXPECT_TRUE(why.empty()) << why;
  EXPECT_EQ(back.object_id, "90001");
  EXPECT_EQ(back.accepted_count, step.updated_track->accepted_count);
  EXPECT_EQ(back.history.size(), step.updated_track->history.size());
  EXPECT_EQ(back.last_od.state.epoch, step.updated_track->last_od.state.epoch);
  EXPECT_EQ(back.pending.has_value(), step.updated_track->pending.has_value());
  store::TrackRecord broken = record;
  // A layout this build does not know, and text that is not JSON: resumed from the head, with
  // the reason.
  for (const char* text : {R"({"version":999})", "{\"version\":2,\"hist", ""}) {
    broken.pipeline_state_json = text;
    why.clear();
    const pipeline::Track resumed = to_pipeline_track(broken, &why);
    EXPECT_NE(why.find("'90001'"), std::string::npos) << text << ": " << why;
    EXPECT_EQ(resumed.accepted_count, record.accepted_count);
    EXPECT_TRUE(resumed.history.empty());
    EXPECT_EQ(resumed.last_od.state.epoch, record.last_od.state.epoch);
  }
}

}  // namespace
}  // namespace argus::catalog_store
