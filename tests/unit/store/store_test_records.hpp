#pragma once
// Sample records for the store tests (tests/unit/store): every field set, values chosen to be
// exact in binary and decimal, so that a round trip can be compared bit for bit.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "argus/io/records.hpp"

namespace argus::store::testing_records {

// 2026-03-01T12:00:00 UTC as TAI ns since J2000: 9556 days after 2000-01-01T12:00 plus the 5
// leap seconds added since (TAI-UTC 32 s -> 37 s). Only needs to be a plausible epoch here.
inline constexpr std::int64_t kBaseTaiNs = (9556LL * 86400 + 5) * 1'000'000'000LL;
inline constexpr std::int64_t kHourNs = 3600LL * 1'000'000'000LL;

inline astro::Epoch at_hours(double hours) {
  // Whole microseconds: the JSON epochs are written to the microsecond.
  return astro::Epoch::from_tai_ns(kBaseTaiNs +
                                   static_cast<std::int64_t>(std::llround(hours * 3600e6)) * 1000);
}

inline io::StateRecord make_state(const std::string& object_id, astro::Epoch epoch) {
  io::StateRecord s;
  s.object_id = object_id;
  s.frame = astro::Frame::GCRF;
  s.state.epoch = epoch;
  s.state.position_m = Eigen::Vector3d(6778137.0, -1250.5, 3000.25);
  s.state.velocity_mps = Eigen::Vector3d(-1.5, 7668.5, 12.125);
  astro::Matrix6d covariance = astro::Matrix6d::Zero();
  for (int i = 0; i < 6; ++i) {
    covariance(i, i) = i < 3 ? 100.0 : 0.25;
  }
  covariance(1, 0) = covariance(0, 1) = 4.0;
  s.covariance = covariance;
  s.drag_m2kg = 0.0125;
  s.srp_m2kg = 0.015625;
  s.source = "unit-test";
  return s;
}

inline io::ManeuverReport make_report(const std::string& report_id, const std::string& object_id,
                                      double after_hours, const std::string& model, double dv_mps) {
  io::ManeuverReport r;
  r.report_id = report_id;
  r.object_id = object_id;
  r.detected_before = at_hours(after_hours - 1.5);
  r.detected_after = at_hours(after_hours);
  r.model = model;
  io::Burn burn;
  burn.start = at_hours(after_hours - 0.75);
  burn.duration_s = model.starts_with("lowthrust") ? 600.0 : 0.0;
  burn.dv_rtn_mps = Eigen::Vector3d(0.0, dv_mps, 0.0);
  if (burn.duration_s > 0) {
    burn.accel_mps2 = dv_mps / burn.duration_s;
  }
  burn.sigma.dv_rtn_mps = Eigen::Vector3d(0.01, 0.02, 0.03);
  burn.sigma.start_s = 2.5;
  r.burns.push_back(burn);
  r.dv_total_mps = dv_mps;
  r.fit.chi2_before = 1234.5;
  r.fit.chi2_after = 5.75;
  r.fit.iterations = 7;
  r.fit.method = "velocity-difference-at-epoch";
  r.alternatives.push_back({"impulsive-2", dv_mps * 1.25, 6.5});
  r.post_state.frame = astro::Frame::GCRF;
  r.post_state.state = make_state(object_id, r.detected_after).state;
  r.post_state.covariance = make_state(object_id, r.detected_after).covariance;
  r.confirmed = true;
  r.extensions = {{"detection", {{"mahalanobis", 42.5}, {"threshold", 25.0}}}};
  return r;
}

inline std::vector<std::string> ids_of(const std::vector<io::ManeuverReport>& reports) {
  std::vector<std::string> ids;
  ids.reserve(reports.size());
  for (const auto& r : reports) {
    ids.push_back(r.report_id);
  }
  return ids;
}

}  // namespace argus::store::testing_records
