#pragma once
// systemd's notification protocol (sd_notify(3), through libsystemd) for a `Type=notify` unit
// (deploy/argusd.service): READY=1 once the tracks are resumed and the readers subscribed,
// STOPPING=1 when the drain starts, and WATCHDOG=1 keep-alives when the unit sets WatchdogSec.
// Outside systemd (no NOTIFY_SOCKET in the environment) every call does nothing, so the daemon
// runs the same from a shell, a container or a test.
#include <chrono>
#include <string_view>

namespace argus::argusd {

class ServiceNotifier {
 public:
  // Reads WATCHDOG_USEC (sd_watchdog_enabled(3)): the interval the service manager expects.
  ServiceNotifier();

  void ready(std::string_view status) const;
  void stopping(std::string_view status) const;
  // WATCHDOG=1, at most once per half watchdog interval (systemd's advice); cheap to call from
  // every turn of the daemon's loop.
  void keep_alive();
  bool watchdog_enabled() const { return watchdog_interval_.count() > 0; }

 private:
  std::chrono::microseconds watchdog_interval_{0};
  std::chrono::steady_clock::time_point last_keep_alive_{};
};

}  // namespace argus::argusd
