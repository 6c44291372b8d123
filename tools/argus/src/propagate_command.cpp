// `argus propagate` (DESIGN.md, CLI contract):
//   --tle FILE --start MIN --stop MIN --step MIN [--format csv]
//       SGP4 of every element set of FILE; CSV norad,tsince_min,x_km,y_km,z_km,vx_kms,vy_kms,vz_kms
//       in TEME. An SGP4 error ends that object, with its code on stderr.
//   --state FILE.jsonl --to UTC [--step S] [--force-model twobody|j2|leo|geo] [--format csv|oem]
//       numerical propagation of every state; CSV object_id,epoch,x_km,...,vz_kms in GCRF, or
//       (--format oem) a CCSDS OEM 2.0 KVN message with one segment per state, in GCRF.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "argus/astro/force_model.hpp"
#include "argus/astro/frames.hpp"
#include "argus/astro/propagator.hpp"
#include "argus/astro/sgp4.hpp"
#include "argus/astro/time.hpp"
#include "argus/io/oem.hpp"
#include "argus/io/state_jsonl.hpp"
#include "argus/io/tle.hpp"
#include "commands.hpp"

namespace argus::cli {
namespace {

struct PropagateOptions {
  std::string tle_path;
  std::string state_path;
  double start_min = 0.0;
  double stop_min = 0.0;
  double step_min = 0.0;
  std::string to_utc;
  double step_s = 0.0;  // 0: only the target epoch
  std::string force_model = "j2";
  std::string format = "csv";
};

// Buffered stdout: one fwrite per ~64 KiB instead of one per row.
class CsvOut {
 public:
  ~CsvOut() { flush(); }
  fmt::memory_buffer& buffer() { return buffer_; }
  void maybe_flush() {
    if (buffer_.size() > (1u << 16)) {
      flush();
    }
  }
  void flush() {
    std::fwrite(buffer_.data(), 1, buffer_.size(), stdout);
    buffer_.clear();
    std::fflush(stdout);
  }

 private:
  fmt::memory_buffer buffer_;
};

int run_tle(const PropagateOptions& o) {
  if (!(o.step_min > 0.0) || !(o.stop_min >= o.start_min) || !std::isfinite(o.start_min) ||
      !std::isfinite(o.stop_min)) {
    spdlog::error("--step must be > 0 and --stop >= --start (minutes since each TLE's epoch)");
    return kExitBadInput;
  }
  std::ifstream in(o.tle_path);
  if (!in) {
    spdlog::error("{}: cannot open", o.tle_path);
    return kExitBadInput;
  }
  // The times, as in the reference driver of AIAA 2006-6753: start, start + step, ..., with the
  // stop time last even when the step does not divide the span. Computed as start + k * step so
  // that long spans do not accumulate rounding.
  std::vector<double> times;
  for (long k = 0;; ++k) {
    const double t = o.start_min + static_cast<double>(k) * o.step_min;
    if (t >= o.stop_min - 1e-9 * o.step_min) {
      times.push_back(o.stop_min);
      break;
    }
    times.push_back(t);
  }

  CsvOut out;
  fmt::format_to(std::back_inserter(out.buffer()),
                 "norad,tsince_min,x_km,y_km,z_km,vx_kms,vy_kms,vz_kms\n");
  io::TleReader reader(in);
  std::size_t objects = 0, rejected = 0, sgp4_errors = 0;
  while (auto item = reader.next()) {
    if (const auto* bad = std::get_if<io::TleReader::Rejected>(&*item)) {
      ++rejected;
      spdlog::error("{}: {}", o.tle_path, bad->error.what());
      continue;
    }
    const io::Tle& tle = std::get<io::Tle>(*item);
    ++objects;
    const astro::Sgp4 sgp4(io::to_sgp4_elements(tle));
    for (double t : times) {
      const astro::Sgp4State s = sgp4.propagate(t);
      if (!s.ok()) {
        ++sgp4_errors;
        out.flush();  // keep stdout and stderr in order on a terminal
        spdlog::error(
            "{}:{}: object {}: SGP4 error {} ({}) at tsince {} min: {}; no further "
            "output for this object",
            o.tle_path, tle.line_number, tle.catalog_number, static_cast<int>(s.error),
            astro::to_string(s.error), t, astro::describe(s.error));
        break;
      }
      fmt::format_to(std::back_inserter(out.buffer()),
                     "{},{:.8f},{:.8f},{:.8f},{:.8f},{:.9f},{:.9f},{:.9f}\n", tle.catalog_number, t,
                     s.position_km.x(), s.position_km.y(), s.position_km.z(), s.velocity_kms.x(),
                     s.velocity_kms.y(), s.velocity_kms.z());
      out.maybe_flush();
    }
  }
  out.flush();
  if (sgp4_errors > 0) {
    spdlog::warn("{} of {} objects ended early with an SGP4 error", sgp4_errors, objects);
  }
  if (rejected > 0) {
    spdlog::error("{}: {} element set(s) rejected", o.tle_path, rejected);
    return kExitBadInput;
  }
  if (objects == 0) {
    spdlog::error("{}: no element sets", o.tle_path);
    return kExitBadInput;
  }
  return kExitOk;
}

void write_state_row(CsvOut& out, const std::string& object_id, const astro::CartesianState& s) {
  fmt::format_to(std::back_inserter(out.buffer()),
                 "{},{},{:.9f},{:.9f},{:.9f},{:.12f},{:.12f},{:.12f}\n", object_id,
                 s.epoch.to_utc_iso(6), s.position_m.x() * 1e-3, s.position_m.y() * 1e-3,
                 s.position_m.z() * 1e-3, s.velocity_mps.x() * 1e-3, s.velocity_mps.y() * 1e-3,
                 s.velocity_mps.z() * 1e-3);
  out.maybe_flush();
}

// The wall clock as an Epoch, for CREATION_DATE (whole seconds: the header writes no more).
astro::Epoch now_utc() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  return astro::Epoch::from_calendar(utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday, utc.tm_hour,
                                     utc.tm_min, utc.tm_sec);
}

// One OEM segment (502.0-B-2 sect. 5) for one propagated input state, as the CSV has one run of
// rows per input state (an object with several states in the file gets several segments; a new
// metadata block tells readers not to interpolate across them, 5.2.4.6): OBJECT_NAME and
// OBJECT_ID are the object_id, states in GCRF in increasing time (a backward propagation is
// reversed; a repeated epoch, as when --to equals the state's epoch, is written once).
void write_oem_segment(CsvOut& out, const std::string& object_id,
                       std::vector<astro::CartesianState> states) {
  std::sort(states.begin(), states.end(),
            [](const auto& a, const auto& b) { return a.epoch < b.epoch; });
  states.erase(std::unique(states.begin(), states.end(),
                           [](const auto& a, const auto& b) { return a.epoch == b.epoch; }),
               states.end());
  io::OemSegment segment;
  segment.object_name = object_id;
  segment.object_id = object_id;
  segment.frame = astro::Frame::GCRF;
  segment.states = std::move(states);
  out.buffer().push_back('\n');  // a blank line before each META_START (7.3.5)
  const std::string text = io::format_oem_segment(segment);
  out.buffer().append(text.data(), text.data() + text.size());
  out.maybe_flush();
}

int run_state(const PropagateOptions& o) {
  const bool oem = o.format == "oem";
  const auto preset = astro::parse_force_model_preset(o.force_model);
  if (!preset) {
    spdlog::error("--force-model {}: expected twobody, j2, leo or geo", o.force_model);
    return kExitBadInput;
  }
  if (o.step_s < 0.0 || !std::isfinite(o.step_s)) {
    spdlog::error("--step must be a positive number of seconds");
    return kExitBadInput;
  }
  astro::Epoch target;
  try {
    target = astro::Epoch::from_utc_iso(o.to_utc);
  } catch (const astro::TimeError& e) {
    spdlog::error("--to {}: {}", o.to_utc, e.what());
    return kExitBadInput;
  }
  std::ifstream in(o.state_path);
  if (!in) {
    spdlog::error("{}: cannot open", o.state_path);
    return kExitBadInput;
  }

  CsvOut out;
  if (oem) {
    io::OemHeader header;
    header.creation_date = now_utc();
    header.originator = "ARGUS";
    const std::string text = io::format_oem_header(header);
    out.buffer().append(text.data(), text.data() + text.size());
  } else {
    fmt::format_to(std::back_inserter(out.buffer()),
                   "object_id,epoch,x_km,y_km,z_km,vx_kms,vy_kms,vz_kms\n");
  }
  io::StateJsonlReader reader(in);
  std::size_t rejected = 0, failed = 0, states = 0;
  while (auto item = reader.next()) {
    if (const auto* bad = std::get_if<io::StateJsonlReader::Rejected>(&item->value)) {
      ++rejected;
      spdlog::error("{}:{}: rejected ({}): {}", o.state_path, bad->line_number, bad->error.reason(),
                    bad->error.what());
      continue;
    }
    const io::StateRecord& record = std::get<io::StateRecord>(item->value);
    ++states;
    // CSV rows stream out as they are computed; an OEM segment needs its whole span first.
    std::vector<astro::CartesianState> segment_states;
    const auto emit = [&](const astro::CartesianState& s) {
      if (oem) {
        segment_states.push_back(s);
      } else {
        write_state_row(out, record.object_id, s);
      }
    };
    try {
      const astro::CartesianState initial = record.frame == astro::Frame::GCRF
                                                ? record.state
                                                : astro::to_gcrf(record.state, record.frame);
      astro::ObjectParameters parameters;
      if (record.drag_m2kg) {
        parameters.drag_m2kg = *record.drag_m2kg;
      }
      if (record.srp_m2kg) {
        parameters.srp_m2kg = *record.srp_m2kg;
      }
      const astro::Propagator propagator(astro::make_force_model(*preset, parameters));
      // Output times: every --step seconds from the state's epoch towards the target, then the
      // target itself; each leg starts from the previous output state.
      astro::CartesianState current = initial;
      const double span_s = target.seconds_since(initial.epoch);
      if (o.step_s > 0.0) {
        emit(current);
        const double direction = span_s >= 0.0 ? 1.0 : -1.0;
        for (long k = 1;; ++k) {
          const double offset_s = direction * static_cast<double>(k) * o.step_s;
          if (std::fabs(offset_s) >= std::fabs(span_s) - 1e-6) {
            break;
          }
          current = propagator.propagate_to(current, initial.epoch.plus_seconds(offset_s));
          emit(current);
        }
      }
      current = propagator.propagate_to(current, target);
      emit(current);
      if (oem) {
        write_oem_segment(out, record.object_id, std::move(segment_states));
      }
    } catch (const std::exception& e) {
      ++failed;
      out.flush();
      spdlog::error("{}:{}: object {}: propagation failed: {}", o.state_path, item->line_number,
                    record.object_id, e.what());
    }
  }
  out.flush();
  if (rejected > 0) {
    spdlog::error("{}: {} line(s) rejected", o.state_path, rejected);
    return kExitBadInput;
  }
  if (failed > 0) {
    return kExitRuntimeFailure;
  }
  if (states == 0) {
    spdlog::error("{}: no states", o.state_path);
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

void add_propagate_command(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<PropagateOptions>();
  CLI::App* cmd = root.add_subcommand(
      "propagate",
      "Propagate TLEs with SGP4/SDP4 (TEME output), or states numerically (GCRF output).\n"
      "  argus propagate --tle FILE --start MIN --stop MIN --step MIN [--format csv]\n"
      "  argus propagate --state FILE.jsonl --to UTC [--step S] [--force-model M] "
      "[--format csv|oem]");
  auto* tle = cmd->add_option("--tle", options->tle_path,
                              "TLE file (two- or three-line sets, any number); SGP4 with WGS-72, "
                              "CSV norad,tsince_min,x_km,...,vz_kms in TEME");
  auto* state = cmd->add_option("--state", options->state_path,
                                "state JSON Lines file (DESIGN.md); CSV object_id,epoch,x_km,..., "
                                "vz_kms in GCRF, or CCSDS OEM with --format oem");
  tle->excludes(state);
  state->excludes(tle);
  auto* start = cmd->add_option("--start", options->start_min,
                                "with --tle: first time, minutes since each TLE's epoch");
  auto* stop = cmd->add_option("--stop", options->stop_min, "with --tle: last time [min]");
  auto* step = cmd->add_option(
      "--step", options->step_min,
      "with --tle: step [min]; with --state: output every S seconds (default: the target only)");
  auto* to = cmd->add_option("--to", options->to_utc,
                             "with --state: target epoch, UTC ISO-8601 (2026-03-01T12:00:00Z)");
  auto* model = cmd->add_option("--force-model", options->force_model,
                                "with --state: twobody, j2 (default), leo or geo")
                    ->capture_default_str();
  cmd->add_option("--format", options->format,
                  "csv (default), or oem (with --state only): a CCSDS OEM 2.0 KVN message "
                  "(502.0-B-2) on stdout, ORIGINATOR = ARGUS, one segment per input state "
                  "(so one per object when each object has one state; OBJECT_NAME = OBJECT_ID = "
                  "object_id) in GCRF, UTC epochs to the "
                  "microsecond, km and km/s; no covariance. Several objects in one message go "
                  "beyond the blue book's one object per OEM: split per object for strict "
                  "readers")
      ->check(CLI::IsMember({"csv", "oem"}));
  start->excludes(state);
  stop->excludes(state);
  to->excludes(tle);
  model->excludes(tle);

  cmd->callback([options, &exit_code, start, stop, step, to, tle, state]() {
    PropagateOptions o = *options;
    if (tle->count() > 0) {
      if (start->count() == 0 || stop->count() == 0 || step->count() == 0) {
        throw CLI::RequiredError("--tle needs --start, --stop and --step (minutes)");
      }
      if (o.format != "csv") {
        throw CLI::ValidationError("--format", "--tle writes csv only");
      }
      exit_code = run_tle(o);
    } else if (state->count() > 0) {
      if (to->count() == 0) {
        throw CLI::RequiredError("--state needs --to UTC");
      }
      o.step_s = step->count() > 0 ? o.step_min : 0.0;  // --step is seconds with --state
      exit_code = run_state(o);
    } else {
      throw CLI::RequiredError("one of --tle or --state");
    }
  });
}

}  // namespace argus::cli
