// argusd under a service manager (issue 6, deploy/argusd.service is Type=notify): the real
// argusd talks systemd's notification protocol to a socket this test listens on, as systemd
// would (sd_notify(3): NOTIFY_SOCKET, WATCHDOG_USEC), so the test needs no systemd.
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "dds_env.hpp"
#include "test_env.hpp"

namespace argus::testing {
namespace {

using namespace std::chrono_literals;

// A datagram socket at `path`, the service manager's end.
class NotifySocket {
 public:
  explicit NotifySocket(const std::string& path) : fd_(::socket(AF_UNIX, SOCK_DGRAM, 0)) {
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    if (fd_ < 0 || path.size() >= sizeof(address.sun_path)) {
      throw std::runtime_error("cannot make a notify socket at " + path);
    }
    std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
      throw std::runtime_error("cannot bind " + path + ": " + std::strerror(errno));
    }
  }
  NotifySocket(const NotifySocket&) = delete;
  NotifySocket& operator=(const NotifySocket&) = delete;
  ~NotifySocket() { ::close(fd_); }

  // The next message, or "" after `timeout`.
  std::string receive(std::chrono::milliseconds timeout) const {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return "";
    char buffer[4096];
    const ssize_t n = ::recv(fd_, buffer, sizeof(buffer), 0);
    return n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : "";
  }

  // Messages until one contains `text` (that one included) or `timeout` passes.
  std::vector<std::string> receive_until(const std::string& text,
                                         std::chrono::milliseconds timeout) const {
    std::vector<std::string> messages;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      const std::string message = receive(100ms);
      if (message.empty()) continue;
      messages.push_back(message);
      if (message.find(text) != std::string::npos) break;
    }
    return messages;
  }

 private:
  int fd_;
};

bool any_contains(const std::vector<std::string>& messages, const std::string& text) {
  for (const auto& m : messages) {
    if (m.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(ArgusdUnderAServiceManager, SaysReadyKeepsTheWatchdogFedAndSaysStopping) {
  TempDir dir{"argus-notify"};
  const std::string socket_path = (dir.path() / "notify.sock").string();
  const NotifySocket manager(socket_path);
  // This suite's second domain (the security test has the first).
  const std::string domain = std::to_string(ARGUS_TEST_DOMAIN + 2);
  ChildProcess daemon(
      with_loopback_dds({argusd_binary(), "--domain", domain, "--store",
                         "sqlite://" + (dir.path() / "argus.db").string(), "--http", "off"},
                        "", {"NOTIFY_SOCKET=" + socket_path, "WATCHDOG_USEC=400000"}),
      dir.path() / "argusd.out", dir.path() / "argusd.err");

  const auto until_ready = manager.receive_until("READY=1", 30s);
  ASSERT_TRUE(any_contains(until_ready, "READY=1")) << daemon.stderr_text();
  EXPECT_TRUE(any_contains(until_ready, "STATUS=domain " + domain)) << until_ready.back();

  // WatchdogSec = 0.4 s: keep-alives every 0.2 s or so; in 1.5 s at least four.
  int keep_alives = 0;
  const auto watch_until = std::chrono::steady_clock::now() + 1500ms;
  while (std::chrono::steady_clock::now() < watch_until) {
    if (manager.receive(100ms) == "WATCHDOG=1") ++keep_alives;
  }
  EXPECT_GE(keep_alives, 4) << daemon.stderr_text();

  daemon.signal(SIGTERM);
  EXPECT_TRUE(any_contains(manager.receive_until("STOPPING=1", 30s), "STOPPING=1"));
  EXPECT_EQ(daemon.wait(30s).value_or(-1), 0) << daemon.stderr_text();
}

TEST(ArgusdUnit, PassesSystemdAnalyzeVerify) {
  // deploy/argusd.service as systemd reads it (syntax, directives, the hardening options), with
  // ExecStart pointed at the argusd under test.
  if (::access("/usr/bin/systemd-analyze", X_OK) != 0) {
    GTEST_SKIP() << "systemd-analyze is not installed (package systemd)";
  }
  TempDir dir{"argus-unit"};
  std::string unit = read_file(std::string(ARGUS_SOURCE_DIR) + "/deploy/argusd.service");
  const std::string installed = "ExecStart=/usr/local/bin/argusd";
  const auto at = unit.find(installed);
  ASSERT_NE(at, std::string::npos);
  unit.replace(at, installed.size(), "ExecStart=" + argusd_binary());
  const auto unit_path = dir.path() / "argusd.service";
  std::ofstream(unit_path) << unit;
  std::string out;
  std::string err;
  EXPECT_EQ(run_command({"/usr/bin/systemd-analyze", "verify", unit_path.string()}, dir.path(),
                        "verify", 60s, &out, &err),
            0)
      << out << err;
  EXPECT_EQ(out + err, "");
}

}  // namespace
}  // namespace argus::testing
