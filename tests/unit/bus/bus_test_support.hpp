#pragma once
// Helpers of the bus tests: the test domain, per-process topic names, bit-exact record
// comparison, and a peer process (bus_test_peer) for traffic that really crosses loopback.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "argus/io/records.hpp"

extern char** environ;

namespace argus::bus::testing {

// tests/unit/bus/CMakeLists.txt sets ARGUS_TEST_DOMAIN (and CYCLONEDDS_URI, the loopback
// profile); every suite has its own domain (DDS-NOTES.md).
inline std::uint32_t test_domain() {
  const char* text = std::getenv("ARGUS_TEST_DOMAIN");
  return text == nullptr ? 71u : static_cast<std::uint32_t>(std::stoul(text));
}

// Topic names private to this process, so that concurrent runs of the suite (several build
// trees, ctest -j) on the same domain never see each other's samples.
inline std::string unique_topic(const std::string& name) {
  return "argus_test_" + std::to_string(::getpid()) + "_" + name;
}

inline std::uint64_t bits(double value) {
  return std::bit_cast<std::uint64_t>(value);
}

inline void expect_same_bits(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const std::string& what) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(bits(a[i]), bits(b[i])) << what << "[" << i << "]";
  }
}

inline void expect_same_bits(const std::optional<double>& a, const std::optional<double>& b,
                             const std::string& what) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what;
  if (a) {
    EXPECT_EQ(bits(*a), bits(*b)) << what;
  }
}

inline void expect_same_bits(const std::optional<astro::Matrix6d>& a,
                             const std::optional<astro::Matrix6d>& b, const std::string& what) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what;
  if (a) {
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        EXPECT_EQ(bits((*a)(i, j)), bits((*b)(i, j))) << what << "(" << i << "," << j << ")";
      }
    }
  }
}

inline void expect_same_state(const io::StateRecord& a, const io::StateRecord& b) {
  EXPECT_EQ(a.object_id, b.object_id);
  EXPECT_EQ(a.frame, b.frame);
  EXPECT_EQ(a.epoch_scale, b.epoch_scale);
  EXPECT_EQ(a.state.epoch.tai_ns(), b.state.epoch.tai_ns());
  expect_same_bits(a.state.position_m, b.state.position_m, "position_m");
  expect_same_bits(a.state.velocity_mps, b.state.velocity_mps, "velocity_mps");
  expect_same_bits(a.covariance, b.covariance, "covariance");
  expect_same_bits(a.drag_m2kg, b.drag_m2kg, "drag_m2kg");
  expect_same_bits(a.srp_m2kg, b.srp_m2kg, "srp_m2kg");
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.od_sequence, b.od_sequence);
}

inline void expect_same_report(const io::ManeuverReport& a, const io::ManeuverReport& b) {
  EXPECT_EQ(a.report_id, b.report_id);
  EXPECT_EQ(a.object_id, b.object_id);
  EXPECT_EQ(a.detected_before.tai_ns(), b.detected_before.tai_ns());
  EXPECT_EQ(a.detected_after.tai_ns(), b.detected_after.tai_ns());
  EXPECT_EQ(a.model, b.model);
  ASSERT_EQ(a.burns.size(), b.burns.size());
  for (std::size_t i = 0; i < a.burns.size(); ++i) {
    const io::Burn& x = a.burns[i];
    const io::Burn& y = b.burns[i];
    const std::string at = "burns[" + std::to_string(i) + "].";
    EXPECT_EQ(x.start.tai_ns(), y.start.tai_ns()) << at;
    EXPECT_EQ(bits(x.duration_s), bits(y.duration_s)) << at;
    expect_same_bits(x.dv_rtn_mps, y.dv_rtn_mps, at + "dv_rtn_mps");
    expect_same_bits(x.accel_mps2, y.accel_mps2, at + "accel_mps2");
    expect_same_bits(x.sigma.start_s, y.sigma.start_s, at + "sigma.start_s");
    expect_same_bits(x.sigma.duration_s, y.sigma.duration_s, at + "sigma.duration_s");
    ASSERT_EQ(x.sigma.dv_rtn_mps.has_value(), y.sigma.dv_rtn_mps.has_value()) << at;
    if (x.sigma.dv_rtn_mps) {
      expect_same_bits(*x.sigma.dv_rtn_mps, *y.sigma.dv_rtn_mps, at + "sigma.dv_rtn_mps");
    }
    expect_same_bits(x.sigma.accel_mps2, y.sigma.accel_mps2, at + "sigma.accel_mps2");
    expect_same_bits(x.sigma.dv_mps, y.sigma.dv_mps, at + "sigma.dv_mps");
  }
  EXPECT_EQ(bits(a.dv_total_mps), bits(b.dv_total_mps));
  expect_same_bits(a.sigma.dv_total_mps, b.sigma.dv_total_mps, "sigma.dv_total_mps");
  EXPECT_EQ(bits(a.fit.chi2_before), bits(b.fit.chi2_before));
  EXPECT_EQ(bits(a.fit.chi2_after), bits(b.fit.chi2_after));
  EXPECT_EQ(a.fit.iterations, b.fit.iterations);
  EXPECT_EQ(a.fit.method, b.fit.method);
  ASSERT_EQ(a.alternatives.size(), b.alternatives.size());
  for (std::size_t i = 0; i < a.alternatives.size(); ++i) {
    EXPECT_EQ(a.alternatives[i].model, b.alternatives[i].model);
    EXPECT_EQ(bits(a.alternatives[i].dv_total_mps), bits(b.alternatives[i].dv_total_mps));
    EXPECT_EQ(bits(a.alternatives[i].chi2), bits(b.alternatives[i].chi2));
  }
  EXPECT_EQ(a.post_state.frame, b.post_state.frame);
  EXPECT_EQ(a.post_state.state.epoch.tai_ns(), b.post_state.state.epoch.tai_ns());
  expect_same_bits(a.post_state.state.position_m, b.post_state.state.position_m, "post position");
  expect_same_bits(a.post_state.state.velocity_mps, b.post_state.state.velocity_mps,
                   "post velocity");
  expect_same_bits(a.post_state.covariance, b.post_state.covariance, "post covariance");
  EXPECT_EQ(a.confirmed, b.confirmed);
  EXPECT_EQ(a.extensions, b.extensions);
}

inline void expect_same_event(const io::TrackEvent& a, const io::TrackEvent& b) {
  EXPECT_EQ(a.object_id, b.object_id);
  ASSERT_EQ(a.epoch.has_value(), b.epoch.has_value());
  if (a.epoch) {
    EXPECT_EQ(a.epoch->tai_ns(), b.epoch->tai_ns());
  }
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.detail, b.detail);
  EXPECT_EQ(a.source, b.source);
}

// The peer executable (bus_test_peer.cpp) run as a child with pipes on its stdin and stdout.
// It inherits the environment (CYCLONEDDS_URI).
class PeerProcess {
 public:
  explicit PeerProcess(const std::vector<std::string>& arguments) {
    int to_child[2];
    int from_child[2];
    if (::pipe(to_child) != 0 || ::pipe(from_child) != 0) {
      throw std::runtime_error("pipe failed");
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, to_child[0], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, from_child[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, to_child[1]);
    posix_spawn_file_actions_addclose(&actions, from_child[0]);
    std::vector<std::string> all = {ARGUS_BUS_PEER};
    all.insert(all.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& a : all) {
      argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    const int rc = posix_spawn(&pid_, ARGUS_BUS_PEER, &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(to_child[0]);
    ::close(from_child[1]);
    if (rc != 0) {
      ::close(to_child[1]);
      ::close(from_child[0]);
      throw std::runtime_error("posix_spawn " ARGUS_BUS_PEER " failed");
    }
    stdin_ = to_child[1];
    stdout_ = ::fdopen(from_child[0], "r");
  }
  ~PeerProcess() {
    close_stdin();
    if (pid_ > 0) {
      static_cast<void>(wait());
    }
    if (stdout_ != nullptr) {
      std::fclose(stdout_);
    }
  }
  PeerProcess(const PeerProcess&) = delete;
  PeerProcess& operator=(const PeerProcess&) = delete;

  // One line the peer printed (without the newline); empty at end of file.
  std::string read_line() {
    std::string line;
    for (int c = std::fgetc(stdout_); c != EOF && c != '\n'; c = std::fgetc(stdout_)) {
      line.push_back(static_cast<char>(c));
    }
    return line;
  }
  // Tells the peer we are done (it exits when its stdin closes).
  void close_stdin() {
    if (stdin_ >= 0) {
      ::close(stdin_);
      stdin_ = -1;
    }
  }
  // Kills the peer without letting it say goodbye (a crashed process).
  void kill_hard() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
    }
  }
  // The peer's exit status (-1 if it did not exit normally).
  int wait() {
    int status = 0;
    const pid_t pid = pid_;
    pid_ = -1;
    if (::waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) {
      return -1;
    }
    return WEXITSTATUS(status);
  }

 private:
  pid_t pid_ = -1;
  int stdin_ = -1;
  FILE* stdout_ = nullptr;
};

}  // namespace argus::bus::testing
