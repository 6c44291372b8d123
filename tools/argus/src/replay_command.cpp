// `argus replay INPUT... [--rate X | --max] [--domain N]`: publish archived ODs to DDS in epoch
// order, as an OD producer would.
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

struct ReplayOptions {
  std::vector<std::string> inputs;
  double rate = 0.0;  // simulated seconds per wall-clock second; 0 = as fast as possible
  bool max = false;
  std::uint32_t domain = 0;
  std::uint32_t wait_for_readers = 1;
  double discovery_timeout_s = 10.0;
  double linger_s = 30.0;
};

int run_replay(const ReplayOptions& o) {
  std::size_t rejected = 0;
  std::vector<InputState> states;
  try {
    states = read_state_files(o.inputs, [&rejected](const InputRejection& r) {
      ++rejected;
      spdlog::warn("{}: rejected ({}): {}", r.origin, r.reason, r.message);
    });
  } catch (const std::runtime_error& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }
  const bus::Participant participant(o.domain);
  const bus::OrbitStateWriter writer(participant);
  if (o.wait_for_readers > 0 &&
      !writer.wait_for_readers(o.wait_for_readers,
                               std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::duration<double>(o.discovery_timeout_s)))) {
    // The writer is transient-local, so a reader that joins later still gets the history; say
    // so rather than fail.
    spdlog::warn(
        "no {} reader(s) of OrbitState on domain {} after {:.0f} s; publishing anyway "
        "(transient-local: late readers get the history)",
        o.wait_for_readers, o.domain, o.discovery_timeout_s);
  }
  const bool on_terminal = ::isatty(STDERR_FILENO) != 0;
  const auto wall_start = std::chrono::steady_clock::now();
  auto last_progress = wall_start;
  std::size_t published = 0;
  std::size_t failed = 0;
  for (const auto& input : states) {
    if (o.rate > 0.0 && !o.max) {
      // Pace by epoch: the first OD goes at once, the others at their scaled epoch offsets.
      const double sim_s =
          input.record.state.epoch.seconds_since(states.front().record.state.epoch);
      const auto due = wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(sim_s / o.rate));
      std::this_thread::sleep_until(due);
    }
    try {
      writer.write(input.record);
      ++published;
    } catch (const std::exception& e) {
      ++failed;
      spdlog::warn("{}: not published: {}", input.origin, e.what());
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last_progress > std::chrono::seconds(2)) {
      last_progress = now;
      const double elapsed = std::chrono::duration<double>(now - wall_start).count();
      const double per_s = static_cast<double>(published) / elapsed;
      const double eta = per_s > 0 ? static_cast<double>(states.size() - published) / per_s : 0.0;
      const auto line =
          fmt::format("replay: {}/{} published ({:.0f}/s, ETA {:.0f} s), epoch {}", published,
                      states.size(), per_s, eta, input.record.state.epoch.to_utc_iso(0));
      if (on_terminal) {
        std::fprintf(stderr, "\r%s", line.c_str());
      } else {
        spdlog::info("{}", line);
      }
    }
  }
  if (on_terminal) {
    std::fprintf(stderr, "\n");
  }
  // Stay until readers acknowledged everything: leaving earlier would lose the tail
  // (DDS-NOTES.md).
  const bool acknowledged =
      writer.wait_for_acknowledgments(std::chrono::duration_cast<std::chrono::nanoseconds>(
          std::chrono::duration<double>(o.linger_s)));
  spdlog::info("replay: {} published, {} rejected lines, {} not published{}", published, rejected,
               failed, acknowledged ? ", all acknowledged" : ", NOT all acknowledged in time");
  return failed == 0 && acknowledged ? kExitOk : kExitRuntimeFailure;
}

}  // namespace

void add_replay_command(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<ReplayOptions>();
  auto* cmd = root.add_subcommand(
      "replay", "Publish state JSON Lines archives to DDS (topic OrbitState) in epoch order");
  cmd->add_option("inputs", o->inputs, "State JSON Lines files (DESIGN.md contract)")
      ->required()
      ->check(CLI::ExistingFile);
  auto* rate = cmd->add_option("--rate", o->rate,
                               "Time scale: simulated seconds per wall second (3600 = an hour a "
                               "second)")
                   ->check(CLI::PositiveNumber);
  cmd->add_flag("--max", o->max, "As fast as possible (the default)")->excludes(rate);
  cmd->add_option("--domain", o->domain, "DDS domain id")->capture_default_str();
  cmd->add_option("--wait-for-readers", o->wait_for_readers,
                  "Wait for this many OrbitState readers before publishing (0: do not wait)")
      ->capture_default_str();
  cmd->add_option("--discovery-timeout", o->discovery_timeout_s,
                  "How long to wait for those readers [s]")
      ->capture_default_str();
  cmd->add_option("--linger", o->linger_s,
                  "How long to wait at the end for readers to acknowledge everything [s]")
      ->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = run_replay(*o); });
}

}  // namespace argus::cli
