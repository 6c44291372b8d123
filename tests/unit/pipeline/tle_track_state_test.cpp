// A TLE track's noise window (the residuals of its last consistent pairs, whose robust
// statistics set the object's thresholds) persists with the track's stored state.
#include <gtest/gtest.h>

#include "argus/pipeline/catalog_pipeline.hpp"

namespace argus::pipeline {
namespace {

Track track_with_window() {
  Track track;
  track.object_id = "36508";
  track.accepted_count = 12;
  for (int k = 0; k < 12; ++k) {
    track.tle_residuals.push_back(
        {1.0 + 0.1 * k, 0.3 * k - 1.0 / 3.0, 1e-5 / (k + 1), {10.0 / 3.0, -50.0 * k, 0.1}});
  }
  return track;
}

TEST(TleTrackState, TheNoiseWindowRoundTripsBitForBit) {
  const Track stored = track_with_window();
  const nlohmann::json state = nlohmann::json::parse(track_state_json(stored));
  EXPECT_EQ(state.at("version").get<int>(), kTrackStateVersion);
  Track restored;
  restored.object_id = stored.object_id;
  restore_track_state(restored, state, kTrackStateVersion);
  ASSERT_EQ(restored.tle_residuals.size(), stored.tle_residuals.size());
  for (std::size_t k = 0; k < stored.tle_residuals.size(); ++k) {
    const auto& a = stored.tle_residuals[k];
    const auto& b = restored.tle_residuals[k];
    EXPECT_EQ(a.gap_days, b.gap_days);
    EXPECT_EQ(a.semi_major_axis_jump_m, b.semi_major_axis_jump_m);
    EXPECT_EQ(a.inclination_jump_deg, b.inclination_jump_deg);
    EXPECT_EQ(a.position_residual_rtn_m, b.position_residual_rtn_m);
  }
}

TEST(TleTrackState, AVersionOneStateRestoresWithAnEmptyWindow) {
  // Version 1 (before the noise window): the same layout without "tle_residuals".
  nlohmann::json state = nlohmann::json::parse(track_state_json(track_with_window()));
  state.erase("tle_residuals");
  state["version"] = 1;
  Track restored = track_with_window();
  restore_track_state(restored, state, 1);
  EXPECT_TRUE(restored.tle_residuals.empty());
  EXPECT_TRUE(restored.history.empty());
  // A window entry that is not six numbers is an unreadable state, not a silent default.
  nlohmann::json broken = nlohmann::json::parse(track_state_json(track_with_window()));
  broken["tle_residuals"][0] = {1.0, 2.0};
  Track target;
  EXPECT_THROW(restore_track_state(target, broken, kTrackStateVersion), std::invalid_argument);
  EXPECT_THROW(restore_track_state(target, broken, 3), std::invalid_argument);
}

}  // namespace
}  // namespace argus::pipeline
