#include "sqlite_handle.hpp"

#include <limits>

namespace argus::store::detail {

namespace {

std::string describe(sqlite3* db, int result_code) {
  // sqlite3_errmsg() has the specific message ("CHECK constraint failed: ..."); the extended
  // code's name tells the class of failure when the message is generic.
  const std::string generic = sqlite3_errstr(result_code);
  std::string message = db != nullptr ? sqlite3_errmsg(db) : generic;
  message += message == generic ? " (code " : " (" + generic + ", code ";
  message += std::to_string(result_code) + ")";
  return message;
}

}  // namespace

Database::Database(const std::string& path) : path_(path) {
  // NOMUTEX: SqliteStore serialises every use of the connection with its own mutex, so SQLite's
  // per-connection mutex would only be paid for twice. EXRESCODE: extended result codes
  // (SQLITE_CONSTRAINT_CHECK rather than SQLITE_CONSTRAINT) in every error.
  const int flags =
      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX | SQLITE_OPEN_EXRESCODE;
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = describe(db_, rc);
    sqlite3_close_v2(db_);  // a handle is returned even on failure and must be released
    db_ = nullptr;
    throw StoreError("sqlite store " + path_ + ": open: " + message);
  }
}

Database::~Database() {
  // close_v2 defers the close until every statement is finalised, which our RAII guarantees.
  sqlite3_close_v2(db_);
}

void Database::fail(int result_code, std::string_view operation) const {
  throw StoreError("sqlite store " + path_ + ": " + std::string(operation) + ": " +
                   describe(db_, result_code));
}

void Database::exec(std::string_view sql, std::string_view operation) {
  const std::string text(sql);
  char* error = nullptr;
  const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &error);
  if (rc != SQLITE_OK) {
    const std::string generic = sqlite3_errstr(rc);
    std::string message = error != nullptr ? error : generic;
    sqlite3_free(error);
    message += message == generic ? " (code " : " (" + generic + ", code ";
    throw StoreError("sqlite store " + path_ + ": " + std::string(operation) + ": " + message +
                     std::to_string(rc) + ")");
  }
}

std::optional<std::string> Database::query_text(std::string_view sql, std::string_view operation) {
  Statement statement(*this, sql, std::string(operation));
  if (!statement.step()) {
    return std::nullopt;
  }
  return statement.column_text(0);
}

std::optional<std::int64_t> Database::query_int64(std::string_view sql,
                                                  std::string_view operation) {
  Statement statement(*this, sql, std::string(operation));
  if (!statement.step()) {
    return std::nullopt;
  }
  return statement.column_int64(0);
}

Statement::Statement(Database& db, std::string_view sql, std::string operation)
    : db_(db), operation_(std::move(operation)) {
  if (sql.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw StoreError("sqlite store " + db_.path() + ": " + operation_ + ": statement too long");
  }
  const int rc =
      sqlite3_prepare_v2(db_.handle(), sql.data(), static_cast<int>(sql.size()), &stmt_, nullptr);
  if (rc != SQLITE_OK) {
    db_.fail(rc, operation_ + ": prepare");
  }
}

Statement::~Statement() {
  sqlite3_finalize(stmt_);
}

int Statement::parameter_index(std::string_view name) const {
  const std::string key(name);
  const int index = sqlite3_bind_parameter_index(stmt_, key.c_str());
  if (index == 0) {
    // A programming error (the SQL and the binding disagree), reported like any other failure.
    throw StoreError("sqlite store " + db_.path() + ": " + operation_ + ": no parameter " + key);
  }
  return index;
}

void Statement::bind(std::string_view name, std::string_view text) {
  // SQLITE_TRANSIENT: SQLite copies the bytes, so the caller's string may go away at once.
  const int rc =
      sqlite3_bind_text64(stmt_, parameter_index(name), text.data(),
                          static_cast<sqlite3_uint64>(text.size()), SQLITE_TRANSIENT, SQLITE_UTF8);
  if (rc != SQLITE_OK) {
    db_.fail(rc, operation_ + ": bind " + std::string(name));
  }
}

void Statement::bind(std::string_view name, std::int64_t value) {
  const int rc =
      sqlite3_bind_int64(stmt_, parameter_index(name), static_cast<sqlite3_int64>(value));
  if (rc != SQLITE_OK) {
    db_.fail(rc, operation_ + ": bind " + std::string(name));
  }
}

void Statement::bind(std::string_view name, double value) {
  // Note: SQLite stores a NaN as NULL, which the NOT NULL columns then refuse.
  const int rc = sqlite3_bind_double(stmt_, parameter_index(name), value);
  if (rc != SQLITE_OK) {
    db_.fail(rc, operation_ + ": bind " + std::string(name));
  }
}

void Statement::bind_null(std::string_view name) {
  const int rc = sqlite3_bind_null(stmt_, parameter_index(name));
  if (rc != SQLITE_OK) {
    db_.fail(rc, operation_ + ": bind " + std::string(name));
  }
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) {
    return true;
  }
  if (rc == SQLITE_DONE) {
    return false;
  }
  db_.fail(rc, operation_);
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

bool Statement::column_is_null(int column) const {
  return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}

std::int64_t Statement::column_int64(int column) const {
  return static_cast<std::int64_t>(sqlite3_column_int64(stmt_, column));
}

double Statement::column_double(int column) const {
  return sqlite3_column_double(stmt_, column);
}

std::string Statement::column_text(int column) const {
  // column_text first, then column_bytes: the order SQLite documents for a stable length.
  const unsigned char* text = sqlite3_column_text(stmt_, column);
  const int size = sqlite3_column_bytes(stmt_, column);
  if (text == nullptr) {
    return {};
  }
  return std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(size));
}

Transaction::Transaction(Database& db, std::string_view operation)
    : db_(db), operation_(operation) {
  db_.exec("BEGIN IMMEDIATE", operation_ + ": begin");
}

Transaction::~Transaction() {
  if (!open_) {
    return;
  }
  // Some errors (SQLITE_FULL, SQLITE_IOERR...) already rolled the transaction back; a second
  // ROLLBACK would then fail, so only issue it while one is open.
  if (sqlite3_get_autocommit(db_.handle()) == 0) {
    sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
  }
}

void Transaction::commit() {
  db_.exec("COMMIT", operation_ + ": commit");
  open_ = false;
}

}  // namespace argus::store::detail
