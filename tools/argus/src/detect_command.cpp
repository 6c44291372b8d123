// `argus detect INPUT... --out REPORTS.jsonl [--config FILE] [--events EVENTS.jsonl]
//  [--explain OBJECT] [--no-confirm] [--store URL]`: the catalog pipeline offline, on state JSON
// Lines and TLE files, without DDS. Jumps still pending when the input ends are reported
// unconfirmed.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

#include "argus/catalog_store/step_batch.hpp"
#include "argus/io/report_jsonl.hpp"
#include "argus/pipeline/catalog_pipeline.hpp"
#include "argus/store/store.hpp"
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
  bool no_confirm = false;
  std::string store_url;     // --store: also commit everything to this store, as argusd does
  std::string from_utc;      // --from
  std::string sample_every;  // --sample-every
};

std::string vector_text(const Eigen::Vector3d& v, int decimals) {
  return fmt::format("[{:.{}f}, {:.{}f}, {:.{}f}]", v.x(), decimals, v.y(), decimals, v.z(),
                     decimals);
}

// One line per OD pair: what was compared, the RTN residual, the distance against its threshold,
// what drove it, and the verdict.
void print_decision(const pipeline::Decision& d) {
  const auto& t = d.test;
  std::string extra;
  if (d.tle) {
    extra = fmt::format(", da {:.1f} m (sigma {:.1f}), di {:.5f} deg (sigma {:.5f})",
                        d.tle->semi_major_axis_jump_m, d.tle->semi_major_axis_sigma_m,
                        d.tle->inclination_jump_deg, d.tle->inclination_sigma_deg);
  }
  std::cout << fmt::format(
      "pair {} {} -> {} [{} {}]: dr_rtn_m {} dv_rtn_mps {}{}, distance {:.3f} (threshold "
      "{:.3f}), driven by {}: {}\n",
      d.object_id, d.previous_epoch.to_utc_iso(), d.epoch.to_utc_iso(), d.comparison, t.test,
      vector_text(t.position_residual_rtn_m, 3), vector_text(t.velocity_residual_rtn_mps, 6), extra,
      t.distance, std::sqrt(t.threshold_chi2), t.driver, d.verdict);
}

// `argus detect --store`: every step's reports, track, events and residuals, committed in
// batches of kStepsPerCommit steps (one fsync per batch, as argusd commits one per DDS take).
// The first failed commit is kept and ends the writing; finish() reports it.
class StoreWriter {
 public:
  explicit StoreWriter(const std::string& url) : store_(store::open_store(url)) {}

  void add_event(const io::TrackEvent& event) { batch_.events.push_back(event); }
  // The step's events come through add_event (with the input rejections), not from here.
  void add_step(pipeline::StepResult step) {
    step.events.clear();
    catalog_store::add_step(batch_, step);
    if (++steps_in_batch_ >= kStepsPerCommit) {
      commit();
    }
  }
  // Commits what is left; returns the first commit failure, if any.
  std::optional<std::string> finish() {
    commit();
    return failure_;
  }

 private:
  static constexpr std::size_t kStepsPerCommit = 512;

  void commit() {
    steps_in_batch_ = 0;
    if (failure_) {
      batch_ = {};
      return;
    }
    try {
      store_->commit(batch_);
    } catch (const store::StoreError& e) {
      failure_ = e.what();
    }
    batch_ = {};
  }

  std::unique_ptr<store::Store> store_;
  store::StoreBatch batch_;
  std::size_t steps_in_batch_ = 0;
  std::optional<std::string> failure_;
};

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
  if (options.no_confirm) {
    config.confirm = false;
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
  std::unique_ptr<StoreWriter> store_writer;
  if (!options.store_url.empty()) {
    try {
      store_writer = std::make_unique<StoreWriter>(options.store_url);
    } catch (const store::StoreError& e) {
      spdlog::error("{}", e.what());
      return kExitRuntimeFailure;
    }
  }
  auto write_event = [&](const io::TrackEvent& event) {
    if (store_writer) {
      store_writer->add_event(event);
    }
    spdlog::warn("{}: {} {} ({}): {}", event.source, event.object_id, event.kind, event.reason,
                 event.detail);
    if (events_out.is_open()) {
      events_out << io::format_event_line(event) << '\n';
    }
  };

  std::unique_ptr<InputStream> inputs;
  try {
    inputs = std::make_unique<InputStream>(
        options.inputs, parse_input_selection(options.from_utc, options.sample_every),
        [&](const InputRejection& r) {
          write_event(pipeline::make_rejection_event("", r.reason, r.message, r.origin));
        });
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  } catch (const std::runtime_error& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }

  pipeline::CatalogPipeline pipeline(config);
  std::size_t accepted = 0;
  std::size_t report_count = 0;
  std::size_t unconfirmed_count = 0;
  auto handle = [&](const pipeline::StepResult& step) {
    accepted += step.accepted ? 1 : 0;
    if (store_writer) {
      store_writer->add_step(step);
    }
    for (const auto& event : step.events) {
      write_event(event);
      if (event.object_id == options.explain_object) {
        std::cout << fmt::format("event {} {}: {} ({}): {}\n", event.object_id,
                                 event.epoch ? event.epoch->to_utc_iso() : "-", event.kind,
                                 event.reason, event.detail);
      }
    }
    for (const auto& report : step.reports) {
      out << io::format_report_line(report) << '\n';
      ++report_count;
      unconfirmed_count += report.confirmed ? 0 : 1;
    }
    for (const auto& decision : step.decisions) {
      if (decision.object_id == options.explain_object) {
        print_decision(decision);
      }
    }
  };
  std::size_t records_used = 0;
  while (const auto input = inputs->next()) {
    ++records_used;
    handle(input->tle ? pipeline.ingest_tle(*input->tle, input->origin)
                      : pipeline.ingest(input->record, input->origin));
  }
  // End of input: what is still pending is reported, unconfirmed, never dropped.
  for (const auto& step : pipeline.finish()) {
    handle(step);
  }
  if (store_writer) {
    if (const auto failure = store_writer->finish()) {
      spdlog::error("--store: {}", *failure);
      return kExitRuntimeFailure;
    }
  }
  out.flush();
  if (!out) {
    spdlog::error("writing '{}' failed", options.out_path);
    return kExitRuntimeFailure;
  }
  spdlog::info(
      "{} records read, {} used ({} before --from, {} thinned by --sample-every), {} accepted, {} "
      "objects, {} maneuver reports ({} unconfirmed) written to {}",
      inputs->records_read(), records_used, inputs->skipped_before_from(),
      inputs->skipped_by_sampling(), accepted, pipeline.track_count(), report_count,
      unconfirmed_count, options.out_path);
  return kExitOk;
}

}  // namespace

void add_detect_command(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<DetectOptions>();
  auto* cmd = root.add_subcommand(
      "detect",
      "Run the catalog pipeline offline on state JSON Lines and TLE files and write maneuver "
      "reports (the same code path as argusd, without DDS)");
  cmd->add_option(
         "inputs", options->inputs,
         "Archives recognised by content: state JSON Lines (DESIGN.md contract), TLE files, "
         "CCSDS OPM/OMM/OEM in KVN or XML; merged in epoch order, streamed (each file "
         "in epoch order)")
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
                  "Print every decision about this object, one line per OD pair: RTN residual, "
                  "distance, threshold, driver, verdict; and its track events");
  cmd->add_flag("--no-confirm", options->no_confirm,
                "Report every jump at once (unconfirmed) instead of waiting for the next OD to "
                "tell a maneuver from an outlier: faster, but each bad OD becomes a report "
                "(the config key pipeline.confirm: false does the same)");
  cmd->add_option("--from", options->from_utc,
                  "Skip records before this UTC epoch (ISO-8601, e.g. 2021-12-20T00:00:00Z)");
  cmd->add_option("--sample-every", options->sample_every,
                  "Per object, take one record per interval (90s, 30m, 8h, 2d): OD-like "
                  "sampling of a dense ephemeris such as an OEM");
  cmd->add_option("--store", options->store_url,
                  "Also commit every step's reports, tracks, events and residual history to "
                  "this store (sqlite:///abs/path.db, a path, postgresql://...) as argusd does, "
                  "for `argus query` and `argus plot` offline");
  cmd->callback([options, &exit_code] { exit_code = run_detect(*options); });
}

}  // namespace argus::cli
