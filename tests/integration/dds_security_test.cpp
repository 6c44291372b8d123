// DDS Security (issue 6): the real argusd, `argus replay` and `argus subscribe` under Cyclone's
// security plugins with the test PKI of deploy/security/make-test-pki.sh. Only the `tracker`
// identity may publish ODs and only certified readers get reports: a participant without
// security, one whose certificate comes from another CA, and a certified `observer` without the
// right to publish all fail to inject states, and the first two cannot read reports either.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "argus/store/store.hpp"
#include "child_process.hpp"
#include "dds_env.hpp"
#include "test_env.hpp"

namespace argus::testing {
namespace {

using namespace std::chrono_literals;

const std::string kDomain = std::to_string(ARGUS_TEST_DOMAIN);

class DdsSecurity : public ::testing::Test {
 protected:
  void SetUp() override {
    pki = dir.path() / "pki";
    std::string err;
    ASSERT_EQ(run_command(
                  {"/bin/bash", std::string(ARGUS_SOURCE_DIR) + "/deploy/security/make-test-pki.sh",
                   pki.string()},
                  dir.path(), "pki", 60s, nullptr, &err),
              0)
        << err;
    sim = (dir.path() / "sim.jsonl").string();
    ASSERT_EQ(run_command({argus_binary(), "simulate", "--out", sim, "--quiet-objects", "1"},
                          dir.path(), "simulate", 60s),
              0);
    store_url = "sqlite://" + (dir.path() / "argus.db").string();
  }

  // argv run with CYCLONEDDS_URI = the loopback profile plus `identity`'s security fragment
  // (no fragment for an empty identity: a participant without security).
  std::vector<std::string> as(const std::string& identity,
                              const std::vector<std::string>& argv) const {
    return with_loopback_dds(
        argv, identity.empty() ? "" : "file://" + (pki / (identity + ".xml")).string());
  }

  // `argus replay` of the simulated catalog as `identity`; returns its exit code.
  int replay_as(const std::string& identity, std::string* err = nullptr) const {
    return run_command(as(identity, {argus_binary(), "replay", sim, "--domain", kDomain,
                                     "--discovery-timeout", "3", "--linger", "5"}),
                       dir.path(), "replay-" + identity, 90s, nullptr, err);
  }

  // `argus subscribe --count 1` as `identity`; returns its exit code and what it printed.
  int subscribe_as(const std::string& identity, const std::string& timeout_s,
                   std::string* out) const {
    return run_command(as(identity, {argus_binary(), "subscribe", "--domain", kDomain, "--count",
                                     "1", "--timeout", timeout_s}),
                       dir.path(), "subscribe-" + identity, 90s, out);
  }

  TempDir dir{"argus-security"};
  std::filesystem::path pki;
  std::string sim;
  std::string store_url;
};

TEST_F(DdsSecurity, OnlyTheTrackerInjectsStatesAndOnlyCertifiedReadersGetReports) {
  ChildProcess daemon(
      as("argusd", {argusd_binary(), "--domain", kDomain, "--store", store_url, "--http", "off"}),
      dir.path() / "argusd.out", dir.path() / "argusd.err");
  ASSERT_TRUE(daemon.wait_for_log("argusd ready", 30s)) << daemon.stderr_text();

  // Without security, and with a certificate of a CA argusd does not trust: the replay finds no
  // reader, publishes into the void and nothing reaches argusd.
  EXPECT_EQ(replay_as(""), 0);
  EXPECT_EQ(replay_as("intruder"), 0);
  // A valid certificate without the right to publish OrbitState: refused locally, and said so.
  std::string observer_err;
  EXPECT_NE(replay_as("observer", &observer_err), 0);
  EXPECT_NE(observer_err.find("Not Allowed By Security"), std::string::npos) << observer_err;
  std::this_thread::sleep_for(1s);
  EXPECT_TRUE(store::open_store(store_url)->tracks().empty()) << daemon.stderr_text();

  // The tracker's states go through (the control: the daemon was listening all along).
  std::string tracker_err;
  ASSERT_EQ(replay_as("tracker", &tracker_err), 0) << tracker_err;
  std::string report_line;
  ASSERT_EQ(subscribe_as("observer", "60", &report_line), 0) << daemon.stderr_text();
  EXPECT_NE(report_line.find("\"object_id\":\"90001\""), std::string::npos) << report_line;

  // The report exists and the observer read it; the uncertified cannot.
  for (const std::string identity : {"", "intruder"}) {
    std::string out;
    EXPECT_EQ(subscribe_as(identity, "5", &out), 1) << identity;
    EXPECT_TRUE(out.empty()) << identity << ": " << out;
  }

  daemon.signal(SIGTERM);
  ASSERT_EQ(daemon.wait(30s).value_or(-1), 0) << daemon.stderr_text();
  const auto stored = store::open_store(store_url);
  EXPECT_EQ(stored->tracks().size(), 2u);
  EXPECT_EQ(stored->query_reports({}).size(), 1u);
}

}  // namespace
}  // namespace argus::testing
