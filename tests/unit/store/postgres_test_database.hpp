#pragma once
// A private schema in the tests' PostgreSQL server, dropped at the end of the test, so that
// every test starts from an empty database and tests may run in parallel on one server.
//
// The server is the one tests/run-all.sh starts (tests/support/postgres-test-server.sh); its
// URL comes in ARGUS_TEST_POSTGRES_URL. Without it the PostgreSQL tests are skipped, unless
// ARGUS_REQUIRE_POSTGRES=1 (set by tests/run-all.sh, so CI never skips them silently).
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <pqxx/pqxx>
#include <random>
#include <string>

namespace argus::store::testing_postgres {

inline const char* server_url() {
  const char* url = std::getenv("ARGUS_TEST_POSTGRES_URL");
  return url != nullptr && *url != '\0' ? url : nullptr;
}

inline bool postgres_required() {
  const char* required = std::getenv("ARGUS_REQUIRE_POSTGRES");
  return required != nullptr && std::string(required) == "1";
}

// `url` with libpq's `options` parameter setting the search path to `schema`.
inline std::string url_with_search_path(const std::string& url, const std::string& schema) {
  const char separator = url.find('?') == std::string::npos ? '?' : '&';
  return url + separator + "options=-c%20search_path%3D" + schema;
}

class TestSchema {
 public:
  explicit TestSchema(const std::string& server) : server_(server) {
    static std::atomic<int> counter{0};
    std::random_device entropy;
    name_ = "argus_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" +
            std::to_string(entropy() % 100000);
    pqxx::connection admin(server_);
    pqxx::work tx(admin);
    tx.exec0("CREATE SCHEMA " + tx.quote_name(name_));
    tx.commit();
    url_ = url_with_search_path(server_, name_);
  }
  ~TestSchema() {
    try {
      pqxx::connection admin(server_);
      pqxx::work tx(admin);
      tx.exec0("DROP SCHEMA IF EXISTS " + tx.quote_name(name_) + " CASCADE");
      tx.commit();
    } catch (const std::exception&) {
      // The server may be gone (a restart test); a leftover schema only costs disk space.
    }
  }
  TestSchema(const TestSchema&) = delete;
  TestSchema& operator=(const TestSchema&) = delete;

  const std::string& url() const { return url_; }
  const std::string& name() const { return name_; }

 private:
  std::string server_;
  std::string name_;
  std::string url_;
};

}  // namespace argus::store::testing_postgres

// In a test body or SetUp(): skips the test when no PostgreSQL server is configured, or fails it
// when one is required.
#define ARGUS_POSTGRES_OR_SKIP()                                                            \
  do {                                                                                      \
    if (::argus::store::testing_postgres::server_url() == nullptr) {                        \
      if (::argus::store::testing_postgres::postgres_required()) {                          \
        FAIL() << "ARGUS_REQUIRE_POSTGRES=1 but ARGUS_TEST_POSTGRES_URL is not set";        \
      }                                                                                     \
      GTEST_SKIP() << "no PostgreSQL: set ARGUS_TEST_POSTGRES_URL (tests/run-all.sh does)"; \
    }                                                                                       \
  } while (false)
