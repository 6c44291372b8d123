#pragma once
// The contract-level records of Argus: one orbit determination (OD) state, one maneuver report,
// one track event. They mirror the JSON Lines of DESIGN.md and the DDS topics of proto/argus.idl;
// codecs (state_jsonl.hpp, report_jsonl.hpp, and libs/bus for DDS) translate them, and the
// pipeline computes on them. All quantities are SI internally (m, m/s, s); text edges use km.
#include <Eigen/Dense>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "argus/astro/state.hpp"
#include "argus/astro/time.hpp"

namespace argus::io {

// Bounds shared by every codec (the DDS key is string<64>).
inline constexpr std::size_t kMaxObjectIdLength = 64;

// One orbit determination of one object.
struct StateRecord {
  std::string object_id;
  astro::Frame frame = astro::Frame::GCRF;
  astro::CartesianState state;                // SI, expressed in `frame`
  std::optional<astro::Matrix6d> covariance;  // of (x,y,z,vx,vy,vz), SI (m^2, m^2/s, m^2/s^2)
  std::optional<double> drag_m2kg;            // Cd*A/m as estimated by the OD
  std::optional<double> srp_m2kg;             // Cr*A/m
  std::string source;
  std::uint64_t od_sequence = 0;                         // producer's sequence number (0 = unknown)
  astro::TimeScale epoch_scale = astro::TimeScale::UTC;  // the scale the epoch arrived in
};

// 1-sigma uncertainties of one burn's parameters; absent when not estimated.
struct BurnSigma {
  std::optional<double> start_s;
  std::optional<double> duration_s;
  std::optional<Eigen::Vector3d> dv_rtn_mps;
  // Of |dv|, with the correlations between the components (which the three values above lack).
  // JSON only: the DDS type's typed fields do not carry it; its report_json does.
  std::optional<double> dv_mps;
  std::optional<double> accel_mps2;
};

struct Burn {
  astro::Epoch start;       // impulse epoch, or ignition of a finite burn
  double duration_s = 0.0;  // 0 for an impulse
  Eigen::Vector3d dv_rtn_mps = Eigen::Vector3d::Zero();  // RTN of the state at burn start
  std::optional<double> accel_mps2;                      // thrust acceleration, finite burns
  BurnSigma sigma;
};

// 1-sigma uncertainties of the report's totals; absent when not estimated.
struct ReportSigma {
  // Of dv_total_mps, with the correlations between the burns (two arcs that share one orbit
  // change trade dv against each other), which the burns' sigma.dv_mps in quadrature lack.
  // JSON only, like BurnSigma::dv_mps.
  std::optional<double> dv_total_mps;
};

struct FitStatistics {
  double chi2_before = 0.0;  // of the prediction without a maneuver
  double chi2_after = 0.0;   // with the estimated maneuver
  int iterations = 0;
  std::string method;  // how the burns were obtained, e.g. "velocity-difference-at-epoch"
};

struct ModelAlternative {
  std::string model;
  double dv_total_mps = 0.0;
  double chi2 = 0.0;
};

// The orbit after the last burn, for re-acquisition by a tracking pipeline.
struct PostState {
  astro::Frame frame = astro::Frame::GCRF;
  astro::CartesianState state;
  std::optional<astro::Matrix6d> covariance;
};

struct ManeuverReport {
  std::string report_id;  // deterministic: the same input yields the same id
  std::string object_id;
  astro::Epoch detected_before;  // epoch of the OD before the jump
  astro::Epoch detected_after;   // epoch of the OD after the jump
  std::string model;             // "impulsive-1" | "impulsive-2" | "lowthrust-1" | "lowthrust-2"
  std::vector<Burn> burns;
  double dv_total_mps = 0.0;  // sum of |dv| over the burns
  ReportSigma sigma;
  FitStatistics fit;
  std::vector<ModelAlternative> alternatives;
  PostState post_state;
  bool confirmed = true;  // false: reported before a following OD could confirm the jump
  // Extension members of the JSON report that this struct does not model ("detection",
  // "reentry", ...). Kept verbatim so that a report read and written again loses nothing.
  nlohmann::json extensions = nlohmann::json::object();
};

// Something operators should know about a track: a rejected OD, an outlier, a cross-tag...
struct TrackEvent {
  std::string object_id;              // may be empty when the input did not say
  std::optional<astro::Epoch> epoch;  // of the OD concerned, when known
  std::string kind;                   // "rejected" | "duplicate" | "outlier" | "cross-tag" | "lost"
  std::string reason;                 // machine-readable code, e.g. "non-finite", "unknown-frame"
  std::string detail;                 // human-readable, with the offending value
  std::string source;                 // where the input came from (file:line, DDS, ...)
};

}  // namespace argus::io
