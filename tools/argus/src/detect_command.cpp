// `argus detect INPUT... --out REPORTS.jsonl [--config FILE] [--events EVENTS.jsonl]
//  [--explain OBJECT]`: the catalog pipeline offline, on files, without DDS.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>

#include "argus/io/report_jsonl.hpp"
#include "argus/pipeline/catalog_pipeline.hpp"
#include "commands.hpp"
#include "state_inputs.hpp"

namespace argus::cli {
namespace {

struct DetectOptions {
  std::vector<std::string> inputs;
  std::string out_path;
  std::string config_path;
  std::string events_path;
  std::string explain_object;
};

void print_decision(const pipeline::Decision& d) {
  const auto& t = d.test;
  std::cout << fmt::format(
      "{} {} -> {}: dr_rtn_m [{:.3f}, {:.3f}, {:.3f}] |dr| {:.3f} m (threshold {:.3f}), "
      "dv_rtn_mps [{:.6f}, {:.6f}, {:.6f}] |dv| {:.6f} m/s (threshold {:.6f}), chi2 {:.3f}: {}"
      "{}\n",
      d.object_id, d.previous_epoch.to_utc_iso(), d.epoch.to_utc_iso(),
      t.position_residual_rtn_m.x(), t.position_residual_rtn_m.y(), t.position_residual_rtn_m.z(),
      t.position_residual_m, d.thresholds.position_m, t.velocity_residual_rtn_mps.x(),
      t.velocity_residual_rtn_mps.y(), t.velocity_residual_rtn_mps.z(), t.velocity_residual_mps,
      d.thresholds.velocity_mps, t.chi2, d.verdict,
      t.is_jump ? fmt::format(" (driven by {})", t.driver) : "");
}

int run_detect(const DetectOptions& options) {
  pipeline::PipelineConfig config;
  try {
    if (!options.config_path.empty()) {
      config = pipeline::load_pipeline_config_file(options.config_path);
    }
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }
  std::ofstream out(options.out_path);
  if (!out) {
    spdlog::error("cannot write '{}'", options.out_path);
    return kExitRuntimeFailure;
  }
  std::ofstream events_out;
  if (!options.events_path.empty()) {
    events_out.open(options.events_path);
    if (!events_out) {
      spdlog::error("cannot write '{}'", options.events_path);
      return kExitRuntimeFailure;
    }
  }
  auto write_event = [&](const io::TrackEvent& event) {
    spdlog::warn("{}: {} {} ({}): {}", event.source, event.object_id, event.kind, event.reason,
                 event.detail);
    if (events_out.is_open()) {
      events_out << io::format_event_line(event) << '\n';
    }
  };

  std::vector<InputState> states;
  try {
    states = read_state_files(options.inputs, [&](const InputRejection& r) {
      write_event(pipeline::make_rejection_event("", r.reason, r.message, r.origin));
    });
  } catch (const std::runtime_error& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }

  pipeline::CatalogPipeline pipeline(config);
  std::size_t accepted = 0;
  std::size_t report_count = 0;
  for (const auto& input : states) {
    const auto step = pipeline.ingest(input.record, input.origin);
    accepted += step.accepted ? 1 : 0;
    for (const auto& event : step.events) {
      write_event(event);
    }
    for (const auto& report : step.reports) {
      out << io::format_report_line(report) << '\n';
      ++report_count;
    }
    if (step.decision && step.decision->object_id == options.explain_object) {
      print_decision(*step.decision);
    }
  }
  out.flush();
  if (!out) {
    spdlog::error("writing '{}' failed", options.out_path);
    return kExitRuntimeFailure;
  }
  spdlog::info("{} states read, {} accepted, {} objects, {} maneuver reports written to {}",
               states.size(), accepted, pipeline.track_count(), report_count, options.out_path);
  return kExitOk;
}

}  // namespace

void add_detect_command(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<DetectOptions>();
  auto* cmd = root.add_subcommand(
      "detect",
      "Run the catalog pipeline offline on state JSON Lines files and write maneuver "
      "reports (the same code path as argusd, without DDS)");
  cmd->add_option("inputs", options->inputs, "State JSON Lines files (DESIGN.md contract)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", options->out_path, "Maneuver report JSON Lines to write")->required();
  cmd->add_option("--config", options->config_path,
                  "YAML config whose `pipeline:` mapping sets thresholds and force model (the "
                  "same file argusd reads)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--events", options->events_path,
                  "Also write track events (rejections, duplicates, lost tracks) as JSON Lines");
  cmd->add_option("--explain", options->explain_object,
                  "Print every decision about this object: residual, thresholds, verdict");
  cmd->callback([options, &exit_code] { exit_code = run_detect(*options); });
}

}  // namespace argus::cli
