#pragma once
// The checks every backend applies to a ResidualRecord before writing it, so that both refuse
// the same records with the same words (the schemas' CHECKs back them up).
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "argus/store/store.hpp"

namespace argus::store::detail {

// Why `r` cannot be stored (naming the first offending field), or nullopt when it can: an empty key
// or verdict (a residual that could never be found or says nothing), a NaN (no ordering, no plot),
// or a negative distance, threshold or residual norm (each is a norm: >= 0 by construction).
// +infinity is kept: it is what a singular residual covariance gives (maneuver/jump_test.cpp).
inline std::optional<std::string> residual_refusal(const ResidualRecord& r) {
  if (r.object_id.empty()) {
    return "residual with an empty object_id";
  }
  if (r.comparison.empty()) {
    return "residual with an empty comparison";
  }
  if (r.verdict.empty()) {
    return "residual with an empty verdict";
  }
  const std::pair<double, const char*> norms[] = {
      {r.distance_sigma, "distance_sigma"},
      {r.threshold_sigma, "threshold_sigma"},
      {r.position_residual_m, "position_residual_m"},
      {r.velocity_residual_mps, "velocity_residual_mps"}};
  for (const auto& [value, name] : norms) {
    if (std::isnan(value)) {
      return std::string("residual ") + name + " is NaN";
    }
    if (value < 0.0) {
      return std::string("residual ") + name + " is negative";
    }
  }
  return std::nullopt;
}

}  // namespace argus::store::detail
