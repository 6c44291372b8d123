#pragma once
// Private RAII layer over the SQLite C API (https://sqlite.org/c3ref/intro.html): a connection,
// a prepared statement, a transaction. Every failure becomes a StoreError that names the
// database, the operation and SQLite's own message, so that a log line says what went wrong
// without a debugger.
#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "argus/store/store.hpp"

namespace argus::store::detail {

// One SQLite connection. Not thread-safe by itself: SqliteStore guards it with a mutex.
class Database {
 public:
  // Opens (creating if needed) `path`; ":memory:" is a private in-memory database.
  explicit Database(const std::string& path);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  sqlite3* handle() const { return db_; }
  const std::string& path() const { return path_; }

  // Runs one or more SQL statements that return no rows of interest (DDL, PRAGMA, BEGIN...).
  void exec(std::string_view sql, std::string_view operation);
  // Runs a statement that returns one row with one column and gives that column as text /
  // integer (e.g. "PRAGMA journal_mode=WAL"); nullopt when no row comes back.
  std::optional<std::string> query_text(std::string_view sql, std::string_view operation);
  std::optional<std::int64_t> query_int64(std::string_view sql, std::string_view operation);

  // A StoreError for the last failure on this connection: "<path>: <operation>: <message>".
  [[noreturn]] void fail(int result_code, std::string_view operation) const;

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

// A prepared statement with named parameters (":name"), reset for reuse after each execution.
class Statement {
 public:
  Statement(Database& db, std::string_view sql, std::string operation);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void bind(std::string_view name, std::string_view text);
  void bind(std::string_view name, std::int64_t value);
  void bind(std::string_view name, double value);
  void bind_null(std::string_view name);
  template <typename T>
  void bind(std::string_view name, const std::optional<T>& value) {
    if (value) {
      bind(name, *value);
    } else {
      bind_null(name);
    }
  }

  // Advances; true while a row is available. Throws StoreError on failure.
  bool step();
  // Runs a statement that returns no rows, then makes it ready for the next bindings.
  void run();
  // Clears the bindings and rewinds, ready for the next execution.
  void reset();

  bool column_is_null(int column) const;
  std::int64_t column_int64(int column) const;
  double column_double(int column) const;
  std::string column_text(int column) const;

 private:
  int parameter_index(std::string_view name) const;

  Database& db_;
  sqlite3_stmt* stmt_ = nullptr;
  std::string operation_;
};

// BEGIN IMMEDIATE ... COMMIT, rolled back by the destructor unless commit() succeeded.
// IMMEDIATE takes the write lock at once, so a second writer (another process on the same file)
// waits out the busy timeout at BEGIN rather than failing half-way through a batch.
class Transaction {
 public:
  Transaction(Database& db, std::string_view operation);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  void commit();

 private:
  Database& db_;
  std::string operation_;
  bool open_ = true;
};

}  // namespace argus::store::detail
