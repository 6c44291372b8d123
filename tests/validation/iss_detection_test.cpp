// Detection on a real ephemeris (issue 4): NASA JSC's ISS predicted ephemerides, sampled like ODs
// (hourly; tests/data/iss-oem/*.hourly.xml, see tests/data/README.md), run through the pipeline
// argusd and `argus detect` run (CatalogPipeline, default config: no covariance in an OEM, so
// the LEO regime's RTN sigmas). The headers' trajectory event summaries list what happened:
//   ISS.OEM_J2K_EPH-10-16-21: 64S undock (290:01:13), 78P relocation (293:23:42 and 295:04:31),
//     79P launch (301:00:00) and docking (303:01:33), Crew-3 launch; every dv 0;
//   ISS.OEM_J2K_EPH-12-17-21: 66S undock (353:23:50), SpX-24 launch (355:10:06) and docking
//     (356:09:25), 6R-PAO undock (356:23:03), all dv 0; and the deboost, TIG 358:01:18:00 GMT,
//     1.1 m/s (in the states from 01:18:00 to 01:27:28.908, tests/data/README.md).
// The deboost must be the one report of the second file, and the first file must give none.
// Measured: the largest distance of any other pair is 1.0 against a threshold of 5.3 (the
// dockings move nothing the test sees); the deboost's pairs reach 25 and 23.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "argus/io/archive.hpp"
#include "argus/pipeline/catalog_pipeline.hpp"

namespace argus {
namespace {

struct DetectionRun {
  std::vector<io::ManeuverReport> reports;
  std::size_t states = 0;
  std::size_t rejected = 0;
  std::size_t outliers = 0;
};

DetectionRun detect(const std::string& file) {
  pipeline::CatalogPipeline pipeline{pipeline::PipelineConfig{}};
  DetectionRun run;
  auto take = [&run](const pipeline::StepResult& step) {
    for (const auto& report : step.reports) {
      run.reports.push_back(report);
    }
    for (const auto& event : step.events) {
      run.outliers += event.kind == "outlier" ? 1 : 0;
    }
  };
  auto reader = io::open_archive(std::string(ARGUS_TEST_DATA_DIR) + "/iss-oem/" + file);
  while (auto item = reader->next()) {
    const io::StateRecord* state = item->state();
    if (state == nullptr) {
      run.rejected += 1;
      continue;
    }
    run.states += 1;
    const auto step = pipeline.ingest(*state, item->origin);
    run.rejected += step.accepted ? 0 : 1;
    take(step);
  }
  for (const auto& step : pipeline.finish()) {
    take(step);
  }
  return run;
}

TEST(IssDetection, DockingsUndockingsAndRelocationsAreNotManeuvers) {
  const DetectionRun run = detect("ISS.OEM_J2K_EPH-10-16-21.hourly.xml");
  EXPECT_EQ(run.states, 360u);
  EXPECT_EQ(run.rejected, 0u);
  EXPECT_EQ(run.outliers, 0u);
  for (const auto& report : run.reports) {
    ADD_FAILURE() << "report between " << report.detected_before.to_utc_iso() << " and "
                  << report.detected_after.to_utc_iso() << ", dv " << report.dv_total_mps;
  }
}

TEST(IssDetection, TheDeboostIsTheOneManeuver) {
  const DetectionRun run = detect("ISS.OEM_J2K_EPH-12-17-21.hourly.xml");
  EXPECT_EQ(run.states, 360u);
  EXPECT_EQ(run.rejected, 0u);
  ASSERT_EQ(run.reports.size(), 1u);
  const io::ManeuverReport& report = run.reports.front();
  fmt::print("deboost: reported between {} and {}, {} dv {:.3f} m/s, confirmed {}\n",
             report.detected_before.to_utc_iso(), report.detected_after.to_utc_iso(), report.model,
             report.dv_total_mps, report.confirmed);
  const astro::Epoch ignition = astro::Epoch::from_utc_iso("2021-12-24T01:18:00Z");
  const astro::Epoch cutoff = astro::Epoch::from_utc_iso("2021-12-24T01:27:28.908Z");
  EXPECT_TRUE(report.confirmed);
  EXPECT_LE(report.detected_before, ignition);
  EXPECT_GE(report.detected_after, cutoff);
  // Hourly ODs: the estimate itself is issue 5's (iss_deboost_test.cpp); here only that the
  // report says what happened, a retrograde burn of about the header's 1.1 m/s.
  EXPECT_NEAR(report.dv_total_mps, 1.1, 0.15);
  ASSERT_FALSE(report.burns.empty());
  EXPECT_LT(report.burns.front().dv_rtn_mps.y(), 0.0);
}

}  // namespace
}  // namespace argus
