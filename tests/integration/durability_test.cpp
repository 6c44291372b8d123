// Fault tests (issue 6): argusd killed with SIGKILL in the middle of a 10 000-OD replay,
// restarted on the same store, and given the whole replay again, ends with exactly the reports
// of an uninterrupted run: nothing accepted is lost (it was committed before it counted), and
// nothing is reported twice (report ids are deterministic; the resumed tracks skip what they
// already hold).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "argus/io/report_jsonl.hpp"
#include "argus/store/store.hpp"
#include "child_process.hpp"
#include "dds_env.hpp"
#include "test_env.hpp"
// Last: httplib.h pulls in <resolv.h>, whose `_res` macro breaks Eigen headers included after it.
#include <httplib.h>

namespace argus::testing {
namespace {

using namespace std::chrono_literals;

const std::string kDomain = std::to_string(ARGUS_TEST_DOMAIN);

// Equal JSON, floating-point numbers to `relative` (see the test for why not bit for bit): of
// their own size for a scalar, of the array's largest element for an array of numbers (a
// covariance's near-zero off-diagonal terms carry the rounding of its large ones).
void expect_same_json(const nlohmann::json& a, const nlohmann::json& b, const std::string& path,
                      double relative, double scale = 0.0) {
  if (a.is_number_float() || b.is_number_float()) {
    ASSERT_TRUE(a.is_number() && b.is_number()) << path;
    const double x = a.get<double>();
    const double y = b.get<double>();
    EXPECT_LE(std::abs(x - y), relative * std::max({scale, std::abs(x), std::abs(y)})) << path;
    return;
  }
  ASSERT_EQ(a.type(), b.type()) << path;
  if (a.is_object()) {
    ASSERT_EQ(a.size(), b.size()) << path;
    for (const auto& [key, value] : a.items()) {
      ASSERT_TRUE(b.contains(key)) << path << "/" << key;
      expect_same_json(value, b[key], path + "/" + key, relative);
    }
  } else if (a.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << path;
    double largest = 0.0;
    for (const auto* array : {&a, &b}) {
      for (const auto& element : *array) {
        if (element.is_number()) largest = std::max(largest, std::abs(element.get<double>()));
      }
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
      expect_same_json(a[i], b[i], path + "[" + std::to_string(i) + "]", relative, largest);
    }
  } else {
    EXPECT_EQ(a, b) << path;
  }
}

class Durability : public ::testing::Test {
 protected:
  void SetUp() override {
    sim = (dir.path() / "sim.jsonl").string();
    // 770 objects x 13 ODs (3 days, one every 6 h) = 10 010 ODs, 20 of the objects burn.
    // Truth and prediction both J2, so the run is about durability, not about dynamics.
    ASSERT_EQ(run_command({argus_binary(), "simulate", "--out", sim, "--force-model", "j2",
                           "--quiet-objects", "750", "--burning-objects", "20"},
                          dir.path(), "simulate", 120s),
              0);
    config = (dir.path() / "argusd.yaml").string();
    std::ofstream(config) << "pipeline:\n  force_model: j2\n";
  }

  std::unique_ptr<ChildProcess> start_daemon(const std::string& name, const std::string& store) {
    auto daemon = std::make_unique<ChildProcess>(
        with_loopback_dds({argusd_binary(), "--config", config, "--domain", kDomain, "--store",
                           "sqlite://" + (dir.path() / store).string(), "--http", "127.0.0.1:0"}),
        dir.path() / (name + ".out"), dir.path() / (name + ".err"));
    EXPECT_TRUE(daemon->wait_for_log("argusd ready", 30s)) << daemon->stderr_text();
    return daemon;
  }

  void replay_all(const std::string& name) const {
    std::string err;
    ASSERT_EQ(run_command(with_loopback_dds({argus_binary(), "replay", sim, "--domain", kDomain}),
                          dir.path(), name, 300s, nullptr, &err),
              0)
        << err;
  }

  static void stop(ChildProcess& daemon) {
    daemon.signal(SIGTERM);
    ASSERT_EQ(daemon.wait(120s).value_or(-1), 0) << daemon.stderr_text();
  }

  std::map<std::string, nlohmann::json> reports_in(const std::string& store) const {
    std::map<std::string, nlohmann::json> by_id;
    for (const auto& report :
         store::open_store("sqlite://" + (dir.path() / store).string())->query_reports({})) {
      by_id[report.report_id] = io::report_to_json(report);
    }
    return by_id;
  }

  TempDir dir{"argus-durability"};
  std::string sim;
  std::string config;
};

// argus_states_accepted_total from the daemon's /metrics, or -1.
long states_accepted(const ChildProcess& daemon) {
  std::smatch match;
  const std::string log = daemon.stderr_text();
  if (!std::regex_search(log, match, std::regex(R"(http: serving on [0-9.]+:([0-9]+))"))) {
    return -1;
  }
  httplib::Client client("127.0.0.1", std::stoi(match[1]));
  const auto metrics = client.Get("/metrics");
  if (!metrics || !std::regex_search(metrics->body, match,
                                     std::regex(R"(\nargus_states_accepted_total ([0-9.e+]+))"))) {
    return -1;
  }
  return std::lround(std::stod(match[1]));
}

TEST_F(Durability, KilledMidReplayRestartedAndReplayedAgainEndsWithTheUninterruptedReports) {
  // The uninterrupted run.
  {
    auto daemon = start_daemon("argusd-reference", "reference.db");
    replay_all("replay-reference");
    stop(*daemon);
  }
  const auto expected = reports_in("reference.db");
  ASSERT_GE(expected.size(), 15u);  // most of the 20 burns (the smallest may stay hidden)

  // The interrupted run: the replay paced to 10 s (3 days at 25 920x), SIGKILL to the daemon
  // once it has accepted 4 000 ODs, and to the replay with it: a whole node lost.
  {
    auto daemon = start_daemon("argusd-killed", "interrupted.db");
    ChildProcess replay(
        with_loopback_dds({argus_binary(), "replay", sim, "--domain", kDomain, "--rate", "25920"}),
        dir.path() / "replay-killed.out", dir.path() / "replay-killed.err");
    long accepted = 0;
    const auto deadline = std::chrono::steady_clock::now() + 120s;
    while ((accepted = states_accepted(*daemon)) < 4000 &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(20ms);
    }
    daemon->signal(SIGKILL);
    replay.signal(SIGKILL);
    ASSERT_GE(accepted, 4000) << daemon->stderr_text();
    ASSERT_LT(accepted, 10010) << "the replay ended before the kill";
    EXPECT_EQ(daemon->wait(30s).value_or(-1), 128 + SIGKILL);
  }
  EXPECT_LT(reports_in("interrupted.db").size(), expected.size());

  // Restarted on the same store, the whole replay again.
  {
    auto daemon = start_daemon("argusd-restarted", "interrupted.db");
    EXPECT_NE(daemon->stderr_text().find("770 tracks resumed"), std::string::npos)
        << daemon->stderr_text();
    replay_all("replay-again");
    stop(*daemon);
  }
  const auto recovered = reports_in("interrupted.db");
  ASSERT_EQ(recovered.size(), expected.size());
  for (const auto& [id, report] : expected) {
    ASSERT_TRUE(recovered.contains(id)) << id << " is missing after the restart";
    // Two uninterrupted argusd runs already differ in the last digits of the post-fit
    // covariances (~1e-11 relative: rounding that depends on how DDS batched the arrivals;
    // `argus detect`, which reads in one order, is bit-reproducible), so numbers are compared
    // to 1e-9 relative and everything else exactly.
    expect_same_json(report, recovered.at(id), id, 1e-9);
  }
}

}  // namespace
}  // namespace argus::testing
