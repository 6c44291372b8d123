// `argus subscribe [--domain N] [--events] [--count K] [--timeout S]`: print what argusd
// publishes on DDS as it arrives, one JSON line per record in DESIGN.md's contract: maneuver
// reports (transient-local, so the reports argusd still holds arrive first), or with --events
// the track events. The live counterpart of `argus query`, for a tracking pipeline that wants
// to re-acquire maneuvered objects at once, and for checking who may read what (DDS Security).
#include <signal.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "argus/bus/endpoints.hpp"
#include "argus/bus/waitset.hpp"
#include "argus/io/report_jsonl.hpp"
#include "commands.hpp"

namespace argus::cli {
namespace {

struct SubscribeOptions {
  std::uint32_t domain = 0;
  bool events = false;
  std::size_t count = 0;   // stop after this many records; 0: never
  double timeout_s = 0.0;  // stop after this long; 0: never
};

// The stop signals, blocked in every thread (Cyclone's threads inherit the mask) and polled by
// the take loop: nothing runs inside a signal handler.
sigset_t block_stop_signals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return signals;
}

bool stop_signal_pending(const sigset_t& signals) {
  timespec no_wait{0, 0};
  return sigtimedwait(&signals, nullptr, &no_wait) > 0;
}

// Takes from `reader` until a stop condition; prints each record with `format`. Returns how
// many were printed.
template <class Reader, class Format>
std::size_t print_until_stopped(const bus::Participant& participant, Reader& reader,
                                const SubscribeOptions& o, const sigset_t& signals,
                                Format&& format) {
  bus::WaitSet waitset(participant);
  waitset.attach(reader.read_condition());
  const auto start = std::chrono::steady_clock::now();
  const auto past_timeout = [&] {
    return o.timeout_s > 0.0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
               o.timeout_s;
  };
  std::size_t printed = 0;
  while ((o.count == 0 || printed < o.count) && !past_timeout() && !stop_signal_pending(signals)) {
    // Short waits: the loop also watches the timeout and the stop signals.
    waitset.wait(std::chrono::milliseconds(200));
    for (const auto& result : reader.take()) {
      if (const auto* record = std::get_if<typename Reader::Record>(&result)) {
        std::fputs((format(*record) + "\n").c_str(), stdout);
        std::fflush(stdout);
        if (++printed == o.count) {
          break;
        }
      } else {
        spdlog::warn("a sample that is not a valid record: {}",
                     std::get<bus::ConversionError>(result).reason);
      }
    }
  }
  return printed;
}

int run_subscribe(const SubscribeOptions& o) {
  const sigset_t signals = block_stop_signals();
  const bus::Participant participant(o.domain);
  std::size_t printed = 0;
  if (o.events) {
    bus::TrackEventReader reader(participant);
    printed = print_until_stopped(participant, reader, o, signals, io::format_event_line);
  } else {
    bus::ManeuverReportReader reader(participant);
    printed = print_until_stopped(participant, reader, o, signals, io::format_report_line);
  }
  spdlog::info("subscribe: {} {} received", printed, o.events ? "events" : "reports");
  if (o.count != 0 && printed < o.count) {
    spdlog::error("subscribe: {} of the {} wanted arrived within {:.0f} s", printed, o.count,
                  o.timeout_s);
    return kExitRuntimeFailure;
  }
  return kExitOk;
}

}  // namespace

void add_subscribe_command(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<SubscribeOptions>();
  auto* cmd = root.add_subcommand(
      "subscribe",
      "Print argusd's maneuver reports (or, with --events, its track events) from DDS as they "
      "arrive, as JSON Lines; the reports argusd still holds come first");
  cmd->add_option("--domain", o->domain, "DDS domain id")->capture_default_str();
  cmd->add_flag("--events", o->events,
                "Track events (rejections, outliers, cross-tags, lost "
                "tracks) instead of maneuver reports");
  cmd->add_option("--count", o->count,
                  "Stop after this many records (exit 1 if fewer arrive before --timeout)");
  cmd->add_option("--timeout", o->timeout_s, "Stop after this many seconds (0: never)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = run_subscribe(*o); });
}

}  // namespace argus::cli
