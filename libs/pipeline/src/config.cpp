#include "argus/pipeline/config.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace argus::pipeline {
namespace {

double number(const YAML::Node& node, const std::string& key) {
  try {
    const double value = node.as<double>();
    if (!std::isfinite(value)) {
      throw std::invalid_argument(fmt::format("pipeline.{}: must be finite", key));
    }
    return value;
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(fmt::format("pipeline.{}: not a number", key));
  }
}

double positive_number(const YAML::Node& node, const std::string& key) {
  const double value = number(node, key);
  if (!(value > 0.0)) {
    throw std::invalid_argument(
        fmt::format("pipeline.{}: must be a positive number, got {}", key, value));
  }
  return value;
}

// [a, b, c] of non-negative numbers (sigmas: zero is allowed, it says "known exactly").
Eigen::Vector3d sigma_triple(const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence() || node.size() != 3) {
    throw std::invalid_argument(fmt::format("pipeline.{}: must be a list of 3 numbers", key));
  }
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) {
    v(static_cast<Eigen::Index>(i)) = number(node[i], key);
    if (v(static_cast<Eigen::Index>(i)) < 0.0) {
      throw std::invalid_argument(fmt::format("pipeline.{}: sigmas must be >= 0", key));
    }
  }
  return v;
}

void check_keys(const YAML::Node& node, const std::set<std::string>& known,
                const std::string& prefix) {
  if (!node.IsMap()) {
    throw std::invalid_argument(fmt::format("pipeline{}: must be a mapping", prefix));
  }
  for (const auto& entry : node) {
    const auto key = entry.first.as<std::string>();
    if (!known.contains(key)) {
      throw std::invalid_argument(fmt::format("pipeline{}.{}: unknown setting", prefix, key));
    }
  }
}

double probability(const YAML::Node& node, const std::string& key) {
  const double p = number(node, key);
  if (!(p > 0.0 && p < 1.0)) {
    throw std::invalid_argument(fmt::format("pipeline.{}: must be in (0, 1), got {}", key, p));
  }
  return p;
}

void parse_regimes(const YAML::Node& node, maneuver::StatisticalTestSettings& test) {
  check_keys(node, {"leo", "meo", "geo", "heo"}, ".regimes");
  for (const auto& entry : node) {
    const auto name = entry.first.as<std::string>();
    const auto regime = *maneuver::parse_orbit_regime(name);
    const YAML::Node settings = entry.second;
    const std::string prefix = ".regimes." + name;
    check_keys(
        settings,
        {"od_position_sigma_rtn_m", "od_velocity_sigma_rtn_mps", "unmodelled_accel_sigma_rtn_mps2"},
        prefix);
    auto& noise = test.noise(regime);
    if (settings["od_position_sigma_rtn_m"]) {
      noise.od_position_sigma_rtn_m = sigma_triple(settings["od_position_sigma_rtn_m"],
                                                   prefix.substr(1) + ".od_position_sigma_rtn_m");
    }
    if (settings["od_velocity_sigma_rtn_mps"]) {
      noise.od_velocity_sigma_rtn_mps = sigma_triple(
          settings["od_velocity_sigma_rtn_mps"], prefix.substr(1) + ".od_velocity_sigma_rtn_mps");
    }
    if (settings["unmodelled_accel_sigma_rtn_mps2"]) {
      noise.unmodelled_accel_sigma_rtn_mps2 =
          sigma_triple(settings["unmodelled_accel_sigma_rtn_mps2"],
                       prefix.substr(1) + ".unmodelled_accel_sigma_rtn_mps2");
    }
    if ((noise.od_position_sigma_rtn_m.array() <= 0.0).any() ||
        (noise.od_velocity_sigma_rtn_mps.array() <= 0.0).any()) {
      throw std::invalid_argument(
          fmt::format("pipeline{}: OD sigmas must be > 0 (a zero sigma makes every OD "
                      "without covariance a jump)",
                      prefix));
    }
  }
}

// A whole number >= minimum.
std::size_t count_at_least(const YAML::Node& node, const std::string& key, std::size_t minimum,
                           std::size_t maximum) {
  const double value = number(node, key);
  if (value != std::floor(value) || value < static_cast<double>(minimum) ||
      value > static_cast<double>(maximum)) {
    throw std::invalid_argument(fmt::format(
        "pipeline.{}: must be a whole number in [{}, {}], got {}", key, minimum, maximum, value));
  }
  return static_cast<std::size_t>(value);
}

void parse_tle_adaptive(const YAML::Node& node, maneuver::TleAdaptiveSettings& adaptive) {
  check_keys(
      node,
      {"enabled", "window_pairs", "min_pairs", "threshold_sigma", "deep_space_threshold_sigma",
       "sigma_floor_fraction", "gap_exponent", "position_threshold_scale"},
      ".tle.adaptive");
  if (node["enabled"]) {
    try {
      adaptive.enabled = node["enabled"].as<bool>();
    } catch (const YAML::Exception&) {
      throw std::invalid_argument("pipeline.tle.adaptive.enabled: must be true or false");
    }
  }
  if (node["window_pairs"]) {
    adaptive.window_pairs = count_at_least(node["window_pairs"], "tle.adaptive.window_pairs", 2,
                                           maneuver::kMaxTleWindowPairs);
  }
  if (node["min_pairs"]) {
    adaptive.min_pairs = count_at_least(node["min_pairs"], "tle.adaptive.min_pairs", 2,
                                        maneuver::kMaxTleWindowPairs);
  }
  if (adaptive.min_pairs > adaptive.window_pairs) {
    throw std::invalid_argument("pipeline.tle.adaptive.min_pairs: must be <= window_pairs");
  }
  if (node["threshold_sigma"]) {
    adaptive.threshold_sigma =
        positive_number(node["threshold_sigma"], "tle.adaptive.threshold_sigma");
  }
  if (node["deep_space_threshold_sigma"]) {
    adaptive.deep_space_threshold_sigma = positive_number(
        node["deep_space_threshold_sigma"], "tle.adaptive.deep_space_threshold_sigma");
  }
  if (node["gap_exponent"]) {
    adaptive.gap_exponent = number(node["gap_exponent"], "tle.adaptive.gap_exponent");
    if (adaptive.gap_exponent < 0.0) {
      throw std::invalid_argument("pipeline.tle.adaptive.gap_exponent: must be >= 0");
    }
  }
  if (node["sigma_floor_fraction"]) {
    adaptive.sigma_floor_fraction =
        positive_number(node["sigma_floor_fraction"], "tle.adaptive.sigma_floor_fraction");
  }
  if (node["position_threshold_scale"]) {
    adaptive.position_threshold_scale =
        positive_number(node["position_threshold_scale"], "tle.adaptive.position_threshold_scale");
  }
}

void parse_tle(const YAML::Node& node, maneuver::TleJumpSettings& tle) {
  check_keys(node,
             {"false_alarm_probability", "near_earth", "deep_space", "adaptive", "settling_days"},
             ".tle");
  if (node["settling_days"]) {
    tle.settling_days = number(node["settling_days"], "tle.settling_days");
    if (tle.settling_days < 0.0) {
      throw std::invalid_argument("pipeline.tle.settling_days: must be >= 0");
    }
  }
  if (node["adaptive"]) {
    parse_tle_adaptive(node["adaptive"], tle.adaptive);
  }

  if (node["false_alarm_probability"]) {
    tle.false_alarm_probability =
        probability(node["false_alarm_probability"], "tle.false_alarm_probability");
  }
  for (const char* name : {"near_earth", "deep_space"}) {
    const YAML::Node s = node[name];
    if (!s) {
      continue;
    }
    const std::string prefix = std::string(".tle.") + name;
    check_keys(s,
               {"position_sigma_rtn_m", "position_growth_rtn_m_per_day", "semi_major_axis_sigma_m",
                "semi_major_axis_growth_m_per_day", "inclination_sigma_deg",
                "inclination_growth_deg_per_day"},
               prefix);
    auto& sigmas = std::string(name) == "near_earth" ? tle.near_earth : tle.deep_space;
    const std::string key = prefix.substr(1) + ".";
    if (s["position_sigma_rtn_m"]) {
      sigmas.position_rtn_m = sigma_triple(s["position_sigma_rtn_m"], key + "position_sigma_rtn_m");
    }
    if (s["position_growth_rtn_m_per_day"]) {
      sigmas.position_growth_rtn_m_per_day =
          sigma_triple(s["position_growth_rtn_m_per_day"], key + "position_growth_rtn_m_per_day");
    }
    auto set = [&](const char* k, double& target) {
      if (s[k]) {
        target = positive_number(s[k], key + k);
      }
    };
    set("semi_major_axis_sigma_m", sigmas.semi_major_axis_m);
    set("semi_major_axis_growth_m_per_day", sigmas.semi_major_axis_growth_m_per_day);
    set("inclination_sigma_deg", sigmas.inclination_deg);
    set("inclination_growth_deg_per_day", sigmas.inclination_growth_deg_per_day);
    if ((sigmas.position_rtn_m.array() <= 0.0).any()) {
      throw std::invalid_argument(
          fmt::format("pipeline{}.position_sigma_rtn_m: must be > 0", prefix));
    }
  }
}

}  // namespace

astro::IntegratorSettings pipeline_integrator_defaults() {
  astro::IntegratorSettings settings;
  settings.relative_tolerance = 1e-10;
  settings.multistep_stm_order = 7;
  return settings;
}

PipelineConfig parse_pipeline_config(const YAML::Node& node) {
  PipelineConfig config;
  if (!node || node.IsNull()) {
    return config;
  }
  check_keys(node,
             {"force_model", "false_alarm_probability", "confirm", "pending_timeout_days",
              "history_length", "max_prediction_gap_days", "integrator", "relative_tolerance",
              "absolute_tolerance", "regimes", "tle", "refine_estimates", "max_burn_revolutions",
              "radial_thrust_prior_odds", "revise_with_next_od"},
             "");
  if (node["force_model"]) {
    const auto text = node["force_model"].as<std::string>();
    if (text == "auto") {
      config.test.force_model.reset();
    } else {
      const auto preset = astro::parse_force_model_preset(text);
      if (!preset) {
        throw std::invalid_argument(fmt::format(
            "pipeline.force_model: '{}' is not one of auto, twobody, j2, leo, geo", text));
      }
      config.test.force_model = *preset;
    }
  }
  if (node["false_alarm_probability"]) {
    config.test.false_alarm_probability =
        probability(node["false_alarm_probability"], "false_alarm_probability");
  }
  if (node["confirm"]) {
    try {
      config.confirm = node["confirm"].as<bool>();
    } catch (const YAML::Exception&) {
      throw std::invalid_argument("pipeline.confirm: must be true or false");
    }
  }
  if (node["refine_estimates"]) {
    try {
      config.refine_estimates = node["refine_estimates"].as<bool>();
    } catch (const YAML::Exception&) {
      throw std::invalid_argument("pipeline.refine_estimates: must be true or false");
    }
  }
  if (node["revise_with_next_od"]) {
    try {
      config.revise_with_next_od = node["revise_with_next_od"].as<bool>();
    } catch (const YAML::Exception&) {
      throw std::invalid_argument("pipeline.revise_with_next_od: must be true or false");
    }
  }
  if (node["max_burn_revolutions"]) {
    config.max_burn_revolutions =
        positive_number(node["max_burn_revolutions"], "max_burn_revolutions");
  }
  if (node["radial_thrust_prior_odds"]) {
    config.radial_thrust_prior_odds =
        positive_number(node["radial_thrust_prior_odds"], "radial_thrust_prior_odds");
  }
  if (node["pending_timeout_days"]) {
    config.pending_timeout_s =
        positive_number(node["pending_timeout_days"], "pending_timeout_days") * 86400.0;
  }
  if (node["history_length"]) {
    const double n = positive_number(node["history_length"], "history_length");
    if (n != std::floor(n) || n > 1000) {
      throw std::invalid_argument("pipeline.history_length: must be an integer 1..1000");
    }
    config.history_length = static_cast<std::size_t>(n);
  }
  if (node["max_prediction_gap_days"]) {
    config.max_prediction_gap_s =
        positive_number(node["max_prediction_gap_days"], "max_prediction_gap_days") * 86400.0;
  }
  if (node["integrator"]) {
    const auto text = node["integrator"].as<std::string>();
    if (text == "automatic") {
      config.integrator.method = astro::IntegrationMethod::Automatic;
    } else if (text == "dop853") {
      config.integrator.method = astro::IntegrationMethod::Dop853;
    } else {
      throw std::invalid_argument("pipeline.integrator: expected automatic or dop853, got '" +
                                  text + "'");
    }
  }
  if (node["relative_tolerance"]) {
    config.integrator.relative_tolerance =
        positive_number(node["relative_tolerance"], "relative_tolerance");
  }
  if (node["absolute_tolerance"]) {
    config.integrator.absolute_tolerance =
        positive_number(node["absolute_tolerance"], "absolute_tolerance");
  }
  if (node["regimes"]) {
    parse_regimes(node["regimes"], config.test);
  }
  if (node["tle"]) {
    parse_tle(node["tle"], config.tle);
  }
  return config;
}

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
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(fmt::format("config '{}': {}", path, e.what()));
  }
}

}  // namespace argus::pipeline
