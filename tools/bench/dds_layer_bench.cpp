// The DDS layer alone (issue 6): how fast OrbitState samples go from a producer through Cyclone
// into a subscriber with Argus's own endpoints and QoS (argus::bus::OrbitStateWriter/Reader,
// qos::orbit_states_writer/reader), without the pipeline. Two processes on loopback, as ddsperf
// runs, so that the figure can stand beside `ddsperf pub size N` / `ddsperf sub`:
//
//   dds_layer_bench size FILE...                      serialized size of the records (XCDR1
//                                                     payload, what ddsperf's "size" counts)
//   dds_layer_bench sub --domain N [--warmup W] --samples M   take W + M samples as argusd
//                                                     does, print the rate of the last M
//   dds_layer_bench pub --domain N [--warmup W] --samples M FILE...  write W + M samples
//                                                     cycling over the records, as argus replay
//                                                     writes (batched, KEEP_ALL, durable depth 4)
//
// The warm-up fills the writer's transient-local history first (see run_pub), so that the
// timed samples show a producer in its steady state, as a long-running one is.
//
// The records come from state JSON Lines files (the e2e bench's scenario), parsed before timing,
// so the samples are the ones the daemon gets, keys and sizes included. Both sides include the
// record <-> IDL conversion: that is part of what the bus layer costs argusd. tools/bench/
// e2e_bench.sh runs all three.
#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/q_protocol.h>
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "argus/bus/endpoints.hpp"
#include "argus/bus/waitset.hpp"
#include "argus/io/state_jsonl.hpp"
#include "state_files.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

std::vector<argus::io::StateRecord> load_records(const std::vector<std::string>& paths) {
  auto records = argus::bench::read_state_files(paths);
  if (records.empty()) throw std::runtime_error("no state records in the input files");
  return records;
}

// Bytes Cyclone puts on the wire for one sample's payload: the XCDR1 stream of the IDL struct
// (without the 4-byte encapsulation header, as ddsperf's "size" counts its own samples).
std::uint32_t serialized_size(const argus::io::StateRecord& record) {
  const argus::bus::OrbitStateSample sample(record);
  dds_ostream_t stream;
  dds_ostream_init(&stream, 0, CDR_ENC_VERSION_1);
  dds_stream_write(&stream, reinterpret_cast<const char*>(&sample.get()),
                   argus_OrbitState_desc.m_ops);
  const std::uint32_t size = stream.m_index;
  dds_ostream_fini(&stream);
  return size;
}

int run_size(const std::vector<std::string>& paths) {
  const auto records = load_records(paths);
  std::uint64_t total = 0;
  std::uint32_t smallest = UINT32_MAX;
  std::uint32_t largest = 0;
  for (const auto& record : records) {
    const std::uint32_t size = serialized_size(record);
    total += size;
    smallest = std::min(smallest, size);
    largest = std::max(largest, size);
  }
  const auto mean = static_cast<double>(total) / static_cast<double>(records.size());
  // Machine-readable first (e2e_bench.sh reads it), then for people.
  std::printf("size_bytes=%.0f min=%u max=%u records=%zu\n", mean, smallest, largest,
              records.size());
  return 0;
}

int run_pub(std::uint32_t domain, std::uint64_t warmup, std::uint64_t samples,
            std::int32_t durable_depth, bool batch, const std::vector<std::string>& paths) {
  const auto records = load_records(paths);
  const argus::bus::Participant participant(domain);
  // As argus replay publishes: write batching (many samples per datagram, as ddsperf writes
  // too), flushed every bus::kWritesPerFlush writes. --no-batch shows one datagram per write, what
  // it would cost without. Cyclone reads the setting when a writer is created, so it goes before
  // the writer.
  argus::bus::set_write_batching(batch);
  argus::bus::EndpointOptions options;
  // As `argus replay` publishes (its --durable-depth default): the transient-local history
  // then costs what it costs the real producer, no more.
  options.durable_depth = durable_depth;
  const argus::bus::OrbitStateWriter writer(participant, options);
  if (!writer.wait_for_readers(1, std::chrono::seconds(20))) {
    std::fprintf(stderr, "dds_layer_bench pub: no reader on domain %u within 20 s\n", domain);
    return 1;
  }
  // As argus replay writes: again while the reader holds the KEEP_ALL writer back, counted.
  std::uint64_t back_pressure_waits = 0;
  std::uint64_t next = 0;
  auto write_records = [&](std::uint64_t count) {
    for (std::uint64_t i = 0; i < count; ++i, ++next) {
      back_pressure_waits +=
          writer.write_with_back_pressure(records[next % records.size()], std::chrono::seconds(60));
      if ((i + 1) % argus::bus::kWritesPerFlush == 0) writer.flush();
    }
    writer.flush();
  };
  // --warmup: the first samples fill the writer's transient-local history (durable depth per
  // object), untimed. Filling it is a one-off cost of every producer's start (each kept sample
  // is new memory, ~4 kB in Cyclone 0.10, faulted in page by page); a long-running producer
  // then recycles that memory, which is what the timed part measures.
  if (warmup > 0) {
    const auto warm_start = Clock::now();
    write_records(warmup);
    const bool warm = writer.wait_for_acknowledgments(std::chrono::seconds(120));
    std::printf("pub: warm-up of %llu samples in %.2f s (%.0f/s)%s\n",
                static_cast<unsigned long long>(warmup), seconds_between(warm_start, Clock::now()),
                static_cast<double>(warmup) / seconds_between(warm_start, Clock::now()),
                warm ? "" : " (NOT all acknowledged)");
    std::this_thread::sleep_for(std::chrono::seconds(1));  // the reader's clock starts after it
  }
  const auto start = Clock::now();
  write_records(samples);
  const auto written = Clock::now();
  const bool acknowledged = writer.wait_for_acknowledgments(std::chrono::seconds(60));
  const auto end = Clock::now();
  // The producer's peak memory: the records, plus what the writer keeps per object (~4 kB a
  // kept sample in Cyclone 0.10; qos.hpp).
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf(
      "pub: %llu samples written in %.2f s (%.0f/s), all acknowledged after %.2f s%s; %llu "
      "writes waited for the reader; max RSS %.0f MB\n",
      static_cast<unsigned long long>(samples), seconds_between(start, written),
      static_cast<double>(samples) / seconds_between(start, written), seconds_between(start, end),
      acknowledged ? "" : " (NOT all acknowledged)",
      static_cast<unsigned long long>(back_pressure_waits),
      static_cast<double>(usage.ru_maxrss) / 1024.0);
  return acknowledged ? 0 : 1;
}

int run_sub(std::uint32_t domain, std::uint64_t warmup, std::uint64_t samples, double timeout_s) {
  const argus::bus::Participant participant(domain);
  argus::bus::OrbitStateReader reader(participant);
  argus::bus::WaitSet waitset(participant);
  waitset.attach(reader.read_condition());
  // The daemon's loop (services/argusd): wait, then take batches of its default max_batch until
  // the reader is empty, converting every sample to a record.
  constexpr std::size_t kMaxBatch = 256;
  std::vector<argus::bus::OrbitStateReader::Result> batch;
  std::uint64_t received = 0;
  std::uint64_t errors = 0;
  Clock::time_point first;
  Clock::time_point last;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout_s));
  std::printf("sub: ready\n");
  std::fflush(stdout);
  // Stop at the count, at the deadline, or when nothing came for a while after the first sample
  // (a producer that died, or a keep-last one that overwrote samples this reader lagged behind:
  // keep-last is not "lost" in the reader's status, so the count may never be reached).
  constexpr auto kIdle = std::chrono::seconds(3);
  // The first --warmup samples are taken but not timed or counted (see run_pub).
  std::uint64_t warm = 0;
  while (received + errors < samples && Clock::now() < deadline &&
         (received + errors + warm == 0 || Clock::now() - last < kIdle)) {
    waitset.wait(std::chrono::milliseconds(200));
    for (;;) {
      reader.take(kMaxBatch, batch);
      if (batch.empty()) break;
      last = Clock::now();
      // A batch may hold the last warm-up samples and the first timed ones.
      const auto skipped =
          static_cast<std::size_t>(std::min<std::uint64_t>(batch.size(), warmup - warm));
      warm += skipped;
      if (skipped == batch.size()) continue;
      if (received + errors == 0) first = Clock::now();
      for (auto result = batch.begin() + static_cast<std::ptrdiff_t>(skipped);
           result != batch.end(); ++result) {
        if (std::holds_alternative<argus::io::StateRecord>(*result)) {
          ++received;
        } else {
          ++errors;
        }
      }
      last = Clock::now();
    }
  }
  const auto status = reader.status();
  const double seconds = received > 1 ? seconds_between(first, last) : 0.0;
  const double rate = seconds > 0.0 ? static_cast<double>(received) / seconds : 0.0;
  // Machine-readable (e2e_bench.sh reads it): the rate from the first to the last sample taken.
  std::printf(
      "received=%llu wanted=%llu seconds=%.3f rate=%.0f conversion_errors=%llu lost=%u "
      "rejected=%u\n",
      static_cast<unsigned long long>(received), static_cast<unsigned long long>(samples), seconds,
      rate, static_cast<unsigned long long>(errors), status.samples_lost, status.samples_rejected);
  return received > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The DDS layer alone: OrbitState samples through argus::bus with Argus's QoS"};
  app.require_subcommand(1);
  std::uint32_t domain = 93;
  std::uint64_t samples = 1'000'000;
  std::uint64_t warmup = 0;
  std::int32_t durable_depth = 4;
  bool batch = true;
  double timeout_s = 120.0;
  std::vector<std::string> paths;

  auto* size = app.add_subcommand("size", "Serialized size of the records (XCDR1 payload)");
  size->add_option("files", paths, "State JSON Lines files")->required();
  auto* pub = app.add_subcommand("pub", "Write --samples samples, cycling over the records");
  pub->add_option("--domain", domain, "DDS domain id")->capture_default_str();
  pub->add_option("--samples", samples, "Samples to write, timed")->capture_default_str();
  pub->add_option("--warmup", warmup,
                  "Samples to write first, untimed, to fill the transient-local history")
      ->capture_default_str();
  pub->add_option("--durable-depth", durable_depth,
                  "Transient-local depth per object (argus replay's default)")
      ->capture_default_str();
  pub->add_flag("!--no-batch", batch,
                "One datagram per write, without Cyclone's write batching (argus replay and "
                "ddsperf batch)");
  pub->add_option("files", paths, "State JSON Lines files")->required();
  auto* sub = app.add_subcommand("sub", "Take --samples samples as argusd does; print the rate");
  sub->add_option("--domain", domain, "DDS domain id")->capture_default_str();
  sub->add_option("--samples", samples, "Samples to wait for after the warm-up")
      ->capture_default_str();
  sub->add_option("--warmup", warmup, "Samples to take first, untimed (the pub's --warmup)")
      ->capture_default_str();
  sub->add_option("--timeout", timeout_s, "Give up after this long [s]")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    if (size->parsed()) return run_size(paths);
    if (pub->parsed()) return run_pub(domain, warmup, samples, durable_depth, batch, paths);
    return run_sub(domain, warmup, samples, timeout_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_layer_bench: %s\n", e.what());
    return 1;
  }
}
