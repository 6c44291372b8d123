// The DDS layer alone (issue 6): how fast OrbitState samples go from a producer through Cyclone
// into a subscriber with Argus's own endpoints and QoS (argus::bus::OrbitStateWriter/Reader,
// qos::orbit_states_writer/reader), without the pipeline. Two processes on loopback, as ddsperf
// runs, so that the figure can stand beside `ddsperf pub size N` / `ddsperf sub`:
//
//   dds_layer_bench size FILE...                      serialized size of the records (XCDR1
//                                                     payload, what ddsperf's "size" counts)
//   dds_layer_bench sub --domain N --samples M        take M samples as argusd does, print rate
//   dds_layer_bench pub --domain N --samples M FILE...  write M samples cycling over the records
//
// The records come from state JSON Lines files (the e2e bench's scenario), parsed before timing,
// so the samples are the ones the daemon gets, keys and sizes included. Both sides include the
// record <-> IDL conversion: that is part of what the bus layer costs argusd. tools/bench/
// e2e_bench.sh runs all three.
#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/q_protocol.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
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

int run_pub(std::uint32_t domain, std::uint64_t samples, std::int32_t durable_depth, bool batch,
            const std::vector<std::string>& paths) {
  const auto records = load_records(paths);
  const argus::bus::Participant participant(domain);
  // ddsperf packs many samples into one datagram (write batching, flushed after each burst);
  // argus replay and argusd send one datagram per write. --batch shows what batching would buy.
  // Cyclone reads the setting when a writer is created, so it goes before the writer.
  if (batch) dds_write_set_batch(true);
  argus::bus::EndpointOptions options;
  // As `argus replay` publishes (its --durable-depth default): the transient-local history
  // then costs what it costs the real producer, no more.
  options.durable_depth = durable_depth;
  const argus::bus::OrbitStateWriter writer(participant, options);
  if (!writer.wait_for_readers(1, std::chrono::seconds(20))) {
    std::fprintf(stderr, "dds_layer_bench pub: no reader on domain %u within 20 s\n", domain);
    return 1;
  }
  const auto start = Clock::now();
  for (std::uint64_t i = 0; i < samples; ++i) {
    writer.write(records[i % records.size()]);
  }
  if (batch) dds_write_flush(writer.writer().handle());
  const auto written = Clock::now();
  const bool acknowledged = writer.wait_for_acknowledgments(std::chrono::seconds(60));
  const auto end = Clock::now();
  std::printf("pub: %llu samples written in %.2f s (%.0f/s), all acknowledged after %.2f s%s\n",
              static_cast<unsigned long long>(samples), seconds_between(start, written),
              static_cast<double>(samples) / seconds_between(start, written),
              seconds_between(start, end), acknowledged ? "" : " (NOT all acknowledged)");
  return acknowledged ? 0 : 1;
}

int run_sub(std::uint32_t domain, std::uint64_t samples, double timeout_s) {
  const argus::bus::Participant participant(domain);
  argus::bus::OrbitStateReader reader(participant);
  argus::bus::WaitSet waitset(participant);
  waitset.attach(reader.read_condition());
  // The daemon's loop (services/argusd): wait, then take batches of its default max_batch until
  // the reader is empty, converting every sample to a record.
  constexpr std::size_t kMaxBatch = 256;
  std::uint64_t received = 0;
  std::uint64_t errors = 0;
  Clock::time_point first;
  Clock::time_point last;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout_s));
  std::printf("sub: ready\n");
  std::fflush(stdout);
  // Stop at the count, at the deadline, or when nothing came for a while after the first sample:
  // a reader that lags more than a keep-last depth per object loses the overwritten samples
  // (keep-last is not "lost" in the reader's status), so the count may never be reached.
  constexpr auto kIdle = std::chrono::seconds(3);
  while (received + errors < samples && Clock::now() < deadline &&
         (received + errors == 0 || Clock::now() - last < kIdle)) {
    waitset.wait(std::chrono::milliseconds(200));
    for (;;) {
      const auto batch = reader.take(kMaxBatch);
      if (batch.empty()) break;
      if (received + errors == 0) first = Clock::now();
      for (const auto& result : batch) {
        if (std::holds_alternative<argus::io::StateRecord>(result)) {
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
  std::int32_t durable_depth = 4;
  bool batch = false;
  double timeout_s = 120.0;
  std::vector<std::string> paths;

  auto* size = app.add_subcommand("size", "Serialized size of the records (XCDR1 payload)");
  size->add_option("files", paths, "State JSON Lines files")->required();
  auto* pub = app.add_subcommand("pub", "Write --samples samples, cycling over the records");
  pub->add_option("--domain", domain, "DDS domain id")->capture_default_str();
  pub->add_option("--samples", samples, "Samples to write")->capture_default_str();
  pub->add_option("--durable-depth", durable_depth,
                  "Transient-local depth per object (argus replay's default)")
      ->capture_default_str();
  pub->add_flag("--batch", batch, "Cyclone write batching, as ddsperf writes (not as Argus does)");
  pub->add_option("files", paths, "State JSON Lines files")->required();
  auto* sub = app.add_subcommand("sub", "Take --samples samples as argusd does; print the rate");
  sub->add_option("--domain", domain, "DDS domain id")->capture_default_str();
  sub->add_option("--samples", samples, "Samples to wait for")->capture_default_str();
  sub->add_option("--timeout", timeout_s, "Give up after this long [s]")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    if (size->parsed()) return run_size(paths);
    if (pub->parsed()) return run_pub(domain, samples, durable_depth, batch, paths);
    return run_sub(domain, samples, timeout_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_layer_bench: %s\n", e.what());
    return 1;
  }
}
