// `argus replay INPUT... [--rate X | --max] [--domain N] [--from UTC] [--sample-every D]`:
// publish archived ODs to DDS in epoch order, as an OD producer would: states on OrbitState,
// TLEs and SGP4 OMMs on ElementSet. The inputs are streamed (state_inputs.hpp), so a 1 GB
// history replays in bounded memory.
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "argus/bus/endpoints.hpp"
#include "commands.hpp"
#include "state_inputs.hpp"

namespace argus::cli {
namespace {

// Records per object the writers keep for readers that join late or restart (see
// --durable-depth). Memory is objects x depth x ~4 kB (Cyclone 0.10 serializes each sample into
// a 4 kB block), whatever the file size: with the topic's default (bus::qos::kOrbitStateDepth =
// 64) a generated 41 600-object history took 11.2 GB; 4 keeps it near 0.7 GB. A reader matched
// all along loses nothing at any depth: the writers are KEEP_ALL (qos.hpp), so a record stays
// until every reader acknowledged it, and a write blocks while readers lag.
// A reader that restarts mid-replay gets the last 4 records of each object, which covers what a
// daemon has in flight for an interleaved catalog (one or two records per object); for more,
// resume with --from or replay again (report ids are deterministic, so nothing duplicates).
constexpr std::int32_t kDefaultDurableDepth = 4;

struct ReplayOptions {
  std::vector<std::string> inputs;
  double rate = 0.0;  // simulated seconds per wall-clock second; 0 = as fast as possible
  bool max = false;
  std::uint32_t domain = 0;
  std::uint32_t wait_for_readers = 1;
  double discovery_timeout_s = 10.0;
  double linger_s = 30.0;
  std::int32_t durable_depth = kDefaultDurableDepth;
  std::string from_utc;
  std::string sample_every;
};

std::chrono::nanoseconds as_duration(double seconds) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(seconds));
}

// A progress line: a bar with rate and ETA rewritten in place on a terminal, plain periodic log
// lines otherwise (a pipe, a CI log). ETA from the fraction of the input bytes read.
class ReplayProgress {
 public:
  ReplayProgress() : on_terminal_(::isatty(STDERR_FILENO) != 0) {}

  void update(const InputStream& inputs, std::size_t published, const astro::Epoch& epoch) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < (on_terminal_ ? std::chrono::milliseconds(250) : std::chrono::seconds(5))) {
      return;
    }
    last_ = now;
    const double elapsed_s = std::chrono::duration<double>(now - start_).count();
    const double fraction = inputs.fraction_read();
    const double per_s = static_cast<double>(published) / std::max(elapsed_s, 1e-9);
    const std::string eta =
        fraction > 0.0 ? fmt::format("{:.0f} s", elapsed_s * (1.0 - fraction) / fraction) : "?";
    const auto text = fmt::format("{} published, {:.0f}/s, ETA {}, at {}", published, per_s, eta,
                                  epoch.to_utc_iso(0));
    if (on_terminal_) {
      constexpr int kWidth = 30;
      const int filled = static_cast<int>(fraction * kWidth);
      std::fprintf(stderr, "\r[%s%s] %3.0f%% %s   ", std::string(filled, '#').c_str(),
                   std::string(kWidth - filled, '.').c_str(), 100.0 * fraction, text.c_str());
      drawn_ = true;
    } else {
      spdlog::info("replay: {:.0f}% read, {}", 100.0 * fraction, text);
    }
  }

  void finish() const {
    if (drawn_) std::fprintf(stderr, "\n");
  }

 private:
  bool on_terminal_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_ = start_;
};

int run_replay(const ReplayOptions& o) {
  std::size_t rejected = 0;
  std::unique_ptr<InputStream> inputs;
  try {
    inputs = std::make_unique<InputStream>(
        o.inputs, parse_input_selection(o.from_utc, o.sample_every),
        [&rejected](const InputRejection& r) {
          ++rejected;
          spdlog::warn("{}: rejected ({}): {}", r.origin, r.reason, r.message);
        });
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  } catch (const std::runtime_error& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }
  const bus::Participant participant(o.domain);
  // Pack records into shared datagrams (bus::set_write_batching): one datagram per record
  // costs a system call and a loopback delivery each, and halves what a producer can publish.
  // What a batch holds goes out when a datagram is full, before every wait (for readers'
  // acknowledgments, or for the next record's time under --rate) and every bus::kWritesPerFlush
  // records, so nothing waits in it for long.
  bus::set_write_batching(true);
  bus::EndpointOptions writer_options;
  writer_options.durable_depth = o.durable_depth;
  const bus::OrbitStateWriter state_writer(participant, writer_options);
  const bus::ElementSetWriter element_set_writer(participant, writer_options);
  // Before the first record of each topic, wait for its readers (an argusd reads both; another
  // consumer may read one): records written before a reader matched reach it only through the
  // writer's transient-local history, which keeps the last --durable-depth per object.
  bool states_waited = false;
  bool element_sets_waited = false;
  auto wait_for_readers = [&](const auto& writer, const char* topic, bool& waited) {
    if (waited || o.wait_for_readers == 0) return;
    waited = true;
    if (!writer.wait_for_readers(o.wait_for_readers, as_duration(o.discovery_timeout_s))) {
      spdlog::warn(
          "no {} reader(s) of {} on domain {} after {:.0f} s; publishing anyway "
          "(transient-local: late readers get the last {} records of each object)",
          o.wait_for_readers, topic, o.domain, o.discovery_timeout_s, o.durable_depth);
    }
  };
  // The writers are KEEP_ALL: while readers lag (argusd at its reader's bound refuses records
  // until its workers catch up) a write blocks; that is back-pressure, counted, not a failure.
  const auto patience = as_duration(o.linger_s);
  std::size_t back_pressure_waits = 0;  // writes that timed out and went again
  auto flush_batches = [&] {
    state_writer.flush();
    element_set_writer.flush();
  };
  ReplayProgress progress;
  const auto wall_start = std::chrono::steady_clock::now();
  std::optional<astro::Epoch> first_epoch;
  std::size_t published = 0;
  std::size_t failed = 0;
  std::uint64_t sequence = 0;
  while (const auto input = inputs->next()) {
    const astro::Epoch epoch = input->record.state.epoch;
    if (!first_epoch) first_epoch = epoch;
    if (o.rate > 0.0 && !o.max) {
      // Pace by epoch: the first OD goes at once, the others at their scaled epoch offsets.
      const auto due = wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        as_duration(epoch.seconds_since(*first_epoch) / o.rate));
      if (std::chrono::steady_clock::now() < due) {
        flush_batches();
        std::this_thread::sleep_until(due);
      }
    }
    try {
      if (input->tle) {
        wait_for_readers(element_set_writer, "ElementSet", element_sets_waited);
        const bus::ElementSetRecord element_set{*input->tle, input->origin, ++sequence};
        back_pressure_waits += element_set_writer.write_with_back_pressure(element_set, patience);
      } else {
        wait_for_readers(state_writer, "OrbitState", states_waited);
        back_pressure_waits += state_writer.write_with_back_pressure(input->record, patience);
      }
      ++published;
      if (published % bus::kWritesPerFlush == 0) flush_batches();
    } catch (const std::exception& e) {
      ++failed;
      spdlog::warn("{}: not published: {}", input->origin, e.what());
    }
    progress.update(*inputs, published, epoch);
  }
  progress.finish();
  // Stay until readers acknowledged everything: leaving earlier would lose the tail
  // (DDS-NOTES.md).
  const auto linger = as_duration(o.linger_s);
  const bool acknowledged = state_writer.wait_for_acknowledgments(linger) &&
                            element_set_writer.wait_for_acknowledgments(linger);
  spdlog::info(
      "replay: {} published, {} rejected, {} not published, {} skipped before --from, {} "
      "thinned by --sample-every, {} writes waited for lagging readers{}",
      published, rejected, failed, inputs->skipped_before_from(), inputs->skipped_by_sampling(),
      back_pressure_waits, acknowledged ? ", all acknowledged" : ", NOT all acknowledged in time");
  return failed == 0 && acknowledged ? kExitOk : kExitRuntimeFailure;
}

}  // namespace

void add_replay_command(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<ReplayOptions>();
  auto* cmd = root.add_subcommand(
      "replay",
      "Publish archives to DDS in epoch order: states on OrbitState, TLEs and SGP4 OMMs on "
      "ElementSet (streamed: bounded memory whatever the file size)");
  cmd->add_option("inputs", o->inputs,
                  "Archives recognised by content: state JSON Lines (DESIGN.md contract), TLE "
                  "files, CCSDS OPM/OMM/OEM in KVN or XML; merged in epoch order (each file in "
                  "epoch order)")
      ->required()
      ->check(CLI::ExistingFile);
  auto* rate = cmd->add_option("--rate", o->rate,
                               "Time scale: simulated seconds per wall second (3600 = an hour a "
                               "second)")
                   ->check(CLI::PositiveNumber);
  cmd->add_flag("--max", o->max, "As fast as possible (the default)")->excludes(rate);
  cmd->add_option("--domain", o->domain, "DDS domain id")->capture_default_str();
  cmd->add_option("--from", o->from_utc,
                  "Resume: skip records before this UTC epoch (ISO-8601, e.g. "
                  "2021-12-20T00:00:00Z)");
  cmd->add_option("--sample-every", o->sample_every,
                  "Per object, publish one record per interval (90s, 30m, 8h, 2d): OD-like "
                  "sampling of a dense ephemeris such as an OEM");
  cmd->add_option("--wait-for-readers", o->wait_for_readers,
                  "Before the first record of each topic (OrbitState, ElementSet), wait for this "
                  "many of its readers (0: do not wait)")
      ->capture_default_str();
  cmd->add_option("--discovery-timeout", o->discovery_timeout_s,
                  "How long to wait for those readers [s]")
      ->capture_default_str();
  cmd->add_option("--durable-depth", o->durable_depth,
                  "Records per object kept for readers that join late or restart (transient-local "
                  "history); memory is about objects x depth x 4 kB whatever the file size")
      ->check(CLI::Range(1, bus::qos::kOrbitStateDepth))
      ->capture_default_str();
  cmd->add_option("--linger", o->linger_s,
                  "How long to wait at the end for readers to acknowledge everything, and "
                  "at most for lagging readers to take one record (the writers block while "
                  "readers lag) [s]")
      ->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = run_replay(*o); });
}

}  // namespace argus::cli
