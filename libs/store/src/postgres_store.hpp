#pragma once
// The PostgreSQL implementation of Store (private: callers go through open_store()), for
// scale-out: several argusd instances, one shard of the catalog each, write to one database and
// any of them reads every report (DESIGN.md, "Scale-out").
#include <chrono>
#include <memory>
#include <string>

#include "argus/store/store.hpp"

namespace argus::store::detail {

struct PostgresOptions {
  // How long an operation keeps trying to reconnect after the server went away (a restart, a
  // fail-over) before it gives up with a StoreError. The daemon does not acknowledge an input
  // whose commit failed, so a longer outage stalls the pipeline instead of losing data.
  std::chrono::milliseconds reconnect_timeout{std::chrono::seconds(60)};
};

// Connects to `url` (a libpq connection URI, postgresql://user@host:port/db?...) and migrates
// the schema (serialised across processes by an advisory lock, so that N instances may start
// together). Throws StoreError with the URL (password redacted) and the reason.
std::unique_ptr<Store> open_postgres_store(const std::string& url, const PostgresOptions& options);

// postgresql://user:secret@host/db -> postgresql://user:***@host/db: for messages and logs.
std::string redact_store_url(const std::string& url);

}  // namespace argus::store::detail
