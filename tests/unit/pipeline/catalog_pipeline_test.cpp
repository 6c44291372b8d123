// The catalog pipeline on synthetic ODs propagated with the pipeline's own dynamics, so that a
// quiet object's residual is integration noise only and a burn is the only thing to find.
#include "argus/pipeline/catalog_pipeline.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "argus/astro/frames.hpp"
#include "argus/entry/reentry_prediction.hpp"
#include "argus/maneuver/maneuver_model.hpp"

namespace argus::pipeline {
namespace {

constexpr std::int64_t kHourNs = 3'600'000'000'000;

io::StateRecord od(const std::string& id, const astro::CartesianState& state) {
  io::StateRecord r;
  r.object_id = id;
  r.state = state;
  return r;
}

astro::CartesianState leo_start() {
  // Circular, 7000 km, inclined 51.6 deg about x.
  const double v = std::sqrt(3.986004418e14 / 7000e3);
  const double i = 51.6 * 3.14159265358979323846 / 180.0;
  return {astro::Epoch::from_utc_iso("2026-03-01T00:00:00Z"),
          {7000e3, 0.0, 0.0},
          {0.0, v * std::cos(i), v * std::sin(i)}};
}

class CatalogPipelineTest : public ::testing::Test {
 protected:
  CatalogPipelineTest() {
    // J2 for the truth and the prediction: fast, and a quiet object's residual is integration
    // noise only. (The regime models are exercised by the simulate/detect integration tests.)
    config.test.force_model = astro::ForceModelPreset::J2;
  }
  // The state `dv_rtn` after a burn `burn_s` after `start`, propagated to `at_s` after it.
  astro::CartesianState burned(const astro::CartesianState& start, double burn_s,
                               const Eigen::Vector3d& dv_rtn, double at_s) const {
    auto at_burn = truth.propagate_to(start, start.epoch.plus_seconds(burn_s));
    const Eigen::Matrix3d to_rtn = astro::rtn_frame(at_burn.position_m, at_burn.velocity_mps);
    at_burn.velocity_mps += to_rtn.transpose() * dv_rtn;
    return truth.propagate_to(at_burn, start.epoch.plus_seconds(at_s));
  }
  astro::CartesianState quiet(const astro::CartesianState& start, double at_s) const {
    return truth.propagate_to(start, start.epoch.plus_seconds(at_s));
  }
  PipelineConfig config;
  astro::Propagator truth{astro::make_force_model(astro::ForceModelPreset::J2)};
};

TEST_F(CatalogPipelineTest, QuietObjectGivesNoReport) {
  CatalogPipeline pipeline(config);
  auto state = leo_start();
  for (int k = 0; k < 5; ++k) {
    const auto step = pipeline.ingest(od("1", state), "test");
    EXPECT_TRUE(step.accepted);
    EXPECT_TRUE(step.reports.empty());
    EXPECT_TRUE(step.events.empty());
    if (k > 0) {
      ASSERT_EQ(step.decisions.size(), 1u);
      EXPECT_EQ(step.decisions[0].verdict, "consistent");
      EXPECT_EQ(step.decisions[0].test.test, "mahalanobis");
      // The prediction integrates at the pipeline's 1e-10 (pipeline_integrator_defaults), the
      // truth at the astro default 1e-12: 2 cm apart after 6 h with J2 alone (measured).
      EXPECT_LT(step.decisions[0].test.position_residual_m, 5e-2);
      EXPECT_LT(step.decisions[0].test.chi2, 1e-3);
    }
    state = truth.propagate_to(state, state.epoch.plus_seconds(6 * 3600.0));
  }
  EXPECT_EQ(pipeline.track("1")->accepted_count, 5u);
}

TEST_F(CatalogPipelineTest, NoConfirmReportsABurnAtOnceUnconfirmed) {
  config.confirm = false;
  CatalogPipeline pipeline(config);
  const auto start = leo_start();
  ASSERT_TRUE(pipeline.ingest(od("7", start), "test").accepted);
  // 0.8 m/s along-track two hours after the first OD; second OD six hours after the first.
  auto at_burn = truth.propagate_to(start, start.epoch.plus_seconds(2 * 3600.0));
  const Eigen::Matrix3d to_rtn = astro::rtn_frame(at_burn.position_m, at_burn.velocity_mps);
  at_burn.velocity_mps += to_rtn.transpose() * Eigen::Vector3d(0.0, 0.8, 0.0);
  const auto after = truth.propagate_to(at_burn, start.epoch.plus_seconds(6 * 3600.0));

  const auto step = pipeline.ingest(od("7", after), "test");
  ASSERT_EQ(step.reports.size(), 1u);
  const auto& report = step.reports.front();
  EXPECT_EQ(report.object_id, "7");
  EXPECT_EQ(report.model, "impulsive-1");
  EXPECT_EQ(report.detected_before, start.epoch);
  EXPECT_EQ(report.detected_after, after.epoch);
  EXPECT_EQ(report.report_id, make_report_id("7", start.epoch, after.epoch));
  // Seed 001's first guesses, refined by Ceres (config.refine_estimates is on by default).
  EXPECT_TRUE(report.fit.method.starts_with("ceres refinement from orbit-intersection"))
      << report.fit.method;
  ASSERT_TRUE(report.extensions.contains("estimation"));
  EXPECT_EQ(report.extensions["estimation"]["refined"], true) << report.extensions.dump();
  EXPECT_EQ(report.extensions["estimation"]["post_ods"], 1);
  EXPECT_FALSE(report.alternatives.empty());
  ASSERT_EQ(report.burns.size(), 1u);
  EXPECT_TRUE(report.burns[0].sigma.dv_rtn_mps.has_value());
  EXPECT_FALSE(report.confirmed);
  ASSERT_EQ(report.burns.size(), 1u);
  // Noise-free ODs on the pipeline's own dynamics: the orbit intersection recovers the burn.
  EXPECT_NEAR(report.dv_total_mps, 0.8, 1e-3);
  EXPECT_NEAR(report.burns[0].dv_rtn_mps.y(), 0.8, 1e-3);
  EXPECT_NEAR(report.burns[0].start.seconds_since(start.epoch), 2 * 3600.0, 5.0);
  EXPECT_GT(report.fit.chi2_before, 100.0 * report.fit.chi2_after);
  EXPECT_EQ(report.post_state.state.epoch, after.epoch);
  EXPECT_TRUE(report.extensions.contains("detection"));
  ASSERT_EQ(step.decisions.size(), 1u);
  EXPECT_EQ(step.decisions[0].verdict, "jump");
  EXPECT_EQ(report.extensions["detection"]["confirmation"]["status"], "not-requested");
  // The track continues from the post-maneuver OD: the next OD on that orbit is consistent.
  const auto later = truth.propagate_to(after, after.epoch.plus_seconds(6 * 3600.0));
  EXPECT_TRUE(pipeline.ingest(od("7", later), "test").reports.empty());
}

// PipelineConfig::max_burn_revolutions reaches the refinement: an along-track burn of 1.4
// revolutions (electric orbit raising) is fitted when allowed two, and capped at one (seed 001's
// one-burn arc) by default.
TEST_F(CatalogPipelineTest, MaxBurnRevolutionsBoundsTheFittedLongBurn) {
  config.confirm = false;
  const auto start = leo_start();
  const double period_s =
      2.0 * 3.14159265358979323846 * std::sqrt(std::pow(7000e3, 3) / 3.986004418e14);
  maneuver::ManeuverHypothesis thrust;
  thrust.model = maneuver::ManeuverModel::LowThrust1;
  thrust.burns.push_back({start.epoch.plus_seconds(1800.0), 1.4 * period_s,
                          Eigen::Vector3d(0.0, 1e-4 * 1.4 * period_s, 0.0)});
  const auto after =
      maneuver::propagate_through_maneuver(truth.shared_force_model(), truth.settings(), start,
                                           thrust, start.epoch.plus_seconds(6 * 3600.0));
  auto longest_burn_s = [&](const PipelineConfig& c) {
    CatalogPipeline pipeline(c);
    EXPECT_TRUE(pipeline.ingest(od("11", start), "test").accepted);
    const auto step = pipeline.ingest(od("11", after), "test");
    EXPECT_EQ(step.reports.size(), 1u);
    if (step.reports.empty()) {
      return std::make_pair(std::string("no report"), 0.0);
    }
    double longest = 0.0;
    for (const auto& burn : step.reports.front().burns) {
      longest = std::max(longest, burn.duration_s);
    }
    return std::make_pair(step.reports.front().model, longest);
  };
  const auto [capped_model, capped_s] = longest_burn_s(config);
  EXPECT_LE(capped_s, 1.0001 * period_s) << capped_model;
  config.max_burn_revolutions = 2.0;
  const auto [free_model, free_s] = longest_burn_s(config);
  EXPECT_EQ(free_model, "lowthrust-1");
  EXPECT_NEAR(free_s, 1.4 * period_s, 0.01 * period_s);
}

TEST_F(CatalogPipelineTest, DeorbitBurnReportCarriesTheReentryPrediction) {
  // 170 m/s retrograde from the 622 km circular orbit: perigee near 50 km, below the 120 km
  // interface. The post OD comes 20 minutes after the burn, still high on the way down.
  config.confirm = false;
  CatalogPipeline pipeline(config);
  const auto start = leo_start();
  ASSERT_TRUE(pipeline.ingest(od("9", start), "test").accepted);
  const auto after = burned(start, 600.0, Eigen::Vector3d(0.0, -170.0, 0.0), 1800.0);
  const auto step = pipeline.ingest(od("9", after), "test");
  ASSERT_EQ(step.reports.size(), 1u);
  const auto& report = step.reports.front();
  EXPECT_NEAR(report.dv_total_mps, 170.0, 0.5);
  ASSERT_TRUE(report.extensions.contains("reentry")) << report.extensions.dump();
  // The block is seed 000's prediction on the report's own post state, so that `argus entry`
  // and the report agree; and it is about the near future of that state.
  const auto expected =
      entry::predict_reentry(report.post_state.state, 1.0 / astro::ObjectParameters{}.drag_m2kg);
  ASSERT_TRUE(expected.has_value());
  EXPECT_EQ(report.extensions["reentry"], entry::to_json(*expected));
  EXPECT_GT(expected->entry_interface_epoch, report.detected_after);
  EXPECT_LT(expected->entry_interface_epoch.seconds_since(report.detected_after), 3600.0);
  EXPECT_LT(expected->perigee_altitude_m, 120e3);
  EXPECT_GT(expected->analytic.end_epoch, expected->entry_interface_epoch);
}

TEST_F(CatalogPipelineTest, OlderEpochIsRejectedAndTrackKept) {
  CatalogPipeline pipeline(config);
  const auto start = leo_start();
  const auto later = truth.propagate_to(start, start.epoch.plus_seconds(3600.0));
  pipeline.ingest(od("3", later), "test");
  const auto step = pipeline.ingest(od("3", start), "file.jsonl:2");
  EXPECT_FALSE(step.accepted);
  ASSERT_EQ(step.events.size(), 1u);
  EXPECT_EQ(step.events[0].kind, "rejected");
  EXPECT_EQ(step.events[0].reason, "older-than-track");
  EXPECT_EQ(step.events[0].source, "file.jsonl:2");
  EXPECT_EQ(pipeline.track("3")->last_od.state.epoch, later.epoch);
}

TEST_F(CatalogPipelineTest, DuplicatesAndConflictsAtOneEpoch) {
  CatalogPipeline pipeline(config);
  const auto start = leo_start();
  pipeline.ingest(od("4", start), "test");
  auto dup = pipeline.ingest(od("4", start), "test");
  ASSERT_EQ(dup.events.size(), 1u);
  EXPECT_EQ(dup.events[0].kind, "duplicate");
  auto moved = start;
  moved.position_m.x() += 50.0;
  auto conflict = pipeline.ingest(od("4", moved), "test");
  ASSERT_EQ(conflict.events.size(), 1u);
  EXPECT_EQ(conflict.events[0].reason, "conflicting-epoch");
  EXPECT_EQ(pipeline.track("4")->accepted_count, 1u);
}

TEST_F(CatalogPipelineTest, InvalidOdIsRejectedWithItsReason) {
  CatalogPipeline pipeline(config);
  auto bad = leo_start();
  bad.velocity_mps.x() = std::numeric_limits<double>::quiet_NaN();
  const auto step = pipeline.ingest(od("5", bad), "dds");
  EXPECT_FALSE(step.accepted);
  ASSERT_EQ(step.events.size(), 1u);
  EXPECT_EQ(step.events[0].reason, "non-finite");
  EXPECT_EQ(pipeline.track("5"), nullptr);
}

TEST_F(CatalogPipelineTest, LongGapRestartsTheTrack) {
  config.max_prediction_gap_s = 86400.0;
  CatalogPipeline pipeline(config);
  const auto start = leo_start();
  pipeline.ingest(od("6", start), "test");
  auto far = start;
  far.epoch = start.epoch.plus_seconds(2 * 86400.0);
  far.position_m.y() += 1e5;
  const auto step = pipeline.ingest(od("6", far), "test");
  EXPECT_TRUE(step.accepted);
  EXPECT_TRUE(step.reports.empty());
  ASSERT_EQ(step.events.size(), 1u);
  EXPECT_EQ(step.events[0].kind, "lost");
}

TEST(ReportId, IsDeterministicAndDistinguishesInputs) {
  const auto a = astro::Epoch::from_tai_ns(0);
  const auto b = astro::Epoch::from_tai_ns(6 * kHourNs);
  EXPECT_EQ(make_report_id("90001", a, b), make_report_id("90001", a, b));
  EXPECT_NE(make_report_id("90001", a, b), make_report_id("90002", a, b));
  EXPECT_NE(make_report_id("90001", a, b), make_report_id("90001", a, b.plus_seconds(1e-9)));
  EXPECT_EQ(make_report_id("90001", a, b).rfind("90001-", 0), 0u);
}

TEST(PipelineConfigYaml, ReadsSettingsAndRejectsUnknownOnes) {
  const auto config = parse_pipeline_config(YAML::Load(
      "force_model: twobody\nfalse_alarm_probability: 1.0e-6\nconfirm: false\n"
      "pending_timeout_days: 2\nhistory_length: 4\nmax_prediction_gap_days: 3\n"
      "integrator: dop853\nmax_burn_revolutions: 3\nradial_thrust_prior_odds: 1\n"
      "regimes:\n  geo:\n    od_position_sigma_rtn_m: [1, 2, 3]\n"
      "    unmodelled_accel_sigma_rtn_mps2: [0, 1.0e-9, 0]\n"
      "tle:\n  false_alarm_probability: 0.01\n  near_earth:\n    semi_major_axis_sigma_m: 15\n"));
  EXPECT_EQ(config.test.force_model, astro::ForceModelPreset::TwoBody);
  EXPECT_DOUBLE_EQ(config.test.false_alarm_probability, 1e-6);
  EXPECT_FALSE(config.confirm);
  EXPECT_DOUBLE_EQ(config.pending_timeout_s, 2 * 86400.0);
  EXPECT_EQ(config.history_length, 4u);
  EXPECT_DOUBLE_EQ(config.max_prediction_gap_s, 3 * 86400.0);
  EXPECT_EQ(config.integrator.method, astro::IntegrationMethod::Dop853);
  EXPECT_DOUBLE_EQ(config.max_burn_revolutions, 3.0);
  EXPECT_DOUBLE_EQ(parse_pipeline_config(YAML::Load("{}")).max_burn_revolutions, 1.0);
  EXPECT_DOUBLE_EQ(config.radial_thrust_prior_odds, 1.0);
  EXPECT_DOUBLE_EQ(parse_pipeline_config(YAML::Load("{}")).radial_thrust_prior_odds, 0.01)
      << "operated satellites by default";
  EXPECT_EQ(parse_pipeline_config(YAML::Load("{}")).integrator.method,
            astro::IntegrationMethod::Automatic);
  EXPECT_EQ(config.test.noise(maneuver::OrbitRegime::Geo).od_position_sigma_rtn_m,
            Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(config.test.noise(maneuver::OrbitRegime::Geo).unmodelled_accel_sigma_rtn_mps2,
            Eigen::Vector3d(0, 1e-9, 0));
  // Untouched regimes keep their defaults.
  EXPECT_EQ(config.test.noise(maneuver::OrbitRegime::Leo).od_position_sigma_rtn_m,
            maneuver::default_regime_noise(maneuver::OrbitRegime::Leo).od_position_sigma_rtn_m);
  EXPECT_DOUBLE_EQ(config.tle.false_alarm_probability, 0.01);
  EXPECT_DOUBLE_EQ(config.tle.near_earth.semi_major_axis_m, 15.0);
  EXPECT_FALSE(parse_pipeline_config(YAML::Load("force_model: auto\n")).test.force_model);
  EXPECT_TRUE(parse_pipeline_config(YAML::Load("{}")).confirm);
  for (const char* bad :
       {"position_treshold_m: 3\n", "force_model: nbody\n", "false_alarm_probability: 1.5\n",
        "pending_timeout_days: -1\n", "history_length: 2.5\n", "confirm: maybe\n",
        "max_burn_revolutions: 0\n", "radial_thrust_prior_odds: 0\n", "integrator: rk4\n",
        "regimes: {lunar: {}}\n", "regimes: {leo: {od_position_sigma_rtn_m: [1, 2]}}\n",
        "regimes: {leo: {od_position_sigma_rtn_m: [0, 1, 1]}}\n", "tle: {far: 1}\n"}) {
    EXPECT_THROW(parse_pipeline_config(YAML::Load(bad)), std::invalid_argument) << bad;
  }
}

}  // namespace
}  // namespace argus::pipeline
