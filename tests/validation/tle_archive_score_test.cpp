// The pipeline's TLE path (CatalogPipeline::ingest_tle, what argusd and `argus detect` run)
// scored against operators' maneuver lists on real element-set histories (issue 4).
//
// Data: slices of the benchmark dataset of D. Shorten et al., "Wide-scale Monitoring of
// Satellite Lifetimes: Pitfalls and a Benchmark Dataset" (arXiv 2212.08662), repository
// dpshorten/TLE_observation_benchmark_dataset, copied into tests/data/tle-maneuvers/ (see
// tests/data/README.md): CryoSat-2 2011-09..2012-02, Jason-2 2016-08..2016-12 (an orbit-change
// campaign), SARAL 2013-03..2013-08 (commissioning), Fengyun-2F 2014-01..2014-06, each with the
// operator's maneuver records of that period. The full histories run in
// tools/bench/tle_score_bench, which prints the per-satellite table.
//
// The bounds are the slice figures measured when the per-object robust test landed (recall 1.0
// on all four slices; false alarms 6 CryoSat-2 (0 since a settling chain is one report), 0
// Jason-2, 3 SARAL, 0 Fengyun-2F: a slice starts with an empty noise window, so its first weeks
// run on the fixed sigmas and its false-alarm rate is above the full histories'), with a margin
// of one maneuver and one false alarm, so that a regression of the detector fails here.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "argus/io/archive.hpp"
#include "argus/maneuver/detection_score.hpp"
#include "argus/maneuver/tle_delta_v.hpp"
#include "argus/pipeline/catalog_pipeline.hpp"

namespace argus {
namespace {

const std::string kDir = std::string(ARGUS_TEST_DATA_DIR) + "/tle-maneuvers/";

struct SliceScore {
  maneuver::DetectionScore score;
  std::size_t element_sets = 0;
  std::size_t settling_reports = 0;  // reports of a settling chain (detection.settling)
  std::vector<io::ManeuverReport> reports;
};

SliceScore run_slice(const std::string& tle_file,
                     const std::vector<maneuver::LabelledManeuver>& labels,
                     const pipeline::PipelineConfig& config = {}) {
  pipeline::CatalogPipeline pipeline{config};
  std::vector<astro::Epoch> epochs;
  std::vector<maneuver::ScoredDetection> detections;
  std::size_t settling_reports = 0;
  std::vector<io::ManeuverReport> reports;
  auto take = [&detections, &settling_reports, &reports](const pipeline::StepResult& step) {
    for (const auto& report : step.reports) {
      reports.push_back(report);
      detections.push_back({report.detected_before, report.detected_after});
      const auto detection = report.extensions.find("detection");
      if (detection != report.extensions.end() && detection->contains("settling")) {
        settling_reports += 1;
      }
    }
  };
  auto reader = io::open_archive(kDir + tle_file);
  while (auto item = reader->next()) {
    const io::Tle* tle = item->tle();
    EXPECT_NE(tle, nullptr) << item->origin << " did not read as a TLE";
    if (tle == nullptr) {
      continue;
    }
    epochs.push_back(tle->epoch());
    take(pipeline.ingest_tle(*tle, item->origin));
  }
  for (const auto& step : pipeline.finish()) {
    take(step);
  }
  SliceScore result;
  result.element_sets = epochs.size();
  result.settling_reports = settling_reports;
  result.reports = std::move(reports);
  result.score = maneuver::score_detections(epochs, labels, detections);
  return result;
}

std::vector<maneuver::LabelledManeuver> ids_labels(const std::string& file) {
  std::ifstream in(kDir + file);
  EXPECT_TRUE(in) << file << " missing";
  return maneuver::to_labels(
      maneuver::read_ids_maneuver_file(in, file, maneuver::IdsDayCount::ZeroBased), file);
}

TEST(TleArchiveScore, CryoSat2) {
  const auto labels = ids_labels("cs2man.txt");
  ASSERT_EQ(labels.size(), 7u);
  const auto slice = run_slice("CryoSat-2.tle", labels);
  EXPECT_EQ(slice.element_sets, 182u);
  EXPECT_EQ(slice.score.labels_counted, 3u);
  EXPECT_GE(slice.score.labels_matched, 2u);
  EXPECT_LE(slice.score.false_alarms, 1u);
}

// TleJumpSettings::settling_days: the first sets after a burn straddle it, so a burn moved the
// mean elements over two or three pairs and was reported twice, the second report two gaps late
// (a false alarm). One report per settling chain keeps every detection and drops those. On this
// slice (measured): false alarms 6 -> 0, the same three labels found, 4 chain reports.
TEST(TleArchiveScore, CryoSat2SettlingChainIsOneManeuver) {
  const auto labels = ids_labels("cs2man.txt");
  pipeline::PipelineConfig pair_by_pair;
  pair_by_pair.tle.settling_days = 0.0;
  const auto before = run_slice("CryoSat-2.tle", labels, pair_by_pair);
  const auto now = run_slice("CryoSat-2.tle", labels);
  std::printf(
      "CryoSat-2 slice: false alarms %zu pair by pair, %zu with settling chains (%zu chain "
      "reports); labels found %zu, %zu\n",
      before.score.false_alarms, now.score.false_alarms, now.settling_reports,
      before.score.labels_matched, now.score.labels_matched);
  EXPECT_EQ(before.settling_reports, 0u);
  EXPECT_GE(now.settling_reports, 1u);
  EXPECT_LT(now.score.false_alarms, before.score.false_alarms);
  EXPECT_EQ(now.score.labels_matched, before.score.labels_matched);
}

TEST(TleArchiveScore, Jason2OrbitChangeCampaign) {
  const auto labels = ids_labels("ja2man.txt");
  ASSERT_EQ(labels.size(), 7u);
  const auto slice = run_slice("Jason-2.tle", labels);
  EXPECT_EQ(slice.element_sets, 151u);
  EXPECT_EQ(slice.score.labels_counted, 5u);
  EXPECT_GE(slice.score.labels_matched, 4u);
  EXPECT_LE(slice.score.false_alarms, 1u);
}

// The campaign's four records (ja2man.txt, 2016 days 276, 277, 285, 287) are pairs of equal
// along-track burns 1.5 revolutions apart, -9.05 m/s then +9.33 m/s in all: they change a and
// leave the frozen eccentricity alone, which one burn cannot (tle_tangential_pair). Measured:
// 9.34 m/s in two burns, then 7.06 m/s in two and 2.32 m/s in one (a settling set): 18.72 m/s
// against the operator's 18.39.
TEST(TleArchiveScore, Jason2CampaignPairsAreGivenTwoBurns) {
  const auto labels = ids_labels("ja2man.txt");
  const auto slice = run_slice("Jason-2.tle", labels);
  const astro::Epoch start = astro::Epoch::from_utc_iso("2016-10-01T00:00:00Z");
  const astro::Epoch end = astro::Epoch::from_utc_iso("2016-10-20T00:00:00Z");
  std::size_t pairs = 0;
  double total_mps = 0.0;
  for (const auto& report : slice.reports) {
    if (report.detected_after < start || report.detected_before > end) {
      continue;
    }
    total_mps += report.dv_total_mps;
    if (report.burns.size() == 2) {
      pairs += 1;
      EXPECT_EQ(report.model, "impulsive-2");
      EXPECT_EQ(report.fit.method, maneuver::kTleTangentialPairMethod);
      // One sign: the pair shares the change of a.
      EXPECT_GT(report.burns[0].dv_rtn_mps.y() * report.burns[1].dv_rtn_mps.y(), 0.0);
    }
  }
  std::printf("Jason-2 2016-10 campaign: %zu two-burn reports, %.2f m/s in all (operator 18.39)\n",
              pairs, total_mps);
  EXPECT_GE(pairs, 2u);
  EXPECT_NEAR(total_mps, 9.0545 + 9.3324, 0.05 * (9.0545 + 9.3324));
}

TEST(TleArchiveScore, SaralCommissioning) {
  const auto labels = ids_labels("srlman.txt");
  ASSERT_EQ(labels.size(), 11u);
  const auto slice = run_slice("SARAL.tle", labels);
  EXPECT_EQ(slice.element_sets, 135u);
  EXPECT_EQ(slice.score.labels_counted, 4u);
  EXPECT_GE(slice.score.labels_matched, 3u);
  EXPECT_LE(slice.score.false_alarms, 4u);
}

TEST(TleArchiveScore, Fengyun2fStationKeeping) {
  // Fengyun's list prints China Standard Time (UTC+8) as if UTC, and gives no dv: every label
  // counts.
  std::ifstream in(kDir + "manoeuvres_Fengyun-2F.yaml");
  ASSERT_TRUE(in);
  const auto labels = maneuver::read_maneuver_timestamps_yaml(
      in, maneuver::LabelTimeScale::ChinaStandardTimeAsUtc, "manoeuvres_Fengyun-2F.yaml");
  ASSERT_EQ(labels.size(), 3u);
  const auto slice = run_slice("Fengyun-2F.tle", labels);
  EXPECT_EQ(slice.element_sets, 141u);
  EXPECT_EQ(slice.score.labels_counted, 3u);
  EXPECT_GE(slice.score.labels_matched, 2u);
  EXPECT_LE(slice.score.false_alarms, 1u);
}

}  // namespace
}  // namespace argus
