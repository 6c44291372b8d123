// Fault tests (issue 6): argusd killed with SIGKILL in the middle of a 10 000-OD replay,
// restarted on the same store, and given the whole replay again, ends with exactly the reports
// of an uninterrupted run: nothing accepted is lost (it was committed before it counted), and
// nothing is reported twice (report ids are deterministic; the resumed tracks skip what they
// already hold).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../unit/store/postgres_test_database.hpp"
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

// ctest runs the tests in parallel: each takes its own domain, so that one's daemon never hears
// the other's replay.
std::string test_domain() {
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  int offset = 0;
  if (name.rfind("Postgres", 0) == 0) {
    offset = 1;
  } else if (name.rfind("Hostile", 0) == 0) {
    offset = 2;
  }
  return std::to_string(ARGUS_TEST_DOMAIN + offset);
}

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

  std::string sqlite_url(const std::string& file) const {
    return "sqlite://" + (dir.path() / file).string();
  }

  std::unique_ptr<ChildProcess> start_daemon(const std::string& name, const std::string& store) {
    auto daemon = std::make_unique<ChildProcess>(
        with_loopback_dds({argusd_binary(), "--config", config, "--domain", kDomain, "--store",
                           store, "--http", "127.0.0.1:0"}),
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
    for (const auto& report : store::open_store(store)->query_reports({})) {
      by_id[report.report_id] = io::report_to_json(report);
    }
    return by_id;
  }

  // The reports of an uninterrupted run (SQLite).
  std::map<std::string, nlohmann::json> uninterrupted_reports() {
    auto daemon = start_daemon("argusd-reference", sqlite_url("reference.db"));
    replay_all("replay-reference");
    stop(*daemon);
    auto reports = reports_in(sqlite_url("reference.db"));
    EXPECT_GE(reports.size(), 15u);  // most of the 20 burns (the smallest may stay hidden)
    return reports;
  }

  // A paced replay (3 days in 10 s at 25 920x), running in the background.
  std::unique_ptr<ChildProcess> start_paced_replay(const std::string& name) const {
    return std::make_unique<ChildProcess>(
        with_loopback_dds({argus_binary(), "replay", sim, "--domain", kDomain, "--rate", "25920"}),
        dir.path() / (name + ".out"), dir.path() / (name + ".err"));
  }

  TempDir dir{"argus-durability"};
  const std::string kDomain = test_domain();
  std::string sim;
  std::string config;
};

// Two uninterrupted argusd runs already differ in the last digits of the post-fit covariances
// (~1e-11 relative: rounding that depends on how DDS batched the arrivals; `argus detect`,
// which reads in one order, is bit-reproducible), so numbers are compared to 1e-9 relative and
// everything else exactly. A weakly determined fit's covariance (maneuver::RefinementResult::
// weakly_determined, a near-singular Jacobian) amplifies that rounding by about the inverse of
// its singular-value ratio: 5e-8 in the post-state covariance of one in this scenario, so the
// covariance and sigmas of such reports are compared to 1e-6.
void expect_same_reports(const std::map<std::string, nlohmann::json>& expected,
                         const std::map<std::string, nlohmann::json>& got) {
  ASSERT_EQ(got.size(), expected.size());
  for (const auto& [id, report] : expected) {
    ASSERT_TRUE(got.contains(id)) << id << " is missing";
    const std::string text = report.dump();
    if (text.find("weakly determined") == std::string::npos) {
      expect_same_json(report, got.at(id), id, 1e-9);
      continue;
    }
    // The weak parts at 1e-6, the rest as every other report.
    nlohmann::json rest = report;
    nlohmann::json got_rest = got.at(id);
    for (auto* r : {&rest, &got_rest}) {
      r->at("post_state").erase("covariance");
      for (auto& burn : r->at("burns")) {
        burn.erase("sigma");
      }
    }
    expect_same_json(rest, got_rest, id, 1e-9);
    if (report.at("post_state").contains("covariance")) {
      expect_same_json(report.at("post_state").at("covariance"),
                       got.at(id).at("post_state").at("covariance"), id + "/post_state/covariance",
                       1e-6);
    }
    for (std::size_t b = 0; b < report.at("burns").size(); ++b) {
      expect_same_json(report.at("burns")[b].at("sigma"), got.at(id).at("burns")[b].at("sigma"),
                       id + "/burns/sigma", 1e-6);
    }
  }
}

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

// Waits until the daemon's /metrics counts `count` accepted ODs; returns the last count read.
long wait_for_accepted(const ChildProcess& daemon, long count) {
  long accepted = 0;
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while ((accepted = states_accepted(daemon)) < count &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
  }
  return accepted;
}

TEST_F(Durability, KilledMidReplayRestartedAndReplayedAgainEndsWithTheUninterruptedReports) {
  const auto expected = uninterrupted_reports();

  // SIGKILL to the daemon once it has accepted 4 000 ODs, and to the replay with it: a whole
  // node lost.
  const std::string store = sqlite_url("interrupted.db");
  {
    auto daemon = start_daemon("argusd-killed", store);
    auto replay = start_paced_replay("replay-killed");
    const long accepted = wait_for_accepted(*daemon, 4000);
    daemon->signal(SIGKILL);
    replay->signal(SIGKILL);
    ASSERT_GE(accepted, 4000) << daemon->stderr_text();
    ASSERT_LT(accepted, 10010) << "the replay ended before the kill";
    EXPECT_EQ(daemon->wait(30s).value_or(-1), 128 + SIGKILL);
  }
  EXPECT_LT(reports_in(store).size(), expected.size());

  // Restarted on the same store, the whole replay again.
  {
    auto daemon = start_daemon("argusd-restarted", store);
    EXPECT_NE(daemon->stderr_text().find("770 tracks resumed"), std::string::npos)
        << daemon->stderr_text();
    replay_all("replay-again");
    stop(*daemon);
  }
  expect_same_reports(expected, reports_in(store));
}

TEST_F(Durability, PostgresRestartedMidRunLosesNothing) {
  ARGUS_POSTGRES_OR_SKIP();
  const auto expected = uninterrupted_reports();

  // A private server (the shared one serves other tests in parallel), restarted while the
  // daemon commits: its store reconnects and retries (exactly once, by commit token).
  const std::string script =
      std::string(ARGUS_SOURCE_DIR) + "/tests/support/postgres-test-server.sh";
  const std::string server_dir = (dir.path() / "pg").string();
  // As root the server runs as `postgres`, which must be able to reach its directory.
  std::filesystem::permissions(dir.path(), std::filesystem::perms::owner_all |
                                               std::filesystem::perms::group_exec |
                                               std::filesystem::perms::others_exec);
  const std::string port = "25434";  // below the ephemeral range: postgres-test-server.sh
  const auto server = [&](const std::string& command) {
    return run_command({"/bin/bash", script, command, server_dir, port}, dir.path(),
                       "pg-" + command, 120s);
  };
  ASSERT_EQ(server("start"), 0);
  const std::string store = "postgresql://argus@127.0.0.1:" + port + "/argus_test";
  {
    auto daemon = start_daemon("argusd-postgres", store);
    auto replay = start_paced_replay("replay-postgres");
    ASSERT_GE(wait_for_accepted(*daemon, 3000), 3000) << daemon->stderr_text();
    EXPECT_EQ(server("restart"), 0);
    EXPECT_EQ(replay->wait(120s).value_or(-1), 0) << replay->stderr_text();
    stop(*daemon);
    EXPECT_NE(daemon->stderr_text().find("argusd stopped: 10010 states in"), std::string::npos)
        << daemon->stderr_text();
    EXPECT_NE(daemon->stderr_text().find("store: the connection was lost and re-established"),
              std::string::npos)
        << daemon->stderr_text();
  }
  expect_same_reports(expected, reports_in(store));
  EXPECT_EQ(store::open_store(store)->tracks().size(), 770u);
  server("stop");
}

// VmRSS of a running process [kB], or -1.
long resident_kb(int pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

// "KIND WRITTEN REFUSED" lines of hostile_od_producer -> kind -> {written, refused}.
std::map<std::string, std::pair<long, long>> producer_counts(const std::string& out) {
  std::map<std::string, std::pair<long, long>> counts;
  std::istringstream in(out);
  std::string kind;
  long written = 0;
  long refused = 0;
  while (in >> kind >> written >> refused) counts[kind] = {written, refused};
  return counts;
}

// argus_states_rejected_total{reason="R"} from /metrics text, 0 when absent.
long rejected_with(const std::string& metrics, const std::string& reason) {
  std::smatch match;
  const std::regex line("argus_states_rejected_total\\{reason=\"" + reason + "\"\\} ([0-9.e+]+)");
  return std::regex_search(metrics, match, line) ? std::lround(std::stod(match[1])) : 0;
}

TEST_F(Durability, HostileSamplesAreRejectedWithReasonsAndMemoryStaysBounded) {
  // 11 000 samples to warm up (SQLite's cache, the DDS instances of the id pool), then 110 000
  // more: NaN, infinities, 1e300 m, the Earth's centre, short and negative covariances, empty
  // ids, epochs without a UTC date, ODs ever older than their track, and enum values outside
  // the IDL (which Cyclone's own writer refuses to serialize).
  auto daemon = start_daemon("argusd-hostile", sqlite_url("hostile.db"));
  std::string out;
  std::string err;
  ASSERT_EQ(run_command(with_loopback_dds({HOSTILE_PRODUCER_BIN, kDomain, "11000"}), dir.path(),
                        "hostile-1", 300s, &out, &err),
            0)
      << err;
  auto counts = producer_counts(out);
  std::this_thread::sleep_for(1s);
  const long warm_kb = resident_kb(daemon->pid());
  ASSERT_GT(warm_kb, 0);
  ASSERT_EQ(run_command(with_loopback_dds({HOSTILE_PRODUCER_BIN, kDomain, "110000", "11000"}),
                        dir.path(), "hostile-2", 600s, &out, &err),
            0)
      << err;
  for (const auto& [kind, n] : producer_counts(out)) {
    counts[kind].first += n.first;
    counts[kind].second += n.second;
  }
  ASSERT_EQ(counts.size(), 11u) << out;
  // Give the daemon time to take the tail the producer saw acknowledged.
  std::this_thread::sleep_for(2s);
  ASSERT_TRUE(daemon->running()) << daemon->stderr_text();
  const long end_kb = resident_kb(daemon->pid());
  std::printf("argusd resident: %ld kB after the warm-up, %ld kB after 110 000 more\n", warm_kb,
              end_kb);
  // Memory: what 110 000 more hostile samples add after the warm-up (measured ~4 MB).
  EXPECT_LT(end_kb - warm_kb, 32 * 1024) << warm_kb << " kB -> " << end_kb << " kB";

  std::smatch match;
  const std::string log = daemon->stderr_text();
  ASSERT_TRUE(std::regex_search(log, match, std::regex(R"(http: serving on [0-9.]+:([0-9]+))")));
  httplib::Client client("127.0.0.1", std::stoi(match[1]));
  const auto metrics = client.Get("/metrics");
  ASSERT_TRUE(metrics);
  const std::string& text = metrics->body;
  const auto written = [&](const std::string& kind) { return counts.at(kind).first; };
  EXPECT_EQ(rejected_with(text, "non-finite"),
            written("nan-position") + written("infinite-velocity"));
  EXPECT_EQ(rejected_with(text, "implausible-state"),
            written("huge-position") + written("zero-position"));
  EXPECT_EQ(rejected_with(text, "bad-covariance"),
            written("short-covariance") + written("negative-variance"));
  EXPECT_EQ(rejected_with(text, "bad-epoch"), written("absurd-epoch"));
  // 100 victims: each one's first OD is accepted, every later one is older than its track.
  EXPECT_EQ(rejected_with(text, "older-than-track"), written("older") - 100);
  EXPECT_NE(text.find("argus_states_accepted_total 100\n"), std::string::npos) << text;
  // Every empty id is one DDS instance, so a burst of them can overwrite each other in the
  // reader's keep-last history before the daemon takes them: some arrive, none is accepted.
  EXPECT_GT(rejected_with(text, "missing-field"), 0);
  EXPECT_LE(rejected_with(text, "missing-field"), written("empty-id"));
  for (const char* refused : {"unknown-frame", "unknown-time-scale"}) {
    EXPECT_EQ(counts.at(refused).first, 0) << refused;
    EXPECT_GT(counts.at(refused).second, 0) << refused;
  }
  stop(*daemon);
  const auto store = store::open_store(sqlite_url("hostile.db"));
  EXPECT_EQ(store->tracks().size(), 100u);
}

}  // namespace
}  // namespace argus::testing
