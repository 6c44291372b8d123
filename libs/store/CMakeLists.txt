# libs/store: reports, tracks and events; SQLite (embedded default), PostgreSQL (scale-out).
argus_add_library(store PUBLIC_DEPS argus::io PRIVATE_DEPS PkgConfig::SQLITE3 PkgConfig::PQXX argus::io)
