#include "argus/pipeline/config.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <set>
#include <stdexcept>

namespace argus::pipeline {
namespace {

double positive_number(const YAML::Node& node, const std::string& key) {
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(fmt::format("pipeline.{}: not a number", key));
  }
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(
        fmt::format("pipeline.{}: must be a positive number, got {}", key, value));
  }
  return value;
}

}  // namespace

PipelineConfig parse_pipeline_config(const YAML::Node& node) {
  PipelineConfig config;
  if (!node || node.IsNull()) {
    return config;
  }
  if (!node.IsMap()) {
    throw std::invalid_argument("pipeline: must be a mapping");
  }
  static const std::set<std::string> known = {"force_model",
                                              "position_threshold_m",
                                              "velocity_threshold_mps",
                                              "default_position_sigma_m",
                                              "default_velocity_sigma_mps",
                                              "max_prediction_gap_days",
                                              "relative_tolerance",
                                              "absolute_tolerance"};
  for (const auto& entry : node) {
    const auto key = entry.first.as<std::string>();
    if (!known.contains(key)) {
      throw std::invalid_argument(fmt::format("pipeline.{}: unknown setting", key));
    }
  }
  if (node["force_model"]) {
    const auto text = node["force_model"].as<std::string>();
    const auto preset = astro::parse_force_model_preset(text);
    if (!preset) {
      throw std::invalid_argument(
          fmt::format("pipeline.force_model: '{}' is not one of twobody, j2, leo, geo", text));
    }
    config.force_model = *preset;
  }
  auto set = [&node](const char* key, double& target) {
    if (node[key]) {
      target = positive_number(node[key], key);
    }
  };
  set("position_threshold_m", config.thresholds.position_m);
  set("velocity_threshold_mps", config.thresholds.velocity_mps);
  set("default_position_sigma_m", config.default_position_sigma_m);
  set("default_velocity_sigma_mps", config.default_velocity_sigma_mps);
  set("relative_tolerance", config.integrator.relative_tolerance);
  set("absolute_tolerance", config.integrator.absolute_tolerance);
  if (node["max_prediction_gap_days"]) {
    config.max_prediction_gap_s =
        positive_number(node["max_prediction_gap_days"], "max_prediction_gap_days") * 86400.0;
  }
  return config;
}

}  // namespace argus::pipeline

namespace argus::pipeline {

PipelineConfig load_pipeline_config_file(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(fmt::format("config '{}': {}", path, e.what()));
  }
  try {
    return parse_pipeline_config(root["pipeline"]);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("config '{}': {}", path, e.what()));
  }
}

}  // namespace argus::pipeline
