#pragma once
// Settings of the catalog pipeline, shared by argusd and `argus detect` (one code path). Every
// setting has a default that works for LEO catalogs; `pipeline:` in argusd.yaml overrides them
// (see deploy/argusd.example.yaml).
#include <string>

#include "argus/astro/force_model.hpp"
#include "argus/astro/propagator.hpp"
#include "argus/maneuver/jump_test.hpp"

namespace YAML {  // NOLINT(readability-identifier-naming): yaml-cpp's namespace
class Node;
}

namespace argus::pipeline {

struct PipelineConfig {
  // Dynamics used to predict the prior OD to the new epoch.
  astro::ForceModelPreset force_model = astro::ForceModelPreset::J2;
  astro::IntegratorSettings integrator;
  // Jump thresholds of the skeleton's fixed test.
  maneuver::FixedThresholds thresholds;
  // 1-sigma OD uncertainties assumed when an OD carries no covariance. 100 m and 0.1 m/s are
  // typical of a radar-tracked LEO OD; they set the report's chi-square scale only.
  double default_position_sigma_m = 100.0;
  double default_velocity_sigma_mps = 0.1;
  // Two ODs farther apart than this are not compared: the prediction would be dominated by
  // unmodelled forces. The track restarts at the new OD with a "lost" event.
  double max_prediction_gap_s = 10.0 * 86400.0;
  // Two ODs of one object at one epoch whose positions agree within this are duplicates.
  double duplicate_position_tolerance_m = 1e-3;
  double duplicate_velocity_tolerance_mps = 1e-6;
};

// Reads the `pipeline:` mapping of a config file; absent keys keep their defaults, unknown keys
// and bad values throw std::invalid_argument naming the key.
PipelineConfig parse_pipeline_config(const YAML::Node& node);

}  // namespace argus::pipeline

namespace argus::pipeline {
// The `pipeline:` mapping of a YAML config file (argusd.yaml; `argus detect --config`). Throws
// std::invalid_argument naming the file and the problem.
PipelineConfig load_pipeline_config_file(const std::string& path);
}  // namespace argus::pipeline
