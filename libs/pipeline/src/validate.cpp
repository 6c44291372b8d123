#include "argus/pipeline/validate.hpp"

#include <fmt/format.h>

#include <cmath>

namespace argus::pipeline {
namespace {

constexpr double kMinGeocentricDistance_m = 6.0e6;
constexpr double kMaxGeocentricDistance_m = 2.0e9;
constexpr double kMaxSpeed_mps = 20'000.0;

bool all_finite(const Eigen::Vector3d& v) {
  return v.allFinite();
}

}  // namespace

bool has_utc_date(astro::Epoch epoch) {
  try {
    static_cast<void>(epoch.to_utc_iso());
    return true;
  } catch (const astro::TimeError&) {
    return false;
  }
}

std::optional<Rejection> validate_state(const io::StateRecord& record) {
  if (record.object_id.empty()) {
    return Rejection{"empty-object-id", "object_id is empty"};
  }
  if (record.object_id.size() > io::kMaxObjectIdLength) {
    return Rejection{"object-id-too-long",
                     fmt::format("object_id has {} bytes, at most {} allowed",
                                 record.object_id.size(), io::kMaxObjectIdLength)};
  }
  const auto& s = record.state;
  // Every record Argus stores or publishes states its OD's epoch in UTC, which exists from
  // 1960 to the end of astro's date range: an epoch outside (a garbage or zeroed epoch_tai_ns
  // from a producer) is refused here, not discovered when the store cannot write it.
  if (!has_utc_date(s.epoch)) {
    return Rejection{"bad-epoch", fmt::format("epoch {} ns TAI from J2000 has no UTC date "
                                              "(before 1960 or beyond the supported years)",
                                              s.epoch.tai_ns())};
  }
  if (!all_finite(s.position_m)) {
    return Rejection{"non-finite", fmt::format("position_m = [{}, {}, {}]", s.position_m.x(),
                                               s.position_m.y(), s.position_m.z())};
  }
  if (!all_finite(s.velocity_mps)) {
    return Rejection{"non-finite", fmt::format("velocity_mps = [{}, {}, {}]", s.velocity_mps.x(),
                                               s.velocity_mps.y(), s.velocity_mps.z())};
  }
  const double r = s.position_m.norm();
  if (r < kMinGeocentricDistance_m || r > kMaxGeocentricDistance_m) {
    return Rejection{
        "implausible-state",
        fmt::format("geocentric distance {:.3f} km outside [{:.0f}, {:.0f}] km", r / 1e3,
                    kMinGeocentricDistance_m / 1e3, kMaxGeocentricDistance_m / 1e3)};
  }
  const double v = s.velocity_mps.norm();
  if (v > kMaxSpeed_mps) {
    return Rejection{"implausible-state", fmt::format("speed {:.3f} km/s above {:.0f} km/s",
                                                      v / 1e3, kMaxSpeed_mps / 1e3)};
  }
  for (const auto& [name, value] :
       {std::pair{"drag_m2kg", record.drag_m2kg}, std::pair{"srp_m2kg", record.srp_m2kg}}) {
    if (value && (!std::isfinite(*value) || *value < 0.0)) {
      return Rejection{"bad-value", fmt::format("{} = {} (must be finite and >= 0)", name, *value)};
    }
  }
  if (record.covariance) {
    const auto& c = *record.covariance;
    if (!c.allFinite()) {
      return Rejection{"non-finite", "covariance has a non-finite element"};
    }
    for (int i = 0; i < 6; ++i) {
      if (c(i, i) < 0.0) {
        return Rejection{
            "bad-covariance",
            fmt::format("covariance diagonal element {} is negative ({})", i, c(i, i))};
      }
    }
  }
  return std::nullopt;
}

}  // namespace argus::pipeline
