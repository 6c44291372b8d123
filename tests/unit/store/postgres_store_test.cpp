// What only the PostgreSQL store does: its schema and migrations (serialised across processes),
// texts PostgreSQL cannot hold, and riding out a server restart without losing or duplicating a
// commit. The shared contract is in store_contract_test.cpp.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <future>
#include <pqxx/pqxx>
#include <string>
#include <thread>
#include <vector>

#include "argus/store/store.hpp"
#include "argus/testing/temp_dir.hpp"
#include "postgres_test_database.hpp"
#include "store_test_records.hpp"

namespace argus::store {
namespace {

using namespace testing_records;  // NOLINT(google-build-using-namespace): test-local samples
using testing_postgres::TestSchema;

// Rows of a one-column query, through a raw connection (what an operator's psql would see).
std::vector<std::string> texts(const TestSchema& schema, const std::string& sql) {
  pqxx::connection raw(schema.url());
  pqxx::read_transaction tx(raw);
  std::vector<std::string> out;
  for (const auto& row : tx.exec(sql)) {
    out.emplace_back(row[0].c_str());
  }
  return out;
}

TEST(PostgresStoreSchema, FreshDatabaseReachesTheLatestVersionWithEveryTable) {
  ARGUS_POSTGRES_OR_SKIP();
  const TestSchema schema(testing_postgres::server_url());
  auto store = open_store(schema.url());
  // The same version number as the SQLite store with the same features.
  EXPECT_EQ(store->schema_version(), 3);
  EXPECT_EQ(store->schema_version(), latest_sqlite_schema_version());
  EXPECT_EQ(
      texts(schema, "SELECT table_name FROM information_schema.tables WHERE table_schema = '" +
                        schema.name() + "' ORDER BY table_name"),
      (std::vector<std::string>{"commit_log", "events", "reports", "residuals", "schema_version",
                                "tracks"}));
  EXPECT_EQ(texts(schema, "SELECT description FROM schema_version ORDER BY version"),
            (std::vector<std::string>{"create reports, tracks, events and the commit log",
                                      "align version numbers with the SQLite schema",
                                      "residual history"}));
}

TEST(PostgresStoreSchema, ReopeningSkipsAppliedStepsAndKeepsTheData) {
  ARGUS_POSTGRES_OR_SKIP();
  const TestSchema schema(testing_postgres::server_url());
  open_store(schema.url())->commit({{make_report("r1", "90001", 1, "impulsive-1", 0.5)}, {}, {}});
  for (int i = 0; i < 2; ++i) {  // step 1 is plain CREATE TABLE: re-running it would fail
    auto store = open_store(schema.url());
    EXPECT_EQ(store->schema_version(), 3);
    EXPECT_EQ(ids_of(store->query_reports({})), std::vector<std::string>{"r1"});
  }
  EXPECT_EQ(texts(schema, "SELECT count(*) FROM schema_version"), std::vector<std::string>{"3"});
}

TEST(PostgresStoreSchema, InstancesStartingTogetherMigrateOnce) {
  // N sharded daemons started at once on an empty database: the advisory lock lets one migrate
  // while the others wait, then they find the schema in place.
  ARGUS_POSTGRES_OR_SKIP();
  const TestSchema schema(testing_postgres::server_url());
  std::vector<std::future<int>> opened;
  for (int i = 0; i < 4; ++i) {
    opened.push_back(
        std::async(std::launch::async, [&] { return open_store(schema.url())->schema_version(); }));
  }
  for (auto& version : opened) {
    EXPECT_EQ(version.get(), 3);
  }
  EXPECT_EQ(texts(schema, "SELECT count(*) FROM schema_version"), std::vector<std::string>{"3"});
}

TEST(PostgresStoreSchema, RefusesADatabaseFromANewerArgus) {
  ARGUS_POSTGRES_OR_SKIP();
  const TestSchema schema(testing_postgres::server_url());
  open_store(schema.url());
  {
    pqxx::connection raw(schema.url());
    pqxx::work tx(raw);
    tx.exec0("INSERT INTO schema_version (version, description) VALUES (99, 'from the future')");
    tx.commit();
  }
  try {
    open_store(schema.url());
    FAIL() << "expected StoreError";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("newer"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("99"), std::string::npos) << e.what();
  }
}

TEST(PostgresStoreTexts, HostileEventTextsAreStoredReplacedNotRefused) {
  // NUL bytes and invalid UTF-8 from a hostile input: PostgreSQL text can hold neither, and the
  // event (a rejection, typically) must still be recorded.
  ARGUS_POSTGRES_OR_SKIP();
  const TestSchema schema(testing_postgres::server_url());
  auto store = open_store(schema.url());
  io::TrackEvent event;
  event.object_id = "90001";
  event.kind = "rejected";
  event.reason = "bad-json";
  static constexpr char kHostile[] = "nul \0 here, bad \xC3\x28 byte";
  event.detail = std::string(kHostile, sizeof kHostile - 1);  // with the NUL
  event.source = "dds";
  store->commit({{}, {}, {event}});
  const auto events = store->events(std::nullopt, 0);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].detail, "nul \xEF\xBF\xBD here, bad \xEF\xBF\xBD( byte");
}

TEST(PostgresStoreTexts, AKeyPostgresCannotHoldIsRefusedByName) {
  ARGUS_POSTGRES_OR_SKIP();
  const TestSchema schema(testing_postgres::server_url());
  auto store = open_store(schema.url());
  const std::string id("bad\0id", 6);
  try {
    store->commit({{make_report(id, "90001", 1, "impulsive-1", 0.5)}, {}, {}});
    FAIL() << "expected StoreError";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("NUL byte"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("commit"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(store->query_reports({}).empty());
}

// A private server (not the shared one: other tests run against that one in parallel), restarted
// while a writer commits through the store.
TEST(PostgresStoreReconnect, ServerRestartMidRunLosesAndDuplicatesNothing) {
  ARGUS_POSTGRES_OR_SKIP();
  const argus::testing::TempDir dir("argus-pg-restart");
  const std::string script =
      std::string(ARGUS_SOURCE_DIR) + "/tests/support/postgres-test-server.sh";
  const std::string server_dir = dir.file("server").string();
  // As root, the server runs as the `postgres` user, which must be able to reach its directory.
  std::filesystem::permissions(dir.path(), std::filesystem::perms::owner_all |
                                               std::filesystem::perms::group_exec |
                                               std::filesystem::perms::others_exec);
  const std::string port = "25433";  // below the ephemeral range: postgres-test-server.sh
  const auto run = [&](const std::string& command) {
    const std::string line = "bash " + script + " " + command + " " + server_dir + " " + port +
                             " > " + dir.file("script.log").string() + " 2>&1";
    ASSERT_EQ(std::system(line.c_str()), 0) << line;
  };
  run("start");
  const std::string url = "postgresql://argus@127.0.0.1:" + port + "/argus_test";
  {
    auto store = open_store(url);
    constexpr int kBatches = 60;
    std::thread restarter;
    for (int b = 0; b < kBatches; ++b) {
      if (b == 20) {
        restarter = std::thread([&] { run("restart"); });
      }
      io::TrackEvent event;
      event.object_id = "90001";
      event.kind = "duplicate";
      event.reason = "batch-" + std::to_string(b);
      store->commit(
          {{make_report("r" + std::to_string(b), "90001", b, "impulsive-1", 1.0)}, {}, {event}});
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    restarter.join();
    // Every commit that returned is there, once: reports by id, events by their reason.
    EXPECT_EQ(store->query_reports({}).size(), static_cast<std::size_t>(kBatches));
    const auto events = store->events(std::nullopt, 0);
    ASSERT_EQ(events.size(), static_cast<std::size_t>(kBatches));
    for (int b = 0; b < kBatches; ++b) {
      EXPECT_EQ(events[static_cast<std::size_t>(b)].reason, "batch-" + std::to_string(b));
    }
  }
  run("stop");
}

}  // namespace
}  // namespace argus::store
