#pragma once
// The SQLite implementation of Store (private: callers go through open_store()).
#include <memory>
#include <string>

#include "argus/store/store.hpp"

namespace argus::store::detail {

// How long a writer waits for another connection's write lock before failing with SQLITE_BUSY.
// Long enough to ride out any one batch of another process on the same file.
inline constexpr int kBusyTimeoutMs = 5000;

// Opens `path` (a file, created if missing, or ":memory:"), sets WAL, synchronous=FULL, foreign
// keys and the busy timeout, and migrates the schema. Throws StoreError.
std::unique_ptr<Store> open_sqlite_store(const std::string& path);

}  // namespace argus::store::detail
