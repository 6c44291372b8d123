// Maneuver latency measured outside the daemon (issue 6): from publishing the OD that confirms a
// maneuver to receiving its ManeuverReport on DDS, from a running argusd, while a quiet catalog
// streams at a steady rate (tools/bench/e2e_bench.sh starts argusd and runs this):
//
//   report_latency_bench --domain N --rate ODS_PER_S --quiet FILE... --burners FILE...
//
// Every record of the quiet and the burning objects' state JSON Lines (argus simulate) is
// published once, in epoch order, evenly spaced at --rate: a fixed load rather than argus
// replay's "as fast as possible", because under a backlog the latency measures the queue, not
// the daemon. Within one epoch the burners' ODs are spread evenly among the quiet ones, so that
// their maneuvers (each one an estimation of several models) do not all arrive in one batch.
//
// A report's confirming OD is its object's first OD after the report's detected_after epoch (the
// jump OD); the latency is the wall time from just before that OD's write to the report's
// arrival. Reports of quiet objects (false alarms) and unconfirmed reports are counted apart.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "argus/bus/endpoints.hpp"
#include "argus/bus/waitset.hpp"
#include "argus/io/state_jsonl.hpp"
#include "state_files.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::uint32_t domain = 93;
  double rate = 1000.0;
  std::vector<std::string> quiet_paths;
  std::vector<std::string> burner_paths;
  double timeout_s = 120.0;
  std::int32_t durable_depth = 4;
};

struct Outgoing {
  argus::io::StateRecord record;
  bool burner = false;
};

// Epoch order; inside an epoch, the burners' records at evenly spaced positions among the quiet
// ones (the i-th of B at (i + 1/2) Q / B).
std::vector<Outgoing> publication_order(std::vector<argus::io::StateRecord> quiet,
                                        std::vector<argus::io::StateRecord> burners) {
  std::map<argus::astro::Epoch,
           std::pair<std::vector<argus::io::StateRecord>, std::vector<argus::io::StateRecord>>>
      by_epoch;
  for (auto& record : quiet) by_epoch[record.state.epoch].first.push_back(std::move(record));
  for (auto& record : burners) by_epoch[record.state.epoch].second.push_back(std::move(record));
  std::vector<Outgoing> order;
  for (auto& [epoch, group] : by_epoch) {
    auto& [q, b] = group;
    std::size_t next_burner = 0;
    for (std::size_t i = 0; i <= q.size(); ++i) {
      // Burners whose slot (2k + 1) Q / (2B) falls before quiet record i.
      while (next_burner < b.size() && (2 * next_burner + 1) * q.size() < 2 * i * b.size() + 1) {
        order.push_back({std::move(b[next_burner++]), true});
      }
      if (i < q.size()) order.push_back({std::move(q[i]), false});
    }
    while (next_burner < b.size()) order.push_back({std::move(b[next_burner++]), true});
  }
  return order;
}

// What the report thread and the publishing loop share.
struct Ledger {
  std::mutex mutex;
  // Per burning object, the epochs of its published ODs and when each was written.
  std::map<std::string, std::vector<std::pair<argus::astro::Epoch, Clock::time_point>>> published;
  std::set<std::string> reported;  // burners with a confirmed report (the first one counts)
  std::vector<double> latencies_s;
  std::size_t false_alarms = 0;
  std::size_t unconfirmed = 0;
  std::size_t unmatched = 0;  // a report before its confirming OD was written: should not happen
};

void on_report(Ledger& ledger, const argus::io::ManeuverReport& report, Clock::time_point now) {
  std::lock_guard lock(ledger.mutex);
  const auto it = ledger.published.find(report.object_id);
  if (it == ledger.published.end()) {
    ++ledger.false_alarms;
    return;
  }
  if (!report.confirmed) {
    ++ledger.unconfirmed;
    return;
  }
  if (!ledger.reported.insert(report.object_id).second) return;
  for (const auto& [epoch, written] : it->second) {
    if (epoch > report.detected_after) {
      ledger.latencies_s.push_back(std::chrono::duration<double>(now - written).count());
      std::printf("report %s: object %s, %.3f s after its confirming OD (%s)\n",
                  report.report_id.c_str(), report.object_id.c_str(), ledger.latencies_s.back(),
                  epoch.to_utc_iso(0).c_str());
      std::fflush(stdout);
      return;
    }
  }
  ++ledger.unmatched;
}

// Nearest-rank percentile of sorted values.
double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::nan("");
  const auto rank =
      static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

int run(const Options& o) {
  const auto burner_records = argus::bench::read_state_files(o.burner_paths);
  std::set<std::string> burner_ids;
  for (const auto& record : burner_records) burner_ids.insert(record.object_id);
  const auto order =
      publication_order(argus::bench::read_state_files(o.quiet_paths), burner_records);

  const argus::bus::Participant participant(o.domain);
  argus::bus::EndpointOptions writer_options;
  writer_options.durable_depth = o.durable_depth;  // as argus replay publishes
  const argus::bus::OrbitStateWriter writer(participant, writer_options);
  argus::bus::ManeuverReportReader reports(participant);
  if (!writer.wait_for_readers(1, std::chrono::seconds(20)) ||
      !reports.wait_for_writers(1, std::chrono::seconds(20))) {
    std::fprintf(stderr, "report_latency_bench: argusd not found on domain %u within 20 s\n",
                 o.domain);
    return 1;
  }
  Ledger ledger;
  for (const auto& id : burner_ids) ledger.published[id];
  std::atomic<bool> stop{false};
  std::thread report_thread([&] {
    argus::bus::WaitSet waitset(participant);
    waitset.attach(reports.read_condition());
    while (!stop) {
      waitset.wait(std::chrono::milliseconds(100));
      for (const auto& result : reports.take()) {
        if (const auto* report = std::get_if<argus::io::ManeuverReport>(&result)) {
          on_report(ledger, *report, Clock::now());
        }
      }
    }
    waitset.detach(reports.read_condition());
  });

  const auto start = Clock::now();
  const std::chrono::duration<double> spacing(1.0 / o.rate);
  for (std::size_t i = 0; i < order.size(); ++i) {
    std::this_thread::sleep_until(
        start + std::chrono::duration_cast<Clock::duration>(spacing * static_cast<double>(i)));
    if (order[i].burner) {
      std::lock_guard lock(ledger.mutex);
      ledger.published[order[i].record.object_id].emplace_back(order[i].record.state.epoch,
                                                               Clock::now());
    }
    writer.write(order[i].record);
  }
  const double publish_s = std::chrono::duration<double>(Clock::now() - start).count();
  // The last confirmations may still be estimating.
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(o.timeout_s));
  while (Clock::now() < deadline) {
    {
      std::lock_guard lock(ledger.mutex);
      if (ledger.reported.size() + ledger.unconfirmed >= burner_ids.size()) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  stop = true;
  report_thread.join();

  std::lock_guard lock(ledger.mutex);
  auto sorted = ledger.latencies_s;
  std::sort(sorted.begin(), sorted.end());
  std::printf("published %zu ODs (%zu of them of the %zu burning objects) in %.1f s = %.0f ODs/s\n",
              order.size(), burner_records.size(), burner_ids.size(), publish_s,
              static_cast<double>(order.size()) / publish_s);
  // Machine-readable (e2e_bench.sh reads it).
  std::printf(
      "latency n=%zu of=%zu p50=%.3f p90=%.3f p99=%.3f max=%.3f false_alarms=%zu "
      "unconfirmed=%zu unmatched=%zu\n",
      sorted.size(), burner_ids.size(), percentile(sorted, 50), percentile(sorted, 90),
      percentile(sorted, 99), sorted.empty() ? std::nan("") : sorted.back(), ledger.false_alarms,
      ledger.unconfirmed, ledger.unmatched);
  return sorted.size() == burner_ids.size() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Latency from a maneuver's confirming OD to its report on DDS, from a running argusd, "
      "under a steady quiet load"};
  Options o;
  app.add_option("--domain", o.domain, "DDS domain id")->capture_default_str();
  app.add_option("--rate", o.rate, "ODs per second, quiet and burning together")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--quiet", o.quiet_paths, "State JSON Lines of the quiet objects")->required();
  app.add_option("--burners", o.burner_paths, "State JSON Lines of the burning objects")
      ->required();
  app.add_option("--timeout", o.timeout_s, "After the last OD, wait this long for reports [s]")
      ->capture_default_str();
  app.add_option("--durable-depth", o.durable_depth,
                 "Transient-local depth per object (argus replay's default)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "report_latency_bench: %s\n", e.what());
    return 1;
  }
}
