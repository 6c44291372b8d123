#pragma once
// Deterministic records for the bus tests, shared by the test executable and its peer process
// (bus_test_peer.cpp), so that what one side writes the other can check bit by bit.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "argus/io/records.hpp"

namespace argus::bus::testing {

// A finite double drawn from all 2^64 bit patterns (subnormals, -0.0, huge and tiny values
// included): conversions must carry every one of them unchanged.
inline double any_finite(std::mt19937_64& rng) {
  for (;;) {
    const double value = std::bit_cast<double>(rng());
    if (std::isfinite(value)) {
      return value;
    }
  }
}

inline astro::Matrix6d any_symmetric(std::mt19937_64& rng) {
  astro::Matrix6d m;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j <= i; ++j) {
      m(i, j) = any_finite(rng);
      m(j, i) = m(i, j);
    }
    m(i, i) = std::abs(m(i, i));  // variances are non-negative
  }
  return m;
}

inline std::string object_id_of(int object) {
  return "9" + std::to_string(10000 + object);
}

// OD number `sequence` of object `object`: all members set, values from the whole double range.
inline io::StateRecord make_state(int object, int sequence) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(object) * 1000003u +
                      static_cast<std::uint64_t>(sequence));
  io::StateRecord r;
  r.object_id = object_id_of(object);
  r.frame = static_cast<astro::Frame>((object + sequence) % 4);
  r.epoch_scale = static_cast<astro::TimeScale>((object + 2 * sequence) % 4);
  r.state.epoch = astro::Epoch::from_tai_ns(static_cast<std::int64_t>(rng()));
  for (int i = 0; i < 3; ++i) {
    r.state.position_m[i] = any_finite(rng);
    r.state.velocity_mps[i] = any_finite(rng);
  }
  if (sequence % 3 != 2) {  // some without covariance
    r.covariance = any_symmetric(rng);
  }
  if (sequence % 2 == 0) {
    r.drag_m2kg = any_finite(rng);
  }
  if (sequence % 4 != 3) {
    r.srp_m2kg = any_finite(rng);
  }
  r.source = "peer od " + std::to_string(object) + "/" + std::to_string(sequence);
  r.od_sequence = static_cast<std::uint64_t>(sequence) + 1;
  return r;
}

// Report number `index`: realistic magnitudes (io's JSON text form must accept them), with
// non-round values so that any rounding shows; fit.method and an extension member travel only
// in report_json.
inline io::ManeuverReport make_report(int index) {
  std::mt19937_64 rng(777u + static_cast<std::uint64_t>(index));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const astro::Epoch base = astro::Epoch::from_tai_ns(
      825'000'000'000'000'000 + static_cast<std::int64_t>(index) * 3'600'000'000'123);
  io::ManeuverReport r;
  r.report_id = "rpt-" + std::to_string(index) + "-" + std::to_string(rng() % 100000);
  r.object_id = object_id_of(index);
  r.detected_before = base;
  r.detected_after = astro::Epoch::from_tai_ns(base.tai_ns() + 5'400'000'000'007);
  r.model = index % 2 == 0 ? "impulsive-1" : "lowthrust-2";
  const int burn_count = index % 2 == 0 ? 1 : 2;
  for (int b = 0; b < burn_count; ++b) {
    io::Burn burn;
    burn.start = astro::Epoch::from_tai_ns(base.tai_ns() + 1'000'000'003 * (b + 1));
    burn.duration_s = index % 2 == 0 ? 0.0 : 600.0 + unit(rng);
    burn.dv_rtn_mps = {unit(rng) * 0.1, 1.0 + unit(rng), -0.0};
    if (index % 2 == 1) {
      burn.accel_mps2 = 1.7e-3 + 1e-5 * unit(rng);
      burn.sigma.start_s = 2.0 + unit(rng);
      burn.sigma.duration_s = 3.0 + unit(rng);
      burn.sigma.accel_mps2 = 1e-6 * (1.5 + unit(rng));
    }
    burn.sigma.dv_rtn_mps = Eigen::Vector3d(1e-3 + 1e-4 * unit(rng), 2e-3, 3e-3 + 1e-4 * unit(rng));
    if (index % 4 != 3) {  // absent in some, as in a rank-deficient fit
      burn.sigma.dv_mps = 2e-3 + 1e-4 * unit(rng);
    }
    r.burns.push_back(burn);
  }
  r.dv_total_mps = 1.0 + unit(rng);
  if (index % 3 != 1) {  // absent in some, as in a fit without a covariance
    r.sigma.dv_total_mps = 2.5e-3 + 1e-4 * unit(rng);
  }
  r.fit.chi2_before = 1234.5 + unit(rng);
  r.fit.chi2_after = 5.25 + unit(rng);
  r.fit.iterations = 7 + index;
  r.fit.method = "velocity-difference-at-epoch";
  for (int a = 0; a < 3; ++a) {
    r.alternatives.push_back(
        {a == 0 ? "impulsive-2" : "lowthrust-1", 1.5 + unit(rng), 10.0 + unit(rng)});
  }
  r.post_state.frame = astro::Frame::GCRF;
  r.post_state.state.epoch = r.detected_after;
  r.post_state.state.position_m = {7000e3 + 1e3 * unit(rng), -1234.5678 + unit(rng),
                                   3e5 * unit(rng)};
  r.post_state.state.velocity_mps = {1.0 + unit(rng), 7500.0 + unit(rng), 0.5 * unit(rng)};
  if (index % 3 != 1) {
    astro::Matrix6d c = astro::Matrix6d::Zero();
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j <= i; ++j) {
        c(i, j) = (i == j ? 10.0 : 0.1) * (1.5 + unit(rng));
        c(j, i) = c(i, j);
      }
    }
    r.post_state.covariance = c;
  }
  r.confirmed = index % 4 != 3;
  r.extensions = nlohmann::json::object();
  r.extensions["detection"] = {{"statistic", 42.5 + index}, {"threshold", 22.46}};
  return r;
}

inline io::TrackEvent make_event(int index) {
  io::TrackEvent e;
  e.object_id = index % 5 == 4 ? "" : object_id_of(index % 3);
  if (index % 2 == 0) {
    e.epoch = astro::Epoch::from_tai_ns(825'000'000'000'000'000 + index);
  }
  e.kind = index % 3 == 0 ? "rejected" : "outlier";
  e.reason = index % 3 == 0 ? "non-finite" : "mahalanobis";
  e.detail = "event " + std::to_string(index) + ": position_km[1] = nan";
  e.source = "states.jsonl:" + std::to_string(index + 1);
  return e;
}

}  // namespace argus::bus::testing
