// argusd's HTTP API after a replay over real DDS (the contract in services/argusd/src/http_api.hpp,
// which the dashboard codes against): the catalog, the residual history, reports by id, errors;
// and `argus query --api` printing exactly what `argus query --db` prints.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <regex>
#include <thread>

#include "argus/io/report_jsonl.hpp"
#include "argus/store/store.hpp"
#include "child_process.hpp"
#include "test_env.hpp"
// Last: httplib.h pulls in <resolv.h>, whose `_res` macro breaks Eigen headers included after it.
#include <httplib.h>

namespace argus::testing {
namespace {

using namespace std::chrono_literals;

// Its own DDS domain, so that ctest may run it beside daemon_dds_test.cpp's tests (which take
// ARGUS_TEST_DOMAIN + 0..2); ARGUS_API_TEST_DOMAIN overrides it (a developer's free domain).
std::uint32_t api_test_domain() {
  if (const char* domain = std::getenv("ARGUS_API_TEST_DOMAIN"); domain != nullptr) {
    return static_cast<std::uint32_t>(std::stoul(domain));
  }
  return ARGUS_TEST_DOMAIN + 3;
}

class DaemonHttpApi : public ::testing::Test {
 protected:
  void SetUp() override { store_url = "sqlite://" + (dir.path() / "argus.db").string(); }

  int run(const std::vector<std::string>& argv, std::string* out = nullptr,
          std::string* err = nullptr) {
    return run_command(argv, dir.path(), "cmd-" + std::to_string(++calls), 120s, out, err);
  }

  // GET path: the status and the body parsed as JSON (null when it is not JSON).
  std::pair<int, nlohmann::json> get(const std::string& path) {
    httplib::Client client("127.0.0.1", port);
    const auto result = client.Get(path);
    if (!result) {
      ADD_FAILURE() << "GET " << path << ": " << httplib::to_string(result.error());
      return {0, nullptr};
    }
    return {result->status, nlohmann::json::parse(result->body, nullptr, false)};
  }

  TempDir dir{"argus-api"};
  int calls = 0;
  int port = -1;
  std::string store_url;
};

TEST_F(DaemonHttpApi, CatalogResidualsAndReportsAfterAReplayMatchTheStoreAndQueryDb) {
  const std::string argus = argus_binary();
  const std::string domain = std::to_string(api_test_domain());
  const auto sim = (dir.path() / "sim.jsonl").string();
  ASSERT_EQ(run({argus, "simulate", "--out", sim, "--quiet-objects", "2"}), 0);

  ChildProcess daemon(
      {argusd_binary(), "--domain", domain, "--store", store_url, "--http", "127.0.0.1:0"},
      dir.path() / "argusd.out", dir.path() / "argusd.err");
  ASSERT_TRUE(daemon.wait_for_log("argusd ready", 30s)) << daemon.stderr_text();
  std::smatch match;
  const std::string log = daemon.stderr_text();
  ASSERT_TRUE(std::regex_search(log, match, std::regex(R"(http: serving on [0-9.]+:([0-9]+))")))
      << log;
  port = std::stoi(match[1]);

  std::string replay_err;
  ASSERT_EQ(run({argus, "replay", sim, "--domain", domain}, nullptr, &replay_err), 0) << replay_err;
  // The replay returns once its samples are delivered; wait until the daemon has committed the
  // last one (every object's accepted count stops growing) and the report is in.
  nlohmann::json objects;
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  std::string last_seen;
  int stable_polls = 0;
  while (std::chrono::steady_clock::now() < deadline && stable_polls < 6) {
    auto [status, body] = get("/v1/objects");
    ASSERT_EQ(status, 200);
    const std::string text = body.dump();
    stable_polls = text == last_seen && body.size() == 3 ? stable_polls + 1 : 0;
    last_seen = text;
    objects = std::move(body);
    std::this_thread::sleep_for(500ms);
  }
  ASSERT_EQ(stable_polls, 6) << last_seen;

  const auto store = store::open_store(store_url);
  const auto reports = store->query_reports({});
  ASSERT_EQ(reports.size(), 1u) << daemon.stderr_text();
  const auto& report = reports.front();

  // /v1/objects: every track, by object_id, with its report summary.
  const auto tracks = store->tracks();
  ASSERT_EQ(objects.size(), tracks.size());
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const auto& entry = objects[i];
    EXPECT_EQ(entry["object_id"], tracks[i].object_id);
    EXPECT_EQ(entry["accepted_count"], tracks[i].accepted_count);
    EXPECT_EQ(entry["last_epoch"], tracks[i].last_od.state.epoch.to_utc_iso());
    EXPECT_EQ(entry["pending"], false);
    const bool maneuvered = tracks[i].object_id == report.object_id;
    EXPECT_EQ(entry["report_count"], maneuvered ? 1 : 0);
    if (maneuvered) {
      EXPECT_EQ(entry["last_report_epoch"], report.detected_after.to_utc_iso());
    } else {
      EXPECT_TRUE(entry["last_report_epoch"].is_null());
    }
  }
  const auto [limited_status, limited] = get("/v1/objects?limit=1");
  EXPECT_EQ(limited_status, 200);
  ASSERT_EQ(limited.size(), 1u);
  EXPECT_EQ(limited[0]["object_id"], tracks[0].object_id);

  // /v1/objects/{id}/residuals: what the store holds, field by field, in epoch order.
  const auto stored = store->residuals(report.object_id, std::nullopt, std::nullopt, 0);
  ASSERT_GT(stored.size(), 5u);
  const auto [residuals_status, residuals] = get("/v1/objects/" + report.object_id + "/residuals");
  ASSERT_EQ(residuals_status, 200);
  EXPECT_EQ(residuals["object_id"], report.object_id);
  ASSERT_EQ(residuals["residuals"].size(), stored.size());
  int jumps = 0;
  for (std::size_t i = 0; i < stored.size(); ++i) {
    const auto& item = residuals["residuals"][i];
    EXPECT_EQ(item["epoch"], stored[i].epoch.to_utc_iso());
    EXPECT_EQ(item["previous_epoch"], stored[i].previous_epoch.to_utc_iso());
    EXPECT_EQ(item["comparison"], stored[i].comparison);
    EXPECT_EQ(item["test"], stored[i].test);
    EXPECT_EQ(item["distance_sigma"].get<double>(), stored[i].distance_sigma);
    EXPECT_EQ(item["threshold_sigma"].get<double>(), stored[i].threshold_sigma);
    EXPECT_EQ(item["position_residual_m"].get<double>(), stored[i].position_residual_m);
    EXPECT_EQ(item["velocity_residual_mps"].get<double>(), stored[i].velocity_residual_mps);
    EXPECT_EQ(item["verdict"], stored[i].verdict);
    if (stored[i].verdict == "jump-pending") {
      ++jumps;
      EXPECT_EQ(stored[i].epoch, report.detected_after);
      EXPECT_GT(stored[i].distance_sigma, stored[i].threshold_sigma);
    }
  }
  EXPECT_EQ(jumps, 1);
  const auto [window_status, window] = get("/v1/objects/" + report.object_id + "/residuals?since=" +
                                           report.detected_after.to_utc_iso() + "&limit=1");
  EXPECT_EQ(window_status, 200);
  ASSERT_EQ(window["residuals"].size(), 1u);
  EXPECT_EQ(window["residuals"][0]["epoch"], stored.back().epoch.to_utc_iso());

  // Reports by id; errors as the contract says.
  const auto [report_status, by_id] = get("/v1/reports/" + report.report_id);
  EXPECT_EQ(report_status, 200);
  EXPECT_EQ(by_id["report_id"], report.report_id);
  // Bit for bit: the API writes reports with the line codec, so its text reads back exactly.
  httplib::Client client("127.0.0.1", port);
  const auto raw = client.Get("/v1/reports/" + report.report_id);
  ASSERT_TRUE(raw);
  EXPECT_EQ(io::format_report_line(io::parse_report_line(raw->body)),
            io::format_report_line(report));
  EXPECT_EQ(get("/v1/reports/no-such-report").first, 404);
  const auto [missing_status, missing] = get("/v1/objects/no-such-object/residuals");
  EXPECT_EQ(missing_status, 404);
  EXPECT_TRUE(missing.contains("error"));
  const std::vector<std::string> bad_requests = {
      "/v1/objects?limit=-1", "/v1/objects?limit=abc", "/v1/reports?min_dv=fast",
      "/v1/reports?since=yesterday", "/v1/objects/" + report.object_id + "/residuals?until=soon"};
  for (const auto& bad : bad_requests) {
    const auto [status, body] = get(bad);
    EXPECT_EQ(status, 400) << bad;
    EXPECT_TRUE(body.contains("error")) << bad;
  }

  // argus query through the API prints what it prints from the store, in every format but opm
  // (whose CREATION_DATE is the wall clock), with and without filters.
  const std::string api = "http://127.0.0.1:" + std::to_string(port);
  const std::vector<std::vector<std::string>> filter_sets = {
      std::vector<std::string>{},
      {"--object", report.object_id},
      {"--min-dv", "100"},
      {"--since", report.detected_after.to_utc_iso(), "--model", report.model}};
  for (const auto& filters : filter_sets) {
    for (const std::string& format : std::vector<std::string>{"json", "table", "csv"}) {
      std::vector<std::string> db_args = {argus, "query", "--db", store_url, "--format", format};
      std::vector<std::string> api_args = {argus, "query", "--api", api, "--format", format};
      db_args.insert(db_args.end(), filters.begin(), filters.end());
      api_args.insert(api_args.end(), filters.begin(), filters.end());
      std::string from_db;
      std::string from_api;
      std::string err;
      ASSERT_EQ(run(db_args, &from_db), 0);
      ASSERT_EQ(run(api_args, &from_api, &err), 0) << err;
      EXPECT_EQ(from_api, from_db) << format;
    }
  }
  std::string opm;
  ASSERT_EQ(run({argus, "query", "--api", api, "--format", "opm"}, &opm), 0);
  EXPECT_NE(opm.find("MAN_EPOCH_IGNITION"), std::string::npos) << opm;

  // argus plot through the API; an unknown object is exit 2.
  const auto svg = (dir.path() / "api.svg").string();
  std::string plot_err;
  EXPECT_EQ(run({argus, "plot", report.object_id, "--api", api, "--out", svg}, nullptr, &plot_err),
            0)
      << plot_err;
  EXPECT_EQ(run({argus, "plot", "no-such-object", "--api", api, "--out", svg}), 2);

  daemon.signal(SIGTERM);
  const auto code = daemon.wait(30s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << daemon.stderr_text();
}

}  // namespace
}  // namespace argus::testing
