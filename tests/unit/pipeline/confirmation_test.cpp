// Pending jumps and their confirmation by the next OD: maneuver, outlier, cross-tag, timeout,
// end of input; duplicates and out-of-order ODs; the track's stored state across a restart.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "argus/astro/frames.hpp"
#include "argus/astro/sgp4.hpp"
#include "argus/io/tle.hpp"
#include "argus/maneuver/maneuver_model.hpp"
#include "argus/maneuver/tle_delta_v.hpp"
#include "argus/pipeline/catalog_pipeline.hpp"
#include "argus/pipeline/config.hpp"

namespace argus::pipeline {
namespace {

constexpr double kHour = 3600.0;

io::StateRecord od(const std::string& id, const astro::CartesianState& state) {
  io::StateRecord r;
  r.object_id = id;
  r.state = state;
  astro::Matrix6d c = astro::Matrix6d::Zero();
  c.diagonal() << 100.0, 100.0, 100.0, 1e-6, 1e-6, 1e-6;  // 10 m, 1 mm/s
  r.covariance = c;
  return r;
}

astro::CartesianState leo_start() {
  const double v = std::sqrt(3.986004418e14 / 7000e3);
  const double i = 51.6 * 3.14159265358979323846 / 180.0;
  return {astro::Epoch::from_utc_iso("2026-03-01T00:00:00Z"),
          {7000e3, 0.0, 0.0},
          {0.0, v * std::cos(i), v * std::sin(i)}};
}

class Confirmation : public ::testing::Test {
 protected:
  Confirmation() { config.test.force_model = astro::ForceModelPreset::J2; }
  astro::CartesianState at(double t_s) const {
    return truth.propagate_to(start, start.epoch.plus_seconds(t_s));
  }
  // The orbit after a 0.5 m/s along-track burn at 8 h.
  astro::CartesianState burned_at(double t_s) const {
    auto at_burn = at(8 * kHour);
    const Eigen::Matrix3d to_rtn = astro::rtn_frame(at_burn.position_m, at_burn.velocity_mps);
    at_burn.velocity_mps += to_rtn.transpose() * Eigen::Vector3d(0.0, 0.5, 0.0);
    return truth.propagate_to(at_burn, start.epoch.plus_seconds(t_s));
  }
  // Feeds object `id`'s ODs at 0 h and 6 h, then `jump_od`, which is held pending, and
  // `next_od`, which continues neither orbit: a maneuver with the jump OD inside, expected
  // reported at once, confirmed, as `model` with confirmation `status`. The last step.
  StepResult ingest_maneuver_about_jump_od(CatalogPipeline& pipeline, const std::string& id,
                                           const astro::CartesianState& jump_od,
                                           const astro::CartesianState& next_od,
                                           const std::string& model,
                                           const std::string& status) const {
    pipeline.ingest(od(id, at(0)), "f:1");
    pipeline.ingest(od(id, at(6 * kHour)), "f:2");
    EXPECT_TRUE(pipeline.ingest(od(id, jump_od), "f:3").reports.empty());
    StepResult step = pipeline.ingest(od(id, next_od), "f:4");
    EXPECT_TRUE(step.events.empty()) << step.events.front().detail;
    EXPECT_EQ(step.reports.size(), 1u);
    for (const io::ManeuverReport& report : step.reports) {
      EXPECT_TRUE(report.confirmed);
      EXPECT_EQ(report.model, model);
      EXPECT_EQ(report.extensions["detection"]["confirmation"]["status"], status);
      EXPECT_EQ(report.detected_before, at(6 * kHour).epoch);
      EXPECT_EQ(report.detected_after, next_od.epoch);
      EXPECT_EQ(report.report_id, make_report_id(id, at(6 * kHour).epoch, jump_od.epoch));
    }
    return step;
  }
  PipelineConfig config;
  astro::Propagator truth{astro::make_force_model(astro::ForceModelPreset::J2)};
  astro::CartesianState start = leo_start();
};

TEST_F(Confirmation, NextOdOnThePostJumpOrbitConfirmsTheManeuver) {
  CatalogPipeline pipeline(config);
  pipeline.ingest(od("1", at(0)), "f:1");
  pipeline.ingest(od("1", at(6 * kHour)), "f:2");
  const auto jump = pipeline.ingest(od("1", burned_at(12 * kHour)), "f:3");
  EXPECT_TRUE(jump.reports.empty());  // held
  ASSERT_EQ(jump.decisions.size(), 1u);
  EXPECT_EQ(jump.decisions[0].verdict, "jump-pending");
  ASSERT_TRUE(jump.updated_track && jump.updated_track->pending);
  EXPECT_EQ(pipeline.pending_count(), 1u);
  // The head is still the pre-jump OD.
  EXPECT_EQ(pipeline.track("1")->last_od.state.epoch, at(6 * kHour).epoch);

  const auto confirm = pipeline.ingest(od("1", burned_at(18 * kHour)), "f:4");
  ASSERT_EQ(confirm.reports.size(), 1u);
  const auto& report = confirm.reports[0];
  EXPECT_TRUE(report.confirmed);
  EXPECT_EQ(report.detected_before, at(6 * kHour).epoch);
  EXPECT_EQ(report.detected_after, at(12 * kHour).epoch);
  EXPECT_EQ(report.report_id, make_report_id("1", at(6 * kHour).epoch, at(12 * kHour).epoch));
  EXPECT_NEAR(report.dv_total_mps, 0.5, 5e-3);
  EXPECT_NEAR(report.burns[0].start.seconds_since(start.epoch), 8 * kHour, 30.0);
  const auto& detection = report.extensions["detection"];
  EXPECT_EQ(detection["confirmation"]["status"], "confirmed");
  EXPECT_GT(detection["distance"].get<double>(), 5.0);
  ASSERT_EQ(confirm.decisions.size(), 2u);
  EXPECT_EQ(confirm.decisions[0].comparison, "old-track");
  EXPECT_EQ(confirm.decisions[1].comparison, "post-jump");
  EXPECT_EQ(confirm.decisions[1].verdict, "maneuver-confirmed");
  EXPECT_EQ(pipeline.pending_count(), 0u);
  EXPECT_EQ(pipeline.track("1")->last_od.state.epoch, at(18 * kHour).epoch);
  EXPECT_EQ(pipeline.track("1")->accepted_count, 4u);
}

TEST_F(Confirmation, NextOdOnTheOldTrackMakesTheJumpAnOutlier) {
  CatalogPipeline pipeline(config);
  pipeline.ingest(od("2", at(0)), "f:1");
  auto bad = at(6 * kHour);
  bad.position_m.x() += 3000.0;  // a bad OD: 3 km off
  EXPECT_TRUE(pipeline.ingest(od("2", bad), "f:2").reports.empty());
  const auto next = pipeline.ingest(od("2", at(12 * kHour)), "f:3");
  EXPECT_TRUE(next.reports.empty());
  ASSERT_EQ(next.events.size(), 1u);
  EXPECT_EQ(next.events[0].kind, "outlier");
  EXPECT_EQ(next.events[0].epoch, bad.epoch);
  EXPECT_EQ(next.events[0].source, "f:2");
  const Track* track = pipeline.track("2");
  EXPECT_EQ(track->outlier_count, 1u);
  EXPECT_EQ(track->last_od.state.epoch, at(12 * kHour).epoch);
  // The outlier never entered the track.
  for (const auto& h : track->history) {
    EXPECT_NE(h.od.state.epoch, bad.epoch);
  }
  // And the track goes on quietly.
  const auto after = pipeline.ingest(od("2", at(18 * kHour)), "f:4");
  ASSERT_EQ(after.decisions.size(), 1u);
  EXPECT_EQ(after.decisions[0].verdict, "consistent");
}

// The next OD continues neither orbit, and no maneuver through the jump OD explains the three:
// that OD is held for the one after it. That one continues the held OD's orbit, but no maneuver
// explains all four ODs (a 20 km jump, then 40 km the other way): the held OD was a cross-tag,
// the track restarts there, and the last OD continues it. With no OD after the held one, the
// cross-tag comes at the end of input.
TEST_F(Confirmation, NextOdOnNeitherOrbitIsACrossTag) {
  CatalogPipeline pipeline(config);
  for (const char* id : {"3", "8"}) {
    pipeline.ingest(od(id, at(0)), "f:1");
    auto other = at(6 * kHour);
    other.position_m.y() += 20e3;
    pipeline.ingest(od(id, other), "f:2");
  }
  auto third = at(12 * kHour);
  third.position_m.z() -= 40e3;
  for (const char* id : {"3", "8"}) {
    const auto held = pipeline.ingest(od(id, third), "f:3");
    EXPECT_TRUE(held.accepted);
    EXPECT_TRUE(held.reports.empty());
    EXPECT_TRUE(held.events.empty());
    ASSERT_TRUE(pipeline.track(id)->pending);
    ASSERT_TRUE(pipeline.track(id)->pending->next);
    EXPECT_EQ(pipeline.track(id)->pending->next->od.state.epoch, third.epoch);
  }
  const auto step =
      pipeline.ingest(od("3", truth.propagate_to(third, at(18 * kHour).epoch)), "f:4");
  EXPECT_TRUE(step.reports.empty());
  ASSERT_EQ(step.events.size(), 1u);
  EXPECT_EQ(step.events[0].kind, "cross-tag");
  EXPECT_EQ(step.events[0].epoch, third.epoch);
  EXPECT_EQ(step.events[0].source, "f:3");
  ASSERT_FALSE(step.decisions.empty());
  EXPECT_EQ(step.decisions.back().verdict, "consistent");
  // The held OD's two decisions went out as jump-pending; settled, they come again as cross-tags
  // (the store replaces them: the same pairs and comparisons).
  auto expect_held_od_settled = [&](const StepResult& settled, const std::string& why) {
    int held_decisions = 0;
    for (const Decision& d : settled.decisions) {
      if (d.epoch != third.epoch) {
        continue;
      }
      ++held_decisions;
      EXPECT_EQ(d.verdict, "cross-tag") << why << ": " << d.comparison;
      EXPECT_EQ(d.previous_epoch, d.comparison == "post-jump" ? at(6 * kHour).epoch : at(0).epoch)
          << why;
    }
    EXPECT_EQ(held_decisions, 2) << why;
  };
  expect_held_od_settled(step, "at the OD after it");
  EXPECT_EQ(pipeline.track("3")->last_od.state.epoch, at(18 * kHour).epoch);
  EXPECT_FALSE(pipeline.track("3")->pending);

  const auto finished = pipeline.finish();
  ASSERT_EQ(finished.size(), 1u);
  EXPECT_TRUE(finished[0].reports.empty());
  ASSERT_EQ(finished[0].events.size(), 1u);
  EXPECT_EQ(finished[0].events[0].kind, "cross-tag");
  EXPECT_EQ(finished[0].events[0].object_id, "8");
  expect_held_od_settled(finished[0], "at end of input");
  EXPECT_EQ(pipeline.track("8")->last_od.state.epoch, third.epoch);
  EXPECT_FALSE(pipeline.track("8")->pending);
}

// Two impulses with the jump OD between them: the next OD continues neither orbit, and one fit
// of both impulses through the three ODs explains it. Reported as one confirmed impulsive-2
// maneuver spanning both OD gaps, each impulse recovered (the OD between makes the split
// observable), the track going on from the next OD.
TEST_F(Confirmation, NextOdAfterASecondImpulseConfirmsBothImpulses) {
  const Eigen::Vector3d second_dv_rtn_mps{0.1, 0.2, -0.4};
  const auto twice_burned_at = [&](double t_s) {
    auto at_burn = burned_at(14 * kHour);
    const Eigen::Matrix3d to_rtn = astro::rtn_frame(at_burn.position_m, at_burn.velocity_mps);
    at_burn.velocity_mps += to_rtn.transpose() * second_dv_rtn_mps;
    return truth.propagate_to(at_burn, start.epoch.plus_seconds(t_s));
  };
  CatalogPipeline pipeline(config);
  const auto step = ingest_maneuver_about_jump_od(pipeline, "6", burned_at(12 * kHour),
                                                  twice_burned_at(18 * kHour), "impulsive-2",
                                                  "confirmed-second-impulse");
  ASSERT_EQ(step.reports.size(), 1u);
  const io::ManeuverReport& report = step.reports[0];
  EXPECT_EQ(report.extensions["estimation"]["od_between_impulses"],
            at(12 * kHour).epoch.to_utc_iso(6));
  ASSERT_EQ(report.burns.size(), 2u);
  // An along-track impulse's epoch is fixed only to the OD noise's valley (minutes); the second
  // impulse, mostly cross-track, to seconds.
  EXPECT_NEAR(report.burns[0].start.seconds_since(start.epoch), 8 * kHour, 600.0);
  EXPECT_NEAR(report.burns[0].dv_rtn_mps.norm(), 0.5, 0.01);
  EXPECT_NEAR(report.burns[1].start.seconds_since(start.epoch), 14 * kHour, 30.0);
  EXPECT_LT((report.burns[1].dv_rtn_mps - second_dv_rtn_mps).norm(), 0.01)
      << report.burns[1].dv_rtn_mps.transpose();
  EXPECT_EQ(step.decisions.back().verdict, "maneuver-second-impulse");
  EXPECT_EQ(pipeline.track("6")->last_od.state.epoch, at(18 * kHour).epoch);
  EXPECT_FALSE(pipeline.track("6")->pending);
  ASSERT_TRUE(pipeline.track("6")->revisable);
  // And the track goes on from the twice-burned orbit, whose OD revises the report with three
  // post ODs (PipelineConfig::revise_with_next_od): the same report, its impulses as before.
  const auto after = pipeline.ingest(od("6", twice_burned_at(24 * kHour)), "f:5");
  ASSERT_EQ(after.decisions.size(), 1u);
  EXPECT_EQ(after.decisions[0].verdict, "consistent");
  ASSERT_EQ(after.reports.size(), 1u);
  const io::ManeuverReport& revised = after.reports[0];
  EXPECT_EQ(revised.report_id, report.report_id);
  EXPECT_EQ(revised.model, "impulsive-2");
  EXPECT_TRUE(revised.confirmed);
  EXPECT_EQ(revised.detected_after, report.detected_after);
  const auto& estimation = revised.extensions["estimation"];
  EXPECT_EQ(estimation["post_ods"], 3);
  EXPECT_EQ(estimation["revision"]["with_od"], at(24 * kHour).epoch.to_utc_iso(6));
  EXPECT_EQ(estimation["revision"]["model_before"], "impulsive-2");
  EXPECT_EQ(estimation["revision"]["dv_total_mps_before"].get<double>(), report.dv_total_mps);
  ASSERT_EQ(revised.burns.size(), 2u);
  EXPECT_NEAR(revised.burns[0].dv_rtn_mps.norm(), 0.5, 0.01);
  EXPECT_LT((revised.burns[1].dv_rtn_mps - second_dv_rtn_mps).norm(), 0.01)
      << revised.burns[1].dv_rtn_mps.transpose();
  EXPECT_FALSE(pipeline.track("6")->revisable) << "revised once";
  const auto later = pipeline.ingest(od("6", twice_burned_at(30 * kHour)), "f:6");
  EXPECT_TRUE(later.reports.empty());

  // Off, the report stands as it went out; and an OD that jumps again drops the revision.
  for (const bool revise : {false, true}) {
    config.revise_with_next_od = revise;
    CatalogPipeline other(config);
    ingest_maneuver_about_jump_od(other, "6", burned_at(12 * kHour), twice_burned_at(18 * kHour),
                                  "impulsive-2", "confirmed-second-impulse");
    EXPECT_EQ(other.track("6")->revisable.has_value(), revise);
    const auto next =
        other.ingest(od("6", revise ? burned_at(24 * kHour) : twice_burned_at(24 * kHour)), "f:5");
    EXPECT_TRUE(next.reports.empty()) << revise;
    EXPECT_FALSE(other.track("6")->revisable);
  }
}

// A long burn the jump OD falls in: the burn goes on after it, so the next OD continues neither
// orbit, and one long burn through the three ODs explains them (the fit from the impulse pair
// read as the burn's two parts). Reported as one confirmed lowthrust-1 maneuver spanning both OD
// gaps, its ignition, duration and dv recovered (the OD inside fixes how far the burn had got).
TEST_F(Confirmation, NextOdAfterALongBurnThroughTheJumpOdConfirmsOneBurn) {
  // 70 min along track at 0.1 mm/s^2 (0.42 m/s) from 11:30, the jump OD at 12:00.
  const Eigen::Vector3d accel_rtn_mps2{0.0, 1e-4, 0.0};
  const auto thrusting = [&](const astro::CartesianState& from, double to_s, double burn_s) {
    maneuver::ManeuverHypothesis part;
    part.model = maneuver::ManeuverModel::LowThrust1;
    part.burns = {{from.epoch, burn_s, accel_rtn_mps2 * burn_s}};
    return maneuver::propagate_through_maneuver(truth.shared_force_model(), truth.settings(), from,
                                                part, start.epoch.plus_seconds(to_s));
  };
  const auto jump_od = thrusting(at(11.5 * kHour), 12 * kHour, 1800.0);
  const auto next_od = thrusting(jump_od, 18 * kHour, 2400.0);
  CatalogPipeline pipeline(config);
  const auto step = ingest_maneuver_about_jump_od(pipeline, "7", jump_od, next_od, "lowthrust-1",
                                                  "confirmed-burn-through-od");
  ASSERT_EQ(step.reports.size(), 1u);
  const io::ManeuverReport& report = step.reports[0];
  EXPECT_EQ(report.extensions["estimation"]["od_inside_maneuver"], jump_od.epoch.to_utc_iso(6));
  ASSERT_EQ(report.burns.size(), 1u);
  EXPECT_NEAR(report.burns[0].start.seconds_since(start.epoch), 11.5 * kHour, 60.0);
  EXPECT_NEAR(report.burns[0].duration_s, 4200.0, 60.0);
  EXPECT_NEAR(report.dv_total_mps, 0.42, 0.005);
  EXPECT_EQ(step.decisions.back().verdict, "maneuver-burn-through-od");
  EXPECT_EQ(pipeline.track("7")->last_od.state.epoch, next_od.epoch);
  const auto after =
      pipeline.ingest(od("7", truth.propagate_to(next_od, at(24 * kHour).epoch)), "f:5");
  ASSERT_EQ(after.decisions.size(), 1u);
  EXPECT_EQ(after.decisions[0].verdict, "consistent");
  // Revised with that OD: the same burn.
  ASSERT_EQ(after.reports.size(), 1u);
  EXPECT_EQ(after.reports[0].report_id, report.report_id);
  EXPECT_EQ(after.reports[0].model, "lowthrust-1");
  EXPECT_NEAR(after.reports[0].dv_total_mps, 0.42, 0.005);
}

// Two long burns with the jump OD between them (40 min each, along track and out of plane, 1.5
// h apart): an impulse at an arc's centre changes the eccentricity vector and the plane by
// 1 / sinc(dphi / 2) = 1.34 times what the 0.41 revolution arc does (seed 001, eq. (4)), so no
// fit through the jump OD and the next one explains them well enough to report at once, and two
// long burns have 12 parameters, which those two post ODs fit exactly whatever they are. The
// next OD is held, and the OD after it, continuing its orbit, gives the fit through all three
// post ODs its degrees of freedom: one confirmed lowthrust-2 maneuver ending before the held OD.
TEST_F(Confirmation, TheOdAfterNextConfirmsTwoLongBurnsWithTheJumpOdBetween) {
  const Eigen::Vector3d accel_rtn_mps2{0.0, 1e-4, 5e-5};
  maneuver::ManeuverHypothesis first;
  first.model = maneuver::ManeuverModel::LowThrust1;
  first.burns = {{start.epoch.plus_seconds(11 * kHour), 2400.0, accel_rtn_mps2 * 2400.0}};
  maneuver::ManeuverHypothesis second = first;
  second.burns[0].start = start.epoch.plus_seconds(12.5 * kHour);
  const auto jump_od = maneuver::propagate_through_maneuver(
      truth.shared_force_model(), truth.settings(), at(6 * kHour), first, at(12 * kHour).epoch);
  const auto next_od = maneuver::propagate_through_maneuver(
      truth.shared_force_model(), truth.settings(), jump_od, second, at(18 * kHour).epoch);
  const auto after_next = truth.propagate_to(next_od, at(24 * kHour).epoch);
  CatalogPipeline pipeline(config);
  pipeline.ingest(od("9", at(0)), "f:1");
  pipeline.ingest(od("9", at(6 * kHour)), "f:2");
  EXPECT_TRUE(pipeline.ingest(od("9", jump_od), "f:3").reports.empty());
  const auto held = pipeline.ingest(od("9", next_od), "f:4");
  EXPECT_TRUE(held.reports.empty());
  EXPECT_TRUE(held.events.empty());
  const auto step = pipeline.ingest(od("9", after_next), "f:5");
  EXPECT_TRUE(step.events.empty()) << step.events.front().detail;
  ASSERT_EQ(step.reports.size(), 1u);
  const io::ManeuverReport& report = step.reports[0];
  EXPECT_TRUE(report.confirmed);
  EXPECT_EQ(report.model, "lowthrust-2");
  EXPECT_EQ(report.extensions["detection"]["confirmation"]["status"], "confirmed-by-od-after-next");
  EXPECT_EQ(report.extensions["estimation"]["od_inside_maneuver"], jump_od.epoch.to_utc_iso(6));
  EXPECT_EQ(report.extensions["estimation"]["post_ods"], 3);
  EXPECT_EQ(report.detected_before, at(6 * kHour).epoch);
  EXPECT_EQ(report.detected_after, next_od.epoch);
  EXPECT_EQ(report.report_id, make_report_id("9", at(6 * kHour).epoch, jump_od.epoch));
  const double dv_mps = 2.0 * accel_rtn_mps2.norm() * 2400.0;
  EXPECT_NEAR(report.dv_total_mps, dv_mps, 0.01 * dv_mps);
  ASSERT_EQ(report.burns.size(), 2u);
  const double true_starts_s[] = {11 * kHour, 12.5 * kHour};
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(report.burns[i].start.seconds_since(start.epoch), true_starts_s[i], 120.0) << i;
    EXPECT_NEAR(report.burns[i].duration_s, 2400.0, 240.0) << i;
  }
  EXPECT_EQ(step.decisions.back().verdict, "maneuver-confirmed-after-next");
  // The held OD's decisions (jump-pending when it came), settled: it is the OD after a long burn
  // the jump OD fell in, and it left the old track.
  std::map<std::string, std::string> held_verdicts;
  for (const Decision& d : step.decisions) {
    if (d.epoch == next_od.epoch) {
      held_verdicts[d.comparison] = d.verdict;
    }
  }
  EXPECT_EQ(held_verdicts,
            (std::map<std::string, std::string>{{"old-track", "not-continued"},
                                                {"post-jump", "maneuver-burn-through-od"}}));
  EXPECT_EQ(pipeline.track("9")->last_od.state.epoch, after_next.epoch);
  EXPECT_FALSE(pipeline.track("9")->pending);
}

TEST_F(Confirmation, PendingJumpsAreReportedUnconfirmedAtTimeoutAndAtEndOfInput) {
  config.pending_timeout_s = 24 * kHour;
  // The subject is when a pending jump is reported, not its estimate: the first guess alone
  // (the Ceres fits of every model take minutes in the sanitizer build).
  config.refine_estimates = false;
  CatalogPipeline pipeline(config);
  for (const char* id : {"4", "5"}) {
    pipeline.ingest(od(id, at(0)), "f");
    pipeline.ingest(od(id, burned_at(12 * kHour)), "f");
  }
  EXPECT_EQ(pipeline.pending_count(), 2u);
  EXPECT_TRUE(pipeline.flush_expired(burned_at(30 * kHour).epoch).empty());  // 18 h: not yet
  // Object 5 moves on; 4 stays silent past the timeout (catalog time from 5's ODs).
  pipeline.ingest(od("5", burned_at(40 * kHour)), "f");  // > 24 h after its jump: timed out
  EXPECT_EQ(pipeline.pending_count(), 1u);
  const auto expired = pipeline.flush_expired(*pipeline.latest_epoch());
  ASSERT_EQ(expired.size(), 1u);
  ASSERT_EQ(expired[0].reports.size(), 1u);
  EXPECT_FALSE(expired[0].reports[0].confirmed);
  EXPECT_EQ(expired[0].reports[0].object_id, "4");
  EXPECT_EQ(expired[0].reports[0].extensions["detection"]["confirmation"]["status"],
            "unconfirmed-timeout");
  ASSERT_TRUE(expired[0].updated_track);
  EXPECT_FALSE(expired[0].updated_track->pending);

  pipeline.ingest(od("4", burned_at(44 * kHour)), "f");
  pipeline.ingest(od("4", at(50 * kHour)), "f");  // back on the pre-burn orbit: a jump again
  const auto finished = pipeline.finish();
  ASSERT_EQ(finished.size(), 1u);
  ASSERT_EQ(finished[0].reports.size(), 1u);
  EXPECT_FALSE(finished[0].reports[0].confirmed);
  EXPECT_EQ(finished[0].reports[0].extensions["detection"]["confirmation"]["status"],
            "unconfirmed-end-of-input");
  EXPECT_EQ(pipeline.pending_count(), 0u);
}

// flush_expired and pending_count read an index of the pending tracks (by jump epoch), not the
// tracks themselves: it must follow every change, and the reports keep the tracks' id order.
TEST_F(Confirmation, ExpiryFollowsEveryPendingTrackAndReportsInIdOrder) {
  config.pending_timeout_s = 24 * kHour;
  config.refine_estimates = false;  // when, not what
  CatalogPipeline pipeline(config);
  // Jumps seen at 12 h ("c"), 14 h ("a") and 16 h ("b"), ingested in that order.
  const std::vector<std::pair<std::string, double>> jumps = {
      {"c", 12 * kHour}, {"a", 14 * kHour}, {"b", 16 * kHour}};
  for (const auto& [id, jump_s] : jumps) {
    pipeline.ingest(od(id, at(0)), "f");
    pipeline.ingest(od(id, burned_at(jump_s)), "f");
  }
  ASSERT_EQ(pipeline.pending_count(), 3u);
  // At 39 h, the jumps of 12 h and 14 h are more than 24 h old; that of 16 h is not.
  const auto expired = pipeline.flush_expired(start.epoch.plus_seconds(39 * kHour));
  ASSERT_EQ(expired.size(), 2u);
  EXPECT_EQ(expired[0].reports.at(0).object_id, "a");
  EXPECT_EQ(expired[1].reports.at(0).object_id, "c");
  EXPECT_EQ(pipeline.pending_count(), 1u);
  EXPECT_TRUE(pipeline.flush_expired(start.epoch.plus_seconds(39 * kHour)).empty());
  // Restoring "b" without its pending jump takes it out of the index too.
  Track b = *pipeline.track("b");
  ASSERT_TRUE(b.pending);
  b.pending.reset();
  pipeline.restore_track(b);
  EXPECT_EQ(pipeline.pending_count(), 0u);
  EXPECT_TRUE(pipeline.finish().empty());
  // And restoring it with the jump puts it back.
  Track pending_again = *pipeline.track("a");
  pending_again.object_id = "d";
  pending_again.pending = PendingJump{};
  pending_again.pending->jump.od = od("d", burned_at(20 * kHour));
  pipeline.restore_track(pending_again);
  EXPECT_EQ(pipeline.pending_count(), 1u);
  EXPECT_TRUE(pipeline.flush_expired(start.epoch.plus_seconds(43 * kHour)).empty());
  ASSERT_EQ(pipeline.flush_expired(start.epoch.plus_seconds(45 * kHour)).size(), 1u);
  EXPECT_EQ(pipeline.pending_count(), 0u);
}

TEST_F(Confirmation, DuplicatesAreCountedAndOlderOdsCheckedAgainstTheHistory) {
  CatalogPipeline pipeline(config);
  for (int k = 0; k <= 4; ++k) {
    pipeline.ingest(od("6", at(6 * kHour * k)), "f");
  }
  const auto dup = pipeline.ingest(od("6", at(12 * kHour)), "f:dup");  // a history OD again
  ASSERT_EQ(dup.events.size(), 1u);
  EXPECT_EQ(dup.events[0].kind, "duplicate");
  EXPECT_EQ(pipeline.track("6")->duplicate_count, 1u);

  const auto late = pipeline.ingest(od("6", at(15 * kHour)), "f:late");
  ASSERT_EQ(late.events.size(), 1u);
  EXPECT_EQ(late.events[0].kind, "out-of-order");
  EXPECT_EQ(late.events[0].reason, "consistent-with-history");
  ASSERT_EQ(late.decisions.size(), 1u);
  EXPECT_EQ(late.decisions[0].comparison, "history");
  EXPECT_EQ(late.decisions[0].previous_epoch, at(12 * kHour).epoch);

  auto wrong = at(9 * kHour);
  wrong.position_m.x() += 5000.0;
  const auto bad_late = pipeline.ingest(od("6", wrong), "f:bad");
  ASSERT_EQ(bad_late.events.size(), 1u);
  EXPECT_EQ(bad_late.events[0].reason, "inconsistent-with-history");
  EXPECT_TRUE(bad_late.reports.empty());
  // The head never moves back.
  EXPECT_EQ(pipeline.track("6")->last_od.state.epoch, at(24 * kHour).epoch);
  EXPECT_EQ(pipeline.track("6")->accepted_count, 5u);
}

TEST_F(Confirmation, PendingJumpSurvivesARestartThroughTheStoredState) {
  config.refine_estimates = false;  // the stored state is the subject, not the estimate
  CatalogPipeline first(config);
  first.ingest(od("7", at(0)), "f:1");
  first.ingest(od("7", at(6 * kHour)), "f:2");
  first.ingest(od("7", burned_at(12 * kHour)), "f:3");
  const Track& stored = *first.track("7");
  ASSERT_TRUE(stored.pending);
  const std::string state = track_state_json(stored);
  // What the store keeps: the head, the count, and the JSON text.
  Track restored;
  restored.object_id = stored.object_id;
  restored.last_od = stored.last_od;
  restored.accepted_count = stored.accepted_count;
  restore_track_state(restored, nlohmann::json::parse(state), kTrackStateVersion);
  ASSERT_TRUE(restored.pending);
  EXPECT_EQ(restored.pending->jump.od.state.position_m, stored.pending->jump.od.state.position_m);
  EXPECT_EQ(restored.pending->report.report_id, stored.pending->report.report_id);
  EXPECT_EQ(restored.history.size(), stored.history.size());

  CatalogPipeline second(config);
  second.restore_track(restored);
  EXPECT_EQ(second.pending_count(), 1u);
  const auto confirm = second.ingest(od("7", burned_at(18 * kHour)), "f:4");
  ASSERT_EQ(confirm.reports.size(), 1u);
  EXPECT_TRUE(confirm.reports[0].confirmed);
  EXPECT_EQ(confirm.reports[0].report_id,
            make_report_id("7", at(6 * kHour).epoch, at(12 * kHour).epoch));

  // A pending jump that holds its next OD, and the fit through the jump OD, keeps both.
  Track holding = stored;
  holding.pending->next = TrackOd{od("7", at(15 * kHour)), std::nullopt, "f:held"};
  holding.pending->through_jump_od = holding.pending->report;
  holding.pending->through_jump_od->model = "impulsive-2";
  Track held;
  held.object_id = holding.object_id;
  held.last_od = holding.last_od;
  held.accepted_count = holding.accepted_count;
  restore_track_state(held, nlohmann::json::parse(track_state_json(holding)), kTrackStateVersion);
  ASSERT_TRUE(held.pending && held.pending->next && held.pending->through_jump_od);
  EXPECT_EQ(held.pending->next->od.state.epoch, at(15 * kHour).epoch);
  EXPECT_EQ(held.pending->next->origin, "f:held");
  EXPECT_EQ(held.pending->through_jump_od->model, "impulsive-2");
  EXPECT_EQ(held.pending->latest().od.state.epoch, at(15 * kHour).epoch);
  // A report waiting for its revision (Track::revisable) is kept too.
  Track revisable = stored;
  revisable.pending.reset();
  revisable.revisable = stored.pending->report;
  Track with_revision;
  with_revision.object_id = revisable.object_id;
  restore_track_state(with_revision, nlohmann::json::parse(track_state_json(revisable)),
                      kTrackStateVersion);
  ASSERT_TRUE(with_revision.revisable);
  EXPECT_EQ(with_revision.revisable->report_id, stored.pending->report.report_id);
  EXPECT_FALSE(held.revisable);
  // ... and with no OD after the held one, reports the fit through the jump OD at the end of
  // input (a held OD without one is a cross-tag: NextOdOnNeitherOrbitIsACrossTag).
  CatalogPipeline third(config);
  third.restore_track(held);
  const auto settled = third.finish();
  ASSERT_EQ(settled.size(), 1u);
  ASSERT_EQ(settled[0].reports.size(), 1u);
  EXPECT_TRUE(settled[0].events.empty());
  EXPECT_EQ(settled[0].reports[0].model, "impulsive-2");
  EXPECT_TRUE(settled[0].reports[0].confirmed);
  EXPECT_EQ(settled[0].reports[0].extensions["detection"]["confirmation"]["status"],
            "confirmed-second-impulse");
  EXPECT_EQ(third.track("7")->last_od.state.epoch, at(15 * kHour).epoch);
  EXPECT_FALSE(third.track("7")->pending);

  // A track stored before issue 4 (version 0, empty state) restores to its head alone.
  Track old;
  old.object_id = "7";
  old.last_od = stored.last_od;
  restore_track_state(old, nlohmann::json::object(), 0);
  EXPECT_FALSE(old.pending);
  EXPECT_TRUE(old.history.empty());
  EXPECT_THROW(restore_track_state(old, {{"version", 99}}, 99), std::invalid_argument);
}

TEST(TleTracks, ConsecutiveElementSetsAreComparedInSgp4Space) {
  // ISS (ZARYA), two sets a day apart as published (checksums not needed for the test).
  const io::TleParseOptions no_checksum{false};
  const auto first = io::parse_tle(
      "1 25544U 98067A   24001.50000000  .00016717  00000-0  30000-3 0  9990",
      "2 25544  51.6416 200.0000 0005000  90.0000 270.0000 15.50000000 10000", no_checksum);
  // The same mean elements 0.864 s later, the mean anomaly advanced by n dt: SGP4 puts both at
  // the same place to within metres (the J2 rates of node and perigee move it by < 10 m).
  constexpr double kDtDays = 1e-5;
  auto second = first;
  second.epoch_day_of_year += kDtDays;
  second.mean_anomaly_deg += first.mean_motion_revpd * kDtDays * 360.0;
  PipelineConfig config;
  CatalogPipeline pipeline(config);
  ASSERT_TRUE(pipeline.ingest_tle(first, "iss.tle:1").accepted);
  const auto step = pipeline.ingest_tle(second, "iss.tle:4");
  ASSERT_EQ(step.decisions.size(), 1u);
  const auto& decision = step.decisions[0];
  EXPECT_EQ(decision.object_id, "25544");
  EXPECT_EQ(decision.test.test, "tle-sgp4");
  EXPECT_EQ(decision.verdict, "consistent");
  ASSERT_TRUE(decision.tle);
  EXPECT_NEAR(decision.tle->gap_days, kDtDays, 1e-9);
  EXPECT_LT(decision.tle->position_residual_rtn_m.norm(), 30.0);
  EXPECT_LT(std::abs(decision.tle->semi_major_axis_jump_m), 0.1);
  ASSERT_TRUE(pipeline.track("25544")->last_tle);
  EXPECT_EQ(pipeline.track("25544")->last_tle->epoch_day_of_year, second.epoch_day_of_year);
  // A 0.1 deg plane change is a jump, driven by the inclination.
  auto plane_change = second;
  plane_change.epoch_day_of_year += kDtDays;
  plane_change.mean_anomaly_deg += first.mean_motion_revpd * kDtDays * 360.0;
  plane_change.inclination_deg += 0.1;
  const auto jump = pipeline.ingest_tle(plane_change, "iss.tle:7");
  ASSERT_EQ(jump.decisions.size(), 1u);
  EXPECT_EQ(jump.decisions[0].verdict, "jump-pending");
  EXPECT_NE(jump.decisions[0].test.driver.find("inclination"), std::string::npos);
  // Reported at the end of input: its dv is the mean-element (Gauss) estimate, v di for a plane
  // change (tle_delta_v.hpp), not the orbit-intersection impulse.
  const auto end = pipeline.finish();
  ASSERT_EQ(end.size(), 1u);
  ASSERT_EQ(end[0].reports.size(), 1u);
  const auto& report = end[0].reports[0];
  EXPECT_EQ(report.fit.method, maneuver::kTleMeanElementMethod);
  const double a_m = astro::Sgp4(io::to_sgp4_elements(first)).semi_major_axis_er() *
                     astro::sgp4_wgs72::kEarthRadius_km * 1e3;
  const double v_mps = std::sqrt(astro::sgp4_wgs72::kMu_km3s2 * 1e9 / a_m);
  const double expected_mps = v_mps * 0.1 * std::numbers::pi / 180.0;  // 13.4 m/s
  ASSERT_EQ(report.burns.size(), 1u);
  EXPECT_NEAR(report.burns[0].dv_rtn_mps.z(), expected_mps, 0.01 * expected_mps);
  EXPECT_NEAR(report.dv_total_mps, expected_mps, 0.02 * expected_mps);
  EXPECT_TRUE(report.extensions.at("detection").contains("orbit_intersection_dv_mps"));
}

// A settling chain (TleJumpSettings::settling_days) is timed from its first jump set, not from
// the last set before the jump: the burn lies somewhere in the gap before the jump set, and the
// catalog's fits straddle it for days after that set whatever the gap was (Fengyun-2F
// 2015-01-19 -> 22 -> 23: a 3-day gap, then the fit still moving, was two reports).
TEST(TleTracks, ASettlingChainIsTimedFromItsFirstJumpSet) {
  const io::TleParseOptions no_checksum{false};
  const auto base = io::parse_tle(
      "1 25544U 98067A   24001.50000000  .00000000  00000-0  00000-0 0  9990",
      "2 25544  51.6416 200.0000 0005000  90.0000 270.0000 15.50000000 10000", no_checksum);
  // Only the mean-element tests decide here: no drag (B* = 0, ndot = 0), so the mean a and i of
  // a set are its epoch's, and the SGP4-space position test is switched off by huge sigmas
  // (the sets below keep the mean anomaly of the base set, so their positions are arbitrary).
  PipelineConfig config;
  config.tle.near_earth.position_rtn_m = Eigen::Vector3d::Constant(1e12);
  config.refine_estimates = false;
  // A set at day-of-year `day` with its mean a raised by `raised_m` (a ~ n^(-2/3)).
  auto set_at = [&base](double day, double raised_m) {
    auto tle = base;
    tle.epoch_day_of_year = day;
    const double a_m = astro::Sgp4(io::to_sgp4_elements(base)).semi_major_axis_er() *
                       astro::sgp4_wgs72::kEarthRadius_km * 1e3;
    tle.mean_motion_revpd = base.mean_motion_revpd * std::pow(1.0 + raised_m / a_m, -1.5);
    return tle;
  };
  // Quiet sets a day apart up to day 3.5; the first jump set 2.5 days later (+1 km), a second
  // jump 2 days after it (+1 km more: it continues neither orbit, 4.5 days after the last quiet
  // set but 2 after the first jump set), then a set that continues it.
  auto run = [&](const PipelineConfig& pipeline_config) {
    CatalogPipeline pipeline(pipeline_config);
    std::vector<io::ManeuverReport> reports;
    int line = 1;
    for (const auto& [day, raised_m] : std::vector<std::pair<double, double>>{
             {1.5, 0.0}, {2.5, 0.0}, {3.5, 0.0}, {6.0, 1000.0}, {8.0, 2000.0}, {9.0, 2000.0}}) {
      const auto step = pipeline.ingest_tle(set_at(day, raised_m), fmt::format("s.tle:{}", line));
      line += 3;
      EXPECT_TRUE(step.accepted);
      reports.insert(reports.end(), step.reports.begin(), step.reports.end());
    }
    for (const auto& step : pipeline.finish()) {
      reports.insert(reports.end(), step.reports.begin(), step.reports.end());
    }
    return reports;
  };
  const auto chained = run(config);
  ASSERT_EQ(chained.size(), 1u);
  const auto& report = chained[0];
  EXPECT_TRUE(report.confirmed);
  EXPECT_EQ(report.detected_before, set_at(3.5, 0.0).epoch());
  EXPECT_EQ(report.detected_after, set_at(8.0, 0.0).epoch());
  const auto& settling = report.extensions.at("detection").at("settling");
  EXPECT_EQ(settling.at("sets"), 2);
  // The whole change: 2 km of mean a, dv = (v / 2) da / a (tle_delta_v.hpp), ~1.1 m/s.
  const double a_m = astro::Sgp4(io::to_sgp4_elements(base)).semi_major_axis_er() *
                     astro::sgp4_wgs72::kEarthRadius_km * 1e3;
  const double v_mps = std::sqrt(astro::sgp4_wgs72::kMu_km3s2 * 1e9 / a_m);
  EXPECT_NEAR(report.dv_total_mps, 0.5 * v_mps * 2000.0 / a_m, 0.02);
  // With a window shorter than the second jump's 2 days, the two jumps are two reports.
  PipelineConfig short_window = config;
  short_window.tle.settling_days = 1.5;
  EXPECT_EQ(run(short_window).size(), 2u);
}

// The two tangential burns of a TLE pair (tle_tangential_pair) lie inside the gap of the two sets
// that bound them, whatever the phase: a geostationary gap of 22.8 h is shorter than one
// revolution, so "half a revolution from the orbit-intersection epoch" may leave it (Fengyun-2F
// 2017-07-15: a burn 9.7 h before the gap's first set).
TEST(TleTracks, TheBurnsOfATangentialPairLieInsideTheirGap) {
  const io::TleParseOptions no_checksum{false};
  const auto base = io::parse_tle(
      "1 38049U 12002A   24001.50000000  .00000000  00000-0  00000-0 0  9990",
      "2 38049   2.5000 100.0000 0005000  90.0000 270.0000  1.00270000 10000", no_checksum);
  PipelineConfig config;  // as ASettlingChainIsTimedFromItsFirstJumpSet: mean elements decide
  config.tle.deep_space.position_rtn_m = Eigen::Vector3d::Constant(1e12);
  config.refine_estimates = false;
  const double a_m = astro::Sgp4(io::to_sgp4_elements(base)).semi_major_axis_er() *
                     astro::sgp4_wgs72::kEarthRadius_km * 1e3;
  int pairs = 0;
  for (int phase = 0; phase < 8; ++phase) {
    auto quiet = base;
    quiet.arg_perigee_deg = 45.0 * phase;
    quiet.mean_anomaly_deg = std::fmod(270.0 + 40.0 * phase, 360.0);
    // +20 km of mean a, and the eccentricity vector turned by 11 deg: |de| = 9.6e-5, a fifth of
    // |da| / a = 4.7e-4, so one burn cannot explain the sets and two burns are reported.
    auto raised = quiet;
    raised.mean_motion_revpd = quiet.mean_motion_revpd * std::pow(1.0 + 20e3 / a_m, -1.5);
    raised.arg_perigee_deg = quiet.arg_perigee_deg + 11.0;
    CatalogPipeline pipeline(config);
    std::vector<io::ManeuverReport> reports;
    int line = 1;
    for (const auto& [day, tle] : std::vector<std::pair<double, io::Tle>>{
             {1.5, quiet}, {2.5, quiet}, {3.5, quiet}, {4.45, raised}, {5.45, raised}}) {
      auto set = tle;
      set.epoch_day_of_year = day;
      const auto step = pipeline.ingest_tle(set, fmt::format("geo.tle:{}", line));
      line += 3;
      reports.insert(reports.end(), step.reports.begin(), step.reports.end());
    }
    ASSERT_EQ(reports.size(), 1u) << "phase " << phase;
    const auto& report = reports[0];
    EXPECT_EQ(report.model, "impulsive-2") << "phase " << phase;
    pairs += report.burns.size() == 2 ? 1 : 0;
    for (const auto& burn : report.burns) {
      EXPECT_GE(burn.start, report.detected_before) << "phase " << phase;
      EXPECT_LE(burn.start, report.detected_after) << "phase " << phase;
    }
    if (report.burns.size() == 2) {
      // Half a revolution apart, where the eccentricity change put them on the orbit; closer by
      // at most the part of the revolution the gap misses, when burn 2 had to go to its edge.
      const double period_s = 86400.0 / quiet.mean_motion_revpd;
      const double missed_s =
          period_s - report.detected_after.seconds_since(report.detected_before);
      const double separation_s = report.burns[1].start.seconds_since(report.burns[0].start);
      EXPECT_GT(separation_s, 0.5 * period_s - missed_s - 1.0) << "phase " << phase;
      EXPECT_LT(separation_s, 0.5 * period_s + 1.0) << "phase " << phase;
    }
  }
  EXPECT_EQ(pairs, 8);
}

}  // namespace
}  // namespace argus::pipeline

namespace argus::pipeline {
namespace {

TEST(PipelineConfigYaml, TheExampleConfigParsesToTheDefaults) {
  // deploy/argusd.example.yaml lists every key with its default: reading it must change nothing.
  const auto config =
      load_pipeline_config_file(std::string(ARGUS_SOURCE_DIR) + "/deploy/argusd.example.yaml");
  const PipelineConfig defaults;
  EXPECT_EQ(config.test.force_model, defaults.test.force_model);
  EXPECT_EQ(config.test.false_alarm_probability, defaults.test.false_alarm_probability);
  EXPECT_EQ(config.confirm, defaults.confirm);
  EXPECT_EQ(config.pending_timeout_s, defaults.pending_timeout_s);
  EXPECT_EQ(config.history_length, defaults.history_length);
  EXPECT_EQ(config.max_burn_revolutions, defaults.max_burn_revolutions);
  EXPECT_EQ(config.radial_thrust_prior_odds, defaults.radial_thrust_prior_odds);
  EXPECT_EQ(config.revise_with_next_od, defaults.revise_with_next_od);
  EXPECT_FALSE(parse_pipeline_config(YAML::Load("revise_with_next_od: false")).revise_with_next_od);
  EXPECT_THROW(parse_pipeline_config(YAML::Load("revise_with_next_od: sometimes")),
               std::invalid_argument);
  for (const auto regime : {maneuver::OrbitRegime::Leo, maneuver::OrbitRegime::Meo,
                            maneuver::OrbitRegime::Geo, maneuver::OrbitRegime::Heo}) {
    const auto& a = config.test.noise(regime);
    const auto& b = defaults.test.noise(regime);
    EXPECT_EQ(a.od_position_sigma_rtn_m, b.od_position_sigma_rtn_m);
    EXPECT_EQ(a.od_velocity_sigma_rtn_mps, b.od_velocity_sigma_rtn_mps);
    EXPECT_EQ(a.unmodelled_accel_sigma_rtn_mps2, b.unmodelled_accel_sigma_rtn_mps2);
  }
  for (const auto* sigmas : {&config.tle.near_earth, &config.tle.deep_space}) {
    const auto& d =
        sigmas == &config.tle.near_earth ? defaults.tle.near_earth : defaults.tle.deep_space;
    EXPECT_EQ(sigmas->position_rtn_m, d.position_rtn_m);
    EXPECT_EQ(sigmas->position_growth_rtn_m_per_day, d.position_growth_rtn_m_per_day);
    EXPECT_EQ(sigmas->semi_major_axis_m, d.semi_major_axis_m);
    EXPECT_EQ(sigmas->inclination_deg, d.inclination_deg);
  }
  EXPECT_EQ(config.tle.false_alarm_probability, defaults.tle.false_alarm_probability);
  EXPECT_EQ(config.tle.settling_days, defaults.tle.settling_days);
}

TEST(PipelineConfigYaml, TleSettlingDaysIsReadAndANegativeOneRefused) {
  EXPECT_EQ(parse_pipeline_config(YAML::Load("tle: {settling_days: 0}")).tle.settling_days, 0.0);
  EXPECT_EQ(parse_pipeline_config(YAML::Load("tle: {settling_days: 2.5}")).tle.settling_days, 2.5);
  try {
    parse_pipeline_config(YAML::Load("tle: {settling_days: -1}"));
    ADD_FAILURE() << "a negative settling_days was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pipeline.tle.settling_days"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace argus::pipeline
