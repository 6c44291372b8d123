// End to end over real DDS: the real argusd, fed by the real `argus replay`, read back by a DDS
// subscriber in this process, by the store, and by `argus query`.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <thread>

#include "argus/bus/endpoints.hpp"
#include "argus/io/report_jsonl.hpp"
#include "argus/io/state_jsonl.hpp"
#include "argus/store/store.hpp"
#include "child_process.hpp"
#include "test_env.hpp"
// Last: httplib.h pulls in <resolv.h>, whose `_res` macro breaks Eigen headers included after it.
#include <httplib.h>

namespace argus::testing {
namespace {

using namespace std::chrono_literals;

// ctest runs tests in parallel: each test of this file takes its own domain id, from
// ARGUS_TEST_DOMAIN up, so that one test's daemon never hears another test's replay.
std::uint32_t test_domain() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = test->name();
  std::uint32_t offset = 2;
  if (name.rfind("Workers", 0) == 0) {
    return 89;  // 72..86 are the other suites' (tests/integration/CMakeLists.txt)
  }
  if (name.rfind("OneBurn", 0) == 0) {
    offset = 0;
  } else if (name.rfind("BadInput", 0) == 0) {
    offset = 1;
  }
  return ARGUS_TEST_DOMAIN + offset;
}

class DaemonOverDds : public ::testing::Test {
 protected:
  void SetUp() override {
    argusd_bin = argusd_binary();
    argus_bin = argus_binary();
    store_url = "sqlite://" + (dir.path() / "argus.db").string();
  }

  // `http`: "off", or "127.0.0.1:0" for a free port (then http_port() says which).
  std::unique_ptr<ChildProcess> start_daemon(const std::string& http = "off") {
    auto daemon = std::make_unique<ChildProcess>(
        std::vector<std::string>{argusd_bin, "--domain", std::to_string(test_domain()), "--store",
                                 store_url, "--http", http},
        dir.path() / "argusd.out", dir.path() / "argusd.err");
    EXPECT_TRUE(daemon->wait_for_log("argusd ready", 30s)) << daemon->stderr_text();
    return daemon;
  }

  // The port argusd logged ("http: serving on HOST:PORT"), or -1.
  static int http_port(const ChildProcess& daemon) {
    std::smatch match;
    const std::string log = daemon.stderr_text();
    if (std::regex_search(log, match, std::regex(R"(http: serving on [0-9.]+:([0-9]+))"))) {
      return std::stoi(match[1]);
    }
    return -1;
  }

  void stop_daemon(ChildProcess& daemon) {
    daemon.signal(SIGTERM);
    const auto code = daemon.wait(30s);
    ASSERT_TRUE(code.has_value()) << "argusd did not exit after SIGTERM";
    EXPECT_EQ(*code, 0) << daemon.stderr_text();
    EXPECT_NE(daemon.stderr_text().find("argusd stopped"), std::string::npos);
  }

  TempDir dir{"argus-it"};
  std::string argusd_bin;
  std::string argus_bin;
  std::string store_url;
};

TEST_F(DaemonOverDds, OneBurnGivesExactlyOneReportOverDdsInTheStoreAndInQuery) {
  const auto sim = (dir.path() / "sim.jsonl").string();
  ASSERT_EQ(run_command({argus_bin, "simulate", "--out", sim, "--quiet-objects", "1"}, dir.path(),
                        "simulate", 60s),
            0);
  auto daemon = start_daemon();

  const bus::Participant participant(test_domain());
  bus::ManeuverReportReader reports(participant);

  std::string replay_err;
  ASSERT_EQ(run_command({argus_bin, "replay", sim, "--domain", std::to_string(test_domain())},
                        dir.path(), "replay", 120s, nullptr, &replay_err),
            0)
      << replay_err;

  // Wait for the report, then keep listening a while to be sure no second one follows.
  std::vector<io::ManeuverReport> received;
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  auto quiet_until = std::chrono::steady_clock::time_point::max();
  while (std::chrono::steady_clock::now() < std::min(deadline, quiet_until)) {
    for (auto& result : reports.take()) {
      auto* report = std::get_if<io::ManeuverReport>(&result);
      ASSERT_NE(report, nullptr) << std::get<bus::ConversionError>(result).detail;
      received.push_back(*report);
      quiet_until = std::chrono::steady_clock::now() + 3s;
    }
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_EQ(received.size(), 1u) << daemon->stderr_text();
  const auto& report = received.front();
  EXPECT_EQ(report.object_id, "90001");
  ASSERT_EQ(report.burns.size(), 1u);
  // argus simulate's default burn: 1 m/s along-track at 2026-03-02T07:00:00Z.
  const auto burn_epoch = astro::Epoch::from_utc_iso("2026-03-02T07:00:00Z");
  EXPECT_LE(report.detected_before, burn_epoch);
  EXPECT_GE(report.detected_after, burn_epoch);
  EXPECT_NEAR(report.dv_total_mps, 1.0, 0.2);

  stop_daemon(*daemon);

  const auto store = store::open_store(store_url);
  const auto stored = store->query_reports({});
  ASSERT_EQ(stored.size(), 1u);
  EXPECT_EQ(stored.front().report_id, report.report_id);
  EXPECT_EQ(io::report_to_json(stored.front()), io::report_to_json(report));
  EXPECT_EQ(store->tracks().size(), 2u);

  std::string json_out;
  ASSERT_EQ(run_command({argus_bin, "query", "--db", store_url, "--format", "json"}, dir.path(),
                        "query-json", 30s, &json_out),
            0);
  EXPECT_EQ(io::parse_report_line(json_out.substr(0, json_out.find('\n'))).report_id,
            report.report_id);
  std::string table_out;
  ASSERT_EQ(run_command({argus_bin, "query", "--db", store_url}, dir.path(), "query-table", 30s,
                        &table_out),
            0);
  EXPECT_NE(table_out.find(report.report_id), std::string::npos) << table_out;
  EXPECT_NE(table_out.find("(1 report)"), std::string::npos) << table_out;
}

TEST_F(DaemonOverDds, BadInputIsRejectedWithAReasonAndTheDaemonKeepsGoing) {
  // First file: a good OD, a NaN (not JSON), an unknown frame. Second file, replayed after the
  // first (replay orders by epoch within one run): an OD older than the track.
  const auto first = dir.path() / "bad.jsonl";
  const auto second = dir.path() / "older.jsonl";
  std::ofstream(first)
      << R"({"object_id":"95001","epoch":"2026-03-01T06:00:00Z","frame":"GCRF","position_km":[7000,0,0],"velocity_kms":[0,7.546,0]})"
      << "\n"
      << R"({"object_id":"95001","epoch":"2026-03-01T06:10:00Z","frame":"GCRF","position_km":[NaN,0,0],"velocity_kms":[0,7.546,0]})"
      << "\n"
      << R"({"object_id":"95001","epoch":"2026-03-01T06:20:00Z","frame":"MARS","position_km":[7000,0,0],"velocity_kms":[0,7.546,0]})"
      << "\n";
  std::ofstream(second)
      << R"({"object_id":"95001","epoch":"2026-03-01T05:00:00Z","frame":"GCRF","position_km":[7000,0,0],"velocity_kms":[0,7.546,0]})"
      << "\n";
  auto daemon = start_daemon("127.0.0.1:0");
  const int port = http_port(*daemon);
  ASSERT_GT(port, 0) << daemon->stderr_text();
  const bus::Participant participant(test_domain());
  bus::TrackEventReader events(participant);
  const bus::OrbitStateWriter writer(participant);

  // The replay tool rejects what is not a valid state line (NaN, unknown frame) with its line
  // number, and publishes the rest; argusd rejects the older OD.
  std::string replay_err;
  ASSERT_EQ(
      run_command({argus_bin, "replay", first.string(), "--domain", std::to_string(test_domain())},
                  dir.path(), "replay", 120s, nullptr, &replay_err),
      0)
      << replay_err;
  EXPECT_NE(replay_err.find("bad.jsonl:2"), std::string::npos) << replay_err;
  EXPECT_NE(replay_err.find("bad.jsonl:3"), std::string::npos) << replay_err;
  EXPECT_NE(replay_err.find("unknown-frame"), std::string::npos) << replay_err;
  ASSERT_EQ(
      run_command({argus_bin, "replay", second.string(), "--domain", std::to_string(test_domain())},
                  dir.path(), "replay-older", 120s, nullptr, &replay_err),
      0)
      << replay_err;

  // A producer that sends a NaN over DDS directly.
  io::StateRecord nan_od;
  nan_od.object_id = "95002";
  nan_od.state = {astro::Epoch::from_utc_iso("2026-03-01T06:00:00Z"),
                  {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0},
                  {0.0, 7546.0, 0.0}};
  ASSERT_TRUE(writer.wait_for_readers(1, 10s));
  writer.write(nan_od);
  // And then a good OD, which must still be processed.
  io::StateRecord good_od = nan_od;
  good_od.object_id = "95003";
  good_od.state.position_m.x() = 7000e3;
  writer.write(good_od);
  ASSERT_TRUE(writer.wait_for_acknowledgments(10s));

  std::map<std::string, std::string> reason_by_object;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (reason_by_object.size() < 2 && std::chrono::steady_clock::now() < deadline) {
    for (auto& result : events.take()) {
      if (const auto* event = std::get_if<io::TrackEvent>(&result)) {
        reason_by_object[event->object_id] = event->reason;
      }
    }
    std::this_thread::sleep_for(50ms);
  }
  EXPECT_EQ(reason_by_object["95001"], "older-than-track");
  EXPECT_EQ(reason_by_object["95002"], "non-finite");
  EXPECT_TRUE(daemon->running());

  // What an operator's Prometheus and a tracking pipeline would read over HTTP.
  httplib::Client http("127.0.0.1", port);
  const auto metrics = http.Get("/metrics");
  ASSERT_TRUE(metrics) << "GET /metrics failed";
  EXPECT_EQ(metrics->status, 200);
  EXPECT_NE(metrics->body.find(R"(argus_states_rejected_total{reason="non-finite"} 1)"),
            std::string::npos)
      << metrics->body;
  EXPECT_NE(metrics->body.find(R"(argus_states_rejected_total{reason="older-than-track"} 1)"),
            std::string::npos)
      << metrics->body;
  EXPECT_NE(metrics->body.find("argus_states_received_total 4"), std::string::npos)
      << metrics->body;
  EXPECT_NE(metrics->body.find(R"(argus_stage_seconds_count{stage="commit"})"), std::string::npos)
      << metrics->body;
  const auto track = http.Get("/v1/objects/95001/track");
  ASSERT_TRUE(track) << "GET /v1/objects/95001/track failed";
  EXPECT_EQ(track->status, 200) << track->body;
  const auto track_json = nlohmann::json::parse(track->body);
  EXPECT_EQ(track_json.at("object_id"), "95001");
  EXPECT_EQ(track_json.at("accepted_count"), 1);
  EXPECT_TRUE(
      track_json.at("last_od").at("epoch").get<std::string>().starts_with("2026-03-01T06:00:00"))
      << track->body;
  const auto missing = http.Get("/v1/objects/99999/track");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  stop_daemon(*daemon);

  const auto log = daemon->stderr_text();
  EXPECT_NE(log.find("older-than-track"), std::string::npos) << log;
  EXPECT_NE(log.find("non-finite"), std::string::npos) << log;
  const auto store = store::open_store(store_url);
  EXPECT_TRUE(store->track("95001").has_value());
  EXPECT_EQ(store->track("95001")->accepted_count, 1u);
  EXPECT_TRUE(store->track("95003").has_value());
  EXPECT_FALSE(store->track("95002").has_value());
  EXPECT_EQ(store->events(std::nullopt, 100).size(), 2u);
}

TEST_F(DaemonOverDds, RestartedDaemonResumesItsTracksFromTheStore) {
  // The ODs before the burn go to a first daemon; a second daemon on the same store gets the
  // rest. Only a track resumed from the store lets it compare the first OD after the burn.
  const auto sim = (dir.path() / "sim.jsonl").string();
  ASSERT_EQ(run_command({argus_bin, "simulate", "--out", sim}, dir.path(), "simulate", 60s), 0);
  const auto before = dir.path() / "before.jsonl";
  const auto after = dir.path() / "after.jsonl";
  {
    std::ifstream in(sim);
    std::ofstream out_before(before);
    std::ofstream out_after(after);
    const auto burn_epoch = astro::Epoch::from_utc_iso("2026-03-02T07:00:00Z");
    for (std::string line; std::getline(in, line);) {
      const auto od = io::parse_state_line(line);
      (od.state.epoch < burn_epoch ? out_before : out_after) << line << "\n";
    }
  }
  {
    auto first = start_daemon();
    ASSERT_EQ(run_command(
                  {argus_bin, "replay", before.string(), "--domain", std::to_string(test_domain())},
                  dir.path(), "replay-before", 120s),
              0);
    stop_daemon(*first);
    EXPECT_TRUE(store::open_store(store_url)->query_reports({}).empty());
  }
  auto second = std::make_unique<ChildProcess>(
      std::vector<std::string>{argusd_bin, "--domain", std::to_string(test_domain()), "--store",
                               store_url, "--http", "off"},
      dir.path() / "argusd2.out", dir.path() / "argusd2.err");
  ASSERT_TRUE(second->wait_for_log("argusd ready", 30s)) << second->stderr_text();
  EXPECT_NE(second->stderr_text().find("2 tracks resumed"), std::string::npos)
      << second->stderr_text();
  ASSERT_EQ(
      run_command({argus_bin, "replay", after.string(), "--domain", std::to_string(test_domain())},
                  dir.path(), "replay-after", 120s),
      0);
  stop_daemon(*second);
  const auto reports = store::open_store(store_url)->query_reports({});
  ASSERT_EQ(reports.size(), 1u) << second->stderr_text();
  EXPECT_EQ(reports.front().object_id, "90001");
  EXPECT_EQ(reports.front().detected_before, astro::Epoch::from_utc_iso("2026-03-02T06:00:00Z"));
}

TEST_F(DaemonOverDds, WorkersBehindTinyQueuesConcludeWhatArgusDetectConcludes) {
  // Three pipeline workers behind one-input queues: the DDS reader thread waits for room on
  // almost every OD (back-pressure), objects are processed in parallel, and yet every object's
  // ODs meet its track in order, so the daemon reports exactly what the sequential offline
  // pipeline reports, and no OD goes missing.
  const auto sim = (dir.path() / "sim.jsonl").string();
  ASSERT_EQ(
      run_command({argus_bin, "simulate", "--out", sim, "--quiet-objects", "5", "--burning-objects",
                   "3", "--burn-min-mps", "0.5", "--burn-max-mps", "3", "--days", "2"},
                  dir.path(), "simulate", 60s),
      0);
  std::size_t ods = 0;
  {
    std::ifstream in(sim);
    for (std::string line; std::getline(in, line);) ods += line.empty() ? 0 : 1;
  }
  const auto offline = dir.path() / "offline.jsonl";
  std::string err;
  ASSERT_EQ(run_command({argus_bin, "detect", sim, "--out", offline.string()}, dir.path(), "detect",
                        120s, nullptr, &err),
            0)
      << err;
  std::map<std::string, io::ManeuverReport> expected;
  {
    std::ifstream in(offline);
    for (std::string line; std::getline(in, line);) {
      if (line.empty()) continue;
      auto report = io::parse_report_line(line);
      expected.emplace(report.report_id, std::move(report));
    }
  }
  ASSERT_GE(expected.size(), 3u) << "one report per burning object at least";

  const auto config = dir.path() / "argusd.yaml";
  std::ofstream(config) << "workers: 3\nqueue_capacity: 1\nmax_batch: 1\n";
  ChildProcess daemon(
      {argusd_bin, "--config", config.string(), "--domain", std::to_string(test_domain()),
       "--store", store_url, "--http", "127.0.0.1:0"},
      dir.path() / "argusd.out", dir.path() / "argusd.err");
  ASSERT_TRUE(daemon.wait_for_log("argusd ready", 30s)) << daemon.stderr_text();
  EXPECT_NE(daemon.stderr_text().find("3 pipeline workers"), std::string::npos)
      << daemon.stderr_text();
  const int port = http_port(daemon);
  ASSERT_GT(port, 0);
  ASSERT_EQ(run_command({argus_bin, "replay", sim, "--domain", std::to_string(test_domain())},
                        dir.path(), "replay", 120s, nullptr, &err),
            0)
      << err;
  // Wait until every OD is through the pipeline (accepted or not, each is counted received).
  httplib::Client http("127.0.0.1", port);
  std::string metrics;
  const std::string all_accepted = "argus_states_accepted_total " + std::to_string(ods);
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (std::chrono::steady_clock::now() < deadline) {
    if (const auto response = http.Get("/metrics")) metrics = response->body;
    if (metrics.find(all_accepted) != std::string::npos) break;
    std::this_thread::sleep_for(200ms);
  }
  EXPECT_NE(metrics.find(all_accepted), std::string::npos) << metrics;
  EXPECT_NE(metrics.find(R"(argus_dds_samples_lost_total{topic="argus_OrbitState"} 0)"),
            std::string::npos)
      << metrics;
  EXPECT_NE(metrics.find(R"(argus_queue_depth{queue="worker-2"})"), std::string::npos);
  EXPECT_EQ(metrics.find("argus_queue_full_waits_total 0\n"), std::string::npos)
      << "with one-input queues the reader thread must have waited: " << metrics;
  stop_daemon(daemon);

  // Offline, the end of the input reports what is still pending (unconfirmed); the daemon keeps
  // waiting for the next OD. Everything else must be the same report.
  const auto stored = store::open_store(store_url)->query_reports({});
  std::size_t matched = 0;
  for (const auto& report : stored) {
    ASSERT_TRUE(expected.contains(report.report_id)) << "daemon only: " << report.report_id;
    const auto& offline_report = expected.at(report.report_id);
    EXPECT_EQ(report.object_id, offline_report.object_id);
    EXPECT_EQ(report.model, offline_report.model) << report.report_id;
    EXPECT_EQ(report.confirmed, offline_report.confirmed) << report.report_id;
    EXPECT_NEAR(report.dv_total_mps, offline_report.dv_total_mps,
                1e-6 * offline_report.dv_total_mps)
        << report.report_id;
    ++matched;
  }
  for (const auto& [id, report] : expected) {
    if (std::none_of(stored.begin(), stored.end(),
                     [&](const auto& r) { return r.report_id == id; })) {
      EXPECT_FALSE(report.confirmed) << "missing over DDS: " << id;
    }
  }
  EXPECT_GE(matched, 3u);
  EXPECT_EQ(store::open_store(store_url)->tracks().size(), 8u);
}

}  // namespace
}  // namespace argus::testing
