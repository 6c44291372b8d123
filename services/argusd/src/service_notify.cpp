#include "service_notify.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <systemd/sd-daemon.h>

#include <cstdint>
#include <string>

namespace argus::argusd {

namespace {

void notify(const std::string& message) {
  // < 0: the socket exists but the message could not be sent; worth a warning, not a failure.
  if (const int r = sd_notify(0, message.c_str()); r < 0) {
    spdlog::warn("sd_notify({}) failed: error {}", message, -r);
  }
}

}  // namespace

ServiceNotifier::ServiceNotifier() {
  std::uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0) {
    watchdog_interval_ = std::chrono::microseconds(usec);
    spdlog::info("systemd watchdog: keep-alive every {} ms", usec / 2000);
  }
}

void ServiceNotifier::ready(std::string_view status) const {
  notify(fmt::format("READY=1\nSTATUS={}", status));
}

void ServiceNotifier::stopping(std::string_view status) const {
  notify(fmt::format("STOPPING=1\nSTATUS={}", status));
}

void ServiceNotifier::keep_alive() {
  if (!watchdog_enabled()) {
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (now - last_keep_alive_ < watchdog_interval_ / 2) {
    return;
  }
  last_keep_alive_ = now;
  notify("WATCHDOG=1");
}

}  // namespace argus::argusd
