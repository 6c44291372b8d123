#pragma once
// Settings of the catalog pipeline, shared by argusd and `argus detect` (one code path). Every
// setting has a default; `pipeline:` in argusd.yaml overrides them (see
// deploy/argusd.example.yaml, which documents each key).
#include <cstddef>
#include <string>

#include "argus/astro/force_model.hpp"
#include "argus/astro/propagator.hpp"
#include "argus/maneuver/jump_test.hpp"
#include "argus/maneuver/tle_jump.hpp"

namespace YAML {  // NOLINT(readability-identifier-naming): yaml-cpp's namespace
class Node;
}

namespace argus::pipeline {

struct PipelineConfig {
  astro::IntegratorSettings integrator;
  // The statistical test: false-alarm probability per OD pair, dynamics (nullopt = the orbit
  // regime's: `force_model: auto`), per-regime OD sigmas and process noise.
  maneuver::StatisticalTestSettings test;
  // The TLE-to-TLE test (SGP4 space, mean semi-major axis and inclination jumps).
  maneuver::TleJumpSettings tle;
  // Confirmation by the next OD. true: a jump is held as pending until the object's next OD
  // says whether it was a maneuver (the next OD continues the post-jump orbit), an outlier (it
  // continues the old track) or a cross-tag (neither); the report comes one OD later but an
  // outlier OD never becomes a maneuver report. false (`--no-confirm`): every jump is reported
  // at once, unconfirmed; faster, but each bad OD is reported as a maneuver.
  bool confirm = true;
  // A pending jump with no OD of its object for this long (in OD time: the newest epoch the
  // pipeline has seen) is reported as an unconfirmed maneuver. 3 days: longer than the usual OD
  // or TLE cadence of a tracked object, short enough that a report is not held for a week.
  double pending_timeout_s = 3.0 * 86400.0;
  // ODs kept per track (besides the head) to check ODs that arrive out of order.
  std::size_t history_length = 8;
  // Two ODs farther apart than this are not compared: the prediction would be dominated by
  // unmodelled forces. The track restarts at the new OD with a "lost" event.
  double max_prediction_gap_s = 10.0 * 86400.0;
  // Maneuver estimation. true: every report's burns come from seed 001's first guesses for
  // every model, refined by Ceres against the prior OD and every post-maneuver OD, the model
  // chosen by BIC (libs/maneuver model_choice.hpp), with sigmas and alternatives. false: the
  // orbit-intersection impulse alone (fast, no sigmas; noise-sensitive, see single_impulse.hpp).
  bool refine_estimates = true;
  // Two ODs of one object at one epoch whose states agree within this are duplicates.
  double duplicate_position_tolerance_m = 1e-3;
  double duplicate_velocity_tolerance_mps = 1e-6;
};

// Reads the `pipeline:` mapping of a config file; absent keys keep their defaults, unknown keys
// and bad values throw std::invalid_argument naming the key.
PipelineConfig parse_pipeline_config(const YAML::Node& node);

// The `pipeline:` mapping of a YAML config file (argusd.yaml; `argus detect --config`). Throws
// std::invalid_argument naming the file and the problem.
PipelineConfig load_pipeline_config_file(const std::string& path);

}  // namespace argus::pipeline
